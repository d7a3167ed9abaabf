#!/usr/bin/env bash
# The security tests' material under BASE (the build tree, never committed),
# made by the real deploy/security/make_security.sh: BASE/genuine (the
# deployment's table), BASE/rogue (other CAs, rogue_permissions.table) and
# BASE/forged (the genuine identity CA and operator identity with the rogue
# permissions CA, governance and operator permissions granting rt/yaw_cmd).
# Idempotent, and serialised by a lock so parallel test processes share it.
#   tests/security/make_test_material.sh BASE
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: make_test_material.sh BASE" >&2; exit 2; }
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
script="$here/../../deploy/security/make_security.sh"
base="$1"
mkdir -p "$base"
exec 9>"$base/.lock"
flock 9

"$script" "$base/genuine"
"$script" --table "$here/rogue_permissions.table" "$base/rogue"

# Replaces $2 by $1 only when they differ, by rename (readers never see half a file).
place() {
  mkdir -p "$(dirname "$2")"
  if ! cmp -s "$1" "$2"; then
    cp -p "$1" "$2.tmp"
    mv "$2.tmp" "$2"
  fi
}
place "$base/genuine/ca/identity_ca.cert.pem" "$base/forged/ca/identity_ca.cert.pem"
place "$base/genuine/ca/identity_ca.crl.pem" "$base/forged/ca/identity_ca.crl.pem"
place "$base/genuine/identities/operator/cert.pem" "$base/forged/identities/operator/cert.pem"
place "$base/genuine/identities/operator/key.pem" "$base/forged/identities/operator/key.pem"
place "$base/rogue/ca/permissions_ca.cert.pem" "$base/forged/ca/permissions_ca.cert.pem"
place "$base/rogue/governance.p7s" "$base/forged/governance.p7s"
place "$base/rogue/identities/operator/permissions.p7s" "$base/forged/identities/operator/permissions.p7s"
