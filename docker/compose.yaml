# The distributed swarm in containers on one host: a world server, a monitor
# and SWARM_ROBOTS identical robots that take free ids from the world.
#
#   docker/compose.sh up                  (podman or docker; see the README)
#   SWARM_ROBOTS=50 docker/compose.sh up
#
# All three services run on the host's network stack and IPC namespace
# (network_mode: host, ipc: host), the usual choice for DDS in containers:
# the shipped loopback configuration works unchanged and no multicast
# crosses a container network. Every variable below has a default:
#   SWARM_IMAGE         image (docker/build-image.sh builds evolving-swarm:latest)
#   SWARM_EXPERIMENT    experiment file on the host (docker/experiment.txtpb)
#   SWARM_OUT           run folder on the host: the monitor's files and every
#                       process's log (runs/compose)
#   SWARM_ROBOTS        robots (5); also the robot service's replicas
#   SWARM_TICKS         ticks (20000)
#   SWARM_DOMAIN        DDS domain id of the body, the radio uses the next (0)
#   SWARM_RUN           the run's name (docker/compose.sh draws run-<hex> for
#                       `up` and prints it; letters, digits, _ and -)
#   SWARM_DDS_CONFIG    Cyclone XML on the host (launch/cyclonedds-loopback.xml)
#   SWARM_USER          uid:gid the programs run as; the run folder must be
#                       writable by it (1000:1000, the image's user)
#   SWARM_IDLE_TIMEOUT  seconds a robot waits for a world before it gives up (120)
#   SWARM_START_TIMEOUT seconds the world waits for all robots (300)
#   SWARM_SECURITY      a folder made by launch/make_security.sh (readable by
#                       SWARM_USER): DDS Security on, every process presents
#                       its certificate (each robot claims an id in the run
#                       folder and presents robot-<id>'s)
#
# Bounded failure: every process parses the same experiment file, so a bad
# one stops all of them at once with exit 2 and the error on the world's log
# (`logs world`); a robot whose world never answers exits after
# SWARM_IDLE_TIMEOUT. `up --exit-code-from world` ends with the world.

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
  volumes:
    - ${SWARM_EXPERIMENT:-./experiment.txtpb}:/etc/swarm/experiment.txtpb:ro
    - ${SWARM_DDS_CONFIG:-../launch/cyclonedds-loopback.xml}:/etc/swarm/dds.xml:ro
    - ${SWARM_OUT:-../runs/compose}:/out
    # Without SWARM_SECURITY this mounts docker/ itself, unused.
    - ${SWARM_SECURITY:-.}:/etc/swarm/security:ro

services:
  world:
    <<: *swarm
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
    command:
      - monitor
      - --config=/etc/swarm/experiment.txtpb
      - --dds-config=/etc/swarm/dds.xml
      - --out=/out
      - --robots=${SWARM_ROBOTS:-5}
      - --ticks=${SWARM_TICKS:-20000}

  robot:
    <<: *swarm
    depends_on: [world]
    deploy:
      replicas: ${SWARM_ROBOTS:-5}
    command:
      - robot_node
      - --config=/etc/swarm/experiment.txtpb
      - --dds-config=/etc/swarm/dds.xml
      - --out=/out
      - --robots=${SWARM_ROBOTS:-5}
      - --ticks=${SWARM_TICKS:-20000}
      - --idle-timeout=${SWARM_IDLE_TIMEOUT:-120}
