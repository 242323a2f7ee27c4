# What any program needs and nothing of the swarm (namespace swarm::util):
# flags, files written atomically, run files plain or zstd and their reader,
# stop on request, text, clocks, the progress line, logging.
add_library(swarm_util STATIC
  file_io.cc
  id_claim.cc
  flags.cc
  logging.cc
  line_reader.cc
  byte_reader.cc
  output_file.cc
  stop.cc
)
add_library(swarm::util ALIAS swarm_util)
target_include_directories(swarm_util PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_util PUBLIC spdlog::spdlog PRIVATE PkgConfig::ZSTD)
