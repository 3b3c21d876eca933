/// @file
/// @brief Test helper: the set of feasible robot forces of a Problem, as the vertices of its part
/// inside a box, so that two problems' force sets can be compared whatever their row order, signs
/// and force frames.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hfvc/problem.hpp"

namespace hfvc::model::test {

/// The vertices of S = {f_a : exists lambda with N_all^T lambda + f + F = 0, f_u = 0,
/// A [lambda; f] <= b_A, Aeq [lambda; f] = beq, |f_a,i| <= box, |lambda_i| <= lambda_box}, found
/// by enumerating every choice of k active rows (k = the dimension left in lambda by the
/// equalities); meant for small k. With lambda_box far larger than any force the box allows,
/// S's support function equals that of the physical set cut by the box.
/// @throws std::runtime_error when the equalities have no solution.
inline std::vector<Eigen::VectorXd> robot_force_vertices(const Problem& p, double box,
                                                         double lambda_box) {
  const int n_c = p.n_contact(), n = p.n(), n_u = p.n_u, n_a = p.n_a;
  // f = M_f lambda + f_0.
  const Eigen::MatrixXd M_f = -p.N_all.transpose();
  const Eigen::VectorXd f_0 = -p.F;
  // Equalities E lambda = e: f_u = 0 and Aeq.
  Eigen::MatrixXd E(n_u + p.m_eq(), n_c);
  Eigen::VectorXd e(E.rows());
  E.topRows(n_u) = M_f.topRows(n_u);
  e.head(n_u) = -f_0.head(n_u);
  E.bottomRows(p.m_eq()) = p.Aeq.leftCols(n_c) + p.Aeq.rightCols(n) * M_f;
  e.tail(p.m_eq()) = p.beq - p.Aeq.rightCols(n) * f_0;
  // Inequalities on lambda.
  const int m = p.m() + 2 * n_a + 2 * n_c;
  Eigen::MatrixXd A_in(m, n_c);
  Eigen::VectorXd b_in(m);
  A_in.topRows(p.m()) = p.A.leftCols(n_c) + p.A.rightCols(n) * M_f;
  b_in.head(p.m()) = p.b_A - p.A.rightCols(n) * f_0;
  A_in.middleRows(p.m(), n_a) = M_f.bottomRows(n_a);
  b_in.segment(p.m(), n_a) = Eigen::VectorXd::Constant(n_a, box) - f_0.tail(n_a);
  A_in.middleRows(p.m() + n_a, n_a) = -M_f.bottomRows(n_a);
  b_in.segment(p.m() + n_a, n_a) = Eigen::VectorXd::Constant(n_a, box) + f_0.tail(n_a);
  A_in.middleRows(p.m() + 2 * n_a, n_c).setIdentity();
  A_in.bottomRows(n_c) = -Eigen::MatrixXd::Identity(n_c, n_c);
  b_in.tail(2 * n_c).setConstant(lambda_box);

  // lambda = lambda_0 + Z y.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(E, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-10);
  const Eigen::Index rank = svd.rank();
  const Eigen::VectorXd lambda_0 = svd.solve(e);
  if ((E * lambda_0 - e).cwiseAbs().maxCoeff() > 1e-8 * (1 + e.cwiseAbs().maxCoeff()))
    throw std::runtime_error("the force equalities have no solution");
  const Eigen::MatrixXd Z = svd.matrixV().rightCols(n_c - rank);
  const int k = static_cast<int>(Z.cols());
  const Eigen::MatrixXd G = A_in * Z;
  const Eigen::VectorXd h = b_in - A_in * lambda_0;

  std::vector<Eigen::VectorXd> vertices;
  if (k == 0) {  // a single force, if it keeps the guards
    if (!(h.array() < -1e-9 * (1 + h.cwiseAbs().maxCoeff())).any())
      vertices.push_back(M_f.bottomRows(n_a) * lambda_0 + f_0.tail(n_a));
    return vertices;
  }
  std::vector<int> active(static_cast<size_t>(k));
  std::function<void(int, int)> choose = [&](int depth, int first) {
    if (depth == k) {
      Eigen::MatrixXd G_S(k, k);
      Eigen::VectorXd h_S(k);
      for (int i = 0; i < k; ++i) {
        G_S.row(i) = G.row(active[static_cast<size_t>(i)]);
        h_S(i) = h(active[static_cast<size_t>(i)]);
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(G_S);
      lu.setThreshold(1e-10);
      if (lu.rank() < k) return;
      const Eigen::VectorXd y = lu.solve(h_S);
      if (((G * y - h).array() > 1e-9 * (1 + h.cwiseAbs().maxCoeff())).any()) return;
      const Eigen::VectorXd lambda = lambda_0 + Z * y;
      vertices.push_back(M_f.bottomRows(n_a) * lambda + f_0.tail(n_a));
      return;
    }
    for (int r = first; r < m; ++r) {
      active[static_cast<size_t>(depth)] = r;
      choose(depth + 1, r + 1);
    }
  };
  choose(0, 0);
  return vertices;
}

/// max over @p vertices of d . v (-inf for no vertices).
inline double support(const std::vector<Eigen::VectorXd>& vertices, const Eigen::VectorXd& d) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& v : vertices) best = std::max(best, d.dot(v));
  return best;
}

}  // namespace hfvc::model::test
