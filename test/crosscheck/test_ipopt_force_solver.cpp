// IpoptForceSolver (include/hfvc/ipopt_force_solver.hpp) on small problems with known answers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/ipopt_force_solver.hpp"
#include "hfvc/solver.hpp"
#include "utils/guarantees.hpp"

namespace hfvc {
namespace {

using ::testing::HasSubstr;

/// A block (z_o, unactuated) on a table, pressed by a hand (z_h, actuated), vertical only.
/// Rows: the table z_o = 0 (twice when @p duplicate_table), the hand z_h - z_o = 0.
/// Guards: the table pushes (lambda_table >= 0), the hand presses with 5 N <= lambda_hand (<= 8 N
/// when @p hand_limit). Nothing moves, so n_av = 0 and the one actuated direction is force.
Problem pressed_block(double F_object, bool duplicate_table = false, bool hand_limit = false) {
  Problem p;
  p.n_u = 1;
  p.n_a = 1;
  p.n_lambda = duplicate_table ? 3 : 2;
  p.N_all = Eigen::MatrixXd::Zero(p.n_lambda, 2);
  p.N_all(0, 0) = 1.0;
  if (duplicate_table) p.N_all(1, 0) = 1.0;
  p.N_all.bottomRows(1) << -1.0, 1.0;
  p.G.resize(0, 2);
  p.b_G.resize(0);
  p.F = Eigen::Vector2d(F_object, 0.0);
  const int hand = p.n_lambda - 1;
  p.A = Eigen::MatrixXd::Zero(p.n_lambda + (hand_limit ? 1 : 0), p.n_force());
  p.b_A = Eigen::VectorXd::Zero(p.A.rows());
  for (int i = 0; i < hand; ++i) p.A(i, i) = -1.0;
  p.A(hand, hand) = -1.0;
  p.b_A(hand) = -5.0;
  if (hand_limit) {
    p.A(hand + 1, hand) = 1.0;
    p.b_A(hand + 1) = 8.0;
  }
  p.Aeq.resize(0, p.n_force());
  p.beq.resize(0);
  return p;
}

/// The action of the velocity stage for pressed_block: n_av = 0, R_a = [sign].
Action force_only_action(double sign = 1.0) {
  Action a;
  a.n_av = 0;
  a.n_af = 1;
  a.R_a = ActuatedMatrix::Constant(1, 1, sign);
  return a;
}

TEST(IpoptForceSolver, SmallestHandForceThatKeepsTheGuards) {
  const Problem p = pressed_block(-9.8);
  Action a = force_only_action();
  IpoptForceSolver ipopt;
  ASSERT_EQ(ipopt.solve_force(p, a), Status::kSolved) << ipopt.message();
  EXPECT_TRUE(ipopt.message().empty());
  // The hand presses with its minimum 5 N; the table carries 5 N plus the block's weight.
  EXPECT_NEAR(a.eta_af(0), -5.0, 1e-6);
  EXPECT_NEAR(a.lambda(0), 14.8, 1e-6);
  EXPECT_NEAR(a.lambda(1), 5.0, 1e-6);
  EXPECT_NEAR(a.info.min_guard_slack, 0.0, 1e-6);
  EXPECT_GT(a.info.qp_iterations, 0);
  EXPECT_TRUE(test::satisfies_newton(p, a));
  EXPECT_TRUE(test::satisfies_guards(p, a));
}

TEST(IpoptForceSolver, FreeForcesAreSplitAtMinimumNorm) {
  // Two identical table rows: Newton fixes only their sum; the minimum-norm split is equal.
  const Problem p = pressed_block(-9.8, /*duplicate_table=*/true);
  Action a = force_only_action();
  IpoptForceSolver ipopt;
  ASSERT_EQ(ipopt.solve_force(p, a), Status::kSolved) << ipopt.message();
  EXPECT_NEAR(a.lambda(0), 7.4, 1e-6);
  EXPECT_NEAR(a.lambda(1), 7.4, 1e-6);
  EXPECT_TRUE(test::has_min_norm_free_forces(p, a));
}

TEST(IpoptForceSolver, DependentEqualityRowsAreDroppedWhenConsistent) {
  Problem p = pressed_block(-9.8, /*duplicate_table=*/true);
  // The same equality twice, and once more scaled: lambda_0 - lambda_1 = 2.
  p.Aeq = Eigen::MatrixXd::Zero(3, p.n_force());
  p.Aeq.col(0).setConstant(1.0);
  p.Aeq.col(1).setConstant(-1.0);
  p.Aeq.row(2) *= 3.0;
  p.beq = Eigen::Vector3d(2.0, 2.0, 6.0);
  Action a = force_only_action();
  IpoptForceSolver ipopt;
  ASSERT_EQ(ipopt.solve_force(p, a), Status::kSolved) << ipopt.message();
  EXPECT_NEAR(a.lambda(0), 8.4, 1e-6);
  EXPECT_NEAR(a.lambda(1), 6.4, 1e-6);
  EXPECT_TRUE(test::satisfies_guards(p, a));

  p.beq(1) = 3.0;  // now the two copies disagree
  EXPECT_EQ(ipopt.solve_force(p, a), Status::kInfeasibleForce);
  EXPECT_THAT(ipopt.message(), HasSubstr("no solution"));
}

TEST(IpoptForceSolver, EqualityGuardsActOnTheOriginalForce) {
  // With R_a = [-1], eta_af = -f_h: an equality on f differs from the same equality on eta.
  Problem p = pressed_block(-9.8);
  p.Aeq = Eigen::MatrixXd::Zero(1, p.n_force());
  p.Aeq(0, p.n_force() - 1) = 1.0;  // f_h = -6 N: the hand pushes down with 6 N
  p.beq = Eigen::VectorXd::Constant(1, -6.0);
  Action a = force_only_action(-1.0);
  IpoptForceSolver ipopt;
  ASSERT_EQ(ipopt.solve_force(p, a), Status::kSolved) << ipopt.message();
  EXPECT_NEAR(a.f(1), -6.0, 1e-6);
  EXPECT_NEAR(a.eta_af(0), 6.0, 1e-6);
  EXPECT_NEAR(a.lambda(1), 6.0, 1e-6);
}

TEST(IpoptForceSolver, ReportsALoadTheContactsCannotCarry) {
  // The block is pulled up by 9.8 N; the hand may press with at most 8 N; the table cannot pull.
  const Problem p = pressed_block(9.8, false, /*hand_limit=*/true);
  Action a = force_only_action();
  IpoptForceSolver ipopt;
  EXPECT_EQ(ipopt.solve_force(p, a), Status::kInfeasibleForce);
  EXPECT_EQ(a.info.status, Status::kInfeasibleForce);
  EXPECT_THAT(ipopt.message(), HasSubstr("Ipopt"));
  // With 10 N allowed the same load is carried.
  Problem carried = p;
  carried.b_A(carried.m() - 1) = 10.0;
  EXPECT_EQ(ipopt.solve_force(carried, a), Status::kSolved) << ipopt.message();
  EXPECT_NEAR(a.lambda(1), 9.8, 1e-6);
}

TEST(IpoptForceSolver, MaximumMarginCentresTheForce) {
  // The hand force between 5 N and 8 N: the largest margin is 1.5 N at 6.5 N (the table row then
  // has a slack of 16.3 N and does not bind).
  const Problem p = pressed_block(-9.8, false, /*hand_limit=*/true);
  Settings s;
  s.force_objective = ForceObjective::kMaximumMargin;
  s.max_force = 20.0;
  Action a = force_only_action();
  IpoptForceSolver ipopt(s);
  ASSERT_EQ(ipopt.solve_force(p, a), Status::kSolved) << ipopt.message();
  EXPECT_NEAR(a.lambda(1), 6.5, 1e-6);
  EXPECT_NEAR(a.info.min_guard_slack, 1.5, 1e-6);
  EXPECT_TRUE(test::satisfies_guards(p, a));

  s.max_force = 4.0;  // |eta_af| <= 4 cannot reach the 5 N the hand must press with
  IpoptForceSolver capped(s);
  EXPECT_EQ(capped.solve_force(p, a), Status::kInfeasibleForce);
}

TEST(IpoptForceSolver, RejectsAnActionThatDoesNotFit) {
  const Problem p = pressed_block(-9.8);
  IpoptForceSolver ipopt;
  Action wrong_size = force_only_action();
  wrong_size.R_a = ActuatedMatrix::Identity(2, 2);
  EXPECT_THAT([&] { ipopt.solve_force(p, wrong_size); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("R_a: expected shape")));
  Action wrong_split = force_only_action();
  wrong_split.n_av = 1;
  EXPECT_THAT([&] { ipopt.solve_force(p, wrong_split); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("n_av + n_af")));
  Action singular = force_only_action(0.0);
  EXPECT_THAT([&] { ipopt.solve_force(p, singular); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("singular")));
  Problem nan = p;
  nan.F(0) = std::nan("");
  Action a = force_only_action();
  EXPECT_THAT([&] { ipopt.solve_force(nan, a); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("F: entry (0, 0)")));
}

TEST(IpoptForceSolver, RejectsBadSettings) {
  Settings s;
  s.force_objective = ForceObjective::kMaximumMargin;
  s.max_force = 0.0;
  EXPECT_THROW(IpoptForceSolver{s}, std::invalid_argument);
  IpoptOptions o;
  o.max_iterations = 0;
  EXPECT_THROW((IpoptForceSolver{Settings{}, o}), std::invalid_argument);
}

TEST(IpoptForceSolver, BlockTiltingRestsOnTheHandNormalBound) {
  const Problem p = io::read_problem_file(HFVC_PROBLEMS_DIR "/block_tilting_00deg.json");
  Solver solver(p);
  Action a = solver.make_action();
  ASSERT_EQ(solver.solve_velocity(p, a), Status::kSolved);
  IpoptForceSolver ipopt;
  ASSERT_EQ(ipopt.solve_force(p, a), Status::kSolved) << ipopt.message();
  EXPECT_TRUE(test::satisfies_guarantees(p, a));
  // As in the authors' runs, the optimum sits on a guard (the hand's 10 N normal bound).
  EXPECT_NEAR(a.info.min_guard_slack, 0.0, 1e-6);
}

}  // namespace
}  // namespace hfvc
