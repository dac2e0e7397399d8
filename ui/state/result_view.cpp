#include "state/result_view.hpp"

#include <algorithm>
#include <limits>

#include "collision/clearance.hpp"
#include "robot/kinematics.hpp"
#include "solve/profiles.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic::ui {

namespace {

// The binding kind at time t: that of the last grid node at or before t.
LimitKind BindingAt(const std::vector<BindingPoint>& nodes, double t) {
  if (nodes.empty()) return LimitKind::kNone;
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), t,
                                   [](double value, const BindingPoint& p) { return value < p.t; });
  return it == nodes.begin() ? nodes.front().kind : std::prev(it)->kind;
}

// Executed paths of the points and their speeds (200 Hz), and the robot's
// pose at those samples (every few of them past kMaxPoses).
void SamplePointPaths(const RobotModel& model, const std::vector<MimicTarget>& points, const Trajectory& tr,
                      ResultView& view) {
  constexpr int kMaxPoses = 6000;
  RobotData data(model);
  const double duration = tr.duration();
  const int samples = std::clamp(static_cast<int>(duration * 200.0), 2, 20000);
  const int pose_every = (samples + kMaxPoses) / kMaxPoses;
  const size_t n = points.size();
  view.tip_paths.assign(n, {});
  view.tip_speeds.assign(n, {});
  view.tip_binding.assign(n, {});
  PoseTrack& poses = view.poses;
  poses.bodies = data.num_bodies;
  for (int k = 0; k <= samples; ++k) {
    const TrajectoryPoint tp = tr.At(duration * k / samples);
    PoseBodies(model, data, tp.q);
    if (k % pose_every == 0 || k == samples) {
      poses.t.push_back(tp.t);
      for (const Transform& x : data.world_from_body) {
        poses.rotation.emplace_back(x.rotation);
        poses.translation.push_back(x.translation);
      }
    }
    const LimitKind binding = BindingAt(view.binding, tp.t);
    for (size_t i = 0; i < n; ++i) {
      view.tip_binding[i].push_back(binding);
      view.tip_paths[i].push_back(PointPosition(model, data, points[i].point).cast<float>());
      view.tip_speeds[i].push_back(static_cast<float>(PointVelocity(model, data, points[i].point, tp.qd).norm()));
    }
  }
  for (int k = 0; k <= 20; ++k) {
    PoseBodies(model, data, tr.At(duration * k / 20).q);
    for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
      view.link_positions.push_back(LinkPose(model, data, l).translation);
    }
  }
}

// Joint positions, velocities, accelerations, jerks and torques for the
// plots (100 Hz): the core's sampling (timing/sampling.hpp), as floats.
void SampleJoints(const RobotModel& model, const Trajectory& tr, ResultView& view) {
  const double duration = tr.duration();
  const int plot_samples = std::clamp(static_cast<int>(duration * 100.0), 2, 5000);
  std::vector<double> times(static_cast<size_t>(plot_samples) + 1);
  for (int k = 0; k <= plot_samples; ++k) times[static_cast<size_t>(k)] = duration * k / plot_samples;
  auto sampled = SampleTrajectoryAt(model, tr, times, /*torques=*/true, nullptr);
  if (!sampled.ok()) return;  // a trajectory of this model: sizes fit (no plots otherwise)
  const SampledTrajectory& st = *sampled;
  const int n = model.nq();
  const auto column = [&](const Eigen::MatrixXd& m, int j) {
    std::vector<float> out(times.size(), 0.0f);
    if (m.rows() == static_cast<Eigen::Index>(times.size())) {
      for (size_t k = 0; k < times.size(); ++k) out[k] = static_cast<float>(m(static_cast<Eigen::Index>(k), j));
    }
    return out;
  };
  for (double t : times) view.t.push_back(static_cast<float>(t));
  view.q.assign(n, {});
  view.qd.assign(n, {});
  view.qdd.assign(n, {});
  view.tau.assign(n, {});
  if (st.qddd.size() > 0) view.qddd.assign(n, {});
  for (int j = 0; j < n; ++j) {
    view.q[j] = column(st.q, j);
    view.qd[j] = column(st.qd, j);
    view.qdd[j] = column(st.qdd, j);
    view.tau[j] = column(st.tau, j);  // zeros without inertials
    if (st.qddd.size() > 0) view.qddd[j] = column(st.qddd, j);
  }
}

// Tip speed along s for the active (or first drawn) point: desired vs executed.
void SampleSpeedProfile(const RobotModel& model, const std::vector<MimicTarget>& points, int active,
                        const Trajectory& tr, ResultView& view) {
  if (points.empty()) return;
  active = std::clamp(active, 0, static_cast<int>(points.size()) - 1);
  if (active >= 0 && !points[active].drawn()) active = -1;
  for (int i = 0; active < 0 && i < static_cast<int>(points.size()); ++i) {
    if (points[i].drawn()) active = i;
  }
  if (active < 0) return;
  std::vector<MimicTarget> drawn;
  int index_in_drawn = 0;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (!points[i].drawn()) continue;
    if (i == active) index_in_drawn = static_cast<int>(drawn.size());
    drawn.push_back(points[i]);
  }
  auto param = ParameterizeTargets(drawn);
  if (!param.ok()) return;
  auto profile = PointSpeedProfile(model, *param, index_in_drawn, points[active].point, tr, 200);
  if (!profile.ok()) return;
  for (size_t k = 0; k < profile->s.size(); ++k) {
    view.s.push_back(static_cast<float>(profile->s[k]));
    view.speed_desired.push_back(static_cast<float>(profile->desired[k]));
    view.speed_executed.push_back(static_cast<float>(profile->executed[k]));
  }
}

// The sketch's own time where the robot is at each plot sample: t_x(s(t)),
// for the timeline's sketch clock beside the robot's.
void SampleSketchTime(const std::vector<MimicTarget>& points, const Trajectory& tr, ResultView& view) {
  std::vector<MimicTarget> drawn;
  for (const MimicTarget& p : points) {
    if (p.drawn()) drawn.push_back(p);
  }
  if (drawn.empty()) return;
  auto param = ParameterizeTargets(drawn);
  if (!param.ok()) return;
  view.sketch_duration = static_cast<float>(param->duration());
  for (const float t : view.t) view.sketch_time.push_back(static_cast<float>(param->TimeAt(tr.scaling.AtTime(t).s)));
}

// The closest pair at every plot sample.
void SampleClearance(const RobotModel& model, const CollisionWorld& world, ResultView& view) {
  if (world.empty() || view.t.empty()) return;
  std::vector<Eigen::VectorXd> q(view.t.size(), Eigen::VectorXd(model.nq()));
  for (size_t k = 0; k < view.t.size(); ++k) {
    for (int j = 0; j < model.nq(); ++j) q[k][j] = view.q[j][k];
  }
  const ClosestAlong closest = ClosestPairAlong(model, world, q);
  std::vector<int> name_of(world.pairs().size(), -1);
  for (size_t k = 0; k < q.size(); ++k) {
    view.clearance_mm.push_back(static_cast<float>(1e3 * closest.distance[k]));
    const int p = closest.pair[k];
    if (p >= 0 && name_of[p] < 0) {
      name_of[p] = static_cast<int>(view.clearance_names.size());
      view.clearance_names.push_back(world.PairName(p));
    }
    view.clearance_pair.push_back(p >= 0 ? name_of[p] : -1);
  }
  view.margin_mm = static_cast<float>(1e3 * world.options().margin);
  // The links near a collision: only where the closest pair is within the margin.
  RobotData data(model);
  view.touching.assign(q.size(), {});
  for (size_t k = 0; k < q.size(); ++k) {
    if (!(closest.distance[k] <= world.options().margin)) continue;
    PoseBodies(model, data, q[k]);
    view.touching[k] = TouchingLinks(world, model, data);
  }
}

// The balance at every plot sample of a standing robot: the centre of mass,
// the ZMP of the contact wrench the plan needs (the certificate's, at 100 Hz)
// and their margins in the shrunk polygon.
void SampleBalance(const RobotModel& model, const Trajectory& tr, ResultView& view) {
  if (!model.stance() || view.t.empty()) return;
  const Stance& stance = *model.stance();
  view.stance = model.shared_stance();
  RobotData data(model);
  ContactWrench wrench;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const float t : view.t) {
    const TrajectoryPoint p = tr.At(t);
    if (!StanceWrench(model, data, p.q, p.qd, p.qdd, wrench).ok()) return;  // sizes fit: a trajectory of this model
    PoseBodies(model, data, p.q);
    const Eigen::Vector3d com = CentreOfMass(model, data);
    const Eigen::Vector3d from_origin = com - stance.origin;
    const Eigen::Vector2d com_floor(from_origin.dot(stance.t1), from_origin.dot(stance.t2));
    const Eigen::Vector2d zmp = Zmp(stance, wrench);
    view.com.push_back(com.cast<float>());
    view.com_margin_mm.push_back(static_cast<float>(1e3 * ShrunkMargin(stance, com_floor)));
    if (zmp.allFinite()) {
      view.zmp.push_back(FloorPoint(stance, zmp).cast<float>());
      view.zmp_margin_mm.push_back(static_cast<float>(1e3 * ShrunkMargin(stance, zmp)));
    } else {
      view.zmp.push_back(Eigen::Vector3f::Constant(nan));
      view.zmp_margin_mm.push_back(nan);
    }
    view.balance_ratio.push_back(static_cast<float>(BalanceRatio(stance, wrench)));
  }
}

}  // namespace

void PoseTrack::At(double time, RobotData& data) const {
  if (t.empty() || static_cast<int>(data.world_from_body.size()) != bodies) return;
  const auto next = std::upper_bound(t.begin(), t.end(), time);
  const size_t hi = std::min<size_t>(next - t.begin(), t.size() - 1), lo = hi > 0 ? hi - 1 : 0;
  const double span = t[hi] - t[lo];
  const double w = span > 0.0 ? std::clamp((time - t[lo]) / span, 0.0, 1.0) : 0.0;
  for (int b = 0; b < bodies; ++b) {
    const size_t a = lo * bodies + b, c = hi * bodies + b;
    data.world_from_body[b].rotation = rotation[a].slerp(w, rotation[c]).toRotationMatrix();
    data.world_from_body[b].translation = (1.0 - w) * translation[a] + w * translation[c];
  }
}

std::vector<int> TouchingLinks(const CollisionWorld& world, const RobotModel& model, const RobotData& data) {
  std::vector<int> links;
  if (world.empty() || world.objects().empty()) return links;
  std::vector<PairDistance> near;
  world.Distances(model, data, world.options().margin, &near);
  for (const PairDistance& d : near) {
    for (int o : {world.pairs()[d.pair].a, world.pairs()[d.pair].b}) {
      const int link = world.objects()[o].link;
      if (link >= 0 && std::find(links.begin(), links.end(), link) == links.end()) links.push_back(link);
    }
  }
  return links;
}

std::shared_ptr<const ResultView> BuildResultView(const RobotModel& model, const std::vector<MimicTarget>& points,
                                                  int active, SolveResult result, uint64_t revision,
                                                  const CollisionWorld* collision) {
  auto view = std::make_shared<ResultView>();
  view->revision = revision;
  // The solver's own analysis where it made one (the same model and trajectory).
  view->binding = !result.binding.empty() ? result.binding
                                          : AnalyzeBinding(model, result.trajectory, result.metrics.torque_checked).points;
  SamplePointPaths(model, points, result.trajectory, *view);
  SampleJoints(model, result.trajectory, *view);
  SampleSpeedProfile(model, points, active, result.trajectory, *view);
  SampleSketchTime(points, result.trajectory, *view);
  if (collision) SampleClearance(model, *collision, *view);
  SampleBalance(model, result.trajectory, *view);
  view->result = std::move(result);
  return view;
}

double SketchTimeAt(const ResultView& view, double t) {
  if (view.sketch_time.empty() || view.t.empty()) return 0.0;
  const auto it = std::lower_bound(view.t.begin(), view.t.end(), static_cast<float>(t));
  if (it == view.t.begin()) return view.sketch_time.front();
  if (it == view.t.end()) return view.sketch_time.back();
  const size_t k = static_cast<size_t>(it - view.t.begin());
  const double a = view.t[k - 1], b = view.t[k], w = b > a ? (t - a) / (b - a) : 0.0;
  return view.sketch_time[k - 1] + w * (view.sketch_time[k] - view.sketch_time[k - 1]);
}

}  // namespace sketchmimic::ui
