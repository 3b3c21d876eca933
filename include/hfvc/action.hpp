/// @file
/// @brief The solver's output: the hybrid force-velocity action and its diagnostics.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "hfvc/dimensions.hpp"
#include "hfvc/status.hpp"

namespace hfvc {

/// Diagnostics of one solve (ProxSuite's Info). Residuals are absolute, in the problem's units.
struct Info {
  Status status = Status::kNotRun;
  int samples = 0;               ///< candidate C drawn by Algorithm 1
  int refine_iterations = 0;     ///< projected-gradient iterations, summed over refined samples
  int qp_iterations = 0;         ///< active-set iterations of Algorithm 2
  double velocity_residual = 0;  ///< max |[N; G] v* - [0; b_G]|
  double newton_residual = 0;    ///< max |N_all^T lambda + f + F|
  double guard_violation = 0;    ///< max(0, max(A [lambda; f] - b_A))
  double equality_residual = 0;  ///< max |Aeq [lambda; f] - beq|
  /// min over guard rows of (b_A - A [lambda; f]) / ||A_i|| [N]; +inf without guards
  double min_guard_slack = std::numeric_limits<double>::infinity();
  double solve_time_us = 0;  ///< wall time of the solve [us]; the one non-reproducible field
};

/// A hybrid force-velocity action (Hou & Mason, ICRA 2019, eqs. 10-22).
///
/// Invariants of a solved action: n_av + n_af = n_a; R_a (n_a x n_a) is invertible, its first n_af
/// rows (force-controlled directions) are orthonormal and orthogonal to its last n_av rows (the
/// velocity-controlled directions, unit length, not necessarily orthogonal to each other).
/// T = diag(I_{n_u}, R_a) maps generalized velocities and forces to action coordinates, eta = T f.
/// Everything is in the problem's coordinates and units. The n_a-sized members are stored inline,
/// so a solve never allocates whatever n_av turns out to be.
struct Action {
  int n_av = 0;            ///< velocity-controlled dimensions, eq. 10
  int n_af = 0;            ///< force-controlled dimensions, n_a - n_av
  ActuatedMatrix R_a;      ///< n_a x n_a, eq. 16
  ActuatedVector w_av;     ///< n_av velocity set-points, C v = w_av
  ActuatedVector eta_af;   ///< n_af force set-points, (R_a f_a)[0:n_af]
  Eigen::VectorXd lambda;  ///< n_lambda + n_sliding predicted contact forces
  Eigen::VectorXd f;       ///< n predicted generalized force, f_u = 0
  Eigen::VectorXd v_star;  ///< n, the minimum-norm v with N v = 0 and G v = b_G
  double cost = 0;         ///< the eq. 15 cost of C (problem-format.md's basis-free definition)
  Info info;

  bool solved() const noexcept { return info.status == Status::kSolved; }
  int n_a() const noexcept { return static_cast<int>(R_a.rows()); }
  int n_u() const noexcept { return static_cast<int>(f.size()) - n_a(); }

  /// The velocity command matrix C = [0, R_a(n_af:, :)] (n_av x n). Allocates: not for the loop.
  Eigen::MatrixXd C() const {
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n_av, n_u() + n_a());
    c.rightCols(n_a()) = R_a.bottomRows(n_av);
    return c;
  }
};

}  // namespace hfvc
