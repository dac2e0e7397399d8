#include "sim/simulate.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/text.hpp"
#include "robot/dynamics.hpp"
#include "sim/mjcf.hpp"
#include "sim/mujoco.hpp"
#include "sim/reference.hpp"

namespace sketchmimic {

Expected<TrackingController> ParseTrackingController(const std::string& name) {
  if (name == "pd") return TrackingController::kPd;
  if (name == "computed-torque") return TrackingController::kComputedTorque;
  return InvalidInput("--controller must be pd or computed-torque, got '" + name + "'");
}

const char* TrackingControllerName(TrackingController c) {
  return c == TrackingController::kPd ? "pd" : "computed-torque";
}

Status ValidateSimulateOptions(const SimulateOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(std::isfinite(o.kp) && o.kp >= 0.0) || !(std::isfinite(o.kd) && o.kd >= 0.0)) {
    return InvalidInput("--kp and --kd must be finite numbers >= 0 (1/s^2 and 1/s), got " + FormatNumber(o.kp) +
                        " and " + FormatNumber(o.kd));
  }
  if (!(o.timestep == 0.0 || (positive(o.timestep) && o.timestep <= 0.01))) {
    return InvalidInput("the simulator's time step must be in (0, 0.01] s (or 0: automatic), got " +
                        FormatNumber(o.timestep));
  }
  if (!(std::isfinite(o.hold) && o.hold >= 0.0 && o.hold <= 60.0)) {
    return InvalidInput("--hold must be in [0, 60] s, got " + FormatNumber(o.hold));
  }
  if (!positive(o.max_error) || !positive(o.max_drift) || !positive(o.max_settle) || !positive(o.max_depth) ||
      !(std::isfinite(o.max_overspeed) && o.max_overspeed >= 0.0) || !positive(o.max_base_drift) ||
      !positive(o.max_slip) || !positive(o.max_lift) || !positive(o.max_tilt)) {
    return InvalidInput("the thresholds (--max-error, --max-drift, --max-settle, --max-depth, --max-base-drift, "
                        "--max-slip, --max-lift, --max-tilt) must be > 0 and --max-overspeed >= 0");
  }
  if (!(std::isfinite(o.standing_hold) && o.standing_hold >= 0.0 && o.standing_hold <= 60.0)) {
    return InvalidInput("the standing hold must be in [0, 60] s, got " + FormatNumber(o.standing_hold));
  }
  return Status::Ok();
}

namespace {

std::string Sig(double v, int digits) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

double StrokeDistance(const Sketch& stroke, const Eigen::Vector3d& p) {
  if (stroke.x.empty()) return 0.0;
  double best = (stroke.x[0] - p).norm();
  for (size_t i = 1; i < stroke.x.size(); ++i) best = std::min(best, SegmentDistance(p, stroke.x[i - 1], stroke.x[i]));
  return best;
}

// Where the model's degrees of freedom are in MuJoCo's arrays.
struct Layout {
  std::vector<int> qpos, dof, actuator;
};

Expected<Layout> MapLayout(const RobotModel& model, const MujocoInfo& info) {
  Layout l;
  for (int j = 0; j < model.nq(); ++j) {
    const std::string& name = model.DofName(j);
    const auto joint = std::find(info.joints.begin(), info.joints.end(), name);
    const auto motor = std::find(info.actuators.begin(), info.actuators.end(), name);
    if (joint == info.joints.end() || motor == info.actuators.end()) {
      return Internal("the MuJoCo model has no joint or motor '" + name + "'");
    }
    const int id = static_cast<int>(joint - info.joints.begin());
    l.qpos.push_back(info.joint_qpos[id]);
    l.dof.push_back(info.joint_dof[id]);
    l.actuator.push_back(static_cast<int>(motor - info.actuators.begin()));
  }
  return l;
}

// The first time each criterion failed, and what it said then.
struct Failure {
  double time = 0.0;
  std::string what;
};

struct Recorder {
  const RobotModel& model;
  const SimulateOptions& o;
  SimulateReport& r;
  std::vector<double> sq_error;
  std::vector<int> saturated, overspeed;
  std::vector<double> sq_drift;
  std::map<std::string, Failure> first;  // by criterion
  std::map<int, int> contact_index;      // world pair -> r.contacts

  void Fail(const std::string& criterion, double t, const std::string& what) {
    if (!first.count(criterion)) first[criterion] = {t, what};
  }

  void Joints(double t, const Eigen::VectorXd& ref, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
              const Eigen::VectorXd& command) {
    for (int j = 0; j < model.nq(); ++j) {
      JointTracking& jt = r.joints[j];
      const double e = std::abs(ref[j] - q[j]);
      sq_error[j] += e * e;
      if (e > jt.max_error) {
        jt.max_error = e;
        jt.max_error_time = t;
      }
      if (e > o.max_error) {
        Fail("error", t, jt.joint + " tracking error " + Sig(e, 3) + " > " + FormatNumber(o.max_error) +
                             " at " + Sig(t, 4) + " s");
      }
      if (std::abs(command[j]) > model.limits()[j].effort * (1.0 + 1e-9)) ++saturated[j];
      const double speed = std::abs(qd[j]) / model.limits()[j].velocity;
      jt.max_speed_ratio = std::max(jt.max_speed_ratio, speed);
      if (speed > 1.0) ++overspeed[j];
      if (speed > 1.0 + o.max_overspeed) {
        Fail("overspeed", t, jt.joint + " ran at " + Sig(speed, 3) + "x its velocity limit at " + Sig(t, 4) + " s");
      }
    }
  }

  // Each mimicked point's drift from its planned position, and from its stroke.
  // `data` is posed at the simulated q (the caller's ForwardKinematics).
  void Points(double t, const std::vector<SimulatedPoint>& points, const Eigen::VectorXd& q_ref,
              const RobotData& data, RobotData& planned_data, const Transform& base) {
    if (points.empty()) return;
    (void)ForwardKinematics(model, planned_data, q_ref);
    for (size_t p = 0; p < points.size(); ++p) {
      const Eigen::Vector3d at = base * PointPosition(model, data, points[p].point);
      const Eigen::Vector3d plan = PointPosition(model, planned_data, points[p].point);
      const double drift = (at - plan).norm();
      PointDrift& d = r.points[p];
      sq_drift[p] += drift * drift;
      if (drift > d.max_drift) {
        d.max_drift = drift;
        d.max_drift_time = t;
      }
      if (drift > o.max_drift) {
        Fail("drift", t, points[p].name + " drifted " + Sig(drift * 1000.0, 3) + " mm from its path at " +
                             Sig(t, 4) + " s");
      }
      if (points[p].stroke) {
        d.stroke_simulated = std::max(d.stroke_simulated, StrokeDistance(*points[p].stroke, at));
        if (t <= r.duration) d.stroke_planned = std::max(d.stroke_planned, StrokeDistance(*points[p].stroke, plan));
      }
    }
  }

  // A running maximum and when it happened.
  static void Raise(double value, double t, double& max, double& at) {
    if (value > max) {
      max = value;
      at = t;
    }
  }

  // The base and the soles of a standing robot (soles0: where they stood).
  void Standing(double t, const Transform& base, const std::vector<Eigen::Vector3d>& soles,
                const std::vector<Eigen::Vector3d>& soles0) {
    const Stance& st = *model.stance();
    StanceTracking& s = r.stance;
    const double drift = base.translation.norm();
    const double tilt = Eigen::AngleAxisd(base.rotation).angle();
    Raise(drift, t, s.max_base_drift, s.max_base_drift_time);
    Raise(tilt, t, s.max_tilt, s.max_tilt_time);
    if (drift > o.max_base_drift) {
      Fail("base", t, "the base (" + model.links()[model.root_link()].name + ") drifted " + Sig(drift * 100.0, 3) +
                          " cm from its planned place at " + Sig(t, 4) + " s");
    }
    s.final_tilt = tilt;
    s.final_drop = -st.normal.dot(base.translation);
    for (size_t c = 0; c < soles.size() && c < soles0.size(); ++c) {
      const Eigen::Vector3d d = soles[c] - soles0[c];
      const double lift = std::max(0.0, st.normal.dot(d));
      const double slip = (d - st.normal.dot(d) * st.normal).norm();
      const int foot = static_cast<int>(std::find(st.links.begin(), st.links.end(), st.contacts[c].link) -
                                        st.links.begin());
      FootTracking& f = s.feet[foot];
      Raise(slip, t, f.max_slip, f.max_slip_time);
      Raise(lift, t, f.max_lift, f.max_lift_time);
      if (slip > o.max_slip) {
        Fail("slip", t, f.link + " slipped " + Sig(slip * 1000.0, 3) + " mm along the floor at " + Sig(t, 4) + " s");
      }
      if (lift > o.max_lift) {
        Fail("lift", t, f.link + " lifted " + Sig(lift * 1000.0, 3) + " mm off the floor at " + Sig(t, 4) + " s");
      }
    }
  }

  void Contact(const CollisionWorld& world, int pair, double t, double depth) {
    auto [it, added] = contact_index.try_emplace(pair, static_cast<int>(r.contacts.size()));
    if (added) r.contacts.push_back(SimContact{world.PairName(pair), t, t, 0.0, t, 0});
    SimContact& c = r.contacts[it->second];
    const std::string& name = c.pair;
    c.last_time = t;
    ++c.steps;
    if (depth > c.max_depth) {
      c.max_depth = depth;
      c.max_depth_time = t;
    }
    if (depth > o.max_depth) {
      Fail("contact", t, "contact " + name + " " + Sig(depth * 1000.0, 3) + " mm deep at " +
                             Sig(t, 4) + " s");
    }
  }
};

// The controller's torques at state (q, qd) for the reference at this step.
void Command(const RobotModel& model, const SimulateOptions& o, RobotData& data, const Eigen::VectorXd& q,
             const Eigen::VectorXd& qd, const Eigen::VectorXd& q_ref, const Eigen::VectorXd& qd_ref,
             const Eigen::VectorXd& qdd_ref, Eigen::MatrixXd& mass, Eigen::VectorXd& command) {
  const int n = model.nq();
  const Eigen::VectorXd e = q_ref - q, ed = qd_ref - qd;
  if (o.controller == TrackingController::kPd) {
    // Gains times the effective inertia 1/(M^-1)_jj, the inertia joint j feels with the others free.
    (void)MassMatrix(model, data, q, mass);
    const Eigen::VectorXd inverse_diagonal = mass.llt().solve(Eigen::MatrixXd::Identity(n, n)).diagonal();
    Eigen::VectorXd tau(n);
    JointTorques(model, data, q_ref, qd_ref, qdd_ref, tau);
    command = tau + (o.kp * e + o.kd * ed).cwiseQuotient(inverse_diagonal);
  } else {
    const Eigen::VectorXd acc = qdd_ref + o.kp * e + o.kd * ed;
    JointTorques(model, data, q, qd, acc, command);
  }
}

void Finish(Recorder& rec, int steps) {
  SimulateReport& r = rec.r;
  for (size_t j = 0; j < r.joints.size(); ++j) {
    r.joints[j].rms_error = std::sqrt(rec.sq_error[j] / std::max(1, steps));
    r.joints[j].saturated_share = static_cast<double>(rec.saturated[j]) / std::max(1, steps);
    r.joints[j].overspeed_share = static_cast<double>(rec.overspeed[j]) / std::max(1, steps);
    if (r.joints[j].settle_error > rec.o.max_settle) {
      rec.Fail("settle", r.duration + r.hold,
               r.joints[j].joint + " still " + Sig(r.joints[j].settle_error, 3) + " off after the " +
                   FormatNumber(r.hold) + " s hold (> " + FormatNumber(rec.o.max_settle) + ")");
    }
  }
  for (size_t p = 0; p < r.points.size(); ++p) r.points[p].rms_drift = std::sqrt(rec.sq_drift[p] / std::max(1, steps));
  if (r.standing) {
    StanceTracking& st = r.stance;
    st.upright = !r.unstable && st.final_tilt <= rec.o.max_tilt && st.final_drop <= rec.o.max_base_drift;
    if (!st.upright && !r.unstable) {  // a diverged simulation has failed as such already
      rec.Fail("fall", r.duration + r.hold,
               "fell: the base is tilted " + Sig(st.final_tilt * 180.0 / M_PI, 3) + " deg and " +
                   Sig(st.final_drop * 100.0, 3) + " cm lower " + FormatNumber(r.hold) + " s after the motion");
    }
  }
  std::vector<Failure> all;
  for (const auto& [criterion, f] : rec.first) all.push_back(f);
  std::stable_sort(all.begin(), all.end(), [](const Failure& a, const Failure& b) { return a.time < b.time; });
  for (const Failure& f : all) r.failures.push_back(f.what);
  r.tracked = r.failures.empty();
  r.first_failure = r.tracked ? "" : r.failures.front();
}

SimulateReport StartReport(const RobotModel& model, const CollisionWorld& world,
                           const std::vector<SimulatedPoint>& points, const SimulateOptions& o, double duration,
                           double timestep) {
  SimulateReport r;
  r.controller = TrackingControllerName(o.controller);
  r.kp = o.kp;
  r.kd = o.kd;
  r.timestep = timestep;
  r.duration = duration;
  r.hold = o.hold;
  r.thresholds = o;
  r.checked_pairs = static_cast<int>(world.pairs().size());
  if (model.stance()) {
    r.standing = true;
    r.hold = std::max(o.hold, o.standing_hold);
    r.stance.friction = model.stance()->settings.friction;
    for (int link : model.stance()->links) r.stance.feet.push_back({model.links()[link].name});
  }
  for (int j = 0; j < model.nq(); ++j) r.joints.push_back({model.DofName(j)});
  for (const SimulatedPoint& p : points) r.points.push_back({p.name, 0.0, 0.0, 0.0, p.stroke != nullptr});
  return r;
}

// Room for `rows` kept samples.
void StartSamples(const RobotModel& model, int rows, SimulateReport& r) {
  const int n = model.nq();
  r.simulated.joint_names = model.DofNames();
  for (Eigen::MatrixXd* m : {&r.simulated.q, &r.simulated.qd, &r.simulated.qdd, &r.simulated.tau}) m->resize(rows, n);
  r.simulated.t.resize(rows);
  if (r.standing) r.base.resize(rows, 7);
}

// The kept samples up to `t` (fewer than planned when the simulation diverged).
void FinishSamples(double t, SampledTrajectory& s, const SimulateReport& r) {
  const int kept = static_cast<int>(std::lround(t / r.timestep)) + 1;
  s.t.resize(kept);
  for (Eigen::MatrixXd* m : {&s.q, &s.qd, &s.qdd, &s.tau}) m->conservativeResize(kept, s.q.cols());
  const int last = kept - 1;
  s.tau.row(last) = s.tau.row(std::max(0, last - 1));
  s.qdd.row(last) = s.qdd.row(std::max(0, last - 1));
  s.header_notes.push_back("sketchmimic simulate: MuJoCo replay at " + FormatNumber(1.0 / r.timestep) + " Hz (" +
                           r.controller + "), tau is what the motors applied");
}

// A standing robot's PD gains, kp and kd times StanceEffectiveInertia at the
// start, closed by the actuators themselves (implicit in velocity).
Status StandingGains(const RobotModel& model, const TrackingReference& ref, const SimulateOptions& o,
                     Eigen::VectorXd& kp, Eigen::VectorXd& kd, MjcfOptions& mo) {
  if (o.controller != TrackingController::kPd) {
    return InvalidInput("a standing robot is replayed with the pd controller (its actuators' own PD)");
  }
  RobotData data(model);
  Eigen::VectorXd inertia, q0(model.nq()), qd0(model.nq()), qdd0(model.nq());
  ref.Evaluate(0.0, q0, qd0, qdd0);
  SM_RETURN_IF_ERROR(StanceEffectiveInertia(model, data, q0, inertia));
  kp = o.kp * inertia;
  kd = o.kd * inertia;
  mo.kp.assign(kp.data(), kp.data() + kp.size());
  mo.kd.assign(kd.data(), kd.data() + kd.size());
  return Status::Ok();
}

// Where the free joint's 7 coordinates start in qpos (-1: no floating base).
int BaseQpos(const MujocoInfo& info) {
  const auto it = std::find(info.joints.begin(), info.joints.end(), std::string(kFloatingBase));
  return it == info.joints.end() ? -1 : info.joint_qpos[it - info.joints.begin()];
}

}  // namespace

Expected<SimulateReport> SimulateTrajectory(const RobotModel& model, const CollisionWorld& world,
                                            const SampledTrajectory& planned, const std::vector<SimulatedPoint>& points,
                                            const SimulateOptions& o, const StopToken& stop) {
  if (Status s = ValidateSimulateOptions(o); !s.ok()) return s;
  auto reference = TrackingReference::Create(model, planned);
  if (!reference.ok()) return reference.status();
  const TrackingReference& ref = *reference;
  if (ref.duration() > o.max_duration) {
    return InvalidInput("the trajectory lasts " + FormatNumber(ref.duration()) + " s: at most " +
                        FormatNumber(o.max_duration) + " s are simulated");
  }
  MjcfOptions mo;
  mo.timestep = o.timestep > 0.0 ? o.timestep : model.stance() ? 0.0005 : 0.001;
  mo.floating_base = mo.stance = model.stance() != nullptr;
  Eigen::VectorXd kp, kd;  // standing: the actuators' own PD gains (MjcfOptions::kp)
  if (model.stance()) SM_RETURN_IF_ERROR(StandingGains(model, ref, o, kp, kd, mo));
  auto mjcf = BuildMjcf(model, world, mo);
  if (!mjcf.ok()) return mjcf.status();
  auto sim = MujocoModel::Load(mjcf->xml, "sketchmimic.xml", model.name() + " in MuJoCo");
  if (!sim.ok()) return sim.status();
  auto layout = MapLayout(model, (*sim)->info());
  if (!layout.ok()) return layout.status();
  const MjcfPairs pairs(*mjcf, (*sim)->info().geoms);
  const int n = model.nq();
  SimulateReport r = StartReport(model, world, points, o, ref.duration(), (*sim)->info().timestep);
  r.static_pairs = mjcf->static_pairs;
  const int base_qpos = r.standing ? BaseQpos((*sim)->info()) : -1;
  if (r.standing && base_qpos < 0) return Internal("the MuJoCo model has no floating base");
  Recorder rec{model, o, r, std::vector<double>(n), std::vector<int>(n), std::vector<int>(n),
               std::vector<double>(points.size()), {}, {}};

  const int steps = static_cast<int>(std::ceil((r.duration + r.hold) / r.timestep - 1e-9));
  r.steps = steps;
  const int nq_mj = (*sim)->info().nq, nv_mj = (*sim)->info().nv;
  std::vector<double> qpos(nq_mj, 0.0), qvel(nv_mj, 0.0), ctrl((*sim)->info().nu, 0.0);
  Eigen::VectorXd q_ref(n), qd_ref(n), qdd_ref(n), q(n), qd(n), command(n);
  ref.Evaluate(0.0, q_ref, qd_ref, qdd_ref);
  for (int j = 0; j < n; ++j) {
    qpos[layout->qpos[j]] = q_ref[j];
    qvel[layout->dof[j]] = qd_ref[j];
  }
  if (base_qpos >= 0) qpos[base_qpos + 3] = 1.0;  // the plan's pose: the world's frame
  (*sim)->Reset(qpos, qvel);
  Transform base;
  RobotData data(model), planned_data(model);
  const std::vector<Eigen::Vector3d> soles0 =
      r.standing && ForwardKinematics(model, data, q_ref).ok() ? SolePoints(model, data, base)
                                                                : std::vector<Eigen::Vector3d>();
  q = q_ref;
  qd = qd_ref;
  Eigen::MatrixXd mass(n, n);
  MujocoState state;
  if (o.keep_samples) StartSamples(model, steps + 1, r);
  double t = 0.0;
  for (int k = 0; k <= steps; ++k) {
    if (stop.stop_requested()) return Status(StatusCode::kCancelled, "the simulation was stopped");
    t = k * r.timestep;
    ref.Evaluate(t, q_ref, qd_ref, qdd_ref);
    // The controller at this step's state.
    Eigen::VectorXd ff;
    if (kp.size() > 0) {  // the actuators close the loop; command is what they ask before clipping
      (void)StanceFeedforward(model, data, q_ref, qd_ref, qdd_ref, ff);
      command = ff + kp.cwiseProduct(q_ref - q) + kd.cwiseProduct(qd_ref - qd);
      if (!ff.allFinite()) ff.setZero();
    } else {
      Command(model, o, data, q, qd, q_ref, qd_ref, qdd_ref, mass, command);
    }
    if (!command.allFinite()) command.setZero();
    // What it sees at this step.
    rec.Joints(t, q_ref, q, qd, command);
    if (base_qpos >= 0 || !points.empty()) (void)ForwardKinematics(model, data, q);  // the simulated pose, once
    if (base_qpos >= 0) {
      if (k > 0) base = FreeJointPose(state.qpos.data() + base_qpos);
      rec.Standing(t, base, SolePoints(model, data, base), soles0);
    }
    rec.Points(t, points, q_ref, data, planned_data, base);
    for (const MujocoContact& c : (k == 0 ? (*sim)->Contacts(qpos) : state.contacts)) {
      if (c.dist >= 0.0) continue;
      const int pair = pairs.Pair(c.geom1, c.geom2);
      if (pair >= 0) rec.Contact(world, pair, t, -c.dist);
    }
    if (o.keep_samples && base_qpos >= 0) {
      const Eigen::Quaterniond bq(base.rotation);
      r.base.row(k) << base.translation.transpose(), bq.w(), bq.x(), bq.y(), bq.z();
    }
    if (o.keep_samples) {
      r.simulated.t[k] = t;
      r.simulated.q.row(k) = q.transpose();
      r.simulated.qd.row(k) = qd.transpose();
    }
    if (k == steps) break;
    for (int j = 0; j < n; ++j) {
      ctrl[layout->actuator[j]] = kp.size() > 0 ? ff[j] + kp[j] * q_ref[j] + kd[j] * qd_ref[j] : command[j];
    }
    (*sim)->Step(ctrl, state);
    const Eigen::VectorXd qd_before = qd;
    for (int j = 0; j < n; ++j) {
      q[j] = state.qpos[layout->qpos[j]];
      qd[j] = state.qvel[layout->dof[j]];
    }
    if (o.keep_samples) {
      for (int j = 0; j < n; ++j) r.simulated.tau(k, j) = state.actuator_force[layout->actuator[j]];
      r.simulated.qdd.row(k) = ((qd - qd_before) / r.timestep).transpose();
    }
    if (state.unstable || !q.allFinite() || !qd.allFinite()) {
      r.unstable = true;
      r.unstable_time = state.time;
      rec.Fail("unstable", state.time, "the simulation diverged at " + Sig(state.time, 4) + " s");
      break;
    }
  }
  if (o.keep_samples) FinishSamples(t, r.simulated, r);
  if (o.keep_samples && r.standing) r.base.conservativeResize(r.simulated.t.size(), 7);
  ref.Evaluate(t, q_ref, qd_ref, qdd_ref);
  for (int j = 0; j < n; ++j) r.joints[j].settle_error = r.unstable ? INFINITY : std::abs(q_ref[j] - q[j]);
  Finish(rec, steps + 1);
  return r;
}

}  // namespace sketchmimic
