// Takes: several strokes kept for one point (issue 27 item 10). The point's
// stroke and its pins in Document::pins are the active take; the list holds
// the active take's name and place, and the other takes whole.
#include <algorithm>

#include "state/document.hpp"

namespace sketchmimic::ui {

namespace {

// A name no take of point i has yet: "take N", N from the count up.
std::string FreshName(const Document& doc, int i) {
  const std::vector<int> own = doc.TakesOf(i);
  for (size_t n = own.size() + 1;; ++n) {
    const std::string name = "take " + std::to_string(n);
    if (std::none_of(own.begin(), own.end(), [&](int k) { return doc.takes[k].name == name; })) return name;
  }
}

}  // namespace

std::vector<int> Document::TakesOf(int i) const {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(takes.size()); ++k) {
    if (takes[k].point == i) out.push_back(k);
  }
  return out;
}

int Document::ActiveTake(int i) const {
  for (int k : TakesOf(i)) {
    if (takes[k].active) return k;
  }
  return -1;
}

bool Document::NewTake(int i) {
  if (i < 0 || i >= static_cast<int>(points.size()) || !points[i].drawn()) return false;
  if (static_cast<int>(TakesOf(i).size()) >= kMaxTakes) return false;
  if (ActiveTake(i) < 0) takes.push_back(StrokeTake{i, FreshName(*this, i), true, {}, {}});
  // The active take becomes a kept one, its copy the new active take (after
  // the point's last take, so the list reads in the order they were made).
  StrokeTake& kept = takes[ActiveTake(i)];
  kept.active = false;
  kept.stroke = points[i].stroke;
  kept.pins.clear();
  for (const PosePin& p : pins) {
    if (p.target == i) kept.pins.push_back(p);
  }
  const std::vector<int> own = TakesOf(i);
  takes.insert(takes.begin() + own.back() + 1, StrokeTake{i, FreshName(*this, i), true, {}, {}});
  return true;
}

bool Document::UseTake(int k) {
  if (k < 0 || k >= static_cast<int>(takes.size()) || takes[k].active) return false;
  const int i = takes[k].point;
  const int a = ActiveTake(i);
  if (i < 0 || i >= static_cast<int>(points.size()) || a < 0) return false;
  StrokeTake& was = takes[a];
  StrokeTake& now = takes[k];
  was.active = false;
  now.active = true;
  was.stroke = std::move(points[i].stroke);
  was.pins.clear();
  for (const PosePin& p : pins) {
    if (p.target == i) was.pins.push_back(p);
  }
  pins.erase(std::remove_if(pins.begin(), pins.end(), [i](const PosePin& p) { return p.target == i; }), pins.end());
  points[i].stroke = std::move(now.stroke);
  now.stroke = Sketch{};
  pins.insert(pins.end(), now.pins.begin(), now.pins.end());
  now.pins.clear();
  // A take whose stroke was cleared is nothing to keep (nor to save).
  if (was.stroke.size() < 2) takes.erase(takes.begin() + a);
  return true;
}

bool Document::DeleteTake(int k) {
  if (k < 0 || k >= static_cast<int>(takes.size())) return false;
  const int i = takes[k].point;
  const std::vector<int> own = TakesOf(i);
  if (takes[k].active && own.size() > 1 && i >= 0 && i < static_cast<int>(points.size())) {
    // The next take (else the one before) becomes the point's stroke and pins.
    const auto at = std::find(own.begin(), own.end(), k) - own.begin();
    StrokeTake& heir = takes[at + 1 < static_cast<long>(own.size()) ? own[at + 1] : own[at - 1]];
    points[i].stroke = std::move(heir.stroke);
    heir.stroke = Sketch{};
    pins.erase(std::remove_if(pins.begin(), pins.end(), [i](const PosePin& p) { return p.target == i; }), pins.end());
    pins.insert(pins.end(), heir.pins.begin(), heir.pins.end());
    heir.pins.clear();
    heir.active = true;
  }
  takes.erase(takes.begin() + k);
  return true;
}

}  // namespace sketchmimic::ui
