#!/usr/bin/env bash
# Makes ROOT a clean folder root for `dpkg --root=ROOT`, far smaller and faster
# than a debootstrap: the merged-/usr layout, the host's sh, getent, useradd,
# usermod and systemctl with their libraries (what pasillo's maintainer scripts
# run, chrooted by dpkg), Debian's base passwd and group, and an empty dpkg
# database. `package_root.sh --status ROOT PACKAGE...` then records the host's
# installed PACKAGEs in ROOT's database (their status only, no files), so
# dpkg's dependency check runs against them.
#   package_root.sh ROOT | package_root.sh --status ROOT PACKAGE...
set -euo pipefail

if [ "${1:-}" = --status ]; then
  root=${2:?usage: package_root.sh --status ROOT PACKAGE...}
  shift 2
  for package in "$@"; do
    dpkg-query -s "$package" >> "$root/var/lib/dpkg/status"
    echo >> "$root/var/lib/dpkg/status"
    touch "$root/var/lib/dpkg/info/$(dpkg-query -W -f '${binary:Package}' "$package").list"
  done
  exit 0
fi
root=${1:?usage: package_root.sh ROOT}
mkdir -p "$root"/usr/{bin,sbin,lib,lib64} "$root"/etc "$root"/tmp "$root"/var/lib/dpkg/{info,updates}
for dir in bin sbin lib lib64; do ln -sfn "usr/$dir" "$root/$dir"; done
touch "$root/var/lib/dpkg/status"
for program in /usr/bin/dash /usr/bin/getent /usr/sbin/useradd /usr/sbin/usermod /usr/sbin/nologin /usr/bin/systemctl; do
  cp "$program" "$root$program"
  ldd "$program" | grep -o '/[^ ]*' | while read -r library; do
    [ -e "$root$library" ] || cp --parents -L "$library" "$root"
  done
done
ln -sfn dash "$root/usr/bin/sh"
cp /usr/share/base-passwd/passwd.master "$root/etc/passwd"
cp /usr/share/base-passwd/group.master "$root/etc/group"
sed 's/:.*/:*:::::::/' "$root/etc/passwd" > "$root/etc/shadow"
sed 's/:.*/:*::/' "$root/etc/group" > "$root/etc/gshadow"
chmod 0640 "$root/etc/shadow" "$root/etc/gshadow"
cp /etc/login.defs "$root/etc/login.defs"
