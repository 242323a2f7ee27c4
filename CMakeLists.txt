cmake_minimum_required(VERSION 3.22)
# C is needed by Cyclone's idlc-generated sources (idl/swarm_dds.idl).
project(evolving_swarm VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SWARM_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SWARM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SWARM_BUILD_BENCH "Build the Google Benchmark targets" ON)
# swarm_view needs cairo (libcairo2-dev); the container image leaves it out.
option(SWARM_BUILD_VIEW "Build swarm_view, the arena drawn" ON)
# Sanitizers for every target: "address,undefined" (scripts/test-sanitized.sh)
# or "thread". A finding ends the program with a report (no recovery).
set(SWARM_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread; empty: none")

# Every dependency is a Debian package (scripts/install-deps.sh); a missing one
# fails here, at configure time, with CMake's own message naming the package.
find_package(CycloneDDS REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
# zstd ships no CMake package on Debian; pkg-config finds libzstd-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# Determinism: same seed, same bits. No fast-math, and no fused multiply-add
# contraction, so results do not depend on what the optimiser fuses.
add_compile_options(-ffp-contract=off -fno-fast-math)
add_compile_options(-Wall -Wextra)
if(SWARM_WERROR)
  add_compile_options(-Werror)
endif()
if(SWARM_SANITIZE)
  add_compile_options(-fsanitize=${SWARM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SWARM_SANITIZE})
endif()

# A folder a library, from the bottom up (README, "Layout").
add_subdirectory(idl)
add_subdirectory(util)
add_subdirectory(core)
add_subdirectory(world_server)
add_subdirectory(robot_node)
add_subdirectory(monitor)
add_subdirectory(experiment)
add_subdirectory(launch)
add_subdirectory(report)
add_subdirectory(sweep)
add_subdirectory(inspect)
if(SWARM_BUILD_VIEW)
  add_subdirectory(view)
endif()
add_subdirectory(dds)
add_subdirectory(apps)

if(SWARM_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SWARM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
