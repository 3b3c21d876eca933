/// @file
/// @brief Checks of the guarantees 1-4 of a solved action (problem-format.md), computed afresh
/// with SVDs, independently of the solver's own linear algebra.
///
/// Every check uses the spec's tolerance, 1e-6 x max(1, the largest magnitude among the numbers
/// of that check), and returns a gtest AssertionResult whose message says what failed:
/// `EXPECT_TRUE(satisfies_newton(problem, action)) << draw.describe();`
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "hfvc/action.hpp"
#include "hfvc/problem.hpp"

namespace hfvc::test {

/// The spec's relative tolerance.
inline constexpr double kSpecTolerance = 1e-6;
/// Relative singular-value threshold of the rank and null-space decisions in these checks.
inline constexpr double kRankThreshold = 1e-9;

namespace guarantees_detail {

inline double max_abs(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff();
}
inline double tol(std::initializer_list<double> magnitudes) {
  return kSpecTolerance * std::max(1.0, std::max(magnitudes));
}
/// Copy of @p M with its non-zero rows scaled to unit length (rank decisions ignore row units).
inline Eigen::MatrixXd unit_rows(Eigen::MatrixXd M) {
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const double norm = M.row(i).norm();
    if (norm > 0.0) M.row(i) /= norm;
  }
  return M;
}
inline int rank_of(const Eigen::MatrixXd& M) {
  if (M.rows() == 0 || M.cols() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(unit_rows(M));
  svd.setThreshold(kRankThreshold);
  return static_cast<int>(svd.rank());
}
/// Orthonormal basis of null(M) (M.cols() x dim); the identity for a matrix without rows.
inline Eigen::MatrixXd null_basis(const Eigen::MatrixXd& M) {
  if (M.rows() == 0 || M.cols() == 0) return Eigen::MatrixXd::Identity(M.cols(), M.cols());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(unit_rows(M), Eigen::ComputeFullV);
  svd.setThreshold(kRankThreshold);
  const Eigen::Index r = svd.rank();
  return svd.matrixV().rightCols(M.cols() - r);
}
inline Eigen::MatrixXd N_of(const Problem& p) {
  return p.N_all.topRows(p.n_lambda);
}
inline Eigen::VectorXd stacked(const Action& a) {
  Eigen::VectorXd z(a.lambda.size() + a.f.size());
  z << a.lambda, a.f;
  return z;
}
inline ::testing::AssertionResult sizes_fit(const Problem& p, const Action& a) {
  if (a.R_a.rows() != p.n_a || a.R_a.cols() != p.n_a || a.n_av + a.n_af != p.n_a || a.n_av < 0 ||
      a.n_af < 0 || a.w_av.size() != a.n_av || a.eta_af.size() != a.n_af ||
      a.lambda.size() != p.n_contact() || a.f.size() != p.n())
    return ::testing::AssertionFailure()
           << "action sizes do not fit the problem: R_a " << a.R_a.rows() << "x" << a.R_a.cols()
           << ", n_av " << a.n_av << ", n_af " << a.n_af << ", w_av " << a.w_av.size()
           << ", eta_af " << a.eta_af.size() << ", lambda " << a.lambda.size() << ", f "
           << a.f.size() << " (n_a " << p.n_a << ", n_contact " << p.n_contact() << ", n " << p.n()
           << ")";
  return ::testing::AssertionSuccess();
}

}  // namespace guarantees_detail

/// n_av = rank([N; G]) - rank(N) (eq. 10), and the R_a invariants: force rows orthonormal and
/// orthogonal to the unit velocity rows, R_a invertible.
inline ::testing::AssertionResult has_valid_directions(const Problem& p, const Action& a) {
  namespace g = guarantees_detail;
  if (auto fit = g::sizes_fit(p, a); !fit) return fit;
  Eigen::MatrixXd NG(p.n_lambda + p.n_G(), p.n());
  NG << g::N_of(p), p.G;
  const int n_av = g::rank_of(NG) - g::rank_of(g::N_of(p));
  if (a.n_av != n_av)
    return ::testing::AssertionFailure() << "n_av is " << a.n_av << ", eq. 10 gives " << n_av;
  const Eigen::MatrixXd R_f = a.R_a.topRows(a.n_af), R_v = a.R_a.bottomRows(a.n_av);
  const double orthonormal =
      g::max_abs(R_f * R_f.transpose() - Eigen::MatrixXd::Identity(a.n_af, a.n_af));
  const double crossed = g::max_abs(R_f * R_v.transpose());
  const double unit = a.n_av == 0 ? 0.0 : (R_v.rowwise().norm().array() - 1.0).abs().maxCoeff();
  if (orthonormal > kSpecTolerance || crossed > kSpecTolerance || unit > kSpecTolerance)
    return ::testing::AssertionFailure()
           << "R_a rows: |R_f R_f^T - I| = " << orthonormal << ", |R_f R_v^T| = " << crossed
           << ", | |r_v| - 1 | = " << unit;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(a.R_a).singularValues();
  if (!(sv(sv.size() - 1) > kSpecTolerance))
    return ::testing::AssertionFailure()
           << "R_a is singular: smallest singular value " << sv(sv.size() - 1);
  return ::testing::AssertionSuccess();
}

/// Guarantee 1, Sol(N & C) = Sol(N & G) (eq. 11): some v has N v = 0 and C v = w_av, it has
/// G v = b_G, and null([N; C]) lies inside null(G).
inline ::testing::AssertionResult satisfies_velocity_goal(const Problem& p, const Action& a) {
  namespace g = guarantees_detail;
  if (auto fit = g::sizes_fit(p, a); !fit) return fit;
  const Eigen::MatrixXd C = a.C();
  Eigen::MatrixXd NC(p.n_lambda + a.n_av, p.n());
  NC << g::N_of(p), C;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(NC.rows());
  rhs.tail(a.n_av) = a.w_av;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(p.n());
  if (NC.rows() > 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(NC, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(kRankThreshold);
    v = svd.solve(rhs);
    const double residual = g::max_abs(NC * v - rhs);
    if (residual > g::tol({g::max_abs(NC), g::max_abs(rhs), g::max_abs(v)}))
      return ::testing::AssertionFailure()
             << "no v with N v = 0 and C v = w_av: least-squares residual " << residual;
  }
  const double goal = g::max_abs(p.G * v - p.b_G);
  if (goal > g::tol({g::max_abs(p.G), g::max_abs(v), g::max_abs(p.b_G)}))
    return ::testing::AssertionFailure()
           << "a v in Sol(N & C) misses the goal: |G v - b_G| = " << goal;
  const double leak = g::max_abs(p.G * g::null_basis(NC));
  if (leak > g::tol({g::max_abs(p.G)}))
    return ::testing::AssertionFailure() << "null([N; C]) is not inside null(G): |G Z| = " << leak;
  return ::testing::AssertionSuccess();
}

/// Guarantee 2: N_all^T lambda + f + F = 0, f_u = 0 and (R_a f_a)[0:n_af] = eta_af.
inline ::testing::AssertionResult satisfies_newton(const Problem& p, const Action& a) {
  namespace g = guarantees_detail;
  if (auto fit = g::sizes_fit(p, a); !fit) return fit;
  const double t =
      g::tol({g::max_abs(p.N_all), g::max_abs(a.lambda), g::max_abs(a.f), g::max_abs(p.F)});
  const double newton = g::max_abs(p.N_all.transpose() * a.lambda + a.f + p.F);
  if (newton > t) return ::testing::AssertionFailure() << "Newton residual " << newton;
  const double f_u = g::max_abs(a.f.head(p.n_u));
  if (f_u > t) return ::testing::AssertionFailure() << "|f_u| = " << f_u << ", expected 0";
  const Eigen::VectorXd eta = a.R_a * a.f.tail(p.n_a);
  const double eta_af = g::max_abs(eta.head(a.n_af) - a.eta_af);
  if (eta_af > g::tol({g::max_abs(a.R_a), g::max_abs(a.f), g::max_abs(a.eta_af)}))
    return ::testing::AssertionFailure() << "|(R_a f_a)[0:n_af] - eta_af| = " << eta_af;
  return ::testing::AssertionSuccess();
}

/// Guarantee 3: A [lambda; f] <= b_A and Aeq [lambda; f] = beq.
inline ::testing::AssertionResult satisfies_guards(const Problem& p, const Action& a) {
  namespace g = guarantees_detail;
  if (auto fit = g::sizes_fit(p, a); !fit) return fit;
  const Eigen::VectorXd z = g::stacked(a);
  if (p.m() > 0) {
    Eigen::Index worst = 0;
    const double excess = (p.A * z - p.b_A).maxCoeff(&worst);
    if (excess > g::tol({g::max_abs(p.A), g::max_abs(z), g::max_abs(p.b_A)}))
      return ::testing::AssertionFailure() << "guard " << worst << " violated by " << excess;
  }
  if (p.m_eq() > 0) {
    const double residual = g::max_abs(p.Aeq * z - p.beq);
    if (residual > g::tol({g::max_abs(p.Aeq), g::max_abs(z), g::max_abs(p.beq)}))
      return ::testing::AssertionFailure() << "equality guard residual " << residual;
  }
  return ::testing::AssertionSuccess();
}

/// Guarantee 4, first half: for the action's eta_af, x_free = [lambda; eta_u; eta_av] is the
/// minimum-norm solution of the authors' M_newton system, i.e. orthogonal to null(M_free) (its
/// KKT condition, given that guarantee 2 and 3 hold). M_newton is rebuilt here from the problem:
/// [0, H T^-1; T N_all^T, I_n; Aeq_lambda, Aeq_f T^-1] over [lambda; eta].
inline ::testing::AssertionResult has_min_norm_free_forces(const Problem& p, const Action& a) {
  namespace g = guarantees_detail;
  if (auto fit = g::sizes_fit(p, a); !fit) return fit;
  const Eigen::Index n_c = p.n_contact(), n = p.n(), n_u = p.n_u;
  Eigen::MatrixXd T_inv = Eigen::MatrixXd::Identity(n, n), T = T_inv;
  T.bottomRightCorner(p.n_a, p.n_a) = a.R_a;
  T_inv.bottomRightCorner(p.n_a, p.n_a) = Eigen::MatrixXd(a.R_a).inverse();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n_u + n + p.m_eq(), n_c + n);
  M.block(0, n_c, n_u, n) = T_inv.topRows(n_u);
  M.block(n_u, 0, n, n_c) = T * p.N_all.transpose();
  M.block(n_u, n_c, n, n).setIdentity();
  M.block(n_u + n, 0, p.m_eq(), n_c) = p.Aeq.leftCols(n_c);
  M.block(n_u + n, n_c, p.m_eq(), n) = p.Aeq.rightCols(n) * T_inv;
  const Eigen::VectorXd eta = T * a.f;
  std::vector<Eigen::Index> free;
  for (Eigen::Index j = 0; j < n_c + n_u; ++j) free.push_back(j);
  for (Eigen::Index j = 0; j < a.n_av; ++j) free.push_back(n_c + n_u + a.n_af + j);
  Eigen::MatrixXd M_free(M.rows(), static_cast<Eigen::Index>(free.size()));
  Eigen::VectorXd x_free(M_free.cols());
  for (std::size_t k = 0; k < free.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    M_free.col(c) = M.col(free[k]);
    x_free(c) = free[k] < n_c ? a.lambda(free[k]) : eta(free[k] - n_c);
  }
  const double off = g::max_abs(g::null_basis(M_free).transpose() * x_free);
  if (off > g::tol({g::max_abs(x_free)}))
    return ::testing::AssertionFailure()
           << "the free forces are not the minimum-norm ones for this eta_af: their component "
              "in null(M_free) is "
           << off;
  return ::testing::AssertionSuccess();
}

/// Guarantee 4, second half, against an independent optimum: ||eta_af|| is not above
/// @p reference_norm (the smallest ||eta_af|| another solver found for the same R_a).
inline ::testing::AssertionResult has_no_larger_force(const Action& a, double reference_norm) {
  const double norm = a.eta_af.norm();
  if (norm > reference_norm + kSpecTolerance * std::max(1.0, reference_norm))
    return ::testing::AssertionFailure()
           << "||eta_af|| = " << norm << " exceeds the reference optimum " << reference_norm;
  return ::testing::AssertionSuccess();
}

/// The eq. 15 cost, basis-free: sum_{i != j} |c_i . c_j| - sum_i ||U^T c_i|| with U an
/// orthonormal basis of null(N), recomputed and compared with action.cost.
inline ::testing::AssertionResult has_eq15_cost(const Problem& p, const Action& a) {
  namespace g = guarantees_detail;
  if (auto fit = g::sizes_fit(p, a); !fit) return fit;
  const Eigen::MatrixXd C = a.C();
  const Eigen::MatrixXd U = g::null_basis(g::N_of(p));
  double cost = 0.0;
  for (Eigen::Index i = 0; i < C.rows(); ++i) {
    for (Eigen::Index j = 0; j < C.rows(); ++j)
      if (i != j) cost += std::abs(C.row(i).dot(C.row(j)));
    cost -= (U.transpose() * C.row(i).transpose()).norm();
  }
  if (std::abs(cost - a.cost) > g::tol({std::abs(cost)}))
    return ::testing::AssertionFailure()
           << "action.cost " << a.cost << ", eq. 15 recomputed gives " << cost;
  return ::testing::AssertionSuccess();
}

/// Everything a solved action promises, short of the optimality of ||eta_af|| (which needs a
/// reference: has_no_larger_force()).
inline ::testing::AssertionResult satisfies_guarantees(const Problem& p, const Action& a) {
  for (auto check : {has_valid_directions, satisfies_velocity_goal, satisfies_newton,
                     satisfies_guards, has_min_norm_free_forces, has_eq15_cost}) {
    auto r = check(p, a);
    if (!r) return r;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace hfvc::test
