#!/usr/bin/env bash
# Generates the DDS Security material of pasillo's secure profile
# (deploy/profiles/secure.xml) into OUT_DIR with openssl: an identity CA and a
# permissions CA (two CAs: the key that says *who you are* and the key that
# says *what you may do* are held and rotated apart), one ECDSA P-256 identity
# per line of the permissions table, the signed governance document and each
# identity's signed permissions document (S/MIME, as Fast DDS expects).
#
#   deploy/security/make_security.sh [--table FILE] [--governance FILE] [--days N] OUT_DIR
#   deploy/security/make_security.sh --revoke NAME OUT_DIR
#   deploy/security/make_security.sh [--table FILE] --check
#
# Idempotent: what exists is kept (an existing CA or identity is checked, never
# replaced), what is missing is made, and the governance and permissions
# documents are regenerated from the templates and re-signed only when their
# text changed. So: add an identity to the table and re-run to issue it; edit
# the table and re-run to re-sign the permissions; remove identities/NAME and
# re-run to reissue NAME's key (the old certificate stays valid until it
# expires: for a stolen key use --revoke). --revoke NAME adds NAME's
# certificate to the identity CA's revocation list (ca/identity_ca.crl.pem,
# checked by every participant that has the new list), moves identities/NAME to
# private/revoked/ and issues NAME anew. Anything inconsistent (a CA certificate without
# its key, an identity not signed by this CA) stops the script with a one-line
# error and exit status 2; nothing is overwritten. The whole table is read and
# checked before anything is made (a bad line stops the script with
# "TABLE:LINE: ..." and makes nothing); --check does only that and prints the
# table as read, one "identity|publish|subscribe" line per identity, topics
# separated by one space (for a review, and for tests/security/fuzz_table.py).
# Layout and deployment: docs/SECURITY.md.
#
#   OUT_DIR/ca/identity_ca.cert.pem        public, every host
#   OUT_DIR/ca/permissions_ca.cert.pem     public, every host
#   OUT_DIR/ca/identity_ca.crl.pem         public, every host (revoked identities)
#   OUT_DIR/governance.p7s                 public, every host (governance.xml: readable copy)
#   OUT_DIR/identities/NAME/cert.pem       public, the host that runs NAME
#   OUT_DIR/identities/NAME/key.pem        SECRET (0600), the host that runs NAME only
#   OUT_DIR/identities/NAME/permissions.p7s  public, the host that runs NAME
#   OUT_DIR/private/*.key.pem              SECRET (0600): the CA keys, never on a vehicle
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
table="$here/permissions.table"
governance_template="$here/governance.xml"
days=730        # [days] identity certificates and permissions
ca_days=3650    # [days] the two CAs
domain_min=0
domain_max=232
organisation="pasillo"

die() {
  echo "make_security.sh: $*" >&2
  exit 2
}

usage() {
  echo "usage: make_security.sh [--table FILE] [--governance FILE] [--days N] [--revoke NAME] OUT_DIR | [--table FILE] --check" >&2
  exit 2
}

out=""
revoke=""
check=0
while [ $# -gt 0 ]; do
  case "$1" in
    --table) [ $# -ge 2 ] || usage; table="$2"; shift 2 ;;
    --governance) [ $# -ge 2 ] || usage; governance_template="$2"; shift 2 ;;
    --days) [ $# -ge 2 ] || usage; days="$2"; shift 2 ;;
    --revoke) [ $# -ge 2 ] || usage; revoke="$2"; shift 2 ;;
    --check) check=1; shift ;;
    -h|--help) sed -n '2,38p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option $1 (see --help)" ;;
    *) [ -z "$out" ] || die "one OUT_DIR only (got '$out' and '$1')"; out="$1"; shift ;;
  esac
done
[ -r "$table" ] || die "cannot read the permissions table $table"

# trimmed=TEXT without leading and trailing white space (no subshell: the table is read
# without a fork per line).
trim() {
  trimmed="${1#"${1%%[![:space:]]*}"}"
  trimmed="${trimmed%"${trimmed##*[![:space:]]}"}"
}

# Reads the whole table into names[], publishes[], subscribes[] (topics separated by one
# space, "" for '-'), or stops with one line naming the table and line.
declare -a names=() publishes=() subscribes=()
declare -A listed=()
topic_list() {  # line_number "topics" -> topics="the checked topics, one space apart"
  local topic words=()
  topics=""
  [ "$2" != "-" ] || return 0
  read -r -a words <<<"$2"  # read splits without pathname expansion of '*' or '?'
  for topic in "${words[@]}"; do
    [[ "$topic" =~ ^[A-Za-z0-9_/*?.-]+$ ]] || die "$table:$1: '$topic' is not a topic expression"
    topics="${topics:+$topics }$topic"
  done
}
read_table() {
  local line line_number=0 name publish subscribe extra
  while IFS= read -r line || [ -n "$line" ]; do
    line_number=$((line_number + 1))
    line="${line%%#*}"
    trim "$line"
    [ -n "$trimmed" ] || continue
    IFS='|' read -r name publish subscribe extra <<<"$line"
    trim "$name"; name="$trimmed"
    trim "${publish:-}"; publish="$trimmed"
    trim "${subscribe:-}"; subscribe="$trimmed"
    if [ -n "${extra:-}" ] || [ -z "$publish" ] || [ -z "$subscribe" ]; then
      die "$table:$line_number: expected 'identity | publish | subscribe'"
    fi
    [[ "$name" =~ ^[a-z][a-z0-9_]*$ ]] || die "$table:$line_number: '$name' is not an identity name"
    [ -z "${listed[$name]:-}" ] || die "$table:$line_number: identity '$name' listed twice"
    listed[$name]=1
    names+=("$name")
    topic_list "$line_number" "$publish"
    publishes+=("$topics")
    topic_list "$line_number" "$subscribe"
    subscribes+=("$topics")
  done <"$table"
  [ "${#names[@]}" -gt 0 ] || die "$table lists no identity"
}
read_table
if [ "$check" = 1 ]; then
  [ -z "$out" ] || die "--check takes no OUT_DIR"
  for i in "${!names[@]}"; do echo "${names[$i]}|${publishes[$i]}|${subscribes[$i]}"; done
  exit 0
fi

[ -n "$out" ] || usage
command -v openssl >/dev/null || die "openssl not found (apt-get install openssl)"
[ -r "$governance_template" ] || die "cannot read the governance template $governance_template"
[[ "$days" =~ ^[1-9][0-9]*$ ]] || die "--days '$days' is not a positive number of days"

umask 077
mkdir -p "$out" || die "cannot create $out"
out="$(cd "$out" && pwd)"
mkdir -p "$out/ca" "$out/identities" "$out/private"
chmod 755 "$out" "$out/ca" "$out/identities"
chmod 700 "$out/private"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Our own openssl configuration, so the system's openssl.cnf changes nothing.
cnf="$work/openssl.cnf"
cat >"$cnf" <<'EOF'
[ req ]
distinguished_name = dn
prompt = no
[ dn ]
[ v3_ca ]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid:always
[ v3_identity ]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid, issuer
EOF

quiet() {
  # Runs openssl quietly; its messages only when it fails.
  if ! "$@" >"$work/openssl.log" 2>&1; then
    cat "$work/openssl.log" >&2
    die "openssl failed: $*"
  fi
}

new_key() {
  quiet openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1"
  chmod 600 "$1"
}

same_public_key() {  # cert key
  [ "$(openssl x509 -in "$1" -noout -pubkey 2>/dev/null)" = \
    "$(openssl pkey -in "$2" -pubout 2>/dev/null)" ]
}

subject_of() {  # cert -> RFC 2253 subject, as Fast DDS compares it with <subject_name>
  openssl x509 -in "$1" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'
}

# The date of a certificate's notBefore/notAfter as xs:dateTime (UTC), shifted by $3 days.
cert_date() {  # cert startdate|enddate shift_days
  local when
  when="$(openssl x509 -in "$1" -noout "-$2" | sed 's/^[^=]*=//')"
  date -u -d "$when $3 days" +%Y-%m-%dT%H:%M:%S
}

make_ca() {  # name "Common Name"
  local cert="$out/ca/$1.cert.pem" key="$out/private/$1.key.pem"
  if [ -e "$cert" ] && [ -e "$key" ]; then
    same_public_key "$cert" "$key" || die "$key is not the key of $cert"
    return
  fi
  [ ! -e "$cert" ] || die "$cert exists without its key $key; restore the key or remove both"
  [ ! -e "$key" ] || die "$key exists without its certificate $cert; restore it or remove both"
  new_key "$key"
  quiet openssl req -new -x509 -config "$cnf" -extensions v3_ca -key "$key" -sha256 \
    -days "$ca_days" -subj "/O=$organisation/CN=$2" -out "$cert"
  chmod 644 "$cert"
  echo "created $1 ($2)"
}

make_identity() {  # name
  local dir="$out/identities/$1"
  local cert="$dir/cert.pem" key="$dir/key.pem" ca="$out/ca/identity_ca.cert.pem"
  if [ -e "$cert" ] && [ -e "$key" ]; then
    same_public_key "$cert" "$key" || die "$key is not the key of $cert"
    openssl verify -CAfile "$ca" "$cert" >/dev/null 2>&1 ||
      die "$cert is not signed by $ca (another CA?); remove $dir to reissue $1"
    [ "$(subject_of "$cert")" = "CN=$1,O=$organisation" ] ||
      die "$cert is for '$(subject_of "$cert")', not CN=$1,O=$organisation"
    return
  fi
  if [ -e "$cert" ] || [ -e "$key" ]; then
    die "$dir has a certificate or a key alone; remove $dir to reissue $1"
  fi
  mkdir -p "$dir"
  chmod 755 "$dir"
  new_key "$key"
  quiet openssl req -new -config "$cnf" -key "$key" -subj "/O=$organisation/CN=$1" -out "$work/$1.csr"
  quiet openssl x509 -req -in "$work/$1.csr" -CA "$ca" -CAkey "$out/private/identity_ca.key.pem" \
    -CAserial "$out/private/identity_ca.srl" -CAcreateserial -sha256 -days "$days" \
    -extfile "$cnf" -extensions v3_identity -out "$cert"
  chmod 644 "$cert"
  echo "created identity $1"
}

# The identity CA's revocation list, from its database of revoked certificates
# (private/identity_ca.index); made when missing or after a revocation.
ca_config() {
  cat >"$work/ca.cnf" <<CNF
[ ca ]
default_ca = identity_ca
[ identity_ca ]
database = $out/private/identity_ca.index
crlnumber = $out/private/identity_ca.crlnumber
default_md = sha256
default_crl_days = $ca_days
unique_subject = no
CNF
  [ -e "$out/private/identity_ca.index" ] || : >"$out/private/identity_ca.index"
  [ -e "$out/private/identity_ca.crlnumber" ] || echo 01 >"$out/private/identity_ca.crlnumber"
}

make_crl() {  # force|""
  local crl="$out/ca/identity_ca.crl.pem"
  if [ -e "$crl" ] && [ "$1" != force ]; then
    openssl crl -in "$crl" -noout -CAfile "$out/ca/identity_ca.cert.pem" >/dev/null 2>&1 ||
      die "$crl is not a revocation list of ca/identity_ca.cert.pem; remove it to remake it"
    return
  fi
  ca_config
  quiet openssl ca -config "$work/ca.cnf" -gencrl -keyfile "$out/private/identity_ca.key.pem" \
    -cert "$out/ca/identity_ca.cert.pem" -out "$crl.tmp"
  mv "$crl.tmp" "$crl"
  chmod 644 "$crl"
  echo "made ca/identity_ca.crl.pem"
}

revoke_identity() {  # name
  local dir="$out/identities/$1" serial
  [ -e "$dir/cert.pem" ] || die "no identity $1 to revoke ($dir/cert.pem)"
  serial="$(openssl x509 -in "$dir/cert.pem" -noout -serial | sed 's/^serial=//')"
  ca_config
  quiet openssl ca -config "$work/ca.cnf" -revoke "$dir/cert.pem" \
    -keyfile "$out/private/identity_ca.key.pem" -cert "$out/ca/identity_ca.cert.pem"
  mkdir -p "$out/private/revoked"
  mv "$dir" "$out/private/revoked/$1-$serial"
  make_crl force
  echo "revoked identity $1 (serial $serial): deploy ca/identity_ca.crl.pem to every host"
}

# Signs $1 (xml) into $2 (p7s) with the permissions CA unless $2 already holds
# exactly that text, signed by this permissions CA.
sign_document() {  # xml p7s
  local ca="$out/ca/permissions_ca.cert.pem"
  if [ -e "$2" ] && openssl smime -verify -purpose any -in "$2" -CAfile "$ca" -text \
      -out "$work/signed.txt" >/dev/null 2>&1 && cmp -s <(tr -d '\r' <"$work/signed.txt") "$1"; then
    return 1
  fi
  quiet openssl smime -sign -in "$1" -text -out "$2" -signer "$ca" \
    -inkey "$out/private/permissions_ca.key.pem"
  chmod 644 "$2"
  return 0
}

# Writes $2 from $1 when they differ (so an unchanged document keeps its signature).
install_text() {  # new target
  if ! cmp -s "$1" "$2"; then cp "$1" "$2"; fi
  chmod 644 "$2"
}

topic_rules() {  # publish|subscribe "checked topics"
  local topic words=()
  read -r -a words <<<"$2"
  for topic in "${words[@]}"; do
    printf '        <%s>\n          <topics><topic>%s</topic></topics>\n        </%s>\n' \
      "$1" "$topic" "$1"
  done
}

permissions_xml() {  # name publish subscribe
  local cert="$out/identities/$1/cert.pem"
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Permissions of identity "$1", generated by deploy/security/make_security.sh
     from $(basename "$table"); signed by the permissions CA into permissions.p7s. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>$(subject_of "$cert")</subject_name>
      <validity>
        <!-- a day before the certificate: Fast DDS 2.9 reads these as local time -->
        <not_before>$(cert_date "$cert" startdate -1)</not_before>
        <not_after>$(cert_date "$cert" enddate 0)</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range>
            <min>$domain_min</min>
            <max>$domain_max</max>
          </id_range>
        </domains>
$(topic_rules publish "$2")
$(topic_rules subscribe "$3")
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

make_ca identity_ca "$organisation identity CA"
make_ca permissions_ca "$organisation permissions CA"
if [ -n "$revoke" ]; then
  [[ "$revoke" =~ ^[a-z][a-z0-9_]*$ ]] || die "--revoke '$revoke' is not an identity name"
  revoke_identity "$revoke"
fi
make_crl ""

install_text "$governance_template" "$out/governance.xml"
if sign_document "$out/governance.xml" "$out/governance.p7s"; then echo "signed governance.p7s"; fi

for i in "${!names[@]}"; do
  name="${names[$i]}"
  make_identity "$name"
  permissions_xml "$name" "${publishes[$i]}" "${subscribes[$i]}" >"$work/$name.xml"
  install_text "$work/$name.xml" "$out/identities/$name/permissions.xml"
  if sign_document "$out/identities/$name/permissions.xml" "$out/identities/$name/permissions.p7s"; then
    echo "signed identities/$name/permissions.p7s"
  fi
done

for dir in "$out"/identities/*/; do
  name="$(basename "$dir")"
  [ -n "${listed[$name]:-}" ] ||
    echo "warning: identities/$name is not in $(basename "$table") any more: its permissions stay valid until they expire; remove it and stop deploying it" >&2
done
echo "security material in $out (${#listed[@]} identities)"
