# The swarm over several hosts: the world and the monitor on one host
# (profile "world"), robots on any number of hosts (profile "robots"),
# discovery by unicast to a list of peer hosts (docker/cyclonedds-peers.xml).
#
# Why not the default configuration: on a LAN, Cyclone discovers by
# multicast, and multicast across container networks (bridges, overlays,
# cloud VPCs) is unreliable or filtered, as users of DDS in Docker report.
# Listing the hosts makes discovery unicast. Why the host network: every DDS
# participant advertises the addresses and ports it listens on, and a
# bridge network's NAT would advertise addresses the other hosts cannot
# reach. Why MaxAutoParticipantIndex 120 (in the peers file): each process
# on a host takes a participant index, and Cyclone's default of 9 fails
# from the 10th process on a host.
#
# On every host, with the same list of hosts in the same order:
#   export SWARM_PEER_1=host-a SWARM_PEER_2=host-b SWARM_DDS_INTERFACE=eth0
#   export SWARM_ROBOTS=50 SWARM_DOMAIN=20      (the whole swarm's robots)
#   export SWARM_RUN=exp1                       (one name on every host)
# host-a:  docker/compose.sh -f docker/compose.multihost.yaml --profile world up
# host-b:  docker/compose.sh -f docker/compose.multihost.yaml --profile robots up --scale robot=50
# (robots may be split over hosts: --scale robot=25 on two hosts). The
# monitor's files land in SWARM_OUT on host-a; each robot host keeps its
# robots' logs in its own SWARM_OUT/robots.
# Open UDP between the hosts for the domain's ports: 7400 + 250 x domain and
# up (Cyclone's port mapping), for the body's domain and the radio's (+1).

x-swarm: &swarm
  image: ${SWARM_IMAGE:-evolving-swarm:latest}
  network_mode: host
  ipc: host
  user: "${SWARM_USER:-1000:1000}"
  environment:
    SWARM_DOMAIN: "${SWARM_DOMAIN:-0}"
    # DDS Security: docker/compose.sh sets it to the mounted folder when
    # SWARM_SECURITY names one on the host; empty, no security.
    SWARM_SECURE: "${SWARM_SECURE:-}"
    # The run's name (partitions of its own: another swarm on the domain
    # never mixes in); docker/compose.sh draws one for the one-host file.
    SWARM_RUN: "${SWARM_RUN:-}"
    # Read by Cyclone when it expands the peers file.
    SWARM_DDS_INTERFACE: "${SWARM_DDS_INTERFACE:-lo}"
    SWARM_PEER_1: "${SWARM_PEER_1:-localhost}"
    SWARM_PEER_2: "${SWARM_PEER_2:-localhost}"
    SWARM_PEER_3: "${SWARM_PEER_3:-localhost}"
    SWARM_PEER_4: "${SWARM_PEER_4:-localhost}"
    SWARM_PEER_5: "${SWARM_PEER_5:-localhost}"
    SWARM_PEER_6: "${SWARM_PEER_6:-localhost}"
    SWARM_PEER_7: "${SWARM_PEER_7:-localhost}"
    SWARM_PEER_8: "${SWARM_PEER_8:-localhost}"
  volumes:
    - ${SWARM_EXPERIMENT:-./experiment.txtpb}:/etc/swarm/experiment.txtpb:ro
    - ${SWARM_DDS_CONFIG:-./cyclonedds-peers.xml}:/etc/swarm/dds.xml:ro
    - ${SWARM_OUT:-../runs/compose}:/out
    # Without SWARM_SECURITY this mounts docker/ itself, unused.
    - ${SWARM_SECURITY:-.}:/etc/swarm/security:ro

services:
  world:
    <<: *swarm
    profiles: [world]
    command:
      - world_server
      - --config=/etc/swarm/experiment.txtpb
      - --dds-config=/etc/swarm/dds.xml
      - --out=/out
      - --robots=${SWARM_ROBOTS:-5}
      - --ticks=${SWARM_TICKS:-20000}
      - --start-timeout=${SWARM_START_TIMEOUT:-300}

  monitor:
    <<: *swarm
    profiles: [world]
    command:
      - monitor
      - --config=/etc/swarm/experiment.txtpb
      - --dds-config=/etc/swarm/dds.xml
      - --out=/out
      - --robots=${SWARM_ROBOTS:-5}
      - --ticks=${SWARM_TICKS:-20000}

  robot:
    <<: *swarm
    profiles: [robots]
    command:
      - robot_node
      - --config=/etc/swarm/experiment.txtpb
      - --dds-config=/etc/swarm/dds.xml
      - --out=/out
      - --robots=${SWARM_ROBOTS:-5}
      - --ticks=${SWARM_TICKS:-20000}
      - --idle-timeout=${SWARM_IDLE_TIMEOUT:-300}
