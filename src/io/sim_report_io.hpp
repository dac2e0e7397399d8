// `sketchmimic simulate`'s report as JSON (sim/simulate.hpp's SimulateReport).
#pragma once

#include <string>

#include "core/status.hpp"
#include "sim/simulate.hpp"

namespace sketchmimic {

std::string FormatSimulateReportJson(const SimulateReport& report);
/// Formats and writes atomically.
Status WriteSimulateReportJson(const std::string& path, const SimulateReport& report);

}  // namespace sketchmimic
