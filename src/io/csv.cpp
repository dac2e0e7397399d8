#include "io/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

namespace sketchmimic {

namespace {

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(Trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

Expected<CsvTable> ParseCsv(const std::string& text, const std::string& source) {
  CsvTable table;
  if (text.find('\0') != std::string::npos) return InvalidInput(source + ": binary data, expected CSV text");
  // A UTF-8 byte order mark (spreadsheets write one) is not part of the header.
  size_t pos = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  int line_number = 0;
  bool have_header = false;
  while (pos <= text.size()) {
    const size_t end = text.find('\n', pos);
    const std::string raw = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? text.size() + 1 : end + 1;
    ++line_number;
    const std::string line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = Split(line);
    if (!have_header) {
      std::set<std::string> seen;
      for (const std::string& f : fields) {
        if (f.empty()) return InvalidInput(source + ":" + std::to_string(line_number) + ": empty column name in header");
        if (!seen.insert(f).second) {
          return InvalidInput(source + ":" + std::to_string(line_number) + ": duplicate column '" + f + "'");
        }
      }
      table.header = fields;
      table.header_text = line;
      table.header_line = line_number;
      have_header = true;
      continue;
    }
    if (fields.size() != table.header.size()) {
      return InvalidInput(source + ":" + std::to_string(line_number) + ": expected " +
                          std::to_string(table.header.size()) + " values, got " + std::to_string(fields.size()));
    }
    CsvRow row;
    row.line = line_number;
    row.values.reserve(fields.size());
    for (size_t c = 0; c < fields.size(); ++c) {
      const std::string& f = fields[c];
      char* endp = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &endp);
      if (f.empty() || endp != f.c_str() + f.size()) {
        return InvalidInput(source + ":" + std::to_string(line_number) + ": column '" + table.header[c] +
                            "': '" + f.substr(0, 40) + "' is not a number");
      }
      if (!std::isfinite(v) || errno == ERANGE) {
        if (!std::isfinite(v) || std::abs(v) > 1.0) {
          return InvalidInput(source + ":" + std::to_string(line_number) + ": column '" + table.header[c] +
                              "': value '" + f.substr(0, 40) + "' is not finite");
        }
      }
      row.values.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  if (!have_header) return InvalidInput(source + ": no header line (file is empty)");
  return table;
}

}  // namespace sketchmimic
