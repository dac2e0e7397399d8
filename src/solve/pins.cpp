#include "solve/pins.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"

namespace sketchmimic {

namespace {

std::string PointName(const RobotModel& model, const std::vector<MimicTarget>& targets, int target) {
  if (target < 0 || target >= static_cast<int>(targets.size())) return "point " + std::to_string(target + 1);
  const int link = targets[target].point.link;
  if (link < 0 || link >= static_cast<int>(model.links().size())) return "point " + std::to_string(target + 1);
  return model.links()[link].name;
}

}  // namespace

std::string DescribePin(const RobotModel& model, const std::vector<MimicTarget>& targets, const PosePin& pin) {
  return StrFormat("%s sample %d at %.6g s", PointName(model, targets, pin.target).c_str(), pin.shown_sample(), pin.time);
}

Expected<std::vector<TimePin>> PinsOnPath(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                          const SketchParameterization& param, const std::vector<PosePin>& pins) {
  std::vector<TimePin> out;
  for (size_t p = 0; p < pins.size(); ++p) {
    const PosePin& pin = pins[p];
    const std::string what = StrFormat("pin %zu (%s)", p + 1, DescribePin(model, targets, pin).c_str());
    if (pin.target < 0 || pin.target >= static_cast<int>(targets.size())) {
      return InvalidInput(StrFormat("%s: there %s only %zu point%s", what.c_str(), targets.size() == 1 ? "is" : "are",
                                    targets.size(), targets.size() == 1 ? "" : "s"));
    }
    const Sketch& stroke = targets[pin.target].stroke;
    if (pin.sample < 0 || pin.sample >= static_cast<int>(stroke.size())) {
      return InvalidInput(StrFormat("%s: the stroke has samples 0..%zu", what.c_str(), stroke.size() - 1));  // unaligned
    }
    const double s = std::clamp(param.ParameterAtTime(stroke.t[pin.sample] - param.start_time()), 0.0, 1.0);
    if (!(s > 1e-9)) {
      return InvalidInput(what + ": the motion starts there, at 0 s; pin a later sample");
    }
    if (!(pin.time > 0.0)) return InvalidInput(what + ": only the start is passed at 0 s; give a later time");
    out.push_back(TimePin{s, pin.time});
  }
  // Times must run with the path: a pin further along is passed later.
  for (size_t a = 0; a < out.size(); ++a) {
    for (size_t b = a + 1; b < out.size(); ++b) {
      const bool same = std::abs(out[a].s - out[b].s) <= 1e-12;
      const size_t first = out[a].s <= out[b].s ? a : b, second = first == a ? b : a;
      if (same ? out[a].time != out[b].time : !(out[first].time < out[second].time)) {
        return InvalidInput(StrFormat(
            "pin %zu (%s) %s pin %zu (%s)%s", first + 1, DescribePin(model, targets, pins[first]).c_str(),
            same ? "is the same place as" : "comes before", second + 1, DescribePin(model, targets, pins[second]).c_str(),
            same ? " at another time" : " along the stroke, so it must be passed earlier"));
      }
    }
  }
  return out;
}

Expected<std::vector<PosePin>> AlignPins(const std::vector<MimicTarget>& original,
                                         const std::vector<MimicTarget>& aligned, const std::vector<PosePin>& pins,
                                         StrokeAlignment alignment) {
  std::vector<PosePin> out;
  for (size_t p = 0; p < pins.size(); ++p) {
    PosePin pin = pins[p];
    // A pin of no point or sample passes unchanged: PinsOnPath names it.
    const bool exists = pin.target >= 0 && pin.target < static_cast<int>(original.size()) &&
                        pin.target < static_cast<int>(aligned.size()) && pin.sample >= 0 &&
                        pin.sample < static_cast<int>(original[pin.target].stroke.size());
    if (!exists) {
      out.push_back(pin);
      continue;
    }
    const Sketch& from = original[pin.target].stroke;
    const Sketch& to = aligned[pin.target].stroke;
    if (alignment != StrokeAlignment::kStretch || from.size() != to.size()) {
      const double t = from.t[pin.sample];
      const auto it = std::lower_bound(to.t.begin(), to.t.end(), t);
      if (it == to.t.end() || *it != t) {
        return InvalidInput(StrFormat("pin %zu (point %d sample %d at %.6g s on the stroke): --align trim cut that "
                                      "sample (it is outside the time every stroke covers)",
                                      p + 1, pin.target + 1, pin.sample, t));
      }
      pin.label = pin.sample;
      pin.sample = static_cast<int>(it - to.t.begin());
    }
    out.push_back(pin);
  }
  return out;
}

std::vector<PinOutcome> PinOutcomes(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                    const std::vector<PosePin>& pins, const std::vector<TimePin>& on_path,
                                    const TimeScaling& scaling, const std::vector<double>& earliest) {
  std::vector<PinOutcome> out;
  for (size_t p = 0; p < pins.size() && p < on_path.size(); ++p) {
    PinOutcome o;
    o.pin = pins[p];
    o.point = PointName(model, targets, pins[p].target);
    o.s = on_path[p].s;
    o.achieved = scaling.TimeAt(on_path[p].s);
    o.earliest = p < earliest.size() ? earliest[p] : 0.0;
    out.push_back(o);
  }
  return out;
}

std::vector<std::string> PinWarnings(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                     const std::vector<PinOutcome>& outcomes) {
  std::vector<std::string> out;
  for (size_t p = 0; p < outcomes.size(); ++p) {
    const PinOutcome& o = outcomes[p];
    if (o.met()) continue;
    const double off = o.achieved - o.pin.time;
    std::string why;
    if (o.earliest > o.pin.time + kPinTolerance) {
      why = StrFormat("; the limits let it get there no sooner than %.3f s", o.earliest);
    }
    out.push_back(StrFormat("pin %zu (%s) is missed: the motion passes it at %.3f s, %.3f s %s%s", p + 1,
                            DescribePin(model, targets, o.pin).c_str(), o.achieved, std::abs(off),
                            off > 0 ? "late" : "early", why.c_str()));
  }
  return out;
}

}  // namespace sketchmimic
