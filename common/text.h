#pragma once
// Small text helpers shared by config overrides, flags, the sweep and the
// report: trimming, splitting a list, parsing a whole unsigned number.

#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

namespace swarm {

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

}  // namespace swarm
