#pragma once
// The report's statistics (docs/tools.md): for n values x_i,
//   mean = sum x_i / n,  sd = sqrt(sum (x_i - mean)^2 / (n - 1)),
//   95% CI = mean +- t_{0.975, n-1} * sd / sqrt(n)   (no CI for n < 2),
// t from a table for n-1 = 1..30, 1.96 beyond.

#include <cstdint>
#include <vector>

namespace swarm::report {

// t_{0.975, df}: the two-sided 95% quantile of Student's t; 1.96 for df > 30.
// REQUIRES: df >= 1.
double student_t975(int df);

struct MeanCi {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation (n - 1); 0 if n < 2
  double half_width = 0.0;  // t_{0.975,n-1} * sd / sqrt(n); 0 if n < 2
  bool has_ci() const { return n >= 2; }
};
MeanCi mean_ci(const std::vector<double>& xs);

// One seed's values over time; ticks strictly increasing.
struct Series {
  std::vector<uint64_t> ticks;
  std::vector<double> values;
};

// Mean and 95% CI half-width at every tick that all seeds share (seeds of an
// incomplete run are shorter: the band stops where the shortest does).
struct Band {
  int n = 0;  // seeds
  std::vector<uint64_t> ticks;
  std::vector<double> mean;
  std::vector<double> half_width;
};
Band aggregate(const std::vector<Series>& seeds);

}  // namespace swarm::report
