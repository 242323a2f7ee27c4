#include "report/csv_table.h"

#include <algorithm>
#include <charconv>
#include <functional>

#include "util/line_reader.h"
#include "util/text.h"

namespace swarm::report {
namespace {

bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  const char* b = s.data();
  if (*b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, s.data() + s.size(), *out);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

namespace {

// parse_csv's rules over any source of lines: `next` gives a line (without
// '\n') and whether it was terminated, false at the end.
using NextLine = std::function<bool(std::string* line, bool* terminated)>;

std::string parse_csv_lines(const NextLine& next, const std::string& file, CsvTable* out) {
  *out = CsvTable{};
  int line_no = 0;
  bool have_header = false;
  std::string line;
  bool terminated = true;
  while (next(&line, &terminated)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = file + ":" + std::to_string(line_no) + ": ";
    if (!have_header) {
      if (util::trim(line).empty()) return where + "empty header line";
      out->header = util::split(line, ',');
      have_header = true;
      continue;
    }
    if (util::trim(line).empty()) continue;
    const std::vector<std::string> fields = util::split(line, ',');
    std::string err;
    std::vector<double> row(fields.size());
    if (fields.size() != out->header.size()) {
      err = "expected " + std::to_string(out->header.size()) + " fields as in the header, found " +
            std::to_string(fields.size());
    } else {
      for (size_t i = 0; i < fields.size() && err.empty(); ++i) {
        if (!parse_double(fields[i], &row[i])) {
          err = "field " + std::to_string(i + 1) + " (" + out->header[i] + ") '" + fields[i] +
                "' is not a number";
        }
      }
    }
    if (!err.empty()) {
      if (!terminated) {  // a run killed mid-write: drop the half row
        out->dropped_partial_last_line = true;
        break;
      }
      return where + err;
    }
    out->rows.push_back(std::move(row));
    out->lines.push_back(line_no);
  }
  if (!have_header) return file + ":1: empty file (no header line)";
  return "";
}

}  // namespace

std::string parse_csv(const std::string& text, const std::string& file, CsvTable* out) {
  size_t pos = 0;
  return parse_csv_lines(
      [&](std::string* line, bool* terminated) {
        if (pos >= text.size()) return false;
        const size_t nl = text.find('\n', pos);
        *terminated = nl != std::string::npos;
        line->assign(text, pos, *terminated ? nl - pos : std::string::npos);
        pos = *terminated ? nl + 1 : text.size();
        return true;
      },
      file, out);
}

// X.csv or X.csv.zst, read line by line (util/line_reader.h).
std::string read_csv(const std::string& path, CsvTable* out) {
  util::LineReader reader;
  if (auto e = reader.open(path); !e.empty()) return e;
  const auto err = parse_csv_lines(
      [&](std::string* line, bool* terminated) { return reader.next(line, terminated); },
      reader.path(), out);
  // A damaged file ends the lines early: say why, not what that looked like.
  return reader.error().empty() ? err : reader.error();
}

}  // namespace swarm::report
