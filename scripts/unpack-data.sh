#!/usr/bin/env bash
# Unpacks the motion-capture archives of ../shared/data into the cache (outside git), once.
# Usage: scripts/unpack-data.sh [SHARED_DATA_DIR] [CACHE_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
shared="${1:-$here/../shared/data}"
cache="${2:-${SINC_DATA_CACHE:-$here/build/data-cache}}"
mkdir -p "$cache"
for archive in bandai-namco-1 bandai-namco-2 hdm05-subset cmu-subset cmu-extra reactidle deepmimic quaternius-ual; do
  src="$shared/$archive.tar.xz"
  dst="$cache/$archive"
  if [ -f "$dst/.unpacked" ]; then continue; fi
  if [ ! -f "$src" ]; then echo "unpack-data: $src not found, skipping" >&2; continue; fi
  echo "unpack-data: $archive -> $dst"
  rm -rf "$dst.tmp" && mkdir -p "$dst.tmp"
  tar -xJf "$src" -C "$dst.tmp"
  rm -rf "$dst" && mv "$dst.tmp" "$dst" && touch "$dst/.unpacked"
done
