// Strokes of different lengths on one clock (several mimicked points): how
// they are put on the shared timeline, chosen by the user and never silent.
//
//   hold     each stroke keeps its own timing on the shared clock; one that
//            starts later or ends sooner holds its first or last position
//            meanwhile (animators' layered takes). The default.
//   stretch  each stroke is stretched in time (uniformly) to span the longest.
//   trim     only the time every stroke covers is kept (the overlap).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sketch/target.hpp"

namespace sketchmimic {

enum class StrokeAlignment { kHold, kStretch, kTrim };

const char* StrokeAlignmentKey(StrokeAlignment alignment);  ///< "hold", "stretch", "trim".
std::optional<StrokeAlignment> StrokeAlignmentFromKey(const std::string& key);

/// True when at least two drawn strokes start or end more than 1 ms apart.
bool StrokesDiffer(const std::vector<MimicTarget>& targets);

/// The targets with their drawn strokes on one time span (undrawn ones as
/// they are). Strokes that already share their span come back unchanged.
std::vector<MimicTarget> AlignStrokes(std::vector<MimicTarget> targets, StrokeAlignment alignment);

/// What the alignment does to strokes that differ, in a sentence naming each
/// point by `labels[k]` (one per target), e.g. "link2 (2.10 s) holds its last
/// position for 3.81 s of the 5.91 s timeline"; empty when they do not differ.
std::string DescribeAlignment(const std::vector<MimicTarget>& targets, const std::vector<std::string>& labels,
                              StrokeAlignment alignment);

}  // namespace sketchmimic
