// Pose pins in the editor (issue 27, item 9): a pin made from the playhead,
// added as one undo step, and each pin's outcome in the shown result.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/text.hpp"
#include "state/editor_state.hpp"

namespace sketchmimic::ui {

namespace {

int NearestSample(const Sketch& stroke, double time) {
  const auto it = std::lower_bound(stroke.t.begin(), stroke.t.end(), time);
  int k = static_cast<int>(it - stroke.t.begin());
  if (k >= static_cast<int>(stroke.size())) return static_cast<int>(stroke.size()) - 1;
  if (k > 0 && time - stroke.t[k - 1] < stroke.t[k] - time) --k;
  return k;
}

}  // namespace

Expected<PosePin> EditorState::PinAt(double t, bool snap) const {
  const int active = doc_.active_point;
  if (active < 0 || active >= static_cast<int>(doc_.points.size()) || !doc_.points[active].drawn()) {
    return InvalidInput("draw a stroke for the point first");
  }
  if (!view_ || view_->result.metrics.preview) return InvalidInput("a pin is made on a solved result: wait for it");
  if (view_->sketch_time.empty()) return InvalidInput("this result has no sketch clock to pin from");
  const double clock = SketchTimeAt(*view_, t);  // seconds from the strokes' common start
  // The aligned strokes share the clock from their earliest start.
  const std::vector<MimicTarget> aligned = doc_.AlignedPoints();
  double start = std::numeric_limits<double>::infinity();
  for (const MimicTarget& p : aligned) {
    if (p.drawn()) start = std::min(start, p.stroke.t.front());
  }
  const Sketch& on_clock = aligned[active].stroke;
  const Sketch& original = doc_.points[active].stroke;
  int sample = NearestSample(on_clock, start + clock);
  // Back to the user's own samples: "stretch" keeps them all, "hold" and
  // "trim" keep their times (a held first sample is the stroke's first).
  if (!(doc_.settings.align == StrokeAlignment::kStretch && on_clock.size() == original.size())) {
    sample = NearestSample(original, on_clock.t[sample]);
  }
  if (sample == 0) sample = std::min<int>(1, static_cast<int>(original.size()) - 1);  // the start is at 0 s
  double time = t;
  if (snap && doc_.audio.beats.on()) time = doc_.audio.beats.Snap(t);
  return PosePin{active, sample, std::max(0.0, time)};
}

void EditorState::AddPin(const PosePin& pin) {
  std::vector<PosePin>& pins = doc_.pins;
  pins.erase(std::remove_if(pins.begin(), pins.end(),
                            [&](const PosePin& p) { return p.target == pin.target && p.sample == pin.sample; }),
             pins.end());
  pins.push_back(pin);
  std::stable_sort(pins.begin(), pins.end(), [](const PosePin& a, const PosePin& b) {
    return a.target != b.target ? a.target < b.target : a.sample < b.sample;
  });
  CommitEdit();
}

const PinOutcome* EditorState::PinResult(int i) const {
  if (!view_ || i < 0 || i >= static_cast<int>(doc_.pins.size())) return nullptr;
  const PosePin& pin = doc_.pins[i];
  int drawn = 0;
  for (int k = 0; k < pin.target && k < static_cast<int>(doc_.points.size()); ++k) drawn += doc_.points[k].drawn();
  for (const PinOutcome& o : view_->result.metrics.pins) {
    if (o.pin.target == drawn && o.pin.shown_sample() == pin.sample && o.pin.time == pin.time) return &o;
  }
  return nullptr;
}

}  // namespace sketchmimic::ui
