#include "state/reach_shells.hpp"

#include <algorithm>
#include <chrono>

#include "core/text.hpp"

namespace sketchmimic::ui {

const ReachShell* ReachShells::Of(const std::shared_ptr<const RobotModel>& model, const RobotPoint& point) {
  if (!model) return nullptr;
  for (const Cached& c : cache_) {
    if (c.model != model.get() || !(c.point == point)) continue;
    if (c.shell.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return nullptr;
    return c.shell.get().get();
  }
  if (cache_.size() >= kKept) cache_.erase(cache_.begin());
  // Sampled beside the UI: the thread holds its own pointer to the model.
  std::shared_ptr<const RobotModel> keep = model;
  cache_.push_back({model.get(), point, std::async(std::launch::async, [keep, point] {
                                          return std::make_shared<const ReachShell>(ReachShell::Sample(*keep, point));
                                        }).share()});
  return nullptr;
}

std::string ReachShells::Note(const std::shared_ptr<const RobotModel>& model, const MimicTarget& p, bool brief) {
  if (!model || !p.drawn()) return {};
  const ReachShell* shell = Of(model, p.point);
  if (!shell) return {};
  const Sketch& s = p.stroke;
  // Out of reach as the colouring says it (the stroke's speed line), by arc
  // length: a segment with either end outside counts.
  double out = 0.0, total = 0.0, first = -1.0, last = -1.0;
  bool previous_inside = true;
  for (size_t k = 0; k < s.size(); ++k) {
    const bool inside = shell->Contains(s.x[k]);
    if (!inside) {
      if (first < 0.0) first = s.t[k];
      last = s.t[k];
    }
    if (k > 0) {
      const double len = (s.x[k] - s.x[k - 1]).norm();
      total += len;
      if (!inside || !previous_inside) out += len;
    }
    previous_inside = inside;
  }
  if (first < 0.0 || !(total > 0.0)) return {};
  const double percent = std::max(1.0, 100.0 * out / total);
  if (brief) return StrFormat("%.0f %% beyond reach (magenta, %.2f-%.2f s)", percent, first, last);
  const int link = p.point.link;
  const std::string name = link >= 0 && link < static_cast<int>(model->links().size()) ? model->links()[link].name : "the point";
  return StrFormat("%s's stroke leaves its reach on %.0f %% of its length (magenta, %.2f-%.2f s): the robot cannot "
                   "follow it there and cuts inside; draw it nearer or pick a point that reaches",
                   name.c_str(), percent, first, last);
}

}  // namespace sketchmimic::ui
