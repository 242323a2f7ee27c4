#pragma once
// A swarm sample as JSON (nlohmann::ordered_json, fields in wire order):
// the one representation that `swarm_inspect echo` prints as text, JSON
// Lines or CSV, and from which --field picks. Gossip shows its envelope and
// each item's robot, age and genomes (id, parents, fitness); the genes only
// when asked (43 kB a message otherwise).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/gossip.h"
#include "core/messages.h"

namespace swarm::inspect {

using Json = nlohmann::ordered_json;

Json to_json(const Frame& f);
Json to_json(const MotorCommand& m);
Json to_json(const WorldStatus& s);
Json to_json(const EvaluationReport& r);
Json to_json(const RobotStats& s);
Json to_json(const LockstepWindow& w);
Json to_json(const ArenaView& v);
Json join_json(uint64_t nonce, uint32_t robot_id, bool ready);
Json gossip_json(const GossipMessage& m, uint32_t incarnation, uint64_t seq, int64_t sent_ns,
                 bool genes);

// "a.b.c" -> the value at that path ("items.0.robot" indexes arrays), or
// null when there is none.
Json pick(const Json& j, const std::string& dotted);
// Leaves of `j` as (dotted path, value) in order; arrays of numbers stay one
// value (printed as JSON), so a frame is a few columns, not 550.
std::vector<std::pair<std::string, Json>> flatten(const Json& j);
// A value as text: strings bare, everything else as compact JSON.
std::string text_of(const Json& v);
// A CSV cell: quoted when it holds a comma, quote or newline.
std::string csv_cell(const std::string& s);

}  // namespace swarm::inspect
