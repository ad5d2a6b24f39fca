#!/usr/bin/env bash
# Installs a .deb into a clean root and runs a script there:
#   tests/package/clean_root.sh PACKAGE.deb SCRIPT [FILE...]
# The root is this machine's system seen through a scratch layer: /usr, /etc
# and /var are overlays (the system's files below, the root's writes in a
# temporary layer above, so nothing of the machine changes), /tmp is empty,
# /dev and /proc are the machine's, and nothing else is there (no /work, /home,
# /root, /opt: no source or build tree, no pyenv). In it, dpkg -i installs the
# package, checking its Depends against the system's packages, and SCRIPT runs
# in /tmp with a bare environment (PATH=/usr/bin:/bin:/usr/sbin:/sbin,
# HOME=/tmp); the FILEs are copied to /tmp beside it. What the script leaves
# in /tmp/out is copied to $CLEAN_ROOT_OUT when set. Everything lives in a
# private mount namespace (unshare -m) and is gone when it exits.
# Needs root and overlayfs; exits 77 (skipped) without them.
set -euo pipefail
deb=$(realpath "$1")
script=$(realpath "$2")
shift 2
if [ "$(id -u)" -ne 0 ] || ! command -v unshare > /dev/null || ! grep -qw overlay /proc/filesystems; then
  echo "clean_root: needs root, unshare and overlayfs; skipped" >&2
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/files"
cp "$deb" "$work/files/package.deb"
cp "$script" "$work/files/script.sh"
for f in "$@"; do cp -r "$f" "$work/files/"; done

# The part that runs in the private mount namespace.
cat > "$work/inside.sh" <<'SH'
set -euo pipefail
work=$1
root=$work/root
mkdir -p "$root"/{usr,etc,var,tmp,dev,proc}
# Debian 12's merged /usr: /bin, /lib, ... are links into /usr.
for l in bin sbin lib lib32 lib64 libx32; do
  if [ -L "/$l" ]; then ln -s "$(readlink "/$l")" "$root/$l"; fi
done
for d in usr etc var; do
  mkdir -p "$work/upper/$d" "$work/scratch/$d"
  mount -t overlay overlay -o "lowerdir=/$d,upperdir=$work/upper/$d,workdir=$work/scratch/$d" "$root/$d"
done
mount -t tmpfs tmpfs "$root/tmp"
mount --rbind /dev "$root/dev"
mount --rbind /proc "$root/proc"
cp -r "$work/files/." "$root/tmp/"
bare=(env -i PATH=/usr/bin:/bin:/usr/sbin:/sbin HOME=/tmp LANG=C.UTF-8)
if ! chroot "$root" "${bare[@]}" dpkg -i /tmp/package.deb > "$work/dpkg.log" 2>&1; then
  cat "$work/dpkg.log"
  echo "clean_root: dpkg -i failed" >&2
  exit 1
fi
chroot "$root" "${bare[@]}" bash -c 'cd /tmp && bash /tmp/script.sh'
if [ -d "$root/tmp/out" ]; then cp -r "$root/tmp/out" "$work/out"; fi
SH
unshare -m --propagation private bash "$work/inside.sh" "$work"
if [ -n "${CLEAN_ROOT_OUT:-}" ] && [ -d "$work/out" ]; then cp -r "$work/out" "$CLEAN_ROOT_OUT"; fi
