#include "core/progress.hpp"

namespace sketchmimic {

const char* SolveStageName(SolveStage stage) {
  switch (stage) {
    case SolveStage::kInitialization: return "initialization";
    case SolveStage::kGeometric: return "geometric";
    case SolveStage::kTiming: return "timing";
    case SolveStage::kVerification: return "verification";
    case SolveStage::kTimeAware: return "time-aware path";
  }
  return "unknown";
}

}  // namespace sketchmimic
