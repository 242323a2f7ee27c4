# What every process shares. Header-only pieces plus the in-memory radio and
# the fault-injecting wrapper. Nothing here includes a DDS header except dds_*.
add_library(swarm_common STATIC
  radio_memory.cc
  file_io.cc
  body_def.cc
  stop.cc
  radio_faults.cc
  link_stats.cc
  identity.cc
)
add_library(swarm::common ALIAS swarm_common)
target_include_directories(swarm_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_common PUBLIC spdlog::spdlog)

# Experiment config loading (protobuf text format with file:line errors).
target_sources(swarm_common PRIVATE config.cc)
target_link_libraries(swarm_common PUBLIC swarm::proto)
target_sources(swarm_common PRIVATE flags.cc)

# Run files written plain or as zstd frames, and read back either way.
target_sources(swarm_common PRIVATE output_file.cc line_reader.cc)
target_link_libraries(swarm_common PRIVATE PkgConfig::ZSTD)

# The DDS edge: the only library that touches Cyclone (with the three mains).
add_library(swarm_dds STATIC
  dds_config.cc
  dds_convert.cc
  dds_bus.cc
  dds_radio.cc
  dds_inspect.cc
)
add_library(swarm::dds ALIAS swarm_dds)
target_link_libraries(swarm_dds PUBLIC swarm::common swarm_dds_idl CycloneDDS::ddsc Threads::Threads)
# DDS Security's plugins (Debian: libddsc0debian/, beside libddsc); the
# secure mode says so when they are missing.
find_path(SWARM_DDS_SECURITY_DIR libdds_security_auth.so
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib)
if(NOT SWARM_DDS_SECURITY_DIR)
  set(SWARM_DDS_SECURITY_DIR "")
endif()
target_compile_definitions(swarm_dds PRIVATE SWARM_DDS_SECURITY_DIR="${SWARM_DDS_SECURITY_DIR}")
