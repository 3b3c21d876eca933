#include <gtest/gtest.h>

#include <cmath>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/solver.hpp"
#include "utils/guarantees.hpp"

namespace {

using hfvc::Action;
using hfvc::Problem;
using hfvc::Settings;
using hfvc::Solver;
using hfvc::Status;

Problem paper(const char* name) {
  return hfvc::io::read_problem_file(std::string(HFVC_PROBLEMS_DIR) + "/" + name + ".json");
}

Action solve(const Problem& p, const Settings& s = {}, const Action* previous = nullptr) {
  Solver solver(p, s);
  Action a = solver.make_action();
  solver.solve(p, a, previous);
  return a;
}

TEST(Solver, BlockTiltingReachesTheBestKnownCost) {
  const Problem p = paper("block_tilting_00deg");
  const Action a = solve(p);
  ASSERT_EQ(a.info.status, Status::kSolved);
  EXPECT_EQ(a.n_av, 1);
  EXPECT_EQ(a.n_af, 2);
  EXPECT_LE(a.cost, -0.074);
  EXPECT_TRUE(hfvc::test::satisfies_guarantees(p, a));
  // The authors' solution sits on the hand's minimum normal force: the guard margin is ~0.
  EXPECT_NEAR(a.info.min_guard_slack, 0.0, 1e-9);
}

TEST(Solver, BottleRotationReachesTheBestKnownCostOnlyWithRefinement) {
  const Problem p = paper("bottle_rotation_200mrad");
  const Action refined = solve(p);
  ASSERT_EQ(refined.info.status, Status::kSolved);
  EXPECT_EQ(refined.n_av, 3);
  EXPECT_LE(refined.cost, -2.10);
  EXPECT_TRUE(hfvc::test::satisfies_guarantees(p, refined));

  Settings plain;
  plain.velocity_method = hfvc::VelocityMethod::kSampling;
  const Action sampled = solve(p, plain);
  ASSERT_EQ(sampled.info.status, Status::kSolved);
  EXPECT_EQ(sampled.info.refine_iterations, 0);
  EXPECT_GT(sampled.cost, -2.0);  // the paper's plain sampling falls short (solver.md section 6)
  EXPECT_TRUE(hfvc::test::satisfies_guarantees(p, sampled));
}

TEST(Solver, IsReproducibleBitForBit) {
  for (const char* name : {"block_tilting_00deg", "bottle_rotation_200mrad"}) {
    const Problem p = paper(name);
    Solver solver(p);
    Action a = solver.make_action(), b = solver.make_action();
    solver.solve(p, a);
    solver.solve(p, b);
    EXPECT_EQ(a.R_a, b.R_a) << name;
    EXPECT_EQ(a.eta_af, b.eta_af) << name;
    EXPECT_EQ(a.lambda, b.lambda) << name;
    EXPECT_EQ(a.w_av, b.w_av) << name;
    EXPECT_EQ(a.cost, b.cost) << name;
    Settings other;
    other.seed = 12345;
    other.velocity_method = hfvc::VelocityMethod::kSampling;
    const Action c = solve(p, other), d = solve(p, other);
    EXPECT_EQ(c.R_a, d.R_a) << name;
  }
}

// The problem in actuated coordinates v_a' = Q v_a (Q orthogonal): the same physics, so the
// directions are R_a' = R_a Q^T and the forces eta are unchanged.
Problem rotate_actuated(const Problem& p, const Eigen::MatrixXd& Q) {
  Problem r = p;
  const int nu = p.n_u, na = p.n_a, nc = p.n_contact();
  r.N_all.rightCols(na) = p.N_all.rightCols(na) * Q.transpose();
  r.G.rightCols(na) = p.G.rightCols(na) * Q.transpose();
  r.F.tail(na) = Q * p.F.tail(na);
  r.A.middleCols(nc + nu, na) = p.A.middleCols(nc + nu, na) * Q.transpose();
  return r;
}

Eigen::MatrixXd hand_rotation(double angle) {
  // The hand's body frame turned about its z axis: both the linear and the angular part rotate.
  Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(6, 6);
  Q.topLeftCorner(3, 3) = R;
  Q.bottomRightCorner(3, 3) = R;
  return Q;
}

// The largest angle between consecutive velocity directions, mapped back to the fixed frame.
double largest_direction_jump(const Problem& p, bool continuity) {
  double jump = 0;
  Action previous;
  bool have_previous = false;
  Eigen::MatrixXd previous_C;
  for (int step = 0; step <= 100; ++step) {
    const Eigen::MatrixXd Q = hand_rotation(0.03 * step);
    const Problem r = rotate_actuated(p, Q);
    const Action a = solve(r, {}, continuity && have_previous ? &previous : nullptr);
    EXPECT_EQ(a.info.status, Status::kSolved);
    EXPECT_TRUE(hfvc::test::satisfies_guarantees(r, a));
    const Eigen::MatrixXd C = a.R_a.bottomRows(a.n_av) * Q;  // back in the original coordinates
    if (have_previous)
      for (int i = 0; i < a.n_av; ++i)
        jump = std::max(jump, std::acos(std::clamp(C.row(i).dot(previous_C.row(i)), -1.0, 1.0)));
    previous = a;
    previous_C = C;
    have_previous = true;
  }
  return jump;
}

TEST(Solver, ContinuityKeepsDirectionsSmoothOnARotatingFrame) {
  const Problem p = paper("bottle_rotation_200mrad");
  // In the fixed frame the problem does not change at all, so with continuity the directions
  // must stay put; without it, the sign and the choice among near-equivalent bases jump.
  const double with = largest_direction_jump(p, true);
  const double without = largest_direction_jump(p, false);
  EXPECT_LT(with, 0.05);
  EXPECT_GT(without, 0.5);
  std::printf("largest direction jump: %.4f rad with continuity, %.4f without\n", with, without);
}

TEST(Solver, GoalThatContradictsTheConstraintsIsInfeasibleVelocity) {
  Problem p = paper("block_tilting_00deg");
  p.G.row(5) = p.N_all.row(4);  // G asks N_4 v = 1 while N v = 0
  p.b_G(5) = 1.0;
  const Action a = solve(p);
  EXPECT_EQ(a.info.status, Status::kInfeasibleVelocity);
}

TEST(Solver, LoadTheContactsCannotCarryIsInfeasibleForce) {
  Problem p = paper("block_tilting_00deg");
  p.A.row(0) = -p.A.row(18);  // the hand's normal force at most 5 N, and (row 18) at least 10 N
  p.b_A(0) = 5.0;
  Action a = solve(p);
  EXPECT_EQ(a.info.status, Status::kInfeasibleForce);
  p = paper("block_tilting_00deg");
  for (int i = 0; i < 18; ++i) p.A(i, 3 * (i / 6) + 2) = -1e-3;  // nearly frictionless contacts
  p.F(0) = 5.0;  // ... cannot carry a sideways load on the block
  a = solve(p);
  EXPECT_EQ(a.info.status, Status::kInfeasibleForce);
}

TEST(Solver, MaximumMarginObjectiveKeepsGuardsWithMargin) {
  const Problem p = paper("block_tilting_00deg");
  Settings s;
  s.force_objective = hfvc::ForceObjective::kMaximumMargin;
  s.max_force = 40.0;
  const Action margin = solve(p, s);
  const Action least = solve(p);
  ASSERT_EQ(margin.info.status, Status::kSolved);
  EXPECT_GT(margin.info.min_guard_slack, 1.0);
  EXPECT_LE(margin.eta_af.cwiseAbs().maxCoeff(), 40.0 + 1e-9);
  EXPECT_GT(margin.eta_af.norm(), least.eta_af.norm());
  EXPECT_TRUE(hfvc::test::satisfies_newton(p, margin));
  EXPECT_TRUE(hfvc::test::satisfies_guards(p, margin));
}

TEST(Solver, AllDirectionsForceControlledWhenTheGoalAddsNothing) {
  Problem p = paper("block_tilting_00deg");
  p.G = p.N_all.topRows(6);  // a goal already implied by N v = 0
  p.b_G.setZero(6);
  const Action a = solve(p);
  ASSERT_EQ(a.info.status, Status::kSolved);
  EXPECT_EQ(a.n_av, 0);
  EXPECT_EQ(a.n_af, 3);
  EXPECT_TRUE(hfvc::test::satisfies_guarantees(p, a));
}

}  // namespace
