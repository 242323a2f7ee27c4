#include "inspect/print.h"

#include <algorithm>
#include <cstdio>

namespace swarm::inspect {

std::string num(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void print_table(std::ostream& out, const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> w(header.size());
  for (size_t i = 0; i < header.size(); ++i) w[i] = header[i].size();
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], r[i].size());
  }
  auto line = [&](const std::vector<std::string>& r) {
    for (size_t i = 0; i < r.size() && i < w.size(); ++i) {
      out << r[i];
      if (i + 1 < r.size()) out << std::string(w[i] - r[i].size() + 2, ' ');  // the last unpadded
    }
    out << "\n";
  };
  line(header);
  for (const auto& r : rows) line(r);
}

void print_rows(std::ostream& out, const std::vector<Json>& rows, bool json,
                const std::vector<std::string>& header) {
  if (json) {
    for (const Json& r : rows) out << r.dump() << "\n";
    return;
  }
  std::vector<std::string> h = header;
  if (h.empty() && !rows.empty()) {
    for (auto it = rows[0].begin(); it != rows[0].end(); ++it) h.push_back(it.key());
  }
  std::vector<std::vector<std::string>> cells;
  for (const Json& r : rows) {
    std::vector<std::string> c;
    for (const auto& k : h) {
      const Json& v = r.contains(k) ? r[k] : Json(nullptr);
      c.push_back(v.is_number_float() ? num("%.3g", v.get<double>()) : text_of(v));
    }
    cells.push_back(std::move(c));
  }
  print_table(out, h, cells);
}

void print_ls(std::ostream& out, const std::vector<Json>& rows, bool json) {
  if (json) return print_rows(out, rows, true);
  for (const std::string kind : {"participant", "topic", "writer", "reader", "problem"}) {
    std::vector<Json> some;
    for (const Json& r : rows) {
      if (r["kind"] == kind) some.push_back(r);
    }
    if (some.empty()) continue;
    out << kind << "s (" << some.size() << ")\n";
    std::vector<std::string> h;
    if (kind == "participant") h = {"domain", "role", "robot", "host", "pid", "process", "guid"};
    if (kind == "topic") h = {"topic", "type", "writers", "readers"};
    if (kind == "writer" || kind == "reader") {
      h = {"domain", "topic", "role", "robot", "reliability", "durability", "history", "partitions"};
    }
    if (kind == "problem") h = {"problem", "topic", "writer", "reader", "why"};
    print_rows(out, some, false, h);
    out << "\n";
  }
}

void print_ticks(std::ostream& out, const Json& t) {
  out << "ticks " << t["ticks"] << "  wait per tick (frame out to last motor in): mean "
      << num("%.0f", t["latency_mean_us"].get<double>()) << " us, p50 <= " << t["latency_p50_us"]
      << ", p90 <= " << t["latency_p90_us"] << ", p99 <= " << t["latency_p99_us"] << ", max "
      << t["latency_max_us"] << " us\n"
      << "deadlines missed " << t["deadlines_missed"] << "  robots present " << t["present_last"]
      << "/" << t["robots"] << " (fewest " << t["present_min"] << ")\n";
  uint64_t most = 1;
  for (const Json& b : t["histogram"]) most = std::max<uint64_t>(most, b["ticks"].get<uint64_t>());
  for (const Json& b : t["histogram"]) {
    const auto n = b["ticks"].get<uint64_t>();
    char line[96];
    std::snprintf(line, sizeof line, "  %8llu-%-8llu us %8llu ",
                  static_cast<unsigned long long>(b["from_us"].get<uint64_t>()),
                  static_cast<unsigned long long>(b["to_us"].get<uint64_t>()),
                  static_cast<unsigned long long>(n));
    out << line << std::string(static_cast<size_t>(40 * n / most), '#') << "\n";
  }
  out << "slowest (motor came last):";
  for (const Json& s : t["slowest"]) out << " robot " << s["robot"] << " x" << s["last"];
  out << "\n";
}

void print_gossip(std::ostream& out, const Json& g) {
  out << "overlay from " << g["robots_reporting"] << " robots' caches: " << g["components"]
      << " strongly connected component(s), largest " << g["largest"] << ", least in-degree "
      << g["min_in_degree"] << ", mean item age " << num("%.0f", g["item_age_mean"].get<double>())
      << " ticks\nin-degree distribution:";
  for (const Json& h : g["in_degrees"]) out << " " << h["in_degree"] << ":" << h["robots"];
  out << "\nlinks that carried gossip during the watch: " << g["exchanged"].size() << "\n";
  out << "new genomes (born during the watch, seen in gossip): " << g["new_genomes"]
      << "; ticks from birth to reach, of " << g["spread_watched"] << " watched robots,\n"
      << "  half (" << g["reached_half"] << " did): median " << g["spread_half_median_ticks"] << ", p90 "
      << g["spread_half_p90_ticks"] << "\n  90% (" << g["reached_90"] << " did): median "
      << g["spread_90_median_ticks"] << ", p90 " << g["spread_90_p90_ticks"] << "\n  all ("
      << g["reached_all"] << " did): median " << g["spread_all_median_ticks"] << ", p90 "
      << g["spread_all_p90_ticks"] << "\n";
}

void EchoPrinter::print(std::ostream& out, const std::string& topic, const Json& j) {
  if (form_ == Form::kJson) {
    out << j.dump() << "\n";
    return;
  }
  const auto cells = flatten(j);
  if (form_ == Form::kCsv) {
    if (!header_done_) {
      for (size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << csv_cell(cells[i].first);
      out << "\n";
      header_done_ = true;
    }
    for (size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << csv_cell(text_of(cells[i].second));
    out << "\n";
    return;
  }
  out << topic;
  for (const auto& [k, v] : cells) out << "  " << k << "=" << text_of(v);
  out << "\n";
}

}  // namespace swarm::inspect
