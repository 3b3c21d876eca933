// The guarantee checks (test/utils/guarantees.hpp) accept a solved action and reject each kind of
// broken one: a check that cannot fail would prove nothing.
#include <gtest/gtest.h>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/solver.hpp"
#include "utils/guarantees.hpp"

namespace hfvc::test {
namespace {

class Guarantees : public ::testing::Test {
 protected:
  void SetUp() override {
    problem_ = io::read_problem_file(HFVC_PROBLEMS_DIR "/block_tilting_00deg.json");
    Solver solver(problem_);
    action_ = solver.make_action();
    ASSERT_EQ(solver.solve(problem_, action_), Status::kSolved);
  }
  Problem problem_;
  Action action_;
};

TEST_F(Guarantees, AcceptTheSolvedAction) {
  EXPECT_TRUE(satisfies_guarantees(problem_, action_));
  EXPECT_TRUE(has_no_larger_force(action_, action_.eta_af.norm()));
}

TEST_F(Guarantees, RejectBrokenDirections) {
  Action a = action_;
  a.R_a.row(0) *= 1.1;  // force row no longer of unit length
  EXPECT_FALSE(has_valid_directions(problem_, a));
  a = action_;
  a.n_av = 0;
  a.n_af = problem_.n_a;
  a.w_av.resize(0);
  a.eta_af.resize(a.n_af);
  EXPECT_FALSE(has_valid_directions(problem_, a));  // eq. 10 says 1
  a = action_;
  a.lambda.resize(2);
  EXPECT_FALSE(has_valid_directions(problem_, a));  // sizes
}

TEST_F(Guarantees, RejectAVelocityCommandThatMissesTheGoal) {
  Action a = action_;
  a.w_av(0) *= 1.1;
  EXPECT_FALSE(satisfies_velocity_goal(problem_, a));
  // Control a force direction instead: v* still satisfies both, but the direction the goal needs
  // is left free, so null([N; C]) leaves null(G).
  a = action_;
  const Eigen::VectorXd force_row = a.R_a.row(0).transpose();
  a.R_a.row(0) = a.R_a.row(a.n_af);
  a.R_a.row(a.n_af) = force_row.transpose();
  a.w_av(0) = a.C().row(0).dot(a.v_star);
  EXPECT_FALSE(satisfies_velocity_goal(problem_, a));
}

TEST_F(Guarantees, RejectForcesThatBreakNewtonsLaw) {
  Action a = action_;
  a.lambda(0) += 1e-3;
  EXPECT_FALSE(satisfies_newton(problem_, a));
  a = action_;
  a.eta_af(0) += 1e-3;
  EXPECT_FALSE(satisfies_newton(problem_, a));
  // A force on the object, balanced in Newton's law but not allowed (f_u = 0).
  Problem p = problem_;
  a = action_;
  a.f(0) += 1.0;
  p.F(0) -= 1.0;
  EXPECT_FALSE(satisfies_newton(p, a));
}

TEST_F(Guarantees, RejectViolatedGuards) {
  Problem p = problem_;
  const Eigen::VectorXd z = (Eigen::VectorXd(p.n_force()) << action_.lambda, action_.f).finished();
  p.b_A(3) = p.A.row(3).dot(z) - 1e-3;
  EXPECT_FALSE(satisfies_guards(p, action_));
  p = problem_;
  p.Aeq = Eigen::MatrixXd::Zero(1, p.n_force());
  p.Aeq(0, 0) = 1.0;
  p.beq = Eigen::VectorXd::Constant(1, action_.lambda(0) + 1e-3);
  EXPECT_FALSE(satisfies_guards(p, action_));
}

TEST_F(Guarantees, RejectFreeForcesAboveTheMinimumNorm) {
  // The block's contacts are statically indeterminate: an internal force z with N_all^T z = 0
  // keeps Newton's law but is not the minimum-norm choice.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(problem_.N_all.transpose(), Eigen::ComputeFullV);
  const Eigen::VectorXd internal = svd.matrixV().col(problem_.n_contact() - 1);
  ASSERT_LT((problem_.N_all.transpose() * internal).norm(), 1e-12);
  Action a = action_;
  a.lambda += 0.1 * internal;
  EXPECT_TRUE(satisfies_newton(problem_, a));
  EXPECT_FALSE(has_min_norm_free_forces(problem_, a));
}

TEST_F(Guarantees, RejectAWrongCostOrALargerForce) {
  Action a = action_;
  a.cost += 1e-3;
  EXPECT_FALSE(has_eq15_cost(problem_, a));
  EXPECT_FALSE(has_no_larger_force(action_, action_.eta_af.norm() - 1e-3));
}

}  // namespace
}  // namespace hfvc::test
