#pragma once
// swarm_inspect's output (docs/inspect.md): a view's JSON rows as JSON Lines
// or as a padded table, the ls, ticks and gossip views as text, and the
// samples of `echo` as text, JSON Lines or CSV.

#include <ostream>
#include <string>
#include <vector>

#include "inspect/sample_json.h"

namespace swarm::inspect {

// printf of one number, e.g. num("%.1f", 2.25) == "2.2".
std::string num(const char* format, double v);

// A table: a header and rows of cells, columns padded.
void print_table(std::ostream& out, const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows);
// `rows` (objects with the same keys) as JSON Lines, or as a table of the
// `header` columns (default: the first row's keys); floats to 3 digits.
void print_rows(std::ostream& out, const std::vector<Json>& rows, bool json,
                const std::vector<std::string>& header = {});
// ls's rows (inspect/views.h) as a table per kind, or JSON Lines.
void print_ls(std::ostream& out, const std::vector<Json>& rows, bool json);
// tick_summary and gossip_summary as text.
void print_ticks(std::ostream& out, const Json& ticks);
void print_gossip(std::ostream& out, const Json& gossip);

// echo's samples, one a line: "topic  a=1  b.c=2", a JSON object, or a
// CSV row (a header before the first).
class EchoPrinter {
 public:
  enum class Form { kText, kJson, kCsv };
  explicit EchoPrinter(Form form) : form_(form) {}
  void print(std::ostream& out, const std::string& topic, const Json& sample);

 private:
  Form form_;
  bool header_done_ = false;
};

}  // namespace swarm::inspect
