#pragma once
// A run's name (issue 33): two swarms on one DDS domain, each started with
// a --run of its own (launch/swarm_launch.sh draws one), never hear each
// other. Every endpoint of a run is in partitions named for it: the body's
// topics in "<run>", the gossip in "<run>.robot.<k>" and "<run>.group.<g>".
// No run ("") is the default partition and the bare gossip names, as a
// swarm started without one has always used. Pure: the DDS edge sets these
// names on its publishers and subscribers.

#include <string>
#include <vector>

namespace swarm {

// "" if `run` can name a run: at most 64 letters, digits, '_' and '-'
// (partitions are patterns: '*', '?', '[' and '.' mean something there).
std::string run_name_problem(const std::string& run);
// The partition `name` of `run`: "<run>.<name>", or `name` without a run.
std::string in_run(const std::string& run, const std::string& name);
std::vector<std::string> in_run(const std::string& run, const std::vector<std::string>& names);
// The partitions of the body's topics: {"<run>"}, or none (the default).
std::vector<std::string> body_partitions(const std::string& run);
// What a watcher (swarm_inspect, swarm_view) of `run` reads: the run's
// partitions; without a run, every run's on the domain (the names, and
// "*.<name>"; for the body "*", which also matches the default partition).
std::vector<std::string> watched_partitions(const std::string& run, const std::vector<std::string>& names);
std::vector<std::string> watched_body_partitions(const std::string& run);

}  // namespace swarm
