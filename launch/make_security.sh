#!/usr/bin/env bash
# DDS Security for a swarm (docs/distributed.md, "Secure mode"): a CA, one
# certificate per process, and the governance and permissions documents
# signed by the CA, into DIR; the CA's key is deleted once all is signed.
# Only the world may write frames, statuses and the end of the run; the
# monitor and the inspector write nothing; robot k writes motors, reports,
# joins and stats only in its own partition ("from.k" of any run,
# core/run_partition.h), which the receivers hold against the robot a
# sample claims: a stolen robot certificate speaks for that robot only.
# Robot k's gossip goes to any robot's or group's partition, but only to
# its own sender's partition there ("<...>.from.k"), which the radios hold
# against the sender a message names. Robots without --id (compose
# replicas) claim an id and present its certificate (util/id_claim.h).
# Every authenticated participant may read every topic (each process
# creates all the swarm's topics, and Cyclone allows creating only topics
# granted). Needs openssl (Debian's).
# Usage: make_security.sh DIR ROBOTS DOMAIN   (the body domain; the radio is DOMAIN+1)
set -euo pipefail
if [ $# -ne 3 ] || [ "${1:-}" = --help ]; then
  echo "usage: make_security.sh DIR ROBOTS DOMAIN" >&2
  [ "${1:-}" = --help ] && exit 0 || exit 2
fi
dir="$1"; robots="$2"; domain="$3"
case "$robots$domain" in *[!0-9]*) echo "make_security.sh: ROBOTS and DOMAIN are whole numbers" >&2; exit 2 ;; esac
command -v openssl >/dev/null || { echo "make_security.sh: openssl is missing (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$dir"
cd "$dir"
set -f  # topic names such as '*' are not file patterns here
ec=(-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes)
openssl req -x509 "${ec[@]}" -keyout ca.key.pem -out ca.pem -days 3650 -subj "/CN=swarm CA" 2>/dev/null
# robot-<i>: robot i's own.
names=(world monitor inspect)
for i in $(seq 0 $((robots - 1))); do names+=("robot-$i"); done
for n in "${names[@]}"; do
  openssl req "${ec[@]}" -keyout "$n.key.pem" -out "$n.csr" -subj "/CN=$n" 2>/dev/null
  openssl x509 -req -in "$n.csr" -CA ca.pem -CAkey ca.key.pem -CAcreateserial -out "$n.cert.pem" -days 3650 2>/dev/null
  rm -f "$n.csr"
done
radio=$((domain + 1))
# Authenticated participants only, and topics read and written as granted.
# Payloads are not encrypted (data_protection NONE): the swarm's threat is
# forged samples, not eavesdropping, and encryption would cost every tick.
cat >governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$domain</min><max>$radio</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>NONE</discovery_protection_kind>
      <liveliness_protection_kind>NONE</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>false</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
topics() { for t in "$@"; do printf '<topic>%s</topic>' "$t"; done; }
parts() { for p in "$@"; do printf '<partition>%s</partition>' "$p"; done; }
# rule DOMAIN "PUBLISHED" "PARTITIONS": one allow rule that publishes those
# topics in those partitions and subscribes every topic in every partition.
rule() {
  local pub="$2" partitions="$3"
  echo "      <allow_rule>"
  echo "        <domains><id>$1</id></domains>"
  [ -n "$pub" ] && echo "        <publish><topics>$(topics $pub)</topics><partitions>$(parts $partitions)</partitions></publish>"
  echo "        <subscribe><topics>$(topics '*')</topics><partitions>$(parts '*')</partitions></subscribe>"
  echo "      </allow_rule>"
}
# grant NAME RULES...: NAME's certificate may do what the rules allow.
grant() {
  local name="$1"; shift
  cat <<XML
    <grant name="$name">
      <subject_name>CN=$name</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2099-01-01T00:00:00</not_after></validity>
$(printf '%s\n' "$@")
      <default>DENY</default>
    </grant>
XML
}
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  grant world "$(rule "$domain" "swarm_frame swarm_status swarm_control swarm_join_reply swarm_lockstep swarm_view" '*')"
  grant monitor "$(rule "$domain" "" "")"
  grant inspect "$(rule "$domain" "" "")" "$(rule "$radio" "" "")"
  for i in $(seq 0 $((robots - 1))); do
    # Robot i's partition with a run ("<run>.from.i") and without one; its
    # gossip's within each group's ("group.g.from.i").
    grant "robot-$i" "$(rule "$domain" "swarm_motor swarm_report swarm_join swarm_robot_stats" "from.$i *.from.$i")" \
      "$(rule "$radio" "swarm_gossip" "*.from.$i")"
  done
  echo '  </permissions>'
  echo '</dds>'
} >permissions.xml
for doc in governance permissions; do
  openssl smime -sign -in "$doc.xml" -text -out "$doc.p7s" -signer ca.pem -inkey ca.key.pem
done
# Everything is signed: the CA's key goes (issue 33). A run folder that kept
# it would let whoever reads the folder mint a certificate of any name.
rm -f ca.key.pem ca.srl
echo "make_security.sh: CA, ${#names[@]} certificates, governance and permissions for domains $domain-$radio in $dir" >&2
