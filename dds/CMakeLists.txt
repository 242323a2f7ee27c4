# The Cyclone DDS edge (namespace swarm::dds): the only library that includes
# a Cyclone header. RAII over the C API, the domains' configuration, wire
# conversion (wire_*.cc, one message each; dds_convert.h includes them all),
# the DDS bus and radio, the inspector's topics, participant and replayer.
add_library(swarm_dds STATIC
  dds_config.cc
  wire_frame.cc
  wire_motor.cc
  wire_report.cc
  wire_status.cc
  wire_lockstep.cc
  wire_stats.cc
  wire_gossip.cc
  wire_join.cc
  wire_view.cc
  dds_bus.cc
  dds_bus_write.cc
  dds_radio.cc
  dds_topics.cc
  dds_inspector.cc
  dds_replayer.cc
  cdr_decoder.cc
  sender_of.cc
  network_flags.cc
)
add_library(swarm::dds ALIAS swarm_dds)
target_link_libraries(swarm_dds PUBLIC swarm::core swarm::util swarm_dds_idl CycloneDDS::ddsc Threads::Threads)
# DDS Security's plugins (Debian: libddsc0debian/, beside libddsc); the
# secure mode says so when they are missing.
find_path(SWARM_DDS_SECURITY_DIR libdds_security_auth.so
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib)
if(NOT SWARM_DDS_SECURITY_DIR)
  set(SWARM_DDS_SECURITY_DIR "")
endif()
target_compile_definitions(swarm_dds PRIVATE SWARM_DDS_SECURITY_DIR="${SWARM_DDS_SECURITY_DIR}")
