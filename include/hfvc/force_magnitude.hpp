/// @file
/// @brief Algorithm 2 of Hou & Mason (ICRA 2019, section IV-B): force-controlled magnitudes.
#pragma once

#include <Eigen/Core>

#include "hfvc/action.hpp"
#include "hfvc/dense_qp.hpp"
#include "hfvc/detail/pivoted_qr.hpp"
#include "hfvc/dimensions.hpp"
#include "hfvc/problem.hpp"
#include "hfvc/settings.hpp"
#include "hfvc/status.hpp"

namespace hfvc {

/// Algorithm 2: the force command eta_af for the R_a of Algorithm 1.
///
/// The authors' problem (reference: their solvehfvc QP): the smallest ||eta_af|| for which the
/// minimum-norm free forces x = [lambda; eta_av] of eqs. 20-22 keep A [lambda; f] <= b_A and
/// Aeq [lambda; f] = beq. With f = [0; f_a] (f_u = 0) Newton's law (eq. 5) gives
/// f_a = -F_a - N_a^T lambda, so every constraint is linear in x, with eta_af as a parameter:
///   N_u^T lambda = -F_u,   R_f N_a^T lambda = -R_f F_a - eta_af,
///   C_a N_a^T lambda + eta_av = -C_a F_a,   (Aeq_lambda - Aeq_fa N_a^T) lambda = beq + Aeq_fa F_a.
/// A pivoted QR of that system gives the minimum-norm x as an affine function of eta_af, plus the
/// linear conditions on eta_af under which the system is consistent; eliminating those leaves
/// eta_af = eta_0 + P z (P orthonormal, eta_0 orthogonal to it), and the guards become rows in z.
/// What remains is min 1/2 ||z||^2 over a polyhedron in at most n_af unknowns, solved by DenseQP.
/// ForceObjective::kMaximumMargin instead maximizes the smallest row-normalized guard slack t with
/// |eta_af_i| <= max_force, as the exactly regularized LP min -t + eps/2 (||z||^2 + t^2).
/// Real-time safe after construction: no allocation, no throw.
class ForceMagnitude {
 public:
  explicit ForceMagnitude(const Dimensions& dims);

  /// An Action whose buffers fit @p dims (lambda, f, v_star sized; R_a n_a x n_a).
  static Action make_action(const Dimensions& dims);

  /// Runs Algorithm 2 for the n_af and R_a in @p action; writes eta_af, lambda, f and the info
  /// residuals. Status::kInfeasibleForce when no force command keeps Newton's law and the guards.
  Status solve(const Problem& problem, const Settings& settings, Action& action) noexcept;

 private:
  using Index = Eigen::Index;
  void compute_residuals(const Problem& p, Action& action) noexcept;

  Dimensions dims_;
  Eigen::MatrixXd A_bar_;     // m x n_contact: A_lambda - A_fa N_a^T
  Eigen::VectorXd b_bar_;     // m: b_A + A_fa F_a
  Eigen::VectorXd row_norm_;  // m: ||A_i|| over [lambda; f]
  Eigen::MatrixXd Et_;        // E^T with unit columns, n_x x m_E
  Eigen::MatrixXd rhs_;       // m_E x (1 + n_a): [h_0, H], rhs(eta) = h_0 + H eta
  Eigen::MatrixXd X_;         // n_x x (1 + n_a): x(eta) = X(:, 0) + X(:, 1:) eta
  Eigen::MatrixXd cons_;      // consistency rows [c_0, C_m]: c_0 + C_m eta = 0
  Eigen::MatrixXd Ct_;        // C_m^T with unit columns, n_a x m_E
  Eigen::VectorXd c_rhs_;     // -c_0 scaled
  Eigen::MatrixXd P_;         // n_af x n_z
  Eigen::VectorXd eta0_, eta_, work_;
  Eigen::MatrixXd G_eta_;  // m x n_a
  Eigen::VectorXd g_;      // m
  Eigen::MatrixXd Gq_;     // QP rows, (m + 2 n_a + 1) x (n_a + 1)
  Eigen::VectorXd dq_, aq_, zq_;
  Eigen::VectorXd residual_;  // max(m, n, m_eq)
  detail::PivotedQR qr_E_, qr_C_;
  DenseQP qp_;
};

}  // namespace hfvc

#include "hfvc/force_magnitude.hxx"
