#include "hfvc/ipopt_force_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ipopt_qp.hpp"

namespace hfvc {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using ipopt_detail::IpoptQp;
using ipopt_detail::IpoptQpResult;
using ipopt_detail::kInfinity;

/// Rows whose norm is at most this times the largest row norm count as all-zero.
constexpr double kZeroRowRatio = 1e-14;

double max_abs(const MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff();
}

/// The spec's tolerance: acceptance * max(1, largest magnitude among the numbers of a check).
double tolerance(double acceptance, std::initializer_list<double> magnitudes) {
  return acceptance * std::max(1.0, std::max(magnitudes));
}

/// Scales the rows of [M, b] to unit length in M. Returns the indices of the rows that are not
/// all-zero; the all-zero rows are left as they are.
std::vector<Index> normalize_rows(MatrixXd& M, VectorXd& b) {
  const VectorXd norms = M.rowwise().norm();
  const double largest = norms.size() == 0 ? 0.0 : norms.maxCoeff();
  std::vector<Index> nonzero;
  for (Index i = 0; i < M.rows(); ++i) {
    if (norms(i) <= kZeroRowRatio * largest || norms(i) == 0.0) continue;
    M.row(i) /= norms(i);
    b(i) /= norms(i);
    nonzero.push_back(i);
  }
  return nonzero;
}

/// The rows of M (unit rows) that a column-pivoted QR of M^T keeps as linearly independent.
std::vector<Index> independent_rows(const MatrixXd& M, double rank_tolerance) {
  if (M.rows() == 0 || M.cols() == 0) return {};
  MatrixXd unit = M;
  for (Index i = 0; i < unit.rows(); ++i) {
    const double norm = unit.row(i).norm();
    if (norm > 0.0) unit.row(i) /= norm;
  }
  Eigen::ColPivHouseholderQR<MatrixXd> qr(unit.transpose());
  qr.setThreshold(rank_tolerance);
  std::vector<Index> rows;
  for (Index k = 0; k < qr.rank(); ++k) rows.push_back(qr.colsPermutation().indices()(k));
  std::sort(rows.begin(), rows.end());
  return rows;
}

MatrixXd select_rows(const MatrixXd& M, const std::vector<Index>& rows) {
  MatrixXd out(static_cast<Index>(rows.size()), M.cols());
  for (std::size_t k = 0; k < rows.size(); ++k) out.row(static_cast<Index>(k)) = M.row(rows[k]);
  return out;
}
VectorXd select(const VectorXd& v, const std::vector<Index>& rows) {
  VectorXd out(static_cast<Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) out(static_cast<Index>(k)) = v(rows[k]);
  return out;
}
MatrixXd select_cols(const MatrixXd& M, const std::vector<Index>& cols) {
  MatrixXd out(M.rows(), static_cast<Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) out.col(static_cast<Index>(k)) = M.col(cols[k]);
  return out;
}

/// Algorithm 2 in the authors' variables, before it is handed to Ipopt. Everything is over
/// y = [lambda; eta] (n_contact + n) or over x = [x_free; mu; eta_af] (+ t for the margin).
struct Formulation {
  MatrixXd T_inv;                  ///< n x n, diag(I, R_a^-1)
  MatrixXd M;                      ///< independent unit rows of M_newton over y
  VectorXd b;                      ///< their right-hand sides
  MatrixXd M_mu;                   ///< independent rows of M_free (one multiplier each)
  MatrixXd guards;                 ///< unit guard rows over y
  VectorXd b_guards;               ///< their bounds
  std::vector<Index> free_cols;    ///< columns of y that are x_free = [lambda; eta_u; eta_av]
  std::vector<Index> eta_af_cols;  ///< columns of y that are eta_af
  std::string infeasible;          ///< non-empty: the problem is infeasible before any QP, why
};

Formulation formulate(const Problem& p, const Action& a, double rank_tolerance, double acceptance) {
  const Index n_c = p.n_contact(), n_u = p.n_u, n = p.n(), m_eq = p.m_eq();
  Formulation fm;
  Eigen::FullPivLU<MatrixXd> lu(a.R_a);
  fm.T_inv = MatrixXd::Identity(n, n);
  fm.T_inv.bottomRightCorner(p.n_a, p.n_a) = lu.inverse();
  MatrixXd T = MatrixXd::Identity(n, n);
  T.bottomRightCorner(p.n_a, p.n_a) = a.R_a;

  // M_newton [lambda; eta] = b_newton: f_u = 0, T (N_all^T lambda + F) + eta = 0, Aeq [lambda; f].
  MatrixXd M = MatrixXd::Zero(n_u + n + m_eq, n_c + n);
  VectorXd b = VectorXd::Zero(M.rows());
  M.block(0, n_c, n_u, n) = fm.T_inv.topRows(n_u);
  M.block(n_u, 0, n, n_c) = T * p.N_all.transpose();
  M.block(n_u, n_c, n, n).setIdentity();
  b.segment(n_u, n) = -T * p.F;
  M.block(n_u + n, 0, m_eq, n_c) = p.Aeq.leftCols(n_c);
  M.block(n_u + n, n_c, m_eq, n) = p.Aeq.rightCols(n) * fm.T_inv;
  b.tail(m_eq) = p.beq;
  const double b_scale = tolerance(acceptance, {max_abs(b)});
  std::vector<Index> nonzero = normalize_rows(M, b);
  for (Index i = 0, k = 0; i < M.rows(); ++i) {
    if (k < static_cast<Index>(nonzero.size()) && nonzero[k] == i) {
      ++k;
    } else if (std::abs(b(i)) > b_scale) {
      fm.infeasible = "equality guard " + std::to_string(i - n_u - n) +
                      " has an all-zero row but beq = " + std::to_string(b(i));
      return fm;
    }
  }
  const MatrixXd M_nonzero = select_rows(M, nonzero);
  const VectorXd b_nonzero = select(b, nonzero);
  const std::vector<Index> kept = independent_rows(M_nonzero, rank_tolerance);
  fm.M = select_rows(M_nonzero, kept);
  fm.b = select(b_nonzero, kept);
  // The dropped rows are combinations of the kept ones: they must agree on the right-hand side.
  const VectorXd y0 = fm.M.completeOrthogonalDecomposition().solve(fm.b);
  const double inconsistency =
      M_nonzero.rows() == 0 ? 0.0 : (M_nonzero * y0 - b_nonzero).cwiseAbs().maxCoeff();
  if (inconsistency > b_scale) {
    fm.infeasible = "Newton's law with f_u = 0 and the equality guards has no solution (residual " +
                    std::to_string(inconsistency) + ")";
    return fm;
  }

  for (Index j = 0; j < n_c + n_u; ++j) fm.free_cols.push_back(j);
  for (Index j = 0; j < a.n_af; ++j) fm.eta_af_cols.push_back(n_c + n_u + j);
  for (Index j = 0; j < a.n_av; ++j) fm.free_cols.push_back(n_c + n_u + a.n_af + j);
  const MatrixXd M_free = select_cols(fm.M, fm.free_cols);
  fm.M_mu = select_rows(M_free, independent_rows(M_free, rank_tolerance));

  // Guards A [lambda; f] <= b_A over y, with f = T^-1 eta.
  MatrixXd guards(p.m(), n_c + n);
  guards << p.A.leftCols(n_c), p.A.rightCols(n) * fm.T_inv;
  VectorXd b_guards = p.b_A;
  const std::vector<Index> active = normalize_rows(guards, b_guards);
  for (Index i = 0, k = 0; i < guards.rows(); ++i) {
    if (k < static_cast<Index>(active.size()) && active[k] == i) {
      ++k;
    } else if (b_guards(i) < -tolerance(acceptance, {std::abs(b_guards(i))})) {
      fm.infeasible = "guard " + std::to_string(i) +
                      " has an all-zero row but b_A = " + std::to_string(b_guards(i)) + " < 0";
      return fm;
    }
  }
  fm.guards = select_rows(guards, active);
  fm.b_guards = select(b_guards, active);
  return fm;
}

/// The Ipopt QP of a formulation: x = [x_free; mu; eta_af] and, with a margin, t last.
IpoptQp to_qp(const Formulation& fm, bool with_margin) {
  const Index n_free = static_cast<Index>(fm.free_cols.size());
  const Index n_mu = fm.M_mu.rows();
  const Index n_af = static_cast<Index>(fm.eta_af_cols.size());
  const Index n_x = n_free + n_mu + n_af + (with_margin ? 1 : 0);
  const Index n_eq = n_free + fm.M.rows(), m_in = fm.guards.rows();
  IpoptQp qp;
  qp.q = VectorXd::Zero(n_x);
  qp.q.segment(n_free + n_mu, n_af).setOnes();
  qp.c = VectorXd::Zero(n_x);
  qp.x_l = VectorXd::Constant(n_x, -kInfinity);
  qp.x_u = VectorXd::Constant(n_x, kInfinity);
  qp.J = MatrixXd::Zero(n_eq + m_in, n_x);
  // Stationarity of min ||x_free||^2: 2 x_free + M_mu^T mu = 0.
  qp.J.block(0, 0, n_free, n_free) = 2.0 * MatrixXd::Identity(n_free, n_free);
  qp.J.block(0, n_free, n_free, n_mu) = fm.M_mu.transpose();
  // Newton: M_free x_free + M_eta_af eta_af = b_newton.
  qp.J.block(n_free, 0, fm.M.rows(), n_free) = select_cols(fm.M, fm.free_cols);
  qp.J.block(n_free, n_free + n_mu, fm.M.rows(), n_af) = select_cols(fm.M, fm.eta_af_cols);
  // Guards (and the margin t: unit row . y + t <= b).
  qp.J.block(n_eq, 0, m_in, n_free) = select_cols(fm.guards, fm.free_cols);
  qp.J.block(n_eq, n_free + n_mu, m_in, n_af) = select_cols(fm.guards, fm.eta_af_cols);
  if (with_margin) qp.J.block(n_eq, n_x - 1, m_in, 1).setOnes();
  qp.g_l.resize(n_eq + m_in);
  qp.g_u.resize(n_eq + m_in);
  qp.g_l << VectorXd::Zero(n_free), fm.b, VectorXd::Constant(m_in, -kInfinity);
  qp.g_u << VectorXd::Zero(n_free), fm.b, fm.b_guards;
  return qp;
}

/// The phase-1 LP of @p qp: one slack s_i >= 0 per inequality row, min sum(s) subject to the
/// equality rows and J_i x - s_i <= g_u_i. Variables [x; s].
IpoptQp phase_one(const IpoptQp& qp, Index m_in) {
  const Index n_x = qp.q.size(), m = qp.J.rows();
  IpoptQp lp;
  lp.q = VectorXd::Zero(n_x + m_in);
  lp.c = VectorXd::Zero(n_x + m_in);
  lp.c.tail(m_in).setOnes();
  lp.x_l.resize(n_x + m_in);
  lp.x_l << qp.x_l, VectorXd::Zero(m_in);
  lp.x_u = VectorXd::Constant(n_x + m_in, kInfinity);
  lp.x_u.head(n_x) = qp.x_u;
  lp.J = MatrixXd::Zero(m, n_x + m_in);
  lp.J.leftCols(n_x) = qp.J;
  lp.J.bottomRightCorner(m_in, m_in) = -MatrixXd::Identity(m_in, m_in);
  lp.g_l = qp.g_l;
  lp.g_u = qp.g_u;
  return lp;
}

/// [lambda; eta] from Ipopt's x.
VectorXd to_y(const Formulation& fm, const VectorXd& x) {
  const Index n_free = static_cast<Index>(fm.free_cols.size());
  VectorXd y(fm.M.cols());
  for (Index k = 0; k < n_free; ++k) y(fm.free_cols[k]) = x(k);
  const Index eta0 = n_free + fm.M_mu.rows();
  for (std::size_t k = 0; k < fm.eta_af_cols.size(); ++k)
    y(fm.eta_af_cols[k]) = x(eta0 + static_cast<Index>(k));
  return y;
}

/// Residuals of (lambda, f) against the problem, as in Info.
struct Residuals {
  double newton = 0, f_u = 0, guard = 0, equality = 0;
  double min_slack = std::numeric_limits<double>::infinity();
  bool acceptable = false;  ///< every check within the spec's tolerance
};

Residuals residuals(const Problem& p, const VectorXd& lambda, const VectorXd& f,
                    double acceptance) {
  Residuals r;
  VectorXd z(p.n_force());
  z << lambda, f;
  const VectorXd newton = p.N_all.transpose() * lambda + f + p.F;
  r.newton = max_abs(newton);
  r.f_u = max_abs(f.head(p.n_u));
  const double newton_tol =
      tolerance(acceptance, {max_abs(p.N_all), max_abs(lambda), max_abs(f), max_abs(p.F)});
  bool ok = r.newton <= newton_tol && r.f_u <= newton_tol;
  if (p.m() > 0) {
    const VectorXd excess = p.A * z - p.b_A;
    r.guard = std::max(0.0, excess.maxCoeff());
    ok = ok && r.guard <= tolerance(acceptance, {max_abs(p.A), max_abs(z), max_abs(p.b_A)});
    const VectorXd norms = p.A.rowwise().norm();
    for (Index i = 0; i < p.m(); ++i)
      if (norms(i) > 0.0) r.min_slack = std::min(r.min_slack, -excess(i) / norms(i));
  }
  if (p.m_eq() > 0) {
    r.equality = max_abs(p.Aeq * z - p.beq);
    ok = ok && r.equality <= tolerance(acceptance, {max_abs(p.Aeq), max_abs(z), max_abs(p.beq)});
  }
  r.acceptable = ok;
  return r;
}

void check_fits(const Problem& p, const Action& a) {
  p.validate();
  const auto shape = [](Index r, Index c) { return std::to_string(r) + " x " + std::to_string(c); };
  if (a.R_a.rows() != p.n_a || a.R_a.cols() != p.n_a)
    throw std::invalid_argument("action R_a: expected shape " + shape(p.n_a, p.n_a) + ", got " +
                                shape(a.R_a.rows(), a.R_a.cols()));
  if (a.n_av < 0 || a.n_af < 0 || a.n_av + a.n_af != p.n_a)
    throw std::invalid_argument("action n_av + n_af: expected n_a = " + std::to_string(p.n_a) +
                                ", got n_av = " + std::to_string(a.n_av) +
                                ", n_af = " + std::to_string(a.n_af));
  if (!a.R_a.allFinite()) throw std::invalid_argument("action R_a: not finite");
  if (!Eigen::FullPivLU<MatrixXd>(MatrixXd(a.R_a)).isInvertible())
    throw std::invalid_argument("action R_a: singular");
}

}  // namespace

IpoptForceSolver::IpoptForceSolver(const Settings& settings, const IpoptOptions& options)
    : settings_(settings), options_(options) {
  if (!(settings.rank_tolerance > 0.0)) throw std::invalid_argument("rank_tolerance: must be > 0");
  if (settings.force_objective == ForceObjective::kMaximumMargin &&
      !(settings.max_force > 0.0 && std::isfinite(settings.max_force)))
    throw std::invalid_argument("max_force: must be a finite number > 0");
  if (!(options.tolerance > 0.0) || !(options.constraint_tolerance > 0.0) ||
      !(options.acceptance > 0.0))
    throw std::invalid_argument("IpoptOptions: tolerances must be > 0");
  if (options.max_iterations < 1) throw std::invalid_argument("IpoptOptions: max_iterations < 1");
  runner_ = std::make_unique<ipopt_detail::IpoptQpRunner>(options);
}

IpoptForceSolver::~IpoptForceSolver() = default;
IpoptForceSolver::IpoptForceSolver(IpoptForceSolver&&) noexcept = default;
IpoptForceSolver& IpoptForceSolver::operator=(IpoptForceSolver&&) noexcept = default;

Status IpoptForceSolver::solve_force(const Problem& problem, Action& action) {
  check_fits(problem, action);
  message_.clear();
  Info& info = action.info;
  info.qp_iterations = 0;
  const Formulation fm = formulate(problem, action, settings_.rank_tolerance, options_.acceptance);
  if (!fm.infeasible.empty()) {
    message_ = fm.infeasible;
    return info.status = Status::kInfeasibleForce;
  }
  const auto run = [&](const IpoptQp& qp) {
    IpoptQpResult r = runner_->solve(qp);
    info.qp_iterations += r.iterations;
    return r;
  };

  const bool margin = settings_.force_objective == ForceObjective::kMaximumMargin;
  const Index m_in = fm.guards.rows();
  IpoptQp qp = to_qp(fm, margin);
  const Index n_x = qp.q.size();
  IpoptQpResult result;
  if (margin) {
    // Stage 1: the largest margin t (negative when the guards cannot all hold); stage 2: the
    // smallest ||eta_af|| that keeps it.
    const Index n_af = static_cast<Index>(fm.eta_af_cols.size()), eta0 = n_x - 1 - n_af;
    qp.x_l.segment(eta0, n_af).setConstant(-settings_.max_force);
    qp.x_u.segment(eta0, n_af).setConstant(settings_.max_force);
    qp.x_u(n_x - 1) = settings_.max_force;
    const VectorXd q = qp.q;
    qp.q.setZero();
    qp.c(n_x - 1) = -1.0;
    result = run(qp);
    if (result.succeeded) {
      const double t = result.x(n_x - 1);
      if (t < -tolerance(options_.acceptance, {std::abs(t)})) {
        message_ = "Ipopt: no force command within max_force keeps every guard (largest margin " +
                   std::to_string(t) + ")";
        return info.status = Status::kInfeasibleForce;
      }
      qp.q = q;
      qp.c.setZero();
      qp.x_l(n_x - 1) = t - tolerance(options_.acceptance * 1e-2, {std::abs(t)});
      qp.x0 = result.x;
      result = run(qp);
    }
  } else {
    if (m_in > 0) {
      // Phase 1: the smallest total guard violation.
      result = run(phase_one(qp, m_in));
      if (result.succeeded) {
        const double violation = result.x.tail(m_in).maxCoeff();
        if (violation > tolerance(options_.acceptance, {max_abs(fm.b_guards)})) {
          message_ = "Ipopt: no force command keeps every guard (smallest violation " +
                     std::to_string(violation) + ")";
          return info.status = Status::kInfeasibleForce;
        }
        qp.x0 = result.x.head(n_x);
      }
    }
    if (m_in == 0 || result.succeeded) result = run(qp);
  }

  Residuals r;
  VectorXd lambda, f;
  if (result.x.size() == n_x) {
    const VectorXd y = to_y(fm, result.x);
    lambda = y.head(problem.n_contact());
    f = fm.T_inv * y.tail(problem.n());
    r = residuals(problem, lambda, f, options_.acceptance);
    info.newton_residual = std::max(r.newton, r.f_u);
    info.guard_violation = r.guard;
    info.equality_residual = r.equality;
    info.min_guard_slack = r.min_slack;
  }
  if (result.succeeded && r.acceptable) {
    action.lambda = lambda;
    action.f = f;
    action.eta_af = (action.R_a * f.tail(problem.n_a)).head(action.n_af);
    return info.status = Status::kSolved;
  }
  if (result.return_status == 2 /* Infeasible_Problem_Detected */ ||
      (!result.succeeded && result.x.size() == n_x && !r.acceptable)) {
    message_ = "Ipopt finds no feasible force command (" + result.status_name + ")";
    return info.status = Status::kInfeasibleForce;
  }
  message_ = result.succeeded ? "Ipopt's point misses the acceptance tolerance (Newton " +
                                    std::to_string(info.newton_residual) + ", guards " +
                                    std::to_string(info.guard_violation) + ")"
                              : "Ipopt stopped: " + result.status_name;
  return info.status = Status::kNumericalFailure;
}

}  // namespace hfvc
