// The solve report (JSON) written by `sketchmimic solve --report`.
#pragma once

#include <string>

#include "core/status.hpp"
#include "solve/metrics.hpp"

namespace sketchmimic {

/// {"status": "ok"|"infeasible", "geometric_mse", "temporal_mse", "duration",
///  "sketch_duration", "feasible", "max_ratio": {"velocity", "acceleration", "torque"},
///  "solve_ms": {"geometric", "timing", "total"}, "iterations", ...}
std::string FormatReportJson(const SolveMetrics& metrics);

Status WriteReportJson(const std::string& path, const SolveMetrics& metrics);

}  // namespace sketchmimic
