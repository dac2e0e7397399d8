#include "io/sketch_io.hpp"

#include <cstdio>

#include "core/file_util.hpp"
#include "core/guard.hpp"
#include "io/csv.hpp"

namespace sketchmimic {

Expected<Sketch> ParseSketchCsv(const std::string& text, const std::string& source) {
  return GuardApi("reading a sketch", [&]() -> Expected<Sketch> {
    auto table = ParseCsv(text, source);
    if (!table.ok()) return table.status();
    int ct = -1, cx = -1, cy = -1, cz = -1;
    for (int c = 0; c < static_cast<int>(table->header.size()); ++c) {
      const std::string& h = table->header[c];
      if (h == "t") ct = c;
      if (h == "x") cx = c;
      if (h == "y") cy = c;
      if (h == "z") cz = c;
    }
    if (ct < 0 || cx < 0 || cy < 0 || cz < 0) {
      return InvalidInput(source + ":" + std::to_string(table->header_line) +
                          ": header must name the columns t,x,y,z (got '" + table->header_text + "')");
    }
    Sketch sketch;
    sketch.source = source;
    std::vector<int> lines;
    for (const CsvRow& row : table->rows) {
      sketch.t.push_back(row.values[ct]);
      sketch.x.emplace_back(row.values[cx], row.values[cy], row.values[cz]);
      lines.push_back(row.line);
    }
    SM_RETURN_IF_ERROR(ValidateSketch(sketch, &lines));
    return sketch;
  });
}

Expected<Sketch> ReadSketchCsv(const std::string& path) {
  return GuardApi("reading a sketch", [&]() -> Expected<Sketch> {
    // 64 MiB is about two million samples: half an hour of a 1 kHz tablet.
    auto text = ReadFile(path, size_t(64) << 20);
    if (!text.ok()) return text.status();
    return ParseSketchCsv(*text, path);
  });
}

std::string FormatSketchCsv(const Sketch& sketch) {
  std::string out = "t,x,y,z\n";
  char buffer[128];
  for (size_t i = 0; i < sketch.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%.9g,%.9g,%.9g,%.9g\n", sketch.t[i], sketch.x[i].x(), sketch.x[i].y(),
                  sketch.x[i].z());
    out += buffer;
  }
  return out;
}

}  // namespace sketchmimic
