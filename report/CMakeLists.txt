# Reports over run folders (namespace swarm::report): grid tables with
# confidence intervals, the paper's figures, tau selection, lineage spread,
# the phylogeny export.
# They read files only and do not link the simulation.
add_library(swarm_report_lib STATIC
  csv_table.cc
  statistics.cc
  run_set.cc
  results.cc
  results_render.cc
  gnuplot_figures.cc
  report.cc
  evaluation_rows.cc
  lineage.cc
  spread.cc
  phylogeny.cc
  run_commands.cc
)
add_library(swarm::report ALIAS swarm_report_lib)
target_link_libraries(swarm_report_lib PUBLIC swarm::monitor swarm::util)
