#!/usr/bin/env bash
# The Debian packages (cmake/packaging.cmake) from BUILD_DIR, end to end: cpack
# makes them; each holds its programs (every program of BUILD_DIR/bin in one
# package) and deploy/layout.txt's files, its /etc files as conffiles; only
# pasillo-ground depends on OpenCV's GUI. dpkg installs them into a clean folder
# root (tests/deploy/package_root.sh) with its dependency check: refused while
# the root lacks the Depends, done once it has them; the postinst, chrooted,
# makes the pasillo user. apt-get -s resolves every Depends on a system with
# nothing installed. Every unit passes `systemd-analyze --root verify` (its
# ExecStart resolved inside the root). A reinstall keeps an edited conffile and
# the user; removal disables an enabled target and keeps the conffiles; purge
# removes them. Prints the time of each step.
#   test_package.sh BUILD_DIR
set -euo pipefail
build=$(cd "${1:?usage: test_package.sh BUILD_DIR}" && pwd)
[ "$(id -u)" -eq 0 ] || { echo "test_package.sh: skipped: dpkg --root chroots, which needs root"; exit 77; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
work=$(mktemp -d /tmp/pasillo-package-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
t0=$SECONDS
step() { echo "[$((SECONDS - t0)) s] $*"; }

# cpack: one .deb per package, for this build's architecture.
(cd "$build" && cpack -G DEB -B "$work/out") > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
mapfile -t debs < <(ls "$work"/out/*.deb)
[ "${#debs[@]}" -ge 1 ] || fail "cpack made no .deb"
step "cpack: $(for d in "${debs[@]}"; do printf '%s (%s KiB) ' "$(basename "$d")" $(($(stat -c %s "$d") / 1024)); done)"
arch=$(dpkg --print-architecture)
grep -q '^CMAKE_CROSSCOMPILING:.*=ON' "$build/CMakeCache.txt" 2>/dev/null &&
  fail "a cross build: install its packages on the target (docs/DEPLOYMENT.md)"

field() { dpkg-deb -f "$1" "$2"; }
deb_of() { printf '%s\n' "${debs[@]}" | grep "/$1_[^_]*_$arch\.deb$"; }
pasillo_deb=$(deb_of pasillo) || fail "no pasillo_*_$arch.deb"
packaged_programs=''
for deb in "${debs[@]}"; do
  package=$(field "$deb" Package)
  [ "$(field "$deb" Architecture)" = "$arch" ] || fail "$package: Architecture $(field "$deb" Architecture)"
  depends=$(field "$deb" Depends)
  grep -q 'libc6' <<< "$depends" || fail "$package: Depends without shlibdeps' libc6: $depends"
  contents=$(dpkg-deb -c "$deb" | awk '{print $6}' | sed 's#^\./#/#')
  if grep -E '\.(pem|p7s|srl|csr)$|/private/' <<< "$contents"; then fail "$package ships security material"; fi
  programs=$(sed -n 's#^/usr/bin/\(.\)#\1#p' <<< "$contents")
  [ -n "$programs" ] || fail "$package: no programs"
  packaged_programs+="$programs"$'\n'
  # deploy/layout.txt's files for the package, the /etc ones its conffiles.
  listed=$("$source_dir/deploy/install.sh" --list "$package" --prefix /usr --sysconfdir /etc \
    --unitdir /lib/systemd/system 2>/dev/null || true)
  for path in $(awk '{print $2}' <<< "$listed"); do
    grep -qx "$path" <<< "$contents" || fail "$package: no $path"
  done
  dpkg-deb -e "$deb" "$work/control-$package"
  want=$(awk '$2 ~ /^\/etc\// {print $2}' <<< "$listed" | sort)
  have=$(sort "$work/control-$package/conffiles" 2>/dev/null || true)
  [ "$want" = "$have" ] || fail "$package: conffiles '$have', layout.txt's /etc files '$want'"
  if [ "$package" != pasillo-ground ] && grep -q 'libopencv-\(highgui\|videoio\)' <<< "$depends"; then
    fail "$package depends on OpenCV's GUI: $depends"
  fi
done
grep -qx pasillo-laser <<< "$packaged_programs" || fail "pasillo-laser is in no package"
for program in $(ls "$build/bin"); do
  [ "$(grep -cx "$program" <<< "$packaged_programs")" -eq 1 ] ||
    fail "$program (in $build/bin) is in $(grep -cx "$program" <<< "$packaged_programs") packages"
done
if grep -q '^PASILLO_CLI_PNG:BOOL=OFF' "$build/CMakeCache.txt" && grep -q libopencv <<< "$(field "$pasillo_deb" Depends)"; then
  fail "pasillo depends on OpenCV with PASILLO_CLI_PNG=OFF"
fi
step "contents, conffiles and Depends of ${#debs[@]} packages checked"

# apt: every Depends resolves on a system with nothing installed (the archives apt
# knows); without apt lists (no apt-get update yet), on this host as it is.
: > "$work/empty_status"
status_option=(-o Dir::State::status="$work/empty_status")
if ! compgen -G '/var/lib/apt/lists/*_Packages*' > /dev/null; then
  echo "test_package.sh: no apt lists: apt-get -s against this host's installed packages"
  status_option=()
fi
apt-get install -s "${status_option[@]}" "${debs[@]}" > "$work/apt.log" 2>&1 ||
  { cat "$work/apt.log"; fail "apt-get install -s: the Depends are not satisfiable"; }
for deb in "${debs[@]}"; do
  grep -q "^Inst $(field "$deb" Package) " "$work/apt.log" || fail "apt-get -s does not install $deb"
done
step "apt-get -s: the packages install on an empty system ($(grep -c '^Inst' "$work/apt.log") packages)"

# dpkg into a clean root: the dependency check refuses, then (Depends recorded) installs.
root=$work/root
"$here/package_root.sh" "$root"
if dpkg --root="$root" -i "${debs[@]}" > "$work/dpkg.log" 2>&1; then fail "dpkg installed without the Depends"; fi
grep -q 'dependency problems' "$work/dpkg.log" || { cat "$work/dpkg.log"; fail "dpkg failed otherwise"; }
needed=$(for deb in "${debs[@]}"; do field "$deb" Depends; echo ,; done | tr ',' '\n' |
  sed 's/^ *//; s/[ (|].*//' | grep -v '^pasillo\|^$' | sort -u)
# shellcheck disable=SC2086
"$here/package_root.sh" --status "$root" $needed
dpkg --root="$root" --configure -a > "$work/dpkg.log" 2>&1 || { cat "$work/dpkg.log"; fail "dpkg --configure"; }
for deb in "${debs[@]}"; do
  package=$(field "$deb" Package)
  [ "$(dpkg-query --root="$root" -W -f '${db:Status-Abbrev}' "$package")" = "ii " ] ||
    fail "$package is not installed in the root"
  for path in $(dpkg-deb -c "$deb" | awk '$1 !~ /^d/ {print $6}' | sed 's#^\./##'); do
    [ -e "$root/$path" ] || fail "$package: /$path missing in the root"
  done
done
[ -z "$(dpkg --root="$root" --audit)" ] || fail "dpkg --audit: $(dpkg --root="$root" --audit)"
if grep -rl '@[A-Z_]\{2,\}@' "$root/lib/systemd/system"/pasillo-* "$root/etc/pasillo"; then fail "placeholders left"; fi
grep -q '^pasillo:x:[0-9]*:[0-9]*:.*:/usr/sbin/nologin$' "$root/etc/passwd" || fail "postinst made no pasillo user"
grep -q '^dialout:.*pasillo' "$root/etc/group" || fail "pasillo is not in dialout"
step "dpkg --root: refused without the Depends, installed with them; the pasillo user exists"

# Every unit, with the instances the targets want and one of each template.
units=$(cd "$root/lib/systemd/system" && ls pasillo-*)
check=''
for unit in $units; do
  case "$unit" in
    *.target) check+=" $unit $(sed -n 's/^Wants=//p' "$root/lib/systemd/system/$unit" | tr '\n' ' ')" ;;
    *@.service) check+=" ${unit%@.service}@check.service" ;;
    *) check+=" $unit" ;;
  esac
done
verify() { (cd "$work" && systemd-analyze --root="$root" verify --man=no "$@" 2>&1); }
# shellcheck disable=SC2086
out=$(verify $check) || fail "systemd-analyze verify: $out"
[ -z "$out" ] || fail "systemd-analyze verify: $out"
mv "$root/usr/bin/pasillo-filter" "$work/moved"
if verify pasillo-filter@main.service > /dev/null; then fail "verify does not look inside the root"; fi
mv "$work/moved" "$root/usr/bin/pasillo-filter"
step "systemd-analyze --root verify: $(wc -w <<< "$check") units"

# Reinstall: the host's edit of a conffile and the one pasillo user stay.
echo "# edited" >> "$root/etc/pasillo/pasillo.env"
dpkg --root="$root" -i "$pasillo_deb" > "$work/dpkg.log" 2>&1 || { cat "$work/dpkg.log"; fail "reinstall"; }
grep -q '^# edited$' "$root/etc/pasillo/pasillo.env" || fail "the reinstall lost the edit of pasillo.env"
[ "$(grep -c '^pasillo:' "$root/etc/passwd")" -eq 1 ] || fail "the reinstall made a second pasillo user"
# Removal: the enabled target disabled, conffiles kept; purge: conffiles gone.
systemctl --root="$root" enable pasillo-companion.target > /dev/null 2>&1
[ -L "$root/etc/systemd/system/multi-user.target.wants/pasillo-companion.target" ] || fail "enable"
mapfile -t packages < <(for deb in "${debs[@]}"; do field "$deb" Package; done)
dpkg --root="$root" -r "${packages[@]}" > "$work/dpkg.log" 2>&1 || { cat "$work/dpkg.log"; fail "remove"; }
[ ! -e "$root/etc/systemd/system/multi-user.target.wants/pasillo-companion.target" ] ||
  fail "removal left pasillo-companion.target enabled"
[ ! -e "$root/usr/bin/pasillo" ] || fail "removal left /usr/bin/pasillo"
grep -q '^# edited$' "$root/etc/pasillo/pasillo.env" || fail "removal lost the conffiles"
dpkg --root="$root" -P "${packages[@]}" > "$work/dpkg.log" 2>&1 || { cat "$work/dpkg.log"; fail "purge"; }
[ -z "$(find "$root/etc/pasillo" -type f 2> /dev/null)" ] || fail "purge left $(find "$root/etc/pasillo" -type f)"
step "reinstall kept the edit; remove disabled the target, kept the conffiles; purge removed them"
echo "package test passed in $((SECONDS - t0)) s"
