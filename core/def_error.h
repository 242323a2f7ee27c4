#pragma once
// What is wrong with a Def struct, typed: the field (its path in the Def,
// e.g. "body.max_speed", "schedule[2].season") and the reason ("must be
// finite and > 0 (got -1)"). A caller that knows where the Def came from
// (an experiment file) maps the field to the place that set it, instead of
// guessing it from the text.

#include <string>

namespace swarm {

struct DefError {
  std::string field;   // empty when nothing is wrong
  std::string reason;
  bool ok() const { return field.empty() && reason.empty(); }
  // The same error one level down: {"mu", ...} inside "evolution".
  DefError within(const std::string& parent) const {
    return ok() ? *this : DefError{parent + "." + field, reason};
  }
};

// "body.max_speed must be finite and > 0 (got 0)"; "" when ok.
inline std::string to_string(const DefError& e) {
  if (e.ok()) return "";
  return e.field + " " + e.reason;
}

}  // namespace swarm
