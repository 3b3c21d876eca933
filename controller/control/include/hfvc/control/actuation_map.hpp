/// @file
/// @brief From a solver Action to the 6-D tool-frame hybrid set-point: the map a task supplies
/// from its problem's actuated coordinates to the tool twist, and the conversion.
#pragma once

#include <Eigen/Core>

#include "hfvc/action.hpp"
#include "hfvc/control/control_status.hpp"
#include "hfvc/control/hybrid_setpoint.hpp"

namespace hfvc::control {

/// 6 x k matrix with k <= 6, stored inline.
using TwistBasis = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;

/// How a problem's actuated velocities v_a (n_a of them, n_a <= 6) drive the tool.
///
/// T_J_a (6 x n_a): the tool body twist produced by a unit of each actuated velocity. T_J_c
/// (6 x (6 - n_a)): the remaining tool twist directions, velocity-controlled at zero. Together
/// [T_J_a, T_J_c] must be orthonormal (the actuated coordinates are Cartesian velocities of the
/// tool, expressed in some rotated frame), so wrenches map with the same matrix as twists:
/// f_a = T_J_a^T T_w.
///
/// Weight: the hand's (tool's) own weight is removed by the force sensor's tool compensation. A
/// problem that models it puts it in the actuated part of F (F_a, eq. 5); the set-point is then
/// the force the hand applies to the environment, f_a + F_a, so the weight is never counted twice.
/// Give F_a here (zero if the problem's F holds no force on the hand).
struct ActuationMap {
  TwistBasis T_J_a = TwistBasis::Identity(6, 6);
  TwistBasis T_J_c = TwistBasis(6, 0);
  ActuatedVector F_a = ActuatedVector::Zero(6);  ///< actuated part of the problem's F [N, Nm]

  int n_a() const noexcept { return static_cast<int>(T_J_a.cols()); }

  /// v_a is the tool's full body twist (n_a = 6).
  static ActuationMap tool_twist() noexcept { return ActuationMap{}; }
  /// v_a is the hand's world linear velocity (n_a = 3, block tilting); the tool's rotations are
  /// velocity-controlled at zero. @param W_R_T the measured tool orientation.
  static ActuationMap world_linear(const Eigen::Matrix3d& W_R_T) noexcept;
};

/// Builds the tool-frame set-point of @p action (Hou & Mason eqs. 10-22): with
/// R_ext = blkdiag(R_a, I) and J = [T_J_a, T_J_c], T_R_a = R_ext J^T; the velocity set-point is
/// T_v_set = T_R_a^-1 [0_{n_af}; w_av; 0]; the force set-point is the first n_af entries of
/// R_a (f_a + F_a) = eta_af + (R_a F_a)[0:n_af]. The id is left to the caller.
/// @return kInvalidSetpoint when the action is not solved, its sizes disagree with the map, or the
/// map is not orthonormal. Real-time safe.
ControlStatus setpoint_from_action(const Action& action, const ActuationMap& map,
                                   HybridSetpoint& setpoint) noexcept;

}  // namespace hfvc::control
