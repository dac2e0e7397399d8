// A robot standing on the floor (issue 29): the stance links (a humanoid's
// feet) rest on a flat floor at contact points (their soles), and the
// contact wrench that keeps the robot where the plan puts it must come from
// those contacts. That holds when
//   - the zero-moment point (ZMP) lies inside the support polygon (the
//     contact points' convex hull on the floor) shrunk by a margin, and
//   - the contact force lies inside the friction cone (coefficient mu),
// both linear in the contact wrench (force f, moment m about the polygon's
// centre O on the floor; floor coordinates t1, t2 along it, n up):
//   ZMP          p = (-m.t2, m.t1) / f.n
//   edge i       (e_i . (-m.t2, m.t1)) / d_i - f.n <= 0     (e_i . p <= d_i, d_i > 0 from O)
//   friction k   (f.t1 cos th_k + f.t2 sin th_k) - mu cos(pi/8) f.n <= 0   (th_k = k pi/4: an
//                octagonal pyramid inside the cone)
// The edges imply f.n >= 0 (O is inside). The rows do not limit the moment
// about n (the feet's yaw): BalanceRatio does, with the sole forces of
// robot/contact_split, which also give the legs' torques. The base wrench of FloatingInverseDynamics is the
// contact wrench the plan needs (the root link's pose is the plan's).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "robot/dynamics.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

/// What a user sets about the stance (the scene's "stance", the CLI's
/// --stance, --friction, --zmp-margin, --no-balance).
struct StanceSettings {
  std::vector<std::string> links;  ///< The links on the floor; empty: the robot is not standing.
  double friction = 0.7;           ///< Coulomb coefficient of the soles on the floor.
  double margin = 0.02;            ///< The ZMP (and the resting centre of mass) keeps this far inside (m).
  bool balance = true;             ///< Stage 2 holds the ZMP and friction rows (false: --no-balance).
  bool enabled() const { return !links.empty(); }
  bool operator==(const StanceSettings& other) const = default;
};
/// Friction in (0, 10], margin in [0, 0.5] m, no link named twice;
/// messages name the option.
Status ValidateStanceSettings(const StanceSettings& s);

/// A contact point of a stance link: on its sole, in the link's frame.
struct StanceContact {
  int link = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< The floor's normal in the link's frame at the standing pose.
};

/// The support polygon and its rows, in the world (the root link's frame
/// when it is fixed, as the plan has it).
struct Stance {
  StanceSettings settings;
  std::vector<int> links;               ///< Model link indices of settings.links.
  std::vector<StanceContact> contacts;  ///< Every sole point on the floor.
  std::vector<Eigen::Vector3d> points;  ///< The contacts in the world at the standing pose.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< The floor's, against gravity.
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitX(), t2 = Eigen::Vector3d::UnitY();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< O: inside the shrunk polygon, on the floor.
  std::vector<Eigen::Vector2d> polygon;  ///< The support polygon (counter-clockwise, (t1, t2) from O).
  std::vector<Eigen::Vector2d> shrunk;   ///< It shrunk by the margin: where the ZMP must stay.
  std::vector<Eigen::Vector2d> edge_normal;  ///< The shrunk polygon's edges: e_i . p <= d_i.
  std::vector<double> edge_offset;
  double weight = 1.0;  ///< The robot's weight m |g| (N): the rows' unit.
  /// Where it stands (the neutral pose), and per degree of freedom whether it
  /// lies between the root and a stance link: those must stay at the
  /// standing pose, or the feet move and the rows mean nothing.
  Eigen::VectorXd standing_pose;
  std::vector<bool> chain;
  /// The soles and legs at the standing pose, for robot/contact_split: each
  /// contact on the floor ((t1, t2) from O); per degree of freedom on the
  /// chain its joint's axis and a point on it (world; zero elsewhere) and
  /// whether it slides; per contact the chain's degrees of freedom above it.
  std::vector<Eigen::Vector2d> sole;
  std::vector<Eigen::Vector3d> dof_axis, dof_point;
  std::vector<bool> dof_prismatic;
  std::vector<std::vector<int>> contact_dofs;
  /// The largest move of a chain joint from the standing pose that still
  /// counts as planted (rad or m).
  static constexpr double kPlantedTolerance = 1e-6;

  int num_rows() const { return static_cast<int>(edge_normal.size()) + kFrictionRows; }
  static constexpr int kFrictionRows = 8;
};

/// The stance from its contact points (world, at the standing pose) on the
/// floor with `normal`: their convex hull, shrunk by the margin.
/// kInvalidInput when the hull has no area or the shrunk one is empty
/// (naming the links and the sizes).
Expected<Stance> MakeStance(const RobotModel& model, const StanceSettings& settings, std::vector<int> links,
                            std::vector<StanceContact> contacts, std::vector<Eigen::Vector3d> points,
                            const Eigen::Vector3d& normal);

/// The contact wrench about the stance's origin O: force, moment (world).
struct ContactWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
};
/// The base wrench (torque about `base_origin`) moved to O.
ContactWrench AboutOrigin(const Stance& stance, const BaseWrench& base, const Eigen::Vector3d& base_origin);

/// The rows (num_rows(): the edges, then the friction pyramid's faces) at a
/// wrench, divided by the weight: all <= 0 when it balances. Linear in the wrench.
void BalanceRows(const Stance& stance, const ContactWrench& wrench, Eigen::Ref<Eigen::VectorXd> rows);

/// The ZMP in floor coordinates from O (NaN when the force does not push on the floor).
Eigen::Vector2d Zmp(const Stance& stance, const ContactWrench& wrench);

/// How much of its room the balance uses (1 at the limit): the largest of
/// the ZMP's gauge in the shrunk polygon (max_i e_i.p / d_i: 0 at O, 1 on its
/// edge) and the friction's use of the cone at the most loaded sole point,
/// the yaw included (SplitContactWrench); infinite when the force pulls
/// (f.n <= 0).
double BalanceRatio(const Stance& stance, const ContactWrench& wrench);
/// What the rows hold (the yaw aside): max(the ZMP's gauge, |f_t| / (mu f_n)).
double ZmpFrictionRatio(const Stance& stance, const ContactWrench& wrench);

/// Signed distance of a floor point (from O) inside the support polygon shrunk by the margin (m; < 0 outside).
double ShrunkMargin(const Stance& stance, const Eigen::Vector2d& p);

/// A floor point (from O) in the world.
Eigen::Vector3d FloorPoint(const Stance& stance, const Eigen::Vector2d& p);

/// Per degree of freedom: it lies between the root and a stance link (a
/// leg's joint: held where the robot stands, so the feet stay planted).
/// All false when the model does not stand.
std::vector<bool> StanceChainJoints(const RobotModel& model);

/// The model standing: model.stance() is `stance`.
RobotModel WithStance(const RobotModel& model, std::shared_ptr<const Stance> stance);

/// The contact wrench the plan needs at (q, qd, qdd), the root link held where
/// it is (the fixed base): FloatingInverseDynamics' base wrench, moved to O;
/// `tau` the joint torques with the soles carrying it (robot/contact_split).
Status StanceWrench(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                    ContactWrench& wrench, Eigen::VectorXd* tau = nullptr);

}  // namespace sketchmimic
