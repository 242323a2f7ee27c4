#include "report/statistics.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace swarm::report {
namespace {

// Student t quantiles t_{0.975, df} for df = 1..30 (standard tables).
constexpr double kT975[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                              2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                              2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                              2.060,  2.056, 2.052, 2.048, 2.045, 2.042};

}  // namespace

double student_t975(int df) {
  if (df < 1) return 0.0;
  return df <= 30 ? kT975[df - 1] : 1.96;
}

MeanCi mean_ci(const std::vector<double>& xs) {
  MeanCi m;
  m.n = static_cast<int>(xs.size());
  if (m.n == 0) return m;
  double sum = 0.0;
  for (double x : xs) sum += x;
  m.mean = sum / m.n;
  if (m.n < 2) return m;
  double ss = 0.0;
  for (double x : xs) ss += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(ss / (m.n - 1));
  m.half_width = student_t975(m.n - 1) * m.sd / std::sqrt(static_cast<double>(m.n));
  return m;
}

Band aggregate(const std::vector<Series>& seeds) {
  Band b;
  b.n = static_cast<int>(seeds.size());
  if (seeds.empty()) return b;
  std::vector<uint64_t> common = seeds[0].ticks;
  for (size_t k = 1; k < seeds.size(); ++k) {
    std::vector<uint64_t> both;
    std::set_intersection(common.begin(), common.end(), seeds[k].ticks.begin(),
                          seeds[k].ticks.end(), std::back_inserter(both));
    common.swap(both);
  }
  std::vector<size_t> at(seeds.size(), 0);
  std::vector<double> v(seeds.size());
  for (uint64_t t : common) {
    for (size_t k = 0; k < seeds.size(); ++k) {
      while (seeds[k].ticks[at[k]] < t) ++at[k];  // t is in every seed's ticks
      v[k] = seeds[k].values[at[k]];
    }
    const MeanCi m = mean_ci(v);
    b.ticks.push_back(t);
    b.mean.push_back(m.mean);
    b.half_width.push_back(m.half_width);
  }
  return b;
}

}  // namespace swarm::report
