#pragma once
// A small command-line parser shared by every program: "--name value",
// "--name=value" and boolean "--name". Unknown flags and missing values are
// errors with a message; --help is always understood.

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace swarm::util {

class Flags {
 public:
  // `value_flags`: flags that take a value; `bool_flags`: flags that don't.
  Flags(std::vector<std::string> value_flags, std::vector<std::string> bool_flags);

  // "" on success, else a message naming the bad argument.
  std::string parse(int argc, const char* const* argv);

  bool help() const { return has("help"); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  const std::vector<std::string>& positional() const { return positional_; }
  // Flag `name` as a whole number in [min, max] (`fallback` when absent):
  // "" and `*out`, else one message naming the flag, the range and the value
  // given: "--checkpoint-every must be a whole number in [1, 1000000], got '0'".
  // `unit` follows the range (" seconds").
  std::string whole_number(const std::string& name, uint64_t fallback, uint64_t min, uint64_t max, uint64_t* out,
                           const std::string& unit = "") const;

 private:
  std::vector<std::string> value_flags_;
  std::vector<std::string> bool_flags_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

// Lists of flag names (a library's and a program's own) as one.
inline std::vector<std::string> flag_names(std::initializer_list<std::vector<std::string>> lists) {
  std::vector<std::string> out;
  for (const auto& l : lists) out.insert(out.end(), l.begin(), l.end());
  return out;
}

}  // namespace swarm::util
