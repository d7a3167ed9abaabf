#!/usr/bin/env bash
# Installs the deployment files of deploy/layout.txt (the one list of what goes
# where): Fast DDS profiles, component configs, launch files and environment
# files under SYSCONFDIR/pasillo, the systemd units (prefix filled in) in UNITDIR.
#   deploy/install.sh companion|ground [--prefix /usr/local] [--sysconfdir /etc]
#                     [--unitdir /etc/systemd/system] [--force]
#       one host's share, for a source install; the programs come first from
#       `cmake --install build --prefix PREFIX`. An existing pasillo.env or
#       instance file is kept unless --force (it holds the host's addresses).
#       Prints what to run next; it never starts anything.
#   deploy/install.sh --package NAME --destdir DIR [--prefix P] [--sysconfdir D] [--unitdir U]
#       one Debian package's share staged under DIR (cmake/packaging.cmake).
#   deploy/install.sh --list NAME [--prefix P] [--sysconfdir D] [--unitdir U]
#       prints "KIND PATH" for each file of package NAME (its conffiles, tests).
set -euo pipefail

fail() { echo "install.sh: $*" >&2; exit 2; }
role='' package='' mode=''
case "${1:-}" in
  companion|ground) role=$1 mode=role; shift ;;
  --package|--list) mode=${1#--}; package=${2:?$1 needs a package name}; shift 2 ;;
  *) fail "the first argument must be companion, ground, --package NAME or --list NAME, got '${1:-}'" ;;
esac
prefix=/usr/local sysconfdir=/etc unitdir=/etc/systemd/system force=0 destdir=''
while [ $# -gt 0 ]; do
  case "$1" in
    --prefix) prefix=${2:?--prefix needs a folder}; shift 2 ;;
    --sysconfdir) sysconfdir=${2:?--sysconfdir needs a folder}; shift 2 ;;
    --unitdir) unitdir=${2:?--unitdir needs a folder}; shift 2 ;;
    --force) force=1; shift ;;
    --destdir) destdir=${2:?--destdir needs a folder}; shift 2 ;;
    *) fail "unknown option '$1'" ;;
  esac
done
[ "$mode" != package ] || [ -n "$destdir" ] || fail "--package needs --destdir DIR"
[ "$mode" = package ] && force=1   # a package's staging folder holds no host edits
deploy=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
etc=$sysconfdir/pasillo

entries() {  # "KIND SOURCE FOLDER" for each file of layout.txt this host or package gets
  local pkg hosts kind source to file
  while read -r pkg hosts kind source to; do
    case "$pkg" in '' | '#'*) continue ;; esac
    if [ "$mode" = role ]; then
      [ "$hosts" = both ] || [ "$hosts" = "$role" ] || continue
    else
      [ "$pkg" = "$package" ] || continue
    fi
    to=${to/@ETC@/$etc}
    to=${to/@UNITDIR@/$unitdir}
    for file in "$deploy"/$source; do
      if [ -e "$file" ]; then echo "$kind $file $to"; fi
    done
  done < "$deploy/layout.txt"
}
render() {  # render SRC DST: the unit with the install paths filled in
  sed -e "s#@PREFIX@#$prefix#g" -e "s#@SYSCONFDIR@#$sysconfdir#g" "$1" > "$2"
}
keep_or_copy() {  # host files: never overwrite the host's edits without --force
  if [ -e "$2" ] && [ "$force" -eq 0 ]; then
    echo "kept     ${2#"$destdir"} (exists; --force replaces it)"
    return
  fi
  sed -e "s#^PASILLO_PROFILES_DIR=.*#PASILLO_PROFILES_DIR=$etc/profiles#" \
      -e "s#^PASILLO_CONFIG_DIR=.*#PASILLO_CONFIG_DIR=$etc/config#" \
      -e "s#^PASILLO_SECURITY_DIR=.*#PASILLO_SECURITY_DIR=$etc/security#" "$1" > "$2"
  echo "wrote    ${2#"$destdir"}"
}

if [ "$mode" = list ]; then
  entries | while read -r kind file to; do echo "$kind $to/$(basename "$file")"; done
  exit 0
fi
[ "$mode" = package ] || [ -x "$prefix/bin/pasillo" ] ||
  echo "install.sh: warning: $prefix/bin/pasillo is missing (cmake --install build --prefix $prefix)" >&2
found=0
while read -r kind file to; do
  found=1
  dest=$destdir$to/$(basename "$file")
  mkdir -p "$destdir$to"
  case "$kind" in
    copy) cp "$file" "$dest"; echo "wrote    ${dest#"$destdir"}" ;;
    host) keep_or_copy "$file" "$dest" ;;
    unit) render "$file" "$dest"; echo "wrote    ${dest#"$destdir"}" ;;
    *) fail "layout.txt: unknown kind '$kind' for $file" ;;
  esac
  chmod 0644 "$dest"
done < <(entries)
[ "$found" -eq 1 ] || fail "layout.txt has no files for ${role:-package $package}"
[ "$mode" = role ] || exit 0
cat <<NEXT
next, as root on the $role:
  id pasillo >/dev/null 2>&1 || useradd --system --no-create-home --groups dialout pasillo
  \$EDITOR $etc/pasillo.env          # this host's address, the peers, the domain, the profile
  systemctl daemon-reload
  systemctl enable --now pasillo-$role.target
  journalctl -f -u 'pasillo-*'
NEXT
