// ControlLoop: every trip leads to its documented reaction; the step chains the stages.
#include <gtest/gtest.h>

#include "hfvc/control/control_loop.hpp"

namespace hc = hfvc::control;

namespace {

struct Loop : ::testing::Test {
  hc::ControlLoop loop;
  hc::RobotInput robot;
  hc::WrenchInput wrench;

  void SetUp() override {
    loop.configure({});
    robot.W_T_tool.translation() << 0.1, 0.3, 0.2;
    robot.tm_ms = 100;
    wrench.sequence = 1;
    ASSERT_EQ(loop.activate(robot, wrench), hc::ControlStatus::kOk);
  }
  /// Next robot cycle with a fresh wrench sample.
  const hc::StepResult& next(const hc::HybridSetpoint* sp = nullptr) {
    robot.tm_ms += 4;
    ++wrench.sequence;
    return loop.step(robot, wrench, sp);
  }
};

}  // namespace

TEST_F(Loop, HoldsThePoseFoundAtActivation) {
  for (int k = 0; k < 10; ++k) {
    const auto& r = next();
    ASSERT_EQ(r.status, hc::ControlStatus::kOk);
    ASSERT_EQ(r.trip, hc::Trip::kNone);
    ASSERT_TRUE(r.W_T_cmd.isApprox(robot.W_T_tool, 1e-12));
  }
}

TEST_F(Loop, WrenchTripIsAControlledStopThatLatches) {
  wrench.T_w_ext(2) = 80.0;
  const auto& r = next();
  EXPECT_EQ(r.status, hc::ControlStatus::kSafetyStop);
  EXPECT_EQ(r.trip, hc::Trip::kWrenchLimit);
  EXPECT_EQ(hc::reaction_of(loop.latched_trip()), hc::Reaction::kControlledStop);
  const Eigen::Isometry3d held = r.W_T_cmd;
  EXPECT_TRUE(held.isApprox(robot.W_T_tool));
  wrench.T_w_ext.setZero();
  robot.W_T_tool.translation().x() += 0.002;  // the robot drifts: the stop pose stays
  EXPECT_TRUE(next().W_T_cmd.isApprox(held));
  EXPECT_TRUE(loop.stopped());
  EXPECT_EQ(loop.trip_count(hc::Trip::kWrenchLimit), 1u);
}

TEST_F(Loop, StaleFeedbackStops) {
  robot.tm_ms += 40;  // ten robot cycles without a datagram
  EXPECT_EQ(next().trip, hc::Trip::kFeedbackStale);
  EXPECT_TRUE(loop.stopped());
  EXPECT_GE(loop.missed_cycles(), 9u);
}

TEST_F(Loop, StaleWrenchStops) {
  for (int k = 0; k < 5; ++k) {
    robot.tm_ms += 4;
    ASSERT_EQ(loop.step(robot, wrench, nullptr).trip, hc::Trip::kNone) << k;
  }
  robot.tm_ms += 4;
  EXPECT_EQ(loop.step(robot, wrench, nullptr).trip, hc::Trip::kWrenchStale);
  EXPECT_TRUE(loop.stopped());
}

TEST_F(Loop, SensorFaultAndSessionEndStop) {
  wrench.ok = false;
  EXPECT_EQ(next().trip, hc::Trip::kSensorFault);
  EXPECT_TRUE(loop.stopped());
  ASSERT_EQ(loop.activate(robot, wrench = hc::WrenchInput{}), hc::ControlStatus::kOk);
  robot.session_ok = false;
  EXPECT_EQ(next().trip, hc::Trip::kSessionEnded);
  EXPECT_STREQ(loop.stop_reason(), hc::reason_of(hc::Trip::kSessionEnded));
}

TEST_F(Loop, NonFiniteInputAborts) {
  robot.W_T_tool.translation().y() = std::nan("");
  const auto& r = next();
  EXPECT_EQ(r.trip, hc::Trip::kNonFinite);
  EXPECT_EQ(hc::reaction_of(loop.latched_trip()), hc::Reaction::kAbort);
  EXPECT_TRUE(hc::is_finite(r.W_T_cmd));
}

TEST_F(Loop, MeasuredPoseOutsideTheBoxStops) {
  robot.W_T_tool.translation().z() = -0.01;
  EXPECT_EQ(next().trip, hc::Trip::kWorkspaceFeedback);
  EXPECT_TRUE(loop.stopped());
}

TEST_F(Loop, CommandLeavingTheBoxIsHeld) {
  robot.W_T_tool.translation().z() = 0.7999;  // the default box ends at z = 0.8 m
  ASSERT_EQ(loop.activate(robot, wrench), hc::ControlStatus::kOk);
  hc::HybridSetpoint up;
  up.T_v_set << 0, 0, 0.2, 0, 0, 0;  // straight up, through the top of the box
  next(&up);
  const auto& r = next();
  EXPECT_TRUE(r.trip_mask & (1u << static_cast<unsigned>(hc::Trip::kWorkspaceCommand)));
  EXPECT_LE(r.W_T_cmd.translation().z(), 0.8);
  EXPECT_FALSE(loop.stopped());
}

TEST_F(Loop, FastSetpointIsLimited) {
  hc::HybridSetpoint fast;
  fast.T_v_set << 1.0, 0, 0, 0, 0, 0;  // 1 m/s, limit 0.25 m/s
  const Eigen::Vector3d p0 = robot.W_T_tool.translation();
  const auto& r = next(&fast);
  EXPECT_TRUE(r.trip_mask & (1u << static_cast<unsigned>(hc::Trip::kLinearVelocity)));
  EXPECT_NEAR((r.W_T_cmd.translation() - p0).norm(), 0.25 * 0.004, 1e-12);
}

TEST_F(Loop, ForceSetpointIsRateLimitedAndRefusedWithoutSensor) {
  hc::HybridSetpoint push;
  push.n_af = 1;
  push.a_f_set(0) = 20.0;
  next(&push);
  EXPECT_NEAR(loop.law().setpoint().a_f_set(0), 200.0 * 0.004, 1e-12);
  hc::ControlLoopSettings no_sensor;
  no_sensor.use_wrench = false;
  loop.configure(no_sensor);
  loop.activate(robot, wrench);
  EXPECT_TRUE(next(&push).setpoint_rejected);
  EXPECT_EQ(loop.law().setpoint().n_af, 0);
}
