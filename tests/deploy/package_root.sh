#!/usr/bin/env bash
# Makes ROOT a clean folder root for `dpkg --root=ROOT`, far smaller and faster
# than a debootstrap: the merged-/usr layout, the host's sh, getent, useradd,
# usermod and systemctl with their libraries (what pasillo's maintainer scripts
# run, chrooted by dpkg), /dev/null, Debian's base passwd and group, systemd's
# own units, an empty dpkg database. `package_root.sh --status ROOT PACKAGE...` then records the host's
# installed PACKAGEs in ROOT's database (their status only, no files), so
# dpkg's dependency check runs against them.
#   package_root.sh ROOT | package_root.sh --status ROOT PACKAGE...
set -euo pipefail

if [ "${1:-}" = --status ]; then
  root=${2:?usage: package_root.sh --status ROOT PACKAGE...}
  shift 2
  for name in "$@"; do
    package=$name   # a virtual package: the installed package that provides it
    [ "$(dpkg-query -W -f '${db:Status-Status}' "$name" 2>/dev/null)" = installed ] ||
      package=$(dpkg-query -W -f '${Package} ${Provides}\n' | awk -v n="$name" '
        { for (i = 2; i <= NF; i++) { p = $i; sub(/,$/, "", p); if (p == n && !found) found = $1 } } END { print found }')
    [ -n "$package" ] || { echo "package_root.sh: $name is not installed on this host" >&2; exit 1; }
    { dpkg-query -s "$package"; echo; } >> "$root/var/lib/dpkg/status"
    for file in list md5sums; do
      touch "$root/var/lib/dpkg/info/$(dpkg-query -W -f '${binary:Package}' "$package").$file"
    done
  done
  exit 0
fi
root=${1:?usage: package_root.sh ROOT}
mkdir -p "$root"/usr/{bin,sbin,lib,lib64} "$root"/etc "$root"/tmp "$root"/var/lib/dpkg/{info,updates}
for dir in bin sbin lib lib64; do ln -sfn "usr/$dir" "$root/$dir"; done
touch "$root/var/lib/dpkg/status"
mkdir -p "$root/dev" && mknod -m 0666 "$root/dev/null" c 1 3   # as debootstrap makes it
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
# systemd's own units (sysinit.target, network-online.target...), as on a host with
# systemd installed, for `systemd-analyze --root=ROOT verify`.
dpkg-query -L systemd | grep '^/\(usr/\)\?lib/systemd/system/.' | while read -r unit; do
  if [ -f "$unit" ] || [ -L "$unit" ]; then cp -P --parents "$unit" "$root"; fi
done
