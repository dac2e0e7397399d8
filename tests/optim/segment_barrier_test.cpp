// The segment-structured interior-point method on a small model whose terms
// it must screen in: a step that breaks a left-out term is shortened to hold
// it, not thrown away.
#include "optim/segment_barrier.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sketchmimic {
namespace {

// K segments, one variable each: delta_m = h (2 - v_m) (faster as v grows),
// positivity v >= 0 always in the solve, and an upper bound 1 - v / U >= 0
// on each variable left out until an iterate uses 60 % of it. The optimum
// is v = U everywhere; from a small v with a small barrier weight the first
// Newton step (the barrier of positivity alone) lands far past U.
class ToyModel : public SegmentTimeModel {
 public:
  explicit ToyModel(int k) : k_(k) {}
  int num_variables() const override { return k_; }
  int num_segments() const override { return k_; }
  VarWindow SegmentWindow(int m) const override { return {m, 1}; }
  bool SegmentTime(const Eigen::VectorXd& v, int m, double& delta, WindowVector& gradient,
                   WindowMatrix* hess) const override {
    const double h = 1.0 / k_;
    delta = h * (2.0 - v[m]);
    gradient.window = {m, 1};
    gradient.g = {-h, 0.0, 0.0};
    if (hess) hess->fill(0.0);
    return true;
  }
  int num_terms() const override { return k_ + static_cast<int>(upper_.size()); }
  void TermValues(const Eigen::VectorXd& v, Eigen::VectorXd& values) const override {
    values.resize(num_terms());
    for (int i = 0; i < k_; ++i) values[i] = v[i];
    for (size_t j = 0; j < upper_.size(); ++j) values[k_ + j] = 1.0 - v[upper_[j]] / kUpper;
  }
  void TermGradients(const Eigen::VectorXd&, std::vector<WindowVector>& gradients) const override {
    gradients.assign(num_terms(), {});
    for (int i = 0; i < k_; ++i) gradients[i] = {{i, 1}, {1.0, 0.0, 0.0}};
    for (size_t j = 0; j < upper_.size(); ++j) gradients[k_ + j] = {{upper_[j], 1}, {-1.0 / kUpper, 0.0, 0.0}};
  }
  int ScreenTerms(const Eigen::VectorXd& v, bool& violated) override {
    violated = false;
    int added = 0;
    for (int i = 0; i < k_; ++i) {
      if (in_[i] || v[i] < 0.6 * kUpper) continue;
      violated = violated || v[i] >= kUpper;
      breaks += v[i] >= kUpper;
      in_[i] = true;
      upper_.push_back(i);
      ++added;
    }
    return added;
  }
  static constexpr double kUpper = 1.0;
  int breaks = 0;  ///< Screened iterates that broke a left-out bound.

 private:
  int k_;
  std::vector<int> upper_;
  std::vector<bool> in_ = std::vector<bool>(static_cast<size_t>(k_), false);
};

TEST(SegmentBarrier, AStepThatBreaksALeftOutTermIsShortenedNotThrownAway) {
  ToyModel model(6);
  SegmentObjective objective;
  objective.h = 1.0 / 6;
  std::vector<double> objectives;
  const auto progress = [&](const ProgressReport& r) { objectives.push_back(r.objective); };
  BarrierOptions options;
  options.mu_initial = 1e-9;  // a warm start's: long first steps
  const BarrierResult r =
      SolveSegmentBarrier(model, objective, Eigen::VectorXd::Constant(6, 0.1), options, progress, {});
  ASSERT_EQ(r.status, BarrierStatus::kConverged);
  EXPECT_EQ(model.num_terms(), 12) << "every upper bound joined";
  EXPECT_GT(model.breaks, 0) << "a step broke one";
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.y[i], ToyModel::kUpper, 1e-6);
  // Every iteration moved (the objective changed): none stayed where it was
  // to take the terms in.
  ASSERT_GE(objectives.size(), 2u);
  for (size_t i = 1; i < objectives.size(); ++i) EXPECT_NE(objectives[i], objectives[i - 1]) << "iteration " << i;
}

}  // namespace
}  // namespace sketchmimic
