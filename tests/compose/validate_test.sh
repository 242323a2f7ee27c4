# Every compose file of docker/ validates (docker-compose config), with its
# profiles, and the Cyclone files they mount by default are well-formed XML
# (the XML parser is stricter than Cyclone's: it refuses "--" in comments,
# which launch/cyclonedds-lan.xml has). Quick, no
# engine needed.
SRC="$1"
command -v docker-compose >/dev/null || { echo "SKIP: docker-compose not installed" >&2; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
n=0
for f in "$SRC"/docker/compose*.yaml; do
  docker-compose -f "$f" config -q || fail "$f does not validate"
  for p in $(grep -ho 'profiles: \[[a-z]*\]' "$f" | tr -d '[]' | awk '{print $2}' | sort -u); do
    docker-compose -f "$f" --profile "$p" config -q || fail "$f with profile $p does not validate"
  done
  n=$((n + 1))
done
[ "$n" -ge 2 ] || fail "only $n compose files in docker/"
for x in "$SRC"/docker/cyclonedds-*.xml "$SRC"/launch/cyclonedds-loopback.xml; do
  python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' "$x" ||
    fail "$x is not well-formed XML"
done
# The robots of the default file scale with SWARM_ROBOTS.
SWARM_ROBOTS=7 docker-compose -f "$SRC/docker/compose.yaml" config | grep -q 'replicas: 7' ||
  fail "SWARM_ROBOTS does not set the robot service's replicas"
echo "ok: $n compose files validate"
