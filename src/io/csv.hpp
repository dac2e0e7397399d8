// A strict numeric CSV reader: a header line of names, then rows of numbers.
// `#` lines and blank lines are skipped. Every error names source:line and
// the column or value.
#pragma once

#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

struct CsvRow {
  int line = 0;                  ///< 1-based line number in the file.
  std::vector<double> values;    ///< One per header column.
};

struct CsvTable {
  std::vector<std::string> header;
  std::string header_text;
  int header_line = 0;
  std::vector<CsvRow> rows;
};

/// Parses numbers with strtod; "nan"/"inf" are rejected as non-finite.
Expected<CsvTable> ParseCsv(const std::string& text, const std::string& source);

}  // namespace sketchmimic
