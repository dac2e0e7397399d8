// Editing a drawn stroke (the editor's stroke editing, issue 14): moving its
// samples with a smooth falloff (the timing kept), and re-timing it through
// handles on its arc length against time curve (the shape kept).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sketch/sketch.hpp"

namespace sketchmimic {

/// Arc length from the first sample to each sample (metres).
std::vector<double> ArcLengths(const Sketch& sketch);

/// The stroke with sample `index` moved by `delta` and every other sample by
/// delta * exp(-(d / falloff)^2), d its arc length from `index` (falloff <= 0:
/// that sample alone). Times are unchanged.
Sketch MoveStrokeSamples(const Sketch& sketch, int index, const Eigen::Vector3d& delta, double falloff);

/// The times at which the stroke reaches the arc-length fractions k / count,
/// k = 0..count: count + 1 timing handles, the first and last at its ends.
std::vector<double> TimingHandles(const Sketch& sketch, int count);

/// The stroke re-timed: handle k moves from from[k] to to[k] (both strictly
/// increasing, from = TimingHandles), times in between mapped linearly, so
/// the stroke passes the same points, sooner or later (a sample is added at
/// each interior handle, so its point is passed exactly at its new time). The
/// first handle may move too (the stroke starts later), the last one sets the end.
Sketch RetimeStroke(const Sketch& sketch, const std::vector<double>& from, const std::vector<double>& to);

/// The stroke's timing smoothed (the editor's "smooth timing", issue 27,
/// item 12): its speed along its path, sampled at 240 Hz, filtered with a
/// Gaussian of standard deviation strength * duration / 2 and scaled back to
/// the stroke's length, gives each sample a new time. The shape is kept
/// exactly (the same points, in order; repeated points of a pause are
/// dropped), and so are the first and last times. strength <= 0: unchanged;
/// 1: close to a constant speed.
Sketch SmoothStrokeTiming(const Sketch& sketch, double strength);

}  // namespace sketchmimic
