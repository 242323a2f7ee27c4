# swarm_inspect's pure part: samples as JSON, topic rates, endpoint checks,
# the views and their printing, the overlay's files, and the watch and
# replay loops over the seams of core/sample_source.h and core/sample_sink.h.
# No DDS here; dds/dds_inspector and dds/dds_replayer are its edge, apps/swarm_inspect.cpp its main.
find_package(nlohmann_json REQUIRED)
add_library(swarm_inspect_lib STATIC
  sample_json.cc
  topic_rates.cc
  endpoint_check.cc
  recording.cc
  spread_watch.cc
  views.cc
  print.cc
  command.cc
  loop_clock.cc
  overlay_file.cc
  watch.cc
  replay.cc
)
add_library(swarm::inspect ALIAS swarm_inspect_lib)
target_link_libraries(swarm_inspect_lib PUBLIC swarm::core swarm::util swarm::monitor swarm::proto nlohmann_json::nlohmann_json)
