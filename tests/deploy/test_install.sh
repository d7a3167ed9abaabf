#!/usr/bin/env bash
# deploy/install.sh for both hosts into a staging root: `cmake --install`, the
# host's files under etc/pasillo, the systemd units with the prefix filled in;
# every unit instance the host's target wants passes `systemd-analyze verify`
# (unit syntax, and that every ExecStart program exists and is executable);
# the host's edits are kept on a re-install; the installed launch files expand
# against the installed configs; bad arguments give one line and exit 2.
# The package mode (--package, --list) is tests/deploy/test_package.sh's.
#   test_install.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: test_install.sh BUILD_DIR}
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
root=$(mktemp -d /tmp/pasillo-install-test.XXXXXX)
trap 'rm -rf "$root"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$root/usr" > /dev/null
for role in companion ground; do
  etc=$root/$role/etc units=$root/$role/units
  "$source_dir/deploy/install.sh" "$role" --prefix "$root/usr" --sysconfdir "$etc" \
    --unitdir "$units" > "$root/$role.log"
  target=$units/pasillo-$role.target
  [ -f "$target" ] || fail "$role: no $target"
  if grep -l '@PREFIX@\|@SYSCONFDIR@' "$units"/*; then fail "$role: placeholders left"; fi
  grep -q "^PASILLO_PROFILES_DIR=$etc/pasillo/profiles$" "$etc/pasillo/pasillo.env" ||
    fail "$role: pasillo.env does not point at the installed profiles"
  # Every unit the target wants, with its instance.
  wanted=$(sed -n 's/^Wants=//p' "$target" | tr ' ' '\n' | grep -v '^$')
  [ "$(echo "$wanted" | wc -l)" -ge 3 ] || fail "$role: the target wants too few units"
  for unit in $wanted pasillo-$role.target; do
    out=$(SYSTEMD_UNIT_PATH="$units:" systemd-analyze verify --man=no "$unit" 2>&1) ||
      fail "$role: systemd-analyze verify $unit: $out"
    [ -z "$out" ] || fail "$role: systemd-analyze verify $unit: $out"
    echo "$role: $unit verified"
  done
  # The host's edits survive a re-install; --force replaces them.
  echo "# edited" >> "$etc/pasillo/pasillo.env"
  again=$("$source_dir/deploy/install.sh" "$role" --prefix "$root/usr" --sysconfdir "$etc" \
    --unitdir "$units")
  grep -q "kept     $etc/pasillo/pasillo.env" <<< "$again" || fail "$role: env file not kept"
  grep -q "^# edited$" "$etc/pasillo/pasillo.env" || fail "$role: re-install lost the host's edit"
  "$source_dir/deploy/install.sh" "$role" --prefix "$root/usr" --sysconfdir "$etc" \
    --unitdir "$units" --force > /dev/null
  if grep -q "^# edited$" "$etc/pasillo/pasillo.env"; then fail "$role: --force kept the old file"; fi
  # The installed launch files, with the installed environment, use the installed configs.
  for launch in "$etc"/pasillo/launch/*.yaml; do
    out=$( (set -a; . "$etc/pasillo/pasillo.env"; set +a
            "$root/usr/bin/pasillo" launch "$launch" --dry-run) 2>&1) ||
      fail "$role: pasillo launch $launch --dry-run: $out"
    if echo "$out" | grep -q -- "--config" && ! echo "$out" | grep -q "$etc/pasillo/config/"; then
      fail "$role: $launch does not use $etc/pasillo/config: $out"
    fi
    echo "$role: $(basename "$launch") expands"
  done
done
# Bad arguments: one line, exit 2.
set +e
out=$("$source_dir/deploy/install.sh" drone 2>&1); status=$?
set -e
[ "$status" -eq 2 ] && [ "$(echo "$out" | wc -l)" -eq 1 ] || fail "bad role: status $status, '$out'"
set +e
out=$("$source_dir/deploy/install.sh" ground --colour 2>&1); status=$?
set -e
[ "$status" -eq 2 ] && [ "$(echo "$out" | wc -l)" -eq 1 ] || fail "bad option: status $status, '$out'"
set +e
out=$("$source_dir/deploy/install.sh" --package pasillo 2>&1); status=$?
set -e
[ "$status" -eq 2 ] && [ "$(echo "$out" | wc -l)" -eq 1 ] || fail "--package without --destdir: status $status, '$out'"
echo "install test passed"
