/// @file
/// @brief The small SE(3) toolkit of the admittance law (controller.md section 1): skew, SO(3)
/// exp/log, the authors' "spt" pose error, adjoints. All SI (m, rad); twists are [v; omega].
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace hfvc::control {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// [w]x, the cross-product matrix: skew(w) * x = w.cross(x).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& w) noexcept {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

/// exp([w]x): the rotation by |w| rad about w (Rodrigues). Real-time safe.
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w) noexcept {
  const double theta = w.norm();
  if (theta < 1e-12) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

/// log(R)^v: the rotation vector of R, angle in [0, pi] [rad]. Real-time safe.
inline Eigen::Vector3d so3_log(const Eigen::Matrix3d& R) noexcept {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// spt(T) = [p; log(R)^v], position plus rotation vector (the authors' SE32spt, not the se(3) log).
inline Vector6d spt(const Eigen::Isometry3d& T) noexcept {
  Vector6d s;
  s << T.translation(), so3_log(T.linear());
  return s;
}

/// The inverse of spt(): p = s[0:3], R = exp(s[3:6]).
inline Eigen::Isometry3d spt_inverse(const Vector6d& s) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = s.head<3>();
  T.linear() = so3_exp(s.tail<3>());
  return T;
}

/// Ad(A_T_B) = [[R, [p]x R], [0, R]]: maps a twist [v; w] in frame B to frame A.
inline Matrix6d adjoint(const Eigen::Isometry3d& A_T_B) noexcept {
  Matrix6d ad = Matrix6d::Zero();
  const Eigen::Matrix3d R = A_T_B.linear();
  ad.topLeftCorner<3, 3>() = R;
  ad.topRightCorner<3, 3>() = skew(A_T_B.translation()) * R;
  ad.bottomRightCorner<3, 3>() = R;
  return ad;
}

/// Distance between two rotations [rad], in [0, pi].
inline double rotation_angle(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) noexcept {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

/// True when every entry of the pose is finite.
inline bool is_finite(const Eigen::Isometry3d& T) noexcept {
  return T.matrix().allFinite();
}

}  // namespace hfvc::control
