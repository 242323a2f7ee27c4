#pragma once
// Small text helpers shared by config overrides, flags, the programs, the
// sweep and the report: trimming, splitting a list, parsing a whole unsigned
// number, a number and a duration for people.

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace swarm::util {

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// "a, b,c" -> {"a", "b", "c"} (each part trimmed; "" -> {""}).
inline std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      parts.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(trim(cur));
  return parts;
}

// The whole of `s` as an unsigned number; false for "", "12x", "-1", overflow.
inline bool parse_u64(const std::string& s, uint64_t* out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && p == s.data() + s.size();
}

// "41s", "3m05s", "2h01m"; "?" for a negative, NaN or absurd value (an ETA
// before the first tick is measured).
inline std::string format_duration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e8) return "?";
  const auto s = static_cast<long long>(seconds + 0.5);
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%llds", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  return buf;
}

// A number for people and error messages, as printf's %g: "0.5", "1e+06".
inline std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// What a program's exit status means, for its final line: "exit 0 (done)".
// Every program: 0 done, 1 failed, 2 bad input, 130 stopped by a signal.
inline std::string exit_meaning(int status) {
  const char* word = status == 0 ? "done" : status == 1 ? "failed" : status == 2 ? "bad input"
                                          : status == 130 ? "stopped" : "?";
  return "exit " + std::to_string(status) + " (" + word + ")";
}

}  // namespace swarm::util
