// The block-tilt task: its parameters, the tilt estimate, and what plan() produces in each phase
// and strategy, against the modeling layer and the solver.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "hfvc/control/actuation_map.hpp"
#include "hfvc/control/controller_config.hpp"
#include "hfvc/examples/block_tilt_task.hpp"

namespace {

using hfvc::control::ActuationMap;
using hfvc::control::HybridSetpoint;
using hfvc::control::TaskInput;
using hfvc::control::TaskOutcome;
using hfvc::examples::BlockTiltSettings;
using hfvc::examples::BlockTiltTask;
using hfvc::examples::TiltStrategy;

constexpr double kPi = 3.14159265358979323846;

/// The finger pointing down (T is W turned +90 deg about z), at @p W_p, feeling @p W_f_ext.
TaskInput input_at(const Eigen::Vector3d& W_p, const Eigen::Vector3d& W_f_ext, double t) {
  TaskInput in;
  in.W_T_tool.linear() = Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitZ()).matrix();
  in.W_T_tool.translation() = W_p;
  in.T_w_ext.head<3>() = in.W_T_tool.linear().transpose() * W_f_ext;
  in.time_s = t;
  return in;
}

/// The finger centre on the modeled block tilted by @p tilt (hand point 0.1 L inside the pivot).
Eigen::Vector3d finger_at(const BlockTiltSettings& s, double tilt) {
  const Eigen::Vector3d O_p(-0.1 * s.edge_m, 0, s.edge_m + s.finger_radius_m);
  return s.W_p_pivot + Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) * O_p;
}

TEST(BlockTiltSettings, ParsesKeysAndNamesBadOnes) {
  const BlockTiltSettings s = hfvc::examples::block_tilt_settings(
      {{"strategy", "velocity"}, {"edge_m", "0.08"}, {"pivot_x_m", "0.4"}});
  EXPECT_EQ(s.strategy, TiltStrategy::kVelocity);
  EXPECT_DOUBLE_EQ(s.edge_m, 0.08);
  EXPECT_DOUBLE_EQ(s.W_p_pivot.x(), 0.4);
  const auto message = [](const hfvc::control::TaskParameters& p) {
    try {
      hfvc::examples::block_tilt_settings(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"strategy", "admittance"}}).find("strategy"), std::string::npos);
  EXPECT_NE(message({{"edge", "0.08"}}).find("unknown key 'edge'"), std::string::npos);
  EXPECT_NE(message({{"mass_kg", "heavy"}}).find("mass_kg"), std::string::npos);
  EXPECT_NE(message({{"mass_kg", "-1"}}).find("mass_kg"), std::string::npos);
  EXPECT_NE(message({{"rate_rad_s", "0.4x"}}).find("rate_rad_s"), std::string::npos);
}

TEST(BlockTiltTask, EstimatesTheTiltFromTheFingerOnTheArc) {
  const BlockTiltSettings s;
  for (double deg : {0.0, 10.0, 45.0, 80.0, 90.0}) {
    const double tilt = deg * kPi / 180;
    EXPECT_NEAR(hfvc::examples::estimate_tilt(s.W_p_pivot, finger_at(s, 0), finger_at(s, tilt)),
                tilt, 1e-12);
  }
}

TEST(BlockTiltTask, EstimatesTheTiltOfASlidingFingerFromTheFacePlane) {
  const BlockTiltSettings s;
  const double O_h = s.edge_m + s.finger_radius_m;
  for (double deg : {50.0, 60.0, 75.0, 90.0}) {
    for (double d : {0.0, 0.2 * s.edge_m, 0.7 * s.edge_m}) {
      const double tilt = deg * kPi / 180;
      const Eigen::Vector3d W_p =
          s.W_p_pivot + Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) *
                            Eigen::Vector3d(-d, 0, O_h);  // d behind the edge, on the face
      // (d from |r|^2 - h^2 loses half the digits near d = 0: some 1e-8 rad there)
      EXPECT_NEAR(hfvc::examples::estimate_tilt_on_face(s.W_p_pivot, O_h, W_p), tilt, 1e-7)
          << deg << " deg, d " << d;
    }
  }
}

TEST(BlockTiltTask, ApproachesDownThenSolvesOnTheWorldLinearMap) {
  const BlockTiltSettings s;
  BlockTiltTask task(s);
  hfvc::Problem problem;
  ActuationMap map;
  HybridSetpoint sp;
  const Eigen::Vector3d above = finger_at(s, 0) + Eigen::Vector3d(0, 0, 0.005);
  ASSERT_EQ(task.plan(input_at(above, Eigen::Vector3d::Zero(), 0), problem, map, sp),
            TaskOutcome::kSetpoint);
  EXPECT_EQ(sp.n_af, 0);
  const Eigen::Matrix3d W_R_T = input_at(above, Eigen::Vector3d::Zero(), 0).W_T_tool.linear();
  EXPECT_TRUE((W_R_T * sp.T_v_set.head<3>()).isApprox(Eigen::Vector3d(0, 0, -0.01)));
  EXPECT_EQ(task.plan(input_at(above, Eigen::Vector3d::Zero(), 0.1), problem, map, sp),
            TaskOutcome::kUnchanged);

  // Touch: the block pushes up on the finger. From then on every plan is a solve.
  const Eigen::Vector3d up(0, 0, 4);
  ASSERT_EQ(task.plan(input_at(finger_at(s, 0), up, 0.5), problem, map, sp), TaskOutcome::kSolve);
  EXPECT_EQ(map.n_a(), 3);
  // As the executor does: a new solver (and no previous action) when the dimensions change, at
  // slide_start_deg, where the finger's contact turns from sticking to sliding.
  auto solver = std::make_unique<hfvc::Solver>(problem);
  hfvc::Action action = solver->make_action(), previous = action;
  int solved = 0, steps = 0;
  bool have_previous = false;
  for (double deg = 0; deg < s.target_tilt_deg - 1; deg += 2, ++steps) {
    const TaskInput in = input_at(finger_at(s, deg * kPi / 180), up, 1 + deg / 45);
    ASSERT_EQ(task.plan(in, problem, map, sp), TaskOutcome::kSolve) << deg << " deg";
    EXPECT_EQ(problem.n_sliding, deg >= s.slide_start_deg ? 1 : 0) << deg << " deg";
    if (!solver->dimensions().matches(problem)) {
      solver = std::make_unique<hfvc::Solver>(problem);
      action = solver->make_action();
      have_previous = false;
    }
    const bool ok = solver->solve(problem, action, have_previous ? &previous : nullptr) ==
                    hfvc::Status::kSolved;
    if (ok) {
      ++solved;
      previous = action;
      have_previous = true;
      EXPECT_EQ(hfvc::control::setpoint_from_action(action, map, sp),
                hfvc::control::ControlStatus::kOk)
          << deg << " deg";
    }
  }
  EXPECT_GT(solved, steps * 3 / 4);
  const TaskInput done = input_at(finger_at(s, (s.target_tilt_deg + 0.5) * kPi / 180), up, 5);
  EXPECT_EQ(task.plan(done, problem, map, sp), TaskOutcome::kFinished);
}

TEST(BlockTiltTask, VelocityStrategyFollowsThePlannedArc) {
  BlockTiltSettings s;
  s.strategy = TiltStrategy::kVelocity;
  BlockTiltTask task(s);
  hfvc::Problem problem;
  ActuationMap map;
  HybridSetpoint sp;
  const Eigen::Vector3d up(0, 0, 4);
  // Touch at t = 1 s with the finger exactly where the plan starts (pressed press_m in).
  const Eigen::Vector3d touch = finger_at(s, 0);
  ASSERT_EQ(task.plan(input_at(touch, up, 1.0), problem, map, sp), TaskOutcome::kSetpoint);
  const double t = 1.0 + 0.5;  // half a second into the tilt: the planned angle is rate * 0.5
  const double planned = s.rate_rad_s * 0.5;
  const Eigen::Vector3d O_r = touch - s.W_p_pivot - Eigen::Vector3d(0, 0, s.press_m);
  const Eigen::Vector3d on_plan =
      s.W_p_pivot + Eigen::AngleAxisd(planned, Eigen::Vector3d::UnitY()) * O_r;
  ASSERT_EQ(task.plan(input_at(on_plan, up, t), problem, map, sp), TaskOutcome::kSetpoint);
  EXPECT_EQ(sp.n_af, 0);
  const Eigen::Matrix3d W_R_T = input_at(on_plan, up, t).W_T_tool.linear();
  const Eigen::Vector3d expected =
      s.rate_rad_s * Eigen::Vector3d::UnitY().cross(on_plan - s.W_p_pivot);
  EXPECT_TRUE((W_R_T * sp.T_v_set.head<3>()).isApprox(expected, 1e-9));
}

TEST(BlockTiltTask, ForceStrategyForceControlsEveryLinearAxis) {
  BlockTiltSettings s;
  s.strategy = TiltStrategy::kForce;
  BlockTiltTask task(s);
  hfvc::Problem problem;
  ActuationMap map;
  HybridSetpoint sp;
  const Eigen::Vector3d up(0, 0, 4);
  ASSERT_EQ(task.plan(input_at(finger_at(s, 0), up, 1.0), problem, map, sp),
            TaskOutcome::kSetpoint);
  EXPECT_EQ(sp.n_af, 3);
  EXPECT_TRUE(sp.T_v_set.isZero());
  // The planned push holds the finger on the block: down, at least the minimum normal force.
  EXPECT_LT(sp.a_f_set[2], -0.99 * s.min_normal_force_n);
}

}  // namespace

namespace {

// The shipped configurations load, and their task sections build the task (a key the task does
// not know would throw here, at set-up, naming the key).
TEST(BlockTiltConfig, ShippedConfigurationsLoadAndBuildTheirTask) {
  const auto config = hfvc::control::load_controller_config(std::string(HFVC_SOURCE_DIR) +
                                                            "/examples/config/block_tilt.yaml");
  EXPECT_EQ(config.task, "block-tilt");
  EXPECT_NE(hfvc::examples::make_block_tilt_task(config.task_parameters), nullptr);
  EXPECT_NO_THROW(hfvc::control::load_controller_config(std::string(HFVC_SOURCE_DIR) +
                                                        "/examples/config/controller.yaml"));
  hfvc::control::TaskParameters unknown = config.task_parameters;
  unknown["no_such_key"] = "1";
  EXPECT_THROW(hfvc::examples::make_block_tilt_task(unknown), std::invalid_argument);
}

}  // namespace
