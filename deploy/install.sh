#!/usr/bin/env bash
# Installs one host's share of pasillo: its environment file, the Fast DDS
# profiles, the component configs and launch files under SYSCONFDIR/pasillo,
# and the systemd units (with the prefix filled in) in UNITDIR.
#   deploy/install.sh companion|ground [--prefix /usr/local] [--sysconfdir /etc]
#                     [--unitdir /etc/systemd/system] [--force]
# The programs come first from `cmake --install build --prefix PREFIX`.
# An existing pasillo.env or instance file is kept unless --force (it holds the
# host's addresses). Prints what to run next; it never starts anything.
set -euo pipefail

fail() { echo "install.sh: $*" >&2; exit 2; }
role=${1:-}
[ "$role" = companion ] || [ "$role" = ground ] || fail "the first argument must be companion or ground, got '${role}'"
shift
prefix=/usr/local sysconfdir=/etc unitdir=/etc/systemd/system force=0
while [ $# -gt 0 ]; do
  case "$1" in
    --prefix) prefix=${2:?--prefix needs a folder}; shift 2 ;;
    --sysconfdir) sysconfdir=${2:?--sysconfdir needs a folder}; shift 2 ;;
    --unitdir) unitdir=${2:?--unitdir needs a folder}; shift 2 ;;
    --force) force=1; shift ;;
    *) fail "unknown option '$1'" ;;
  esac
done
deploy=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
etc=$sysconfdir/pasillo
[ -x "$prefix/bin/pasillo" ] || echo "install.sh: warning: $prefix/bin/pasillo is missing (cmake --install build --prefix $prefix)" >&2

render() {  # render SRC DST: the unit or env file with the install paths filled in
  sed -e "s#@PREFIX@#$prefix#g" -e "s#@SYSCONFDIR@#$sysconfdir#g" "$1" > "$2"
}
keep_or_copy() {  # host files: never overwrite the host's edits without --force
  if [ -e "$2" ] && [ "$force" -eq 0 ]; then
    echo "kept     $2 (exists; --force replaces it)"
  else
    sed -e "s#^PASILLO_PROFILES_DIR=.*#PASILLO_PROFILES_DIR=$etc/profiles#" \
        -e "s#^PASILLO_CONFIG_DIR=.*#PASILLO_CONFIG_DIR=$etc/config#" \
        -e "s#^PASILLO_SECURITY_DIR=.*#PASILLO_SECURITY_DIR=$etc/security#" "$1" > "$2"
    echo "wrote    $2"
  fi
}

mkdir -p "$etc/profiles" "$etc/config" "$etc/launch" "$unitdir"
cp "$deploy"/profiles/*.xml "$etc/profiles/"
cp "$deploy"/config/*.yaml "$etc/config/"
cp "$deploy/$role"/launch/*.yaml "$etc/launch/"
echo "wrote    $etc/profiles/ $etc/config/ $etc/launch/"
keep_or_copy "$deploy/$role/pasillo.env" "$etc/pasillo.env"
for f in "$deploy/$role"/systemd/*.env; do
  [ -e "$f" ] && keep_or_copy "$f" "$etc/$(basename "$f")"
done
for f in "$deploy"/systemd/*.service "$deploy/$role"/systemd/*.target; do
  render "$f" "$unitdir/$(basename "$f")"
done
echo "wrote    $unitdir/ ($(cd "$unitdir" && ls pasillo-* | tr '\n' ' '))"
cat <<NEXT
next, as root on the $role:
  id pasillo >/dev/null 2>&1 || useradd --system --no-create-home --groups dialout pasillo
  \$EDITOR $etc/pasillo.env          # this host's address, the peers, the domain, the profile
  systemctl daemon-reload
  systemctl enable --now pasillo-$role.target
  journalctl -f -u 'pasillo-*'
NEXT
