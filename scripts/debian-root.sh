# Debian roots for the test tiers that need another system (sourced by scripts/test-blender4.sh
# and scripts/test-addon-bundle.sh; they define skip() and say() first, and set R, CACHE, MIRROR).
# A machine that cannot build or mount a root gets skip "<why>"; nothing here fails silently.

# debian_root SUITE GIGABYTES "PACKAGES": the root $R of SUITE with PACKAGES installed (cached:
# rebuilt only when the package list changes), needing GIGABYTES free the first time.
debian_root() {
  local suite=$1 gigabytes=$2 packages=$3
  [ -x "$R/usr/bin/apt-get" ] && [ "$(cat "$R/.sinc-packages" 2>/dev/null)" = "$packages" ] && return 0
  local free_kb
  free_kb=$(df -Pk "$(dirname "$CACHE")" 2>/dev/null | awk 'NR == 2 {print $4}')
  [ "${free_kb:-0}" -gt $((gigabytes * 1024 * 1024)) ] || skip "less than $gigabytes GB free under $(dirname "$CACHE") for the $suite root"
  command -v debootstrap >/dev/null || apt-get install -y -q debootstrap >/dev/null 2>&1 || skip "debootstrap is not installed and apt-get could not install it"
  mkdir -p "$CACHE"
  if [ ! -x "$R/usr/bin/apt-get" ]; then
    say "creating the Debian $suite root in $R (debootstrap, ~2 min)"
    rm -rf "$R"
    debootstrap --variant=minbase "$suite" "$R" "$MIRROR" > "$CACHE/debootstrap.log" 2>&1 ||
      { rm -rf "$R"; skip "debootstrap $suite from $MIRROR failed (network?): see $CACHE/debootstrap.log"; }
  fi
  cp /etc/resolv.conf "$R/etc/resolv.conf" 2>/dev/null || true
  say "installing $packages in the root (~3 min)"
  chroot "$R" /bin/bash -c "apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $packages" \
    > "$CACHE/apt.log" 2>&1 || skip "apt-get install in the $suite root failed (network?): see $CACHE/apt.log"
  echo "$packages" > "$R/.sinc-packages"
}

# root_bind SOURCE TARGET (or proc): mounted for this run only, unmounted on exit.
ROOT_MOUNTS=()
root_unmount_all() { for ((i = ${#ROOT_MOUNTS[@]} - 1; i >= 0; i--)); do umount -l "${ROOT_MOUNTS[$i]}" 2>/dev/null || true; done; }
trap root_unmount_all EXIT
root_bind() {
  mkdir -p "$2"
  mountpoint -q "$2" && return 0
  if [ "$1" = proc ]; then mount -t proc proc "$2"; else mount --bind "$1" "$2"; fi ||
    skip "cannot mount $2 (no mount privilege here)"
  ROOT_MOUNTS+=("$2")
}

# in_root COMMAND: a login-free shell in the root with a clean environment.
in_root() { chroot "$R" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/tmp/sinc-home LANG=C.UTF-8 /bin/bash -c "$*"; }
