#include <gtest/gtest.h>

#include <random>

#include "hfvc/dense_qp.hpp"

namespace {

struct RandomQp {
  Eigen::MatrixXd C;
  Eigen::VectorXd d, a;
};

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() % 2000001) / 1e6 - 1.0;
}

RandomQp feasible_qp(std::mt19937_64& rng, int n, int m) {
  RandomQp q{Eigen::MatrixXd(m, n), Eigen::VectorXd(m), Eigen::VectorXd(n)};
  Eigen::VectorXd x_feasible(n);
  for (int j = 0; j < n; ++j) x_feasible(j) = 3 * uniform(rng);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) q.C(i, j) = uniform(rng);
    q.C.row(i).normalize();
    q.d(i) = q.C.row(i).dot(x_feasible) + std::abs(uniform(rng));
  }
  for (int j = 0; j < n; ++j) q.a(j) = 5 * uniform(rng);
  return q;
}

// KKT of min 1/2 ||x||^2 + a^T x s.t. C x <= d: feasibility, u >= 0, x + a + C_A^T u = 0.
void expect_kkt(const RandomQp& q, const hfvc::DenseQP& qp, const Eigen::VectorXd& x) {
  if (q.C.rows() > 0) {
    EXPECT_LE((q.C * x - q.d).maxCoeff(), 1e-9);
  }
  Eigen::VectorXd stationarity = x + q.a;
  for (Eigen::Index k = 0; k < qp.active_count(); ++k) {
    EXPECT_GE(qp.multiplier(k), -1e-12);
    stationarity += qp.multiplier(k) * q.C.row(qp.active(k)).transpose();
    EXPECT_NEAR(q.C.row(qp.active(k)).dot(x), q.d(qp.active(k)), 1e-9);
  }
  EXPECT_LT(stationarity.norm(), 1e-9);
}

TEST(DenseQP, SolvesRandomFeasibleProblemsToKkt) {
  std::mt19937_64 rng(1);
  hfvc::DenseQP qp(6, 40);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 6), m = static_cast<int>(rng() % 40);
    const RandomQp q = feasible_qp(rng, n, m);
    Eigen::VectorXd x(n);
    ASSERT_EQ(qp.solve(q.C, q.d, q.a, x, 1e-12, 500), hfvc::QpStatus::kSolved) << trial;
    expect_kkt(q, qp, x);
  }
}

TEST(DenseQP, ProvesInfeasibilityOfAFarkasSystem) {
  // y >= 0 with C^T y = 0 and d^T y < 0 certifies that C x <= d has no solution.
  std::mt19937_64 rng(2);
  hfvc::DenseQP qp(5, 12);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 5), m = 2 + static_cast<int>(rng() % 10);
    RandomQp q = feasible_qp(rng, n, m);
    Eigen::VectorXd y(m - 1);
    for (int i = 0; i < m - 1; ++i) y(i) = std::abs(uniform(rng)) + 0.1;
    q.C.row(m - 1) = -(q.C.topRows(m - 1).transpose() * y).transpose();
    q.d(m - 1) = -q.d.head(m - 1).dot(y) - 1.0;  // d^T [y; 1] = -1
    Eigen::VectorXd x(n);
    EXPECT_EQ(qp.solve(q.C, q.d, q.a, x, 1e-12, 500), hfvc::QpStatus::kInfeasible) << trial;
  }
}

TEST(DenseQP, KnownSolutions) {
  hfvc::DenseQP qp(2, 3);
  Eigen::MatrixXd C{{-1.0, 0.0}, {0.0, -1.0}};
  Eigen::VectorXd d{{-1.0, -2.0}};  // x >= 1, y >= 2
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2), x(2);
  ASSERT_EQ(qp.solve(C, d, a, x, 1e-12, 50), hfvc::QpStatus::kSolved);
  EXPECT_NEAR(x(0), 1.0, 1e-14);
  EXPECT_NEAR(x(1), 2.0, 1e-14);
  // Unconstrained minimum already feasible.
  a << -0.5, -3.0;
  ASSERT_EQ(qp.solve(C, d, a, x, 1e-12, 50), hfvc::QpStatus::kSolved);
  EXPECT_NEAR(x(0), 1.0, 1e-14);
  EXPECT_NEAR(x(1), 3.0, 1e-14);
  EXPECT_EQ(qp.iterations(), 1);
}

}  // namespace
