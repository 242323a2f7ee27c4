# The monitor (namespace swarm::monitor): swarm metrics (F, F_W, plateau,
# convergence) and their checkpoint, run files and the run folder, the
# summary's JSON, the gossip-link watcher. No DDS here;
# apps/monitor.cpp is the edge.
add_library(swarm_monitor STATIC
  swarm_metrics.cc
  run_outputs.cc
  monitor_node.cc
  summary.cc
  metrics_codec.cc
  overlay.cc
  run_folder.cc
  link_watch.cc
  monitor_checkpoint.cc
  monitor_lines.cc
  monitor_process.cc
  view_file.cc
)
add_library(swarm::monitor ALIAS swarm_monitor)
target_link_libraries(swarm_monitor PUBLIC swarm::core swarm::util swarm::proto)
