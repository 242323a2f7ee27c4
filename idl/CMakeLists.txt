# Protocol Buffers schemas: configuration, checkpoints, recorded runs.
add_library(swarm_proto STATIC
  world_state.proto
  robot_state.proto
  experiment.proto
  checkpoint.proto
  summary.proto
)
add_library(swarm::proto ALIAS swarm_proto)
protobuf_generate(TARGET swarm_proto LANGUAGE cpp)
target_include_directories(swarm_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(swarm_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to keep warning-free.
target_compile_options(swarm_proto PRIVATE -Wno-error)
