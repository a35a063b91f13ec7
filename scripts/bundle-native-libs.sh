#!/usr/bin/env bash
# Makes a copy of the native module self-contained (issue "Blender where users are": an
# official Blender has no LibTorch): every shared library it loads, except the C runtime that
# any Linux running Blender has (glibc's libraries, libstdc++, libgcc_s), is copied into
# DIR/libs/, and each copied file gets RUNPATH $ORIGIN (the module: $ORIGIN/libs), so the
# loader finds them there and nowhere else. BLAS and LAPACK are renamed (libsinc-blas.so.3,
# libsinc-lapack.so.3): Debian's libblas.so.3 is whichever BLAS the system's alternatives pick,
# and a process that already loaded the reference BLAS under that name (numpy can) would hand it
# to LibTorch, ~30x slower.
#   scripts/bundle-native-libs.sh MODULE.so      (MODULE.so is patched in place; libs/ beside it)
# Needs patchelf (apt-get install patchelf) and the libraries installed where ldd finds them.
set -euo pipefail
MODULE="$(realpath "$1")"
DIR="$(dirname "$MODULE")"
LIBS="$DIR/libs"
command -v patchelf >/dev/null || { echo "bundle-native-libs: patchelf is missing (apt-get install patchelf)" >&2; exit 1; }
SYSTEM='^(linux-vdso|ld-linux.*|libc|libm|libdl|libpthread|librt|libresolv|libutil|libanl|libnsl|libBrokenLocale|libmvec|libstdc\+\+|libgcc_s)\.so'
declare -A RENAME=([libblas.so.3]=libsinc-blas.so.3 [liblapack.so.3]=libsinc-lapack.so.3)
rm -rf "$LIBS"
mkdir -p "$LIBS"
# "NAME PATH" of every library the module loads but the C runtime (ldd walks the whole closure).
bundled_deps() {
  ldd "$MODULE" | while read -r name arrow path _; do
    [ "$arrow" = "=>" ] && ! [[ "$name" =~ $SYSTEM ]] && echo "$name $path"
  done || true
}
while read -r name path; do
  [ -f "$path" ] || { echo "bundle-native-libs: $name not found ($path)" >&2; exit 1; }
  cp -L "$path" "$LIBS/${RENAME[$name]:-$name}"
done < <(bundled_deps)
chmod u+w "$LIBS"/*
for f in "$MODULE" "$LIBS"/*; do
  for old in "${!RENAME[@]}"; do
    if patchelf --print-needed "$f" | grep -qx "$old"; then patchelf --replace-needed "$old" "${RENAME[$old]}" "$f"; fi
  done
done
for old in "${!RENAME[@]}"; do
  [ -f "$LIBS/${RENAME[$old]}" ] && patchelf --set-soname "${RENAME[$old]}" "$LIBS/${RENAME[$old]}"
done
for f in "$LIBS"/*; do patchelf --set-rpath '$ORIGIN' "$f"; done
patchelf --set-rpath '$ORIGIN/libs' "$MODULE"
# Every dependency must now resolve inside libs/ (or to the C runtime).
outside=0
while read -r name path; do
  case "$path" in "$LIBS"/*) ;; *) echo "bundle-native-libs: $name resolves to $path, not libs/" >&2; outside=1 ;; esac
done < <(bundled_deps)
[ "$outside" = 0 ] || exit 1
echo "bundle-native-libs: $(ls "$LIBS" | wc -l) libraries, $(du -sh "$LIBS" | cut -f1) in $LIBS" >&2
