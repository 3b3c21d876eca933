#include "hfvc/nlopt_polish.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>
#include <vector>

namespace hfvc {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Relative singular-value threshold of the rank and null-space decisions (rows unit length).
constexpr double kRankThreshold = 1e-9;
/// Restarts of the local search from its best point.
constexpr int kMaxRestarts = 20;

MatrixXd unit_rows(MatrixXd M) {
  for (Index i = 0; i < M.rows(); ++i)
    if (M.row(i).norm() > 0.0) M.row(i).normalize();
  return M;
}

Index rank_of(const MatrixXd& M) {
  if (M.rows() == 0 || M.cols() == 0) return 0;
  Eigen::JacobiSVD<MatrixXd> svd(unit_rows(M));
  svd.setThreshold(kRankThreshold);
  return svd.rank();
}

/// Orthonormal basis of null(M), M.cols() x dim.
MatrixXd null_basis(const MatrixXd& M) {
  if (M.rows() == 0 || M.cols() == 0) return MatrixXd::Identity(M.cols(), M.cols());
  Eigen::JacobiSVD<MatrixXd> svd(unit_rows(M), Eigen::ComputeFullV);
  svd.setThreshold(kRankThreshold);
  return svd.matrixV().rightCols(M.cols() - svd.rank());
}

/// The eq. 15 cost of the velocity directions K (columns k_i in the basis B_c), +inf when a
/// direction vanishes or eq. 12 fails.
struct Objective {
  MatrixXd B_c;  ///< n x n_c, admissible directions
  MatrixXd U;    ///< n x dim null(N)
  MatrixXd N;    ///< n_lambda x n
  Index rank_NG = 0;
  Index n_av = 0;
  int evaluations = 0;

  MatrixXd directions(const double* k) const {
    const Eigen::Map<const MatrixXd> K(k, B_c.cols(), n_av);
    MatrixXd C = (B_c * K).transpose();  // n_av x n
    for (Index i = 0; i < n_av; ++i) {
      const double norm = C.row(i).norm();
      if (!(norm > 1e-12)) return MatrixXd();
      C.row(i) /= norm;
    }
    return C;
  }
  bool smooth = false;  ///< the squared (smooth) variant of the cost, as the authors' PGD uses

  double cost(const MatrixXd& C) const {
    if (C.rows() != n_av) return std::numeric_limits<double>::infinity();
    MatrixXd NC(N.rows() + C.rows(), C.cols());
    NC << N, C;
    if (rank_of(NC) != rank_NG) return std::numeric_limits<double>::infinity();
    double c = 0.0;
    for (Index i = 0; i < n_av; ++i) {
      for (Index j = 0; j < n_av; ++j) {
        const double d = C.row(i).dot(C.row(j));
        if (i != j) c += smooth ? d * d : std::abs(d);
      }
      const double along = (U.transpose() * C.row(i).transpose()).norm();
      c -= smooth ? along * along : along;
    }
    return c;
  }
  static double evaluate(unsigned /*n*/, const double* k, double* /*grad*/, void* data) {
    auto* self = static_cast<Objective*>(data);
    ++self->evaluations;
    const double c = self->cost(self->directions(k));
    return std::isfinite(c) ? c : std::numeric_limits<double>::max();
  }
};

}  // namespace

Status polish_velocity(const Problem& problem, Solver& solver, Action& action,
                       const PolishOptions& options, PolishReport* report) {
  if (options.max_evaluations < 1 || !(options.relative_tolerance > 0.0) ||
      !(options.initial_step > 0.0))
    throw std::invalid_argument(
        "PolishOptions: max_evaluations, relative_tolerance and "
        "initial_step must be > 0");
  PolishReport local;
  PolishReport& r = report != nullptr ? *report : local;
  r = PolishReport{};
  r.cost_before = r.cost_after = action.cost;
  if (!action.solved() || action.n_av == 0) return action.info.status;

  const Index n_u = problem.n_u, n_a = problem.n_a, n = problem.n();
  Objective obj;
  obj.N = problem.N_all.topRows(problem.n_lambda);
  MatrixXd NG(obj.N.rows() + problem.n_G(), n);
  NG << obj.N, problem.G;
  obj.rank_NG = rank_of(NG);
  obj.n_av = action.n_av;
  obj.U = null_basis(obj.N);
  // B_c: vectors of rowspace([N; G]) = null(null([N; G])^T) with zero unactuated part.
  const MatrixXd Z = null_basis(NG);
  MatrixXd M(Z.cols() + n_u, n);
  M << Z.transpose(), MatrixXd::Identity(n_u, n);
  obj.B_c = null_basis(M);

  const MatrixXd C0 = action.C();
  const MatrixXd K0 = obj.B_c.transpose() * C0.transpose();  // n_c x n_av
  std::vector<double> k(K0.data(), K0.data() + K0.size());
  const double start = obj.cost(obj.directions(k.data()));
  r.cost_before = start;
  r.cost_after = start;

  // Subplex stalls on the kinks of |c_i . c_j|, so it first descends the smooth squared cost,
  // then the eq. 15 cost, restarting from its best point while that helps. The eq. 15 cost of
  // the result is compared with the start below, so neither stage can make it worse.
  const auto descend = [&](bool smooth, std::vector<double>& x) {
    obj.smooth = smooth;
    double best = obj.cost(obj.directions(x.data()));
    for (int round = 0; round < kMaxRestarts && obj.evaluations < options.max_evaluations;
         ++round) {
      nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(x.size()));
      opt.set_min_objective(&Objective::evaluate, &obj);
      opt.set_maxeval(options.max_evaluations - obj.evaluations);
      opt.set_ftol_rel(options.relative_tolerance);
      opt.set_initial_step(options.initial_step);
      const double before = best;
      try {
        opt.optimize(x, best);
      } catch (const nlopt::roundoff_limited&) {
        // The best point so far is in x; roundoff only stopped the search early.
      }
      if (!(best < before - options.relative_tolerance * std::abs(before))) break;
    }
    obj.smooth = false;
  };
  std::vector<double> k_smooth = k;
  descend(true, k_smooth);
  if (obj.cost(obj.directions(k_smooth.data())) < start) k = k_smooth;
  descend(false, k);
  r.evaluations = obj.evaluations;
  const MatrixXd C = obj.directions(k.data());
  const double best = obj.cost(C);
  if (!(best < start - 1e-12)) return action.info.status;

  // The new R_a: velocity rows C_a, force rows an orthonormal basis of their complement.
  const MatrixXd C_a = C.rightCols(n_a);
  const MatrixXd R_f = null_basis(C_a).transpose();
  if (R_f.rows() != action.n_af) return action.info.status;  // C_a lost rank: keep the old C
  action.R_a.topRows(action.n_af) = R_f;
  action.R_a.bottomRows(action.n_av) = C_a;
  action.w_av = C * action.v_star;
  action.cost = best;
  r.cost_after = best;
  r.improved = true;
  return solver.solve_force(problem, action);
}

}  // namespace hfvc
