#include "hfvc/robot/joint_limits.hpp"

#include <cmath>

namespace hfvc::robot {

const char* to_string(LimitStatus s) noexcept {
  switch (s) {
    case LimitStatus::kWithin:
      return "within";
    case LimitStatus::kBelowLower:
      return "below_lower";
    case LimitStatus::kAboveUpper:
      return "above_upper";
    case LimitStatus::kNotFinite:
      return "not_finite";
  }
  return "unknown";
}

LimitCheck check_position_limits(const RobotModel& model, const JointVector& q,
                                 double margin) noexcept {
  for (int i = 0; i < kNumJoints; ++i) {
    const JointSpec& joint = model.joints[static_cast<std::size_t>(i)];
    if (!std::isfinite(q[i])) return {LimitStatus::kNotFinite, i};
    if (q[i] < joint.lower + margin) return {LimitStatus::kBelowLower, i};
    if (q[i] > joint.upper - margin) return {LimitStatus::kAboveUpper, i};
  }
  return {};
}

LimitCheck check_velocity_limits(const RobotModel& model, const JointVector& dq,
                                 double scale) noexcept {
  for (int i = 0; i < kNumJoints; ++i) {
    const double limit = scale * model.joints[static_cast<std::size_t>(i)].max_velocity;
    if (!std::isfinite(dq[i])) return {LimitStatus::kNotFinite, i};
    if (dq[i] < -limit) return {LimitStatus::kBelowLower, i};
    if (dq[i] > limit) return {LimitStatus::kAboveUpper, i};
  }
  return {};
}

}  // namespace hfvc::robot
