// The solve report (JSON) written by `sketchmimic solve --report`.
#pragma once

#include <string>

#include "core/status.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic {

/// {"geometric_mse", "temporal_mse", "duration", "sketch_duration", "feasible",
///  "max_ratio": {"velocity", "acceleration", "torque"},
///  "solve_ms": {"geometric", "timing", "total"}, "iterations", "status", ...}
std::string FormatReportJson(const SolveMetrics& metrics, const std::string& status, const std::string& extra_json = "");

Status WriteReportJson(const std::string& path, const SolveMetrics& metrics, const std::string& status);

}  // namespace sketchmimic
