#!/usr/bin/env bash
# No program links a library it does not use. Each program's link map
# (build/apps/<program>.map, written by the link: apps/CMakeLists.txt) says
# which members of which static library the linker took; every library the
# program names (apps/CMakeLists.txt) must give it at least one, and no
# program may link what its kind never needs: the one-process tools no
# Cyclone, the distributed programs not the one-process runner nor the
# report and sweep, the report and sweep no simulation.
# Usage: program_links.sh BUILD_DIR. Exit 1 and one line per fault.
set -u
build="${1:?usage: program_links.sh BUILD_DIR}"
faults=0
fault() { echo "$1"; faults=$((faults + 1)); }
# program: the libraries it names; the libraries it must not link.
check() {
  local prog=$1 names=$2 never=$3 line map lib
  line="$build/apps/CMakeFiles/$prog.dir/link.txt"
  map="$build/apps/$prog.map"
  [ -f "$line" ] && [ -f "$map" ] || { fault "$prog: no link line or map in $build/apps (build it first)"; return; }
  for lib in $names; do
    grep -q "lib$lib\.a(" "$map" || fault "$prog: links lib$lib.a but takes nothing from it"
  done
  for lib in $never; do
    grep -qE "(^| |/)lib$lib\.(a|so)" "$line" && fault "$prog: links lib$lib, which its kind never needs"
  done
  echo "$prog: $(grep -oE 'lib(swarm_[a-z_]+|ddsc)\.(a|so)' "$line" | sed -E 's/\.(a|so)$//' | sort -u | tr '\n' ' ')"
}
one_process_never="ddsc swarm_dds swarm_inspect_lib"
distributed_never="swarm_launch swarm_report_lib swarm_sweep_lib swarm_inspect_lib"
files_never="ddsc swarm_dds swarm_world swarm_robot swarm_launch swarm_experiment"
check swarm_run "swarm_launch" "$one_process_never swarm_report_lib swarm_sweep_lib"
check swarm_sweep "swarm_sweep_lib" "$files_never swarm_report_lib"
check swarm_report "swarm_report_lib" "$files_never swarm_sweep_lib"
check world_server "swarm_experiment swarm_dds" "$distributed_never"
check robot_node "swarm_experiment swarm_dds" "$distributed_never"
check monitor "swarm_experiment swarm_dds" "$distributed_never"
check swarm_inspect "swarm_inspect_lib swarm_dds" "swarm_launch swarm_world swarm_robot swarm_experiment swarm_report_lib swarm_sweep_lib"
echo "program_links: $faults faults"
[ $faults -eq 0 ]
