/// @file
/// @brief The wrench the cell's force/torque sensor measures: finger contact plus tool weight,
/// expressed in the sensor frame, plus the sensor's bias (noise is added by the sensor emulator).
#pragma once

#include <Eigen/Geometry>

#include "hfvc/sim/cell/cell_settings.hpp"
#include "hfvc/sim/cell/cell_world.hpp"

namespace hfvc::sim::cell {

/// Quasi-static model of a wrist force/torque sensor carrying a tool (the finger's inertia is
/// neglected). The sensor reports the wrench the tool applies to it, i.e. what the environment
/// applies through the tool: the contact forces on the finger and the tool's weight, about the
/// sensor origin, in S (the ForceSensor contract of hfvc::ati), plus a constant bias.
class SensorWrenchModel {
 public:
  /// \param T_T_S the sensor frame in the tool frame (from the URDF: ft_sensor in finger_tip).
  SensorWrenchModel(const SensorSettings& settings, const Eigen::Isometry3d& T_T_S);

  /// [F; tau] in S [N, Nm] for the tool at W_T_T with `contact`, under gravity W_g [m/s^2].
  /// Real-time safe.
  Vector6d S_w(const FingerContact& contact, const Eigen::Isometry3d& W_T_T,
               const Eigen::Vector3d& W_g) const noexcept;

  /// As S_w() without the bias.
  Vector6d S_w_unbiased(const FingerContact& contact, const Eigen::Isometry3d& W_T_T,
                        const Eigen::Vector3d& W_g) const noexcept;

  const Eigen::Isometry3d& T_T_S() const noexcept { return T_T_S_; }

 private:
  SensorSettings settings_;
  Eigen::Isometry3d T_T_S_;
};

}  // namespace hfvc::sim::cell
