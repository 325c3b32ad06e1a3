#!/usr/bin/env bash
# Makes the documents of DDS Security (OMG DDS Security 1.1, the builtin plugins of Fast DDS:
# PKI-DH authentication, Access-Permissions, AES-GCM-GMAC) for holdwatch's Fast DDS transport:
#   OUTDIR/ca.cert.pem           the identity CA and the permissions CA (one CA here)
#   OUTDIR/<name>.cert.pem/.key.pem   one identity per participant, signed by the CA
#   OUTDIR/governance.p7s        the domain rules, signed: no unauthenticated participant, join
#                                access control on, discovery, liveliness, RTPS messages,
#                                metadata and data all encrypted, on every topic
#   OUTDIR/permissions.p7s       one grant per identity (below), default DENY, signed
# The CA's key stays in OUTDIR/private/ (mode 700): a ship's CA belongs on an offline machine,
# not with the nodes; this script is for tests and for commissioning a bench.
#
# Usage: scripts/make_dds_security.sh OUTDIR [DAYS]   (DAYS the certificates last, default 365)
# Then run each node with --dds-security OUTDIR (and --dds-identity <name>, by default the
# node's own name: simulator, predictor, bridge).
#
# Grants (least privilege; topics are fnmatch patterns, as DDS Security's permissions define):
#   simulator  publishes the sensors, /truth/state, /clock, /diagnostics; subscribes nothing
#   predictor  publishes /cargo/*, /stability/warning, /diagnostics; subscribes the sensors,
#              /stability/ack, /clock
#   bridge     publishes /stability/ack, /diagnostics, /hull/imu (the HRM inclinometer's roll
#              when no IMU is seen); subscribes /stability/warning, /cargo/*, /hull/imu, /clock
#   recorder   subscribes every topic (bag record); publishes nothing
#   player     publishes every topic but /stability/ack (bag replay); subscribes nothing
#   display    subscribes every topic; publishes nothing (a monitor that may not acknowledge)
#   test       publishes and subscribes every topic (the transport's own tests only)
set -euo pipefail
out=${1:?usage: make_dds_security.sh OUTDIR [DAYS]}
days=${2:-365}
command -v openssl >/dev/null || { echo "make_dds_security: openssl not found" >&2; exit 1; }
mkdir -p "$out/private"
chmod 700 "$out/private"
cd "$out"

# EC P-256 keys: what PKI-DH signs with (ECDSA-SHA256) besides RSA, and quick to make.
key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1" 2>/dev/null; chmod 600 "$1"; }

key private/ca.key.pem
openssl req -x509 -new -key private/ca.key.pem -sha256 -days "$days" -subj "/O=holdwatch/CN=holdwatch DDS CA" \
  -out ca.cert.pem

identities=(simulator predictor bridge recorder player display test)
for name in "${identities[@]}"; do
  key "$name.key.pem"
  openssl req -new -key "$name.key.pem" -subj "/O=holdwatch/CN=$name" -out "private/$name.csr.pem"
  openssl x509 -req -in "private/$name.csr.pem" -CA ca.cert.pem -CAkey private/ca.key.pem -CAcreateserial -CAserial private/ca.srl \
    -sha256 -days "$days" -out "$name.cert.pem" 2>/dev/null
done

sensors=("/hull/imu" "/hold/*")
topics() { for t in "$@"; do printf '            <topic>%s</topic>\n' "$t"; done; }
# A grant: name, then "deny-publish:", "publish:", "subscribe:" each followed by topics (any may
# be left out). Rules apply in order, the first that matches decides: the deny rule comes first.
grant() {
  local name=$1
  shift
  local deny=() pub=() sub=() side=""
  for t in "$@"; do
    case "$t" in
      deny-publish:) side=deny ;;
      publish:) side=pub ;;
      subscribe:) side=sub ;;
      *) case "$side" in deny) deny+=("$t") ;; pub) pub+=("$t") ;; *) sub+=("$t") ;; esac ;;
    esac
  done
  local start end
  start=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)  # a day of clock difference between machines
  end=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
  cat <<EOF
    <grant name="$name">
      <subject_name>CN=$name,O=holdwatch</subject_name>
      <validity><not_before>$start</not_before><not_after>$end</not_after></validity>
EOF
  if [ ${#deny[@]} -gt 0 ]; then
    printf '      <deny_rule>\n        <domains><id_range><min>0</min><max>232</max></id_range></domains>\n'
    printf '        <publish>\n          <topics>\n'
    topics "${deny[@]}"
    printf '          </topics>\n        </publish>\n      </deny_rule>\n'
  fi
  cat <<EOF
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
EOF
  if [ ${#pub[@]} -gt 0 ]; then
    printf '        <publish>\n          <topics>\n'
    topics "${pub[@]}"
    printf '          </topics>\n        </publish>\n'
  fi
  if [ ${#sub[@]} -gt 0 ]; then
    printf '        <subscribe>\n          <topics>\n'
    topics "${sub[@]}"
    printf '          </topics>\n        </subscribe>\n'
  fi
  cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
EOF
}

cat >governance.xml <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF

{
  cat <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
EOF
  grant simulator publish: "${sensors[@]}" /truth/state /clock /diagnostics
  grant predictor publish: "/cargo/*" /stability/warning /diagnostics subscribe: "${sensors[@]}" /stability/ack /clock
  grant bridge publish: /stability/ack /diagnostics /hull/imu subscribe: /stability/warning "/cargo/*" /hull/imu /clock
  grant recorder subscribe: "*"
  grant player deny-publish: /stability/ack publish: "*"
  grant display subscribe: "*"
  grant test publish: "*" subscribe: "*"
  cat <<'EOF'
  </permissions>
</dds>
EOF
} >permissions.xml

for doc in governance permissions; do
  openssl smime -sign -in "$doc.xml" -text -out "$doc.p7s" -signer ca.cert.pem -inkey private/ca.key.pem
done
echo "make_dds_security: CA, identities (${identities[*]}), governance.p7s and permissions.p7s in $out"
