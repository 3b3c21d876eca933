// With the authors' set-up (6-sided cones, gravity at the object frame origin), the builders
// reproduce the physics of the shipped problem files: null(N), Sol(N & G), F and the feasible robot
// forces (row order, signs and force frames differ).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "force_set.hpp"
#include "hfvc/io/problem_file.hpp"
#include "hfvc/model/block_tilting.hpp"
#include "hfvc/model/bottle_rotation.hpp"
#include "hfvc/model/scene_model.hpp"

namespace hfvc::model {
namespace {

Problem shipped(const char* file) {
  return io::read_problem_file(std::string(HFVC_PROBLEMS_DIR) + "/" + file);
}

/// The orthogonal projector onto null(M).
Eigen::MatrixXd null_projector(const Eigen::MatrixXd& M) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  svd.setThreshold(1e-10);
  const Eigen::MatrixXd U = svd.matrixV().rightCols(M.cols() - svd.rank());
  return U * U.transpose();
}

/// Sol(N & G) = v* + null([N; G]), v* its minimum-norm point.
struct GoalSet {
  Eigen::VectorXd v_star;
  Eigen::MatrixXd null;
};
GoalSet goal_set(const Problem& p) {
  Eigen::MatrixXd NG(p.n_lambda + p.n_G(), p.n());
  NG << p.N_all.topRows(p.n_lambda), p.G;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(NG.rows());
  rhs.tail(p.n_G()) = p.b_G;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(NG, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-10);
  return {svd.solve(rhs), null_projector(NG)};
}

void expect_same_kinematics(const Problem& built, const Problem& file) {
  ASSERT_EQ(built.n_u, file.n_u);
  ASSERT_EQ(built.n_a, file.n_a);
  ASSERT_EQ(built.n_lambda, file.n_lambda);
  EXPECT_LT((null_projector(built.N_all.topRows(built.n_lambda)) -
             null_projector(file.N_all.topRows(file.n_lambda)))
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
  const GoalSet a = goal_set(built), b = goal_set(file);
  EXPECT_LT((a.v_star - b.v_star).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.null - b.null).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((built.F - file.F).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BlockTilting, ReproducesTheKinematicsAndGravityOfTheShippedFile) {
  expect_same_kinematics(build_problem(block_tilting_scene(BlockTiltingSetup{}, 0.0)),
                         shipped("block_tilting_00deg.json"));
}

/// Largest difference of the support functions of two force-vertex sets over random directions.
double support_gap(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  std::mt19937 rng(21);
  std::normal_distribution<double> n;
  double gap = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d d = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    gap = std::max(gap, std::abs(test::support(a, d) - test::support(b, d)));
  }
  return gap;
}

TEST(BlockTilting, HasTheSameFeasibleRobotForcesAsTheShippedFile) {
  const double box = 60;  // [N] on each hand force component
  const auto file = test::robot_force_vertices(shipped("block_tilting_00deg.json"), box, 1e4);
  const auto built = test::robot_force_vertices(
      build_problem(block_tilting_scene(BlockTiltingSetup{}, 0.0)), box, 1e4);
  ASSERT_GE(file.size(), 4u);
  ASSERT_GE(built.size(), 4u);
  // The lambda box is far from binding: a larger one changes nothing.
  EXPECT_LT(
      support_gap(file, test::robot_force_vertices(shipped("block_tilting_00deg.json"), box, 1e5)),
      1e-9);
  EXPECT_LT(support_gap(file, built), 1e-7);
  // The comparison sees small changes of the physics.
  BlockTiltingSetup other;
  other.min_hand_normal_force = 11;
  EXPECT_GT(support_gap(file, test::robot_force_vertices(
                                  build_problem(block_tilting_scene(other, 0.0)), box, 1e4)),
            0.01);
  other = BlockTiltingSetup{};
  other.mu_table = 0.7;
  EXPECT_GT(support_gap(file, test::robot_force_vertices(
                                  build_problem(block_tilting_scene(other, 0.0)), box, 1e4)),
            0.01);
}

// The authors' bottle example (the hand pulling, gravity at the origins) is the same kinematics
// and gravity as the shipped file; the paper's pressing version only differs in its guards.
TEST(BottleRotation, AuthorsSetUpReproducesTheKinematicsAndGravityOfTheShippedFile) {
  BottleRotationSetup authors;
  authors.pressing = false;
  authors.gravity_at_com = false;
  const Problem file = shipped("bottle_rotation_200mrad.json");
  expect_same_kinematics(build_problem(bottle_rotation_scene(authors, 0.2)), file);
  BottleRotationSetup paper;
  paper.gravity_at_com = false;
  const Problem pressing = build_problem(bottle_rotation_scene(paper, 0.2));
  expect_same_kinematics(pressing, file);
  EXPECT_EQ(pressing.m(), file.m());
}

}  // namespace
}  // namespace hfvc::model
