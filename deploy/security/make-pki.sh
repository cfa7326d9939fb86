#!/usr/bin/env bash
# Creates the DDS Security material of a wns-gps deployment in OUTDIR (never
# committed: keys are made at deploy time, on the machine that runs the services).
#
#   OUTDIR/ca/identity_ca.{pem,key}      signs the services' identity certificates
#   OUTDIR/ca/permissions_ca.{pem,key}   signs the governance and permissions documents
#   OUTDIR/identities/SERVICE.{pem,key}  one identity per service (ECDSA P-256)
#   OUTDIR/governance.p7s                deploy/security/governance.xml, S/MIME signed
#   OUTDIR/permissions/SERVICE.p7s       deploy/security/permissions/SERVICE.xml, S/MIME signed
#   OUTDIR/secure-profiles.xml           deploy/dds/secure.xml with OUTDIR's absolute path
#
# test-intruder is a complete, self-consistent identity of ANOTHER authority
# (its own CA signs its certificate, its governance and a permissions document
# granting every topic), for the tests that show such a participant is kept out:
#   OUTDIR/test-intruder/{ca.pem,ca.key,governance.p7s,permissions.p7s} and
#   OUTDIR/identities/test-intruder.{pem,key}
#
# usage: make-pki.sh OUTDIR   (WNS_PKI_DAYS: validity of certificates and grants, default 365)
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 OUTDIR" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
mkdir -p "$1"
out=$(cd "$1" && pwd)
days=${WNS_PKI_DAYS:-365}
services=(sensor-gateway gnss-gateway fusion recorder dashboard)
org="wns-gps"
umask 077
mkdir -p "$out/ca" "$out/identities" "$out/permissions" "$out/test-intruder"

new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1"; }
new_ca() {  # new_ca KEY PEM COMMON_NAME
  new_key "$1"
  openssl req -new -x509 -sha256 -key "$1" -out "$2" -days "$days" -subj "/O=$org/CN=$3" \
    -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign,cRLSign,digitalSignature
}
new_identity() {  # new_identity NAME CA_PEM CA_KEY
  local key=$out/identities/$1.key pem=$out/identities/$1.pem csr
  csr=$(mktemp)
  new_key "$key"
  openssl req -new -sha256 -key "$key" -subj "/O=$org/CN=$1" -out "$csr"
  openssl x509 -req -sha256 -in "$csr" -CA "$2" -CAkey "$3" -CAcreateserial -days "$days" -out "$pem" \
    -extfile <(printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n') \
    2>/dev/null
  rm -f "$csr"
}
sign() {  # sign IN.xml OUT.p7s CA_PEM CA_KEY: clear-text S/MIME, the form Fast DDS reads
  openssl smime -sign -text -in "$1" -out "$2" -signer "$3" -inkey "$4"
}
# The grants' validity, in the permissions documents' xs:dateTime form (UTC).
not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
grant() {  # grant TEMPLATE OUT.xml: fills the validity in
  sed -e "s/@NOT_BEFORE@/$not_before/" -e "s/@NOT_AFTER@/$not_after/" "$1" > "$2"
}
# A grant's subject must be the certificate's subject (Fast DDS compares them as
# RFC 2253 distinguished names); checked here so that a mismatch fails now, not at discovery.
check_subject() {  # check_subject PERMISSIONS.xml CERT.pem
  local want have
  want=$(sed -n 's:.*<subject_name>\(.*\)</subject_name>.*:\1:p' "$1")
  have=$(openssl x509 -in "$2" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  if [ "$want" != "$have" ]; then
    echo "make-pki: $1 grants '$want' but $2 is '$have'" >&2
    exit 1
  fi
}

new_ca "$out/ca/identity_ca.key" "$out/ca/identity_ca.pem" "wns-gps identity CA"
new_ca "$out/ca/permissions_ca.key" "$out/ca/permissions_ca.pem" "wns-gps permissions CA"
sign "$here/governance.xml" "$out/governance.p7s" "$out/ca/permissions_ca.pem" "$out/ca/permissions_ca.key"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for s in "${services[@]}"; do
  new_identity "$s" "$out/ca/identity_ca.pem" "$out/ca/identity_ca.key"
  grant "$here/permissions/$s.xml" "$tmp/$s.xml"
  check_subject "$tmp/$s.xml" "$out/identities/$s.pem"
  sign "$tmp/$s.xml" "$out/permissions/$s.p7s" "$out/ca/permissions_ca.pem" "$out/ca/permissions_ca.key"
done

# The intruder's world: same governance text, everything signed by its own CA.
i=$out/test-intruder
new_ca "$i/ca.key" "$i/ca.pem" "not the wns-gps CA"
new_identity test-intruder "$i/ca.pem" "$i/ca.key"
grant "$here/permissions/test-intruder.xml" "$tmp/test-intruder.xml"
check_subject "$tmp/test-intruder.xml" "$out/identities/test-intruder.pem"
sign "$here/governance.xml" "$i/governance.p7s" "$i/ca.pem" "$i/ca.key"
sign "$tmp/test-intruder.xml" "$i/permissions.p7s" "$i/ca.pem" "$i/ca.key"

# What Fast DDS will check at start-up and at each handshake, checked once here.
for s in "${services[@]}"; do
  openssl verify -CAfile "$out/ca/identity_ca.pem" "$out/identities/$s.pem" > /dev/null
  openssl smime -verify -in "$out/permissions/$s.p7s" -CAfile "$out/ca/permissions_ca.pem" -out /dev/null 2> /dev/null
done
openssl smime -verify -in "$out/governance.p7s" -CAfile "$out/ca/permissions_ca.pem" -out /dev/null 2> /dev/null
if openssl verify -CAfile "$out/ca/identity_ca.pem" "$out/identities/test-intruder.pem" > /dev/null 2>&1; then
  echo "make-pki: the intruder's certificate verifies against the identity CA" >&2
  exit 1
fi

# The participant profiles, with this directory's absolute path in the file:// URIs.
umask 022
sed "s:@PKI_DIR@:$out:g" "$repo/deploy/dds/secure.xml" > "$out/secure-profiles.xml"
chmod 644 "$out/secure-profiles.xml"
echo "make-pki: PKI in $out; run a service with" \
  "--set dds.profiles=$repo/deploy/dds/wns-qos.xml,$out/secure-profiles.xml --set dds.participant_profile=secure_fusion (etc.)"
