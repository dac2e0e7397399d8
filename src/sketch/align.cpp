#include "sketch/align.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace sketchmimic {
namespace {

constexpr double kSameTime = 1e-3;  // seconds: strokes closer than this share their ends

struct Span {
  double start = std::numeric_limits<double>::infinity();
  double end = -std::numeric_limits<double>::infinity();
};

// The shared span for an alignment: the union (hold, stretch) or the overlap (trim).
Span SharedSpan(const std::vector<MimicTarget>& targets, StrokeAlignment alignment) {
  Span span;
  if (alignment == StrokeAlignment::kTrim) std::swap(span.start, span.end);
  for (const MimicTarget& t : targets) {
    if (!t.drawn()) continue;
    const double a = t.stroke.t.front(), b = t.stroke.t.back();
    if (alignment == StrokeAlignment::kTrim) {
      span.start = std::max(span.start, a);
      span.end = std::min(span.end, b);
    } else {
      span.start = std::min(span.start, a);
      span.end = std::max(span.end, b);
    }
  }
  return span;
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

}  // namespace

const char* StrokeAlignmentKey(StrokeAlignment alignment) {
  switch (alignment) {
    case StrokeAlignment::kStretch: return "stretch";
    case StrokeAlignment::kTrim: return "trim";
    case StrokeAlignment::kHold: break;
  }
  return "hold";
}

std::optional<StrokeAlignment> StrokeAlignmentFromKey(const std::string& key) {
  for (StrokeAlignment a : {StrokeAlignment::kHold, StrokeAlignment::kStretch, StrokeAlignment::kTrim}) {
    if (key == StrokeAlignmentKey(a)) return a;
  }
  return std::nullopt;
}

bool StrokesDiffer(const std::vector<MimicTarget>& targets) {
  const Span all = SharedSpan(targets, StrokeAlignment::kHold);
  for (const MimicTarget& t : targets) {
    if (!t.drawn()) continue;
    if (t.stroke.t.front() - all.start > kSameTime || all.end - t.stroke.t.back() > kSameTime) return true;
  }
  return false;
}

std::vector<MimicTarget> AlignStrokes(std::vector<MimicTarget> targets, StrokeAlignment alignment) {
  if (!StrokesDiffer(targets)) return targets;
  const Span span = SharedSpan(targets, alignment);
  for (MimicTarget& target : targets) {
    if (!target.drawn()) continue;
    Sketch& s = target.stroke;
    const double a = s.t.front(), b = s.t.back();
    switch (alignment) {
      case StrokeAlignment::kHold:
        if (a - span.start > kSameTime) {
          s.t.insert(s.t.begin(), span.start);
          s.x.insert(s.x.begin(), s.x.front());
        }
        if (span.end - b > kSameTime) {
          s.t.push_back(span.end);
          s.x.push_back(s.x.back());
        }
        break;
      case StrokeAlignment::kStretch:
        for (double& t : s.t) t = span.start + (t - a) * (span.end - span.start) / (b - a);
        break;
      case StrokeAlignment::kTrim:
        // The overlap is what the parameterization uses anyway; cut the rest so
        // that every consumer sees the same strokes.
        if (span.end > span.start) {
          Sketch cut;
          cut.source = s.source;
          for (size_t k = 0; k < s.size(); ++k) {
            if (s.t[k] > span.start && s.t[k] < span.end) {
              cut.t.push_back(s.t[k]);
              cut.x.push_back(s.x[k]);
            }
          }
          cut.t.insert(cut.t.begin(), span.start);
          cut.x.insert(cut.x.begin(), s.PositionAt(span.start));
          cut.t.push_back(span.end);
          cut.x.push_back(s.PositionAt(span.end));
          s = std::move(cut);
        }
        break;
    }
  }
  return targets;
}

std::string DescribeAlignment(const std::vector<MimicTarget>& targets, const std::vector<std::string>& labels,
                              StrokeAlignment alignment) {
  if (!StrokesDiffer(targets)) return {};
  const Span all = SharedSpan(targets, StrokeAlignment::kHold);
  const Span overlap = SharedSpan(targets, StrokeAlignment::kTrim);
  const std::string timeline = Seconds(all.end - all.start);
  std::string text;
  for (size_t k = 0; k < targets.size(); ++k) {
    const MimicTarget& t = targets[k];
    if (!t.drawn()) continue;
    const double lead = t.stroke.t.front() - all.start, lag = all.end - t.stroke.t.back();
    if (lead <= kSameTime && lag <= kSameTime && alignment != StrokeAlignment::kTrim) continue;
    const std::string name = (k < labels.size() ? labels[k] : "point " + std::to_string(k + 1)) + " (" +
                             Seconds(t.stroke.duration()) + ")";
    std::string part;
    switch (alignment) {
      case StrokeAlignment::kHold:
        part = name;
        if (lead > kSameTime) part += " holds its first position for " + Seconds(lead);
        if (lead > kSameTime && lag > kSameTime) part += " and";
        if (lag > kSameTime) part += " holds its last position for " + Seconds(lag);
        break;
      case StrokeAlignment::kStretch:
        part = name + " is stretched to the " + timeline + " timeline";
        break;
      case StrokeAlignment::kTrim: {
        const double cut = t.stroke.duration() - std::max(0.0, overlap.end - overlap.start);
        if (cut <= kSameTime) continue;
        part = name + " loses " + Seconds(cut);
        break;
      }
    }
    text += (text.empty() ? "" : "; ") + part;
  }
  if (text.empty()) return {};
  if (alignment == StrokeAlignment::kTrim) {
    return text + ": only the " + Seconds(overlap.end - overlap.start) + " all strokes cover are kept";
  }
  return alignment == StrokeAlignment::kHold ? text + " of the " + timeline + " timeline" : text;
}

}  // namespace sketchmimic
