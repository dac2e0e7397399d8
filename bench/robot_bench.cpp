// Kinematics and dynamics speed: sketchmimic's RNEA, mass matrix and point
// Jacobian against KDL's equivalents on the same robots, in the same binary.
#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntarray.hpp>
#include <random>

#include "io/robot_loader.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"
#include "reference/kdl_reference.hpp"

namespace sketchmimic {
namespace {

struct Fixture {
  std::shared_ptr<const RobotModel> model;
  testing::KdlReference ref;
  KDL::Chain chain;
  std::string tip;
  std::vector<Eigen::VectorXd> q, qd, qdd;
};

const Fixture& GetFixture(const std::string& name, const std::string& tip) {
  static std::map<std::string, Fixture> fixtures;
  auto it = fixtures.find(name);
  if (it != fixtures.end()) return it->second;
  Fixture f;
  const std::string path = std::string(SKETCHMIMIC_SOURCE_DIR) + "/robots/" + name + ".urdf";
  auto model = LoadRobot(path);
  if (!model.ok()) {
    std::fprintf(stderr, "%s\n", model.status().message().c_str());
    std::abort();
  }
  f.model = *model;
  f.ref = testing::BuildKdlReference(path);
  f.tip = tip;
  f.ref.tree.getChain(f.ref.root, tip, f.chain);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 64; ++k) {
    const int n = f.model->nq();
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = u(rng) * 1.5;
      qd[i] = u(rng) * 2.0;
      qdd[i] = u(rng) * 5.0;
    }
    f.q.push_back(q);
    f.qd.push_back(qd);
    f.qdd.push_back(qdd);
  }
  return fixtures.emplace(name, std::move(f)).first->second;
}

KDL::JntArray ToKdl(const Eigen::VectorXd& v) {
  KDL::JntArray a(v.size());
  a.data = v;
  return a;
}

void BM_Rnea_Sketchmimic(benchmark::State& state, const std::string& robot, const std::string& tip) {
  const Fixture& f = GetFixture(robot, tip);
  RobotData data(*f.model);
  Eigen::VectorXd tau(f.model->nq());
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % f.q.size();
    (void)InverseDynamics(*f.model, data, f.q[i], f.qd[i], f.qdd[i], tau);
    benchmark::DoNotOptimize(tau.data());
  }
}

void BM_Rnea_Kdl(benchmark::State& state, const std::string& robot, const std::string& tip) {
  const Fixture& f = GetFixture(robot, tip);
  const Eigen::Vector3d g = f.model->gravity();
  KDL::ChainIdSolver_RNE solver(f.chain, KDL::Vector(g.x(), g.y(), g.z()));
  std::vector<KDL::JntArray> q, qd, qdd;
  for (size_t i = 0; i < f.q.size(); ++i) {
    q.push_back(ToKdl(f.q[i]));
    qd.push_back(ToKdl(f.qd[i]));
    qdd.push_back(ToKdl(f.qdd[i]));
  }
  KDL::JntArray tau(f.model->nq());
  KDL::Wrenches wrenches(f.chain.getNrOfSegments(), KDL::Wrench::Zero());
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % q.size();
    solver.CartToJnt(q[i], qd[i], qdd[i], wrenches, tau);
    benchmark::DoNotOptimize(tau.data.data());
  }
}

void BM_MassMatrix_Sketchmimic(benchmark::State& state, const std::string& robot, const std::string& tip) {
  const Fixture& f = GetFixture(robot, tip);
  RobotData data(*f.model);
  Eigen::MatrixXd mass(f.model->nq(), f.model->nq());
  size_t k = 0;
  for (auto _ : state) {
    (void)MassMatrix(*f.model, data, f.q[k++ % f.q.size()], mass);
    benchmark::DoNotOptimize(mass.data());
  }
}

void BM_MassMatrix_Kdl(benchmark::State& state, const std::string& robot, const std::string& tip) {
  const Fixture& f = GetFixture(robot, tip);
  const Eigen::Vector3d g = f.model->gravity();
  KDL::ChainDynParam dyn(f.chain, KDL::Vector(g.x(), g.y(), g.z()));
  std::vector<KDL::JntArray> q;
  for (const auto& v : f.q) q.push_back(ToKdl(v));
  KDL::JntSpaceInertiaMatrix mass(f.model->nq());
  size_t k = 0;
  for (auto _ : state) {
    dyn.JntToMass(q[k++ % q.size()], mass);
    benchmark::DoNotOptimize(mass.data.data());
  }
}

void BM_PointJacobian_Sketchmimic(benchmark::State& state, const std::string& robot, const std::string& tip) {
  const Fixture& f = GetFixture(robot, tip);
  RobotData data(*f.model);
  const RobotPoint point{*f.model->FindLink(tip), Eigen::Vector3d::Zero()};
  Eigen::Matrix3Xd jacobian(3, f.model->nq());
  size_t k = 0;
  for (auto _ : state) {
    (void)ForwardKinematics(*f.model, data, f.q[k++ % f.q.size()]);
    (void)PointJacobian(*f.model, data, point, jacobian);
    benchmark::DoNotOptimize(jacobian.data());
  }
}

void BM_PointJacobian_Kdl(benchmark::State& state, const std::string& robot, const std::string& tip) {
  const Fixture& f = GetFixture(robot, tip);
  KDL::ChainJntToJacSolver solver(f.chain);
  std::vector<KDL::JntArray> q;
  for (const auto& v : f.q) q.push_back(ToKdl(v));
  KDL::Jacobian jacobian(f.model->nq());
  size_t k = 0;
  for (auto _ : state) {
    solver.JntToJac(q[k++ % q.size()], jacobian);
    benchmark::DoNotOptimize(jacobian.data.data());
  }
}

#define SM_ROBOT_BENCH(fn, robot, tip) BENCHMARK_CAPTURE(fn, robot, #robot, tip)
SM_ROBOT_BENCH(BM_Rnea_Sketchmimic, staubli_tx90l, "tool0");
SM_ROBOT_BENCH(BM_Rnea_Kdl, staubli_tx90l, "tool0");
SM_ROBOT_BENCH(BM_MassMatrix_Sketchmimic, staubli_tx90l, "tool0");
SM_ROBOT_BENCH(BM_MassMatrix_Kdl, staubli_tx90l, "tool0");
SM_ROBOT_BENCH(BM_PointJacobian_Sketchmimic, staubli_tx90l, "tool0");
SM_ROBOT_BENCH(BM_PointJacobian_Kdl, staubli_tx90l, "tool0");
SM_ROBOT_BENCH(BM_Rnea_Sketchmimic, planar4, "tip");
SM_ROBOT_BENCH(BM_Rnea_Kdl, planar4, "tip");
SM_ROBOT_BENCH(BM_MassMatrix_Sketchmimic, planar4, "tip");
SM_ROBOT_BENCH(BM_MassMatrix_Kdl, planar4, "tip");
SM_ROBOT_BENCH(BM_PointJacobian_Sketchmimic, planar4, "tip");
SM_ROBOT_BENCH(BM_PointJacobian_Kdl, planar4, "tip");

}  // namespace
}  // namespace sketchmimic

BENCHMARK_MAIN();
