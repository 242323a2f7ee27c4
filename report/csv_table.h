#pragma once
// A numeric CSV file as the report reads it (a run's timeseries.csv): one
// header line, then rows of numbers.

#include <string>
#include <vector>

namespace swarm::report {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // the 1-based file line of each row
  // A last line without its newline that did not parse (a run killed while
  // writing it) is dropped rather than refused.
  bool dropped_partial_last_line = false;
  int column(const std::string& name) const;  // -1 if absent
};

// "" on success, else "<file>:<line>: <what is wrong>". Every row must have
// as many fields as the header, each a number.
std::string parse_csv(const std::string& text, const std::string& file, CsvTable* out);
// Reads `path` or, if only that exists, `path`.zst (util/line_reader.h);
// errors name the file actually read.
std::string read_csv(const std::string& path, CsvTable* out);

}  // namespace swarm::report
