#include "hfvc/control/actuation_map.hpp"

#include <Eigen/LU>

namespace hfvc::control {

ActuationMap ActuationMap::world_linear(const Eigen::Matrix3d& W_R_T) noexcept {
  ActuationMap map;
  map.T_J_a = TwistBasis::Zero(6, 3);
  map.T_J_a.topRows<3>() = W_R_T.transpose();
  map.T_J_c = TwistBasis::Zero(6, 3);
  map.T_J_c.bottomRows<3>().setIdentity();
  map.F_a = ActuatedVector::Zero(3);
  return map;
}

ControlStatus setpoint_from_action(const Action& action, const ActuationMap& map,
                                   HybridSetpoint& sp) noexcept {
  const int n_a = map.n_a();
  if (!action.solved() || action.n_a() != n_a || n_a < 1 || n_a > 6 ||
      map.T_J_c.cols() != 6 - n_a || map.F_a.size() != n_a || action.n_af < 0 ||
      action.n_af + action.n_av != n_a || action.w_av.size() != action.n_av ||
      action.eta_af.size() != action.n_af)
    return ControlStatus::kInvalidSetpoint;
  Matrix6d J;
  J << map.T_J_a, map.T_J_c;
  if (!J.allFinite() || !(J.transpose() * J).isIdentity(1e-6))
    return ControlStatus::kInvalidSetpoint;
  Matrix6d R_ext = Matrix6d::Identity();
  R_ext.topLeftCorner(n_a, n_a) = action.R_a;
  sp.T_R_a = R_ext * J.transpose();
  sp.n_af = action.n_af;
  const Eigen::FullPivLU<Matrix6d> lu(sp.T_R_a);
  if (!lu.isInvertible()) return ControlStatus::kInvalidSetpoint;
  Vector6d w_set = Vector6d::Zero();
  w_set.segment(action.n_af, action.n_av) = action.w_av;
  sp.T_v_set = lu.solve(w_set);
  sp.a_f_set.setZero();
  const ActuatedVector R_a_F_a = action.R_a * map.F_a;
  sp.a_f_set.head(action.n_af) = action.eta_af + R_a_F_a.head(action.n_af);
  return sp.T_v_set.allFinite() && sp.a_f_set.allFinite() ? ControlStatus::kOk
                                                          : ControlStatus::kInvalidSetpoint;
}

}  // namespace hfvc::control
