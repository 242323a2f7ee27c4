#pragma once
// A run's name (issue 33): two swarms on one DDS domain, each started with
// a --run of its own (launch/swarm_launch.sh draws one), never hear each
// other. Every endpoint of a run is in partitions named for it: the body's
// topics in "<run>", the gossip in "<run>.robot.<k>" and "<run>.group.<g>".
// What a robot speaks on the body (motors, reports, joins, stats) is in a
// partition that names it, "<run>.from.<k>" ("<run>.from.any" before a
// free id is granted): DDS Security grants robot k's certificate that one
// partition, and the receivers check the robot a sample claims against it.
// No run ("") is the default partition and the bare gossip names, as a
// swarm started without one has always used. Pure: the DDS edge sets these
// names on its publishers and subscribers.

#include <cstdint>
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

// The partition robot `robot` speaks in ("<run>.from.<k>"; kAnyRobotId:
// "<run>.from.any"); a replay's is "<run>.from.replay".
std::string speaker_partition(const std::string& run, uint32_t robot);
std::string replay_speaker_partition(const std::string& run);
// What the world and the monitor read robots' samples from: every
// speaker's partition of the run ("<run>.from.*").
std::vector<std::string> speakers_partitions(const std::string& run);
// A partition of robot `robot`'s own within `partition` (the gossip it
// sends to a group: "<run>.group.g.from.<k>"), and the pattern of every
// robot's there ("<run>.group.g.from.*").
std::string from_robot(const std::string& partition, uint32_t robot);
std::string from_any_robot(const std::string& partition);
// The robot that a writer in `partitions` may speak for: the number after
// the last "from." of each (what a grant of "*.from.<k>" allows, so also
// "<run>.from.2.from.1" is robot 1's). kNamesNoRobot if none names one (a
// free id's "from.any", a replay's "from.replay", or no "from." at all);
// kNamesUnclear if they name more than one, or a "from." is followed by
// something else (a pattern, a number with a leading zero).
inline constexpr uint32_t kNamesNoRobot = 0xFFFFFFFFu;
inline constexpr uint32_t kNamesUnclear = 0xFFFFFFFEu;
uint32_t robot_named(const std::vector<std::string>& partitions);
// Whether a writer whose partitions named `named` may speak for `robot`:
// yes if they name it or name none (trust then rests on the writer alone,
// core/sender_binding.h).
inline bool may_speak_for(uint32_t named, uint32_t robot) { return named == kNamesNoRobot || named == robot; }

}  // namespace swarm
