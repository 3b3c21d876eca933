#include "hfvc/sim/cell/sensor_wrench.hpp"

namespace hfvc::sim::cell {

SensorWrenchModel::SensorWrenchModel(const SensorSettings& settings, const Eigen::Isometry3d& T_T_S)
    : settings_(settings), T_T_S_(T_T_S) {}

Vector6d SensorWrenchModel::S_w_unbiased(const FingerContact& contact,
                                         const Eigen::Isometry3d& W_T_T,
                                         const Eigen::Vector3d& W_g) const noexcept {
  const Eigen::Isometry3d W_T_S = W_T_T * T_T_S_;
  const Eigen::Vector3d W_p_S = W_T_S.translation();
  const Eigen::Vector3d W_weight = settings_.tool_mass_kg * W_g;
  const Eigen::Vector3d W_p_com = W_T_T * settings_.T_p_com;
  // The contact torque is about the finger centre; move it and the weight's to the sensor origin.
  const Eigen::Vector3d W_f = contact.W_f + W_weight;
  const Eigen::Vector3d W_tau = contact.W_tau + (contact.W_p_center - W_p_S).cross(contact.W_f) +
                                (W_p_com - W_p_S).cross(W_weight);
  Vector6d S_w;
  S_w.head<3>().noalias() = W_T_S.linear().transpose() * W_f;
  S_w.tail<3>().noalias() = W_T_S.linear().transpose() * W_tau;
  return S_w;
}

Vector6d SensorWrenchModel::S_w(const FingerContact& contact, const Eigen::Isometry3d& W_T_T,
                                const Eigen::Vector3d& W_g) const noexcept {
  return S_w_unbiased(contact, W_T_T, W_g) + settings_.S_w_bias;
}

}  // namespace hfvc::sim::cell
