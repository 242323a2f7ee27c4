#pragma once
// How the report writes a number: in tables, results.csv and figure files.

#include <cmath>
#include <cstdio>
#include <string>

namespace swarm::report {

// `v` in the printf format `f` (one double conversion, e.g. "%.3f").
inline std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Number in a data file or the CSV: enough digits, NaN as gnuplot reads it.
inline std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  return fmt("%.6g", v);
}

}  // namespace swarm::report
