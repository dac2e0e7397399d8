#include "state/replay_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "robot/kinematics.hpp"
#include "sim/reference.hpp"

namespace sketchmimic::ui {

namespace {

std::string Summary(const SimulateReport& r) {
  if (!r.tracked) return "NOT tracked: " + r.first_failure;
  const auto worst = std::max_element(r.joints.begin(), r.joints.end(), [](const JointTracking& a, const JointTracking& b) {
    return a.max_error < b.max_error;
  });
  char b[200];
  std::snprintf(b, sizeof b, "tracked in MuJoCo: worst %.2f mrad (%s), %d contacts", 1e3 * worst->max_error,
                worst->joint.c_str(), static_cast<int>(r.contacts.size()));
  return b;
}

}  // namespace

std::shared_ptr<const ReplayView> BuildReplayView(const RobotModel& model, const ResultView& view,
                                                  const SampledTrajectory& planned, SimulateReport report) {
  auto out = std::make_shared<ReplayView>();
  out->of = &view;
  const SampledTrajectory& sim = report.simulated;
  const int n = sim.samples();
  const double h = report.timestep;
  RobotData data(model);
  out->poses.bodies = data.num_bodies;
  const int pose_every = std::max(1, static_cast<int>(std::lround(0.005 / h)));
  const int plot_every = std::max(1, static_cast<int>(std::lround(0.01 / h)));
  auto reference = TrackingReference::Create(model, planned);  // as the simulation followed it
  out->error.assign(model.nq(), {});
  Eigen::VectorXd q_ref, qd_ref, qdd_ref;
  for (int k = 0; k < n; ++k) {
    if (k % pose_every == 0 || k == n - 1) {
      PoseBodies(model, data, sim.q.row(k).transpose());
      out->poses.t.push_back(sim.t[k]);
      for (const Transform& x : data.world_from_body) {
        out->poses.rotation.emplace_back(x.rotation);
        out->poses.translation.push_back(x.translation);
      }
    }
    if (k % plot_every != 0 && k != n - 1) continue;
    out->t.push_back(static_cast<float>(sim.t[k]));
    if (reference.ok()) reference->Evaluate(sim.t[k], q_ref, qd_ref, qdd_ref);
    bool saturated = false;
    for (int j = 0; j < model.nq(); ++j) {
      out->error[j].push_back(reference.ok() ? static_cast<float>(q_ref[j] - sim.q(k, j)) : 0.0f);
      if (sim.tau.rows() > k && std::abs(sim.tau(k, j)) >= model.limits()[j].effort * (1.0 - 1e-9)) saturated = true;
    }
    out->saturated.push_back(saturated);
  }
  out->summary = Summary(report);
  report.simulated = SampledTrajectory();  // the samples are in the tracks now
  out->report = std::move(report);
  return out;
}

}  // namespace sketchmimic::ui
