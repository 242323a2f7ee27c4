# The swarm's image: the programs of build/bin with only their runtime
# libraries. docker/build-image.sh builds it (docker, or podman with
# docker/containers.conf) and makes the base when no registry serves one.
#
# Build stage: the same Debian packages as scripts/install-deps.sh (CMake
# finds GoogleTest and Google Benchmark even with tests and benchmarks off;
# cyclonedds-tools holds idlc, which compiles idl/swarm_dds.idl).
ARG BASE=debian:12
FROM ${BASE} AS build
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      cmake g++ make cyclonedds-dev cyclonedds-tools libeigen3-dev \
      libprotobuf-dev protobuf-compiler libspdlog-dev libgtest-dev libgmock-dev \
      libbenchmark-dev libzstd-dev pkgconf nlohmann-json3-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# Only what the programs are built from, so that a change to tests, docs or
# scripts leaves the image's cached layers valid.
COPY CMakeLists.txt ./
# The libraries' folders, as the top CMakeLists.txt adds them.
COPY idl idl
COPY util util
COPY core core
COPY world_server world_server
COPY robot_node robot_node
COPY monitor monitor
COPY experiment experiment
COPY launch launch
COPY report report
COPY sweep sweep
COPY inspect inspect
COPY dds dds
COPY apps apps
# No .git in the context: the revision summary.json records comes from here.
ARG GIT_REVISION=unknown
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSWARM_BUILD_TESTS=OFF \
      -DSWARM_BUILD_BENCH=OFF -DSWARM_BUILD_VIEW=OFF -DSWARM_GIT_REVISION="${GIT_REVISION}" >/dev/null \
 && cmake --build build -j "$(nproc)" \
      --target world_server robot_node monitor swarm_run swarm_sweep swarm_report swarm_inspect

# Runtime stage: the shared libraries the programs link (ldd of build/bin:
# Cyclone, which brings iceoryx and OpenSSL, protobuf, spdlog, fmt, zstd).
FROM ${BASE}
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      libddsc0debian libprotobuf32 libspdlog1.10 libfmt9 libzstd1 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --uid 1000 --create-home --shell /usr/sbin/nologin swarm
COPY --from=build /src/build/bin/ /usr/local/bin/
COPY launch/cyclonedds-loopback.xml launch/cyclonedds-lan.xml /etc/swarm/
COPY launch/scenarios /etc/swarm/scenarios
COPY docker/cyclonedds-peers.xml /etc/swarm/
# Fails the build if any library is missing from this stage.
RUN ! ldd /usr/local/bin/world_server /usr/local/bin/robot_node /usr/local/bin/monitor \
        /usr/local/bin/swarm_run /usr/local/bin/swarm_sweep /usr/local/bin/swarm_report \
        /usr/local/bin/swarm_inspect \
      | grep "not found"
USER swarm
WORKDIR /home/swarm
# Cyclone's XML through this variable only when the user names one; the
# programs' built-in default is the loopback configuration.
CMD ["world_server", "--help"]
