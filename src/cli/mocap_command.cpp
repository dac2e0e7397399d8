// `sketchmimic mocap`: a BVH joint's motion as a sketch CSV in the robot's frame.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "core/text.hpp"
#include "core/file_util.hpp"
#include "io/bvh_io.hpp"
#include "io/sketch_io.hpp"

namespace sketchmimic::cli {

namespace {

// "x,-z,y": robot axis i is the signed file axis named in position i.
Expected<Eigen::Matrix3d> ParseAxes(const std::string& text) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  std::stringstream ss(text);
  std::string item;
  int row = 0;
  while (std::getline(ss, item, ',')) {
    if (row >= 3) return InvalidInput("--axes '" + text + "': expected three entries like x,-z,y");
    double sign = 1.0;
    if (!item.empty() && (item[0] == '-' || item[0] == '+')) {
      sign = item[0] == '-' ? -1.0 : 1.0;
      item = item.substr(1);
    }
    if (item.size() != 1 || item[0] < 'x' || item[0] > 'z') {
      return InvalidInput("--axes '" + text + "': '" + item + "' is not x, y or z");
    }
    r(row++, item[0] - 'x') = sign;
  }
  if (row != 3 || std::abs(std::abs(r.determinant()) - 1.0) > 1e-9) {
    return InvalidInput("--axes '" + text + "': each of x, y and z must appear once");
  }
  return r;
}

Expected<Eigen::Vector3d> ParseVector(const std::string& text, const char* what) {
  Eigen::Vector3d v;
  char extra;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v.x(), &v.y(), &v.z(), &extra) != 3 || !v.allFinite()) {
    return InvalidInput(std::string(what) + " '" + Ellipsize(text) + "': expected x,y,z");
  }
  if (v.cwiseAbs().maxCoeff() > 1e4) {
    return InvalidInput(std::string(what) + " '" + Ellipsize(text) + "': out of range (|x|, |y|, |z| <= 10000 m)");
  }
  return v;
}

struct MocapArgs {
  std::string bvh, joint, out, relative_to, axes = "x,-z,y", offset = "0,0,0";
  int first_frame = 0, last_frame = -1;
  double scale = 0.0564;
};

int RunMocap(const MocapArgs& a) {
  auto axes = ParseAxes(a.axes);
  if (!axes.ok()) return ReportError(axes.status());
  auto offset = ParseVector(a.offset, "--offset");
  if (!offset.ok()) return ReportError(offset.status());
  if (!(a.scale > 0.0) || !std::isfinite(a.scale)) return ReportError(InvalidInput("--scale must be > 0"));
  if (const Status s = CheckOutputs({{"--out", a.out}}, {{"--bvh", a.bvh}}); !s.ok()) return ReportError(s);
  auto motion = ReadBvh(a.bvh);
  if (!motion.ok()) return ReportError(motion.status());
  BvhPlacement placement;
  placement.scale = a.scale;
  placement.rotation = *axes;
  placement.translation = *offset;
  auto sketch = BvhJointSketch(*motion, a.joint, placement, a.first_frame, a.last_frame);
  if (!sketch.ok()) return ReportError(sketch.status().WithContext(a.bvh));
  if (!a.relative_to.empty()) {
    // Express the joint relative to another one's position (e.g. a pelvis kept fixed on the robot).
    placement.translation.setZero();
    auto reference = BvhJointSketch(*motion, a.relative_to, placement, a.first_frame, a.last_frame);
    if (!reference.ok()) return ReportError(reference.status().WithContext(a.bvh));
    for (size_t k = 0; k < sketch->size(); ++k) sketch->x[k] -= reference->x[k];
  }
  std::string text = "# " + a.joint + " from " + a.bvh + " (frames " + std::to_string(a.first_frame) + ".." +
                     std::to_string(a.last_frame) + ", " + std::to_string(a.scale) + " m/unit, axes " + a.axes +
                     (a.relative_to.empty() ? "" : ", relative to " + a.relative_to) + ", offset " + a.offset + ")\n";
  text += FormatSketchCsv(*sketch);
  const Status s = WriteFileAtomic(a.out, text);
  if (!s.ok()) return ReportError(s);
  return kExitOk;
}

}  // namespace

void RegisterMocapCommand(CLI::App& app, int& exit_code) {
  static MocapArgs args;
  CLI::App* c = app.add_subcommand("mocap", "Write a BVH joint's motion as a sketch CSV in the robot's frame");
  c->add_option("--bvh", args.bvh, "BVH motion capture file")->required();
  c->add_option("--joint", args.joint, "BVH joint to follow")->required();
  c->add_option("--out", args.out, "Output sketch CSV")->required();
  c->add_option("--first-frame", args.first_frame, "First frame (e.g. 1 to skip a T-pose frame 0)")->capture_default_str();
  c->add_option("--last-frame", args.last_frame, "Last frame (-1: the last)")->capture_default_str();
  c->add_option("--scale", args.scale, "Metres per BVH unit (CMU: about 0.0564)")->capture_default_str();
  c->add_option("--axes", args.axes, "Robot x,y,z as signed file axes (Y-up to Z-up: x,-z,y)")->capture_default_str();
  c->add_option("--relative-to", args.relative_to, "Subtract this joint's position every frame");
  c->add_option("--offset", args.offset, "Then add this offset x,y,z (m)")->capture_default_str();
  c->callback([&exit_code] { exit_code = RunMocap(args); });
}

}  // namespace sketchmimic::cli
