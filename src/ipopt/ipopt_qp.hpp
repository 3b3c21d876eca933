/// @file
/// @brief A dense convex QP with a diagonal Hessian, handed to Ipopt (private to hfvc::ipopt).
#pragma once

#include <Eigen/Core>
#include <IpIpoptApplication.hpp>
#include <string>

#include "hfvc/ipopt_force_solver.hpp"

namespace hfvc::ipopt_detail {

/// Ipopt treats bounds at or beyond 1e19 in magnitude as absent.
inline constexpr double kInfinity = 1e20;

/// min 1/2 x^T diag(q) x + c^T x  subject to  g_l <= J x <= g_u  and  x_l <= x <= x_u.
/// Use g_l = g_u for equality rows and +-kInfinity for absent bounds.
struct IpoptQp {
  Eigen::VectorXd q, c;      ///< objective, size n
  Eigen::VectorXd x_l, x_u;  ///< variable bounds, size n
  Eigen::MatrixXd J;         ///< m x n constraint rows (exact zeros are left out of the sparsity)
  Eigen::VectorXd g_l, g_u;  ///< constraint bounds, size m
  Eigen::VectorXd x0;        ///< starting point; empty: the origin (moved into the bounds)
};

/// What Ipopt returned.
struct IpoptQpResult {
  int return_status = 0;    ///< Ipopt::ApplicationReturnStatus
  std::string status_name;  ///< e.g. "Infeasible_Problem_Detected"
  bool succeeded = false;   ///< Solve_Succeeded or Solved_To_Acceptable_Level
  Eigen::VectorXd x;        ///< Ipopt's last iterate (empty when Ipopt produced none)
  int iterations = 0;
};

/// One Ipopt application, set up once (silent: no banner, no output, no options file) and run
/// on one QP after another.
class IpoptQpRunner {
 public:
  /// @throws std::runtime_error when Ipopt cannot be initialized.
  explicit IpoptQpRunner(const IpoptOptions& options);
  IpoptQpResult solve(const IpoptQp& qp);

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
};

}  // namespace hfvc::ipopt_detail
