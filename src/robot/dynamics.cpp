#include "robot/dynamics.hpp"

#include <cassert>
#include <string>

namespace sketchmimic {

namespace internal {
void JointTransforms(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q);
}  // namespace internal

namespace {

using Eigen::Vector3d;

Status CheckSize(const char* what, Eigen::Index size, int nq) {
  if (size == nq) return Status::Ok();
  return InvalidInput(std::string(what) + " has size " + std::to_string(size) + ", expected nq = " + std::to_string(nq));
}

Status CheckData(const RobotModel& model, const RobotData& data) {
  if (data.nq != model.nq() || data.num_bodies != static_cast<int>(model.bodies().size())) {
    return InvalidInput("RobotData was made for a different robot");
  }
  return Status::Ok();
}

// Spatial inertia times a motion vector (w, v), in body coordinates.
inline void ApplyInertia(const Body& body, const Vector3d& w, const Vector3d& v, Vector3d& n, Vector3d& f) {
  const double m = body.mass_properties.mass;
  n.noalias() = body.inertia_origin * w;
  n += body.mass_com.cross(v);
  f = m * v - body.mass_com.cross(w);
}

// The root body's motion in its own coordinates: velocity (w, v) and spatial
// acceleration (dw, dv). A fixed root has dv = -gravity (gravity included)
// or zero; a floating one also gets its own inertial force, and its
// children's forces, in data.n[0] and data.f[0].
struct RootMotion {
  Vector3d w = Vector3d::Zero(), v = Vector3d::Zero(), dw = Vector3d::Zero(), dv = Vector3d::Zero();
  bool floating = false;
};

RootMotion FixedRoot(const Vector3d& base_acceleration) {
  RootMotion r;
  r.dv = base_acceleration;
  return r;
}

// f = I a + v x* (I v) of body i at its velocity and acceleration in `data`.
void BodyForce(const Body& body, RobotData& data, int i) {
  Vector3d hn, hf;
  ApplyInertia(body, data.w[i], data.v[i], hn, hf);
  ApplyInertia(body, data.dw[i], data.dv[i], data.n[i], data.f[i]);
  data.n[i] += data.w[i].cross(hn) + data.v[i].cross(hf);
  data.f[i] += data.w[i].cross(hf);
}

// Recursive Newton-Euler over prepared joint transforms (data.parent_from_body).
// qd and qdd may be null (zero).
void Rnea(const RobotModel& model, RobotData& data, const double* qd, const double* qdd, const RootMotion& root,
          Eigen::Ref<Eigen::VectorXd> tau) {
  const int nb = data.num_bodies;
  data.w[0] = root.w;
  data.v[0] = root.v;
  data.dw[0] = root.dw;
  data.dv[0] = root.dv;
  if (root.floating) BodyForce(model.bodies()[0], data, 0);
  for (int i = 1; i < nb; ++i) {
    const Body& body = model.bodies()[i];
    const int p = body.parent;
    const Transform& x = data.parent_from_body[i];
    const auto rt = x.rotation.transpose();
    const double qdi = qd ? qd[i - 1] : 0.0;
    const double qddi = qdd ? qdd[i - 1] : 0.0;
    const Vector3d& wp = data.w[p];
    Vector3d& w = data.w[i];
    Vector3d& v = data.v[i];
    Vector3d& dw = data.dw[i];
    Vector3d& dv = data.dv[i];
    w.noalias() = rt * wp;
    v.noalias() = rt * (data.v[p] + wp.cross(x.translation));
    dw.noalias() = rt * data.dw[p];
    dv.noalias() = rt * (data.dv[p] + data.dw[p].cross(x.translation));
    if (body.type == JointType::kPrismatic) {
      const Vector3d sv = body.axis * qdi;
      v += sv;
      dv += body.axis * qddi + w.cross(sv);
    } else {
      const Vector3d sw = body.axis * qdi;
      w += sw;
      dw += body.axis * qddi + w.cross(sw);
      dv += v.cross(sw);
    }
    BodyForce(body, data, i);
  }
  for (int i = nb - 1; i >= 1; --i) {
    const Body& body = model.bodies()[i];
    tau[i - 1] = (body.type == JointType::kPrismatic ? body.axis.dot(data.f[i]) : body.axis.dot(data.n[i])) +
                 (qdd ? model.limits()[i - 1].armature * qdd[i - 1] : 0.0);
    const int p = body.parent;
    if (p > 0 || root.floating) {
      const Transform& x = data.parent_from_body[i];
      const Vector3d fp = x.rotation * data.f[i];
      data.n[p] += x.rotation * data.n[i] + x.translation.cross(fp);
      data.f[p] += fp;
    }
  }
}

}  // namespace

Status InverseDynamics(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                       Eigen::Ref<Eigen::VectorXd> tau) {
  SM_RETURN_IF_ERROR(CheckData(model, data));
  SM_RETURN_IF_ERROR(CheckSize("q", q.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("qd", qd.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("qdd", qdd.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("tau", tau.size(), model.nq()));
  JointTorques(model, data, q, qd, qdd, tau);
  return Status::Ok();
}

void JointTorques(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                  Eigen::Ref<Eigen::VectorXd> tau) {
  assert(CheckData(model, data).ok() && q.size() == model.nq() && qd.size() == model.nq() &&
         qdd.size() == model.nq() && tau.size() == model.nq());
  internal::JointTransforms(model, data, q);
  Rnea(model, data, qd.data(), qdd.data(), FixedRoot(-model.gravity()), tau);
}

Status CoriolisForces(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> coriolis) {
  SM_RETURN_IF_ERROR(CheckData(model, data));
  SM_RETURN_IF_ERROR(CheckSize("q", q.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("qd", qd.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("coriolis", coriolis.size(), model.nq()));
  internal::JointTransforms(model, data, q);
  Rnea(model, data, qd.data(), nullptr, FixedRoot(Vector3d::Zero()), coriolis);
  return Status::Ok();
}

Status GravityForces(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     Eigen::Ref<Eigen::VectorXd> gravity) {
  SM_RETURN_IF_ERROR(CheckData(model, data));
  SM_RETURN_IF_ERROR(CheckSize("q", q.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("gravity", gravity.size(), model.nq()));
  internal::JointTransforms(model, data, q);
  Rnea(model, data, nullptr, nullptr, FixedRoot(-model.gravity()), gravity);
  return Status::Ok();
}

Status FloatingInverseDynamics(const RobotModel& model, RobotData& data, const BaseMotion& base,
                               const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd, BaseWrench& wrench,
                               Eigen::Ref<Eigen::VectorXd> tau) {
  SM_RETURN_IF_ERROR(CheckData(model, data));
  SM_RETURN_IF_ERROR(CheckSize("q", q.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("qd", qd.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("qdd", qdd.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("tau", tau.size(), model.nq()));
  internal::JointTransforms(model, data, q);
  // World quantities into the base's coordinates; the spatial acceleration's
  // linear part is the origin's acceleration less w x v (and less gravity).
  const Eigen::Matrix3d rt = base.world_from_base.rotation.transpose();
  RootMotion root;
  root.floating = true;
  root.w = rt * base.angular_velocity;
  root.v = rt * base.linear_velocity;
  root.dw = rt * base.angular_acceleration;
  root.dv = rt * (base.linear_acceleration - model.gravity()) - root.w.cross(root.v);
  Rnea(model, data, qd.data(), qdd.data(), root, tau);
  wrench.force = base.world_from_base.rotation * data.f[0];
  wrench.torque = base.world_from_base.rotation * data.n[0];
  return Status::Ok();
}

namespace {

// The composite rigid-body algorithm over prepared joint transforms; on a
// floating base the first six rows and columns are the base's (its spatial
// velocity in its own coordinates, (w, v)).
void Crba(const RobotModel& model, RobotData& data, bool floating, Eigen::Ref<Eigen::MatrixXd> mass_matrix) {
  const int nb = data.num_bodies;
  const int o = floating ? 6 : 0;
  // Spatial inertias in body coordinates, (w, v) ordering.
  for (int i = floating ? 0 : 1; i < nb; ++i) {
    const Body& body = model.bodies()[i];
    Matrix6d& ic = data.composite_inertia[i];
    Eigen::Matrix3d mc;
    const Vector3d& h = body.mass_com;
    mc << 0.0, -h.z(), h.y(), h.z(), 0.0, -h.x(), -h.y(), h.x(), 0.0;
    ic.topLeftCorner<3, 3>() = body.inertia_origin;
    ic.topRightCorner<3, 3>() = mc;
    ic.bottomLeftCorner<3, 3>() = mc.transpose();
    ic.bottomRightCorner<3, 3>() = body.mass_properties.mass * Eigen::Matrix3d::Identity();
  }
  // Motion transform from parent to child coordinates for body i.
  const auto motion_transform = [&data](int i) {
    const Transform& x = data.parent_from_body[i];
    const Eigen::Matrix3d rt = x.rotation.transpose();
    Eigen::Matrix3d t;
    const Vector3d& p = x.translation;
    t << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
    Matrix6d m = Matrix6d::Zero();
    m.topLeftCorner<3, 3>() = rt;
    m.bottomLeftCorner<3, 3>() = -rt * t;
    m.bottomRightCorner<3, 3>() = rt;
    return m;
  };
  const auto motion_subspace = [&model](int i) {
    Eigen::Matrix<double, 6, 1> s = Eigen::Matrix<double, 6, 1>::Zero();
    const Body& body = model.bodies()[i];
    if (body.type == JointType::kPrismatic) {
      s.tail<3>() = body.axis;
    } else {
      s.head<3>() = body.axis;
    }
    return s;
  };
  mass_matrix.setZero();
  for (int i = nb - 1; i >= 1; --i) {
    const int p = model.bodies()[i].parent;
    const Matrix6d x = motion_transform(i);
    if (p > 0 || floating) data.composite_inertia[p].noalias() += x.transpose() * data.composite_inertia[i] * x;
    Eigen::Matrix<double, 6, 1> force = data.composite_inertia[i] * motion_subspace(i);
    mass_matrix(o + i - 1, o + i - 1) = motion_subspace(i).dot(force) + model.limits()[i - 1].armature;
    int j = i;
    for (; model.bodies()[j].parent > 0;) {
      force = motion_transform(j).transpose() * force;
      j = model.bodies()[j].parent;
      const double mij = motion_subspace(j).dot(force);
      mass_matrix(o + i - 1, o + j - 1) = mij;
      mass_matrix(o + j - 1, o + i - 1) = mij;
    }
    if (floating) {
      force = motion_transform(j).transpose() * force;  // into the base's coordinates
      mass_matrix.block<6, 1>(0, o + i - 1) = force;
      mass_matrix.block<1, 6>(o + i - 1, 0) = force.transpose();
    }
  }
  if (floating) mass_matrix.topLeftCorner<6, 6>() = data.composite_inertia[0];
}

}  // namespace

Status MassMatrix(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  Eigen::Ref<Eigen::MatrixXd> mass_matrix) {
  SM_RETURN_IF_ERROR(CheckData(model, data));
  SM_RETURN_IF_ERROR(CheckSize("q", q.size(), model.nq()));
  if (mass_matrix.rows() != model.nq() || mass_matrix.cols() != model.nq()) {
    return InvalidInput("mass matrix is " + std::to_string(mass_matrix.rows()) + "x" +
                        std::to_string(mass_matrix.cols()) + ", expected nq x nq = " + std::to_string(model.nq()));
  }
  internal::JointTransforms(model, data, q);
  Crba(model, data, false, mass_matrix);
  return Status::Ok();
}

Status FloatingMassMatrix(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                          Eigen::Ref<Eigen::MatrixXd> mass_matrix) {
  SM_RETURN_IF_ERROR(CheckData(model, data));
  SM_RETURN_IF_ERROR(CheckSize("q", q.size(), model.nq()));
  if (mass_matrix.rows() != model.nq() + 6 || mass_matrix.cols() != model.nq() + 6) {
    return InvalidInput("floating mass matrix is " + std::to_string(mass_matrix.rows()) + "x" +
                        std::to_string(mass_matrix.cols()) + ", expected (nq + 6) x (nq + 6) = " +
                        std::to_string(model.nq() + 6));
  }
  internal::JointTransforms(model, data, q);
  Crba(model, data, true, mass_matrix);
  return Status::Ok();
}

Status PathDynamics(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& dq_ds, const Eigen::Ref<const Eigen::VectorXd>& d2q_ds2,
                    Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b, Eigen::Ref<Eigen::VectorXd> c,
                    PathWrench* base) {
  SM_RETURN_IF_ERROR(CheckData(model, data));
  SM_RETURN_IF_ERROR(CheckSize("q", q.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("dq_ds", dq_ds.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("d2q_ds2", d2q_ds2.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("a", a.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("b", b.size(), model.nq()));
  SM_RETURN_IF_ERROR(CheckSize("c", c.size(), model.nq()));
  internal::JointTransforms(model, data, q);
  // Three accelerations share one velocity pass with velocity q':
  //   b: velocity q', acceleration q'', no gravity  -> M q'' + C(q, q')
  //   a: zero velocity, acceleration q', no gravity -> M q'
  //   c: zero velocity and acceleration, gravity     -> G(q)
  // For a and c the velocity product terms vanish, so they are plain
  // accelerations propagated without the velocity-dependent terms.
  const int nb = data.num_bodies;
  data.w[0].setZero();
  data.v[0].setZero();
  data.dw[0].setZero();
  data.dv[0].setZero();
  data.dw2[0].setZero();
  data.dv2[0].setZero();
  const Vector3d g0 = -model.gravity();
  for (int i = 1; i < nb; ++i) {
    const Body& body = model.bodies()[i];
    const int p = body.parent;
    const Transform& x = data.parent_from_body[i];
    const auto rt = x.rotation.transpose();
    const double qdi = dq_ds[i - 1];
    const double qddi = d2q_ds2[i - 1];
    const Vector3d& wp = data.w[p];
    Vector3d& w = data.w[i];
    Vector3d& v = data.v[i];
    w.noalias() = rt * wp;
    v.noalias() = rt * (data.v[p] + wp.cross(x.translation));
    data.dw[i].noalias() = rt * data.dw[p];
    data.dv[i].noalias() = rt * (data.dv[p] + data.dw[p].cross(x.translation));
    data.dw2[i].noalias() = rt * data.dw2[p];
    data.dv2[i].noalias() = rt * (data.dv2[p] + data.dw2[p].cross(x.translation));
    if (body.type == JointType::kPrismatic) {
      const Vector3d sv = body.axis * qdi;
      v += sv;
      data.dv[i] += body.axis * qddi + w.cross(sv);
      data.dv2[i] += sv;
    } else {
      const Vector3d sw = body.axis * qdi;
      w += sw;
      data.dw[i] += body.axis * qddi + w.cross(sw);
      data.dv[i] += v.cross(sw);
      data.dw2[i] += sw;
    }
    Vector3d hn, hf;
    ApplyInertia(body, w, v, hn, hf);
    ApplyInertia(body, data.dw[i], data.dv[i], data.n[i], data.f[i]);
    data.n[i] += w.cross(hn) + v.cross(hf);
    data.f[i] += w.cross(hf);
    ApplyInertia(body, data.dw2[i], data.dv2[i], data.n2[i], data.f2[i]);
  }
  // Gravity seen in each body frame is a pure linear acceleration: propagate
  // it (kept in n3 for the moment), then turn it into forces in (n3, f3).
  std::vector<Vector3d>& gacc = data.n3;
  gacc[0] = g0;
  for (int i = 1; i < nb; ++i) {
    gacc[i].noalias() = data.parent_from_body[i].rotation.transpose() * gacc[model.bodies()[i].parent];
  }
  for (int i = 1; i < nb; ++i) {
    const Body& body = model.bodies()[i];
    const Vector3d acc = gacc[i];
    data.f3[i] = body.mass_properties.mass * acc;
    gacc[i] = body.mass_com.cross(acc);  // n3 now holds the moment
  }
  if (base) {  // the root's own weight, then its children's wrenches below
    const Body& root = model.bodies()[0];
    data.n[0].setZero();
    data.f[0].setZero();
    data.n2[0].setZero();
    data.f2[0].setZero();
    data.f3[0] = root.mass_properties.mass * g0;
    data.n3[0] = root.mass_com.cross(g0);
  }
  for (int i = nb - 1; i >= 1; --i) {
    const Body& body = model.bodies()[i];
    const bool prismatic = body.type == JointType::kPrismatic;
    const double armature = model.limits()[i - 1].armature;
    b[i - 1] = (prismatic ? body.axis.dot(data.f[i]) : body.axis.dot(data.n[i])) + armature * d2q_ds2[i - 1];
    a[i - 1] = (prismatic ? body.axis.dot(data.f2[i]) : body.axis.dot(data.n2[i])) + armature * dq_ds[i - 1];
    c[i - 1] = prismatic ? body.axis.dot(data.f3[i]) : body.axis.dot(data.n3[i]);
    const int p = body.parent;
    if (p > 0 || base) {
      const Transform& x = data.parent_from_body[i];
      const Vector3d fp = x.rotation * data.f[i];
      data.n[p] += x.rotation * data.n[i] + x.translation.cross(fp);
      data.f[p] += fp;
      const Vector3d fp2 = x.rotation * data.f2[i];
      data.n2[p] += x.rotation * data.n2[i] + x.translation.cross(fp2);
      data.f2[p] += fp2;
      const Vector3d fp3 = x.rotation * data.f3[i];
      data.n3[p] += x.rotation * data.n3[i] + x.translation.cross(fp3);
      data.f3[p] += fp3;
    }
  }
  if (base) {  // body 0's frame is the world's
    base->b = {data.f[0], data.n[0]};
    base->a = {data.f2[0], data.n2[0]};
    base->c = {data.f3[0], data.n3[0]};
  }
  return Status::Ok();
}

}  // namespace sketchmimic
