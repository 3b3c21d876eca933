#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "hfvc/detail/pivoted_qr.hpp"
#include "hfvc/detail/polar.hpp"

namespace {

Eigen::MatrixXd random_matrix(std::mt19937_64& rng, int rows, int cols, int rank) {
  auto gauss = [&rng](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = static_cast<double>(rng() % 20001) / 10000.0 - 1.0;
    return m;
  };
  return gauss(rows, rank) * gauss(rank, cols);
}

TEST(PivotedQR, RankNullSpaceAndComplementMatchTheSvd) {
  std::mt19937_64 rng(7);
  hfvc::detail::PivotedQR qr(12, 12);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + static_cast<int>(rng() % 12), cols = 1 + static_cast<int>(rng() % 12);
    const int rank = static_cast<int>(rng() % (std::min(rows, cols) + 1));
    const Eigen::MatrixXd a = random_matrix(rng, rows, cols, rank);
    qr.compute(a, 1e-9);
    ASSERT_EQ(qr.rank(), rank) << rows << "x" << cols;
    // Q's trailing columns are orthonormal and orthogonal to range(a).
    Eigen::MatrixXd complement(rows, rows - rank);
    qr.q_columns(rank, complement);
    EXPECT_LT(
        (complement.transpose() * complement - Eigen::MatrixXd::Identity(rows - rank, rows - rank))
            .norm(),
        1e-12);
    EXPECT_LT((complement.transpose() * a).norm(), 1e-10);
    // Minimum-norm solution of a^T x = b for b in range(a^T), via A^T P = Q R.
    if (rank > 0) {
      const Eigen::VectorXd b = a.transpose() * Eigen::VectorXd::Random(rows);
      Eigen::VectorXd y = Eigen::VectorXd::Zero(rows);
      for (int k = 0; k < rank; ++k) y(k) = b(qr.perm(k));
      qr.solve_r11_transpose(y.head(rank));
      qr.apply_q(y);
      const Eigen::VectorXd expected =
          a.transpose().jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
      EXPECT_LT((y - expected).norm(), 1e-8 * (1 + expected.norm()));
    }
  }
}

TEST(PolarFactor, MatchesUVTransposeOfTheSvd) {
  std::mt19937_64 rng(11);
  hfvc::detail::PolarFactor polar(6);
  for (int trial = 0; trial < 100; ++trial) {
    const int k = 1 + static_cast<int>(rng() % 6), n = k + static_cast<int>(rng() % 4);
    const Eigen::MatrixXd a = random_matrix(rng, n, k, k);
    Eigen::MatrixXd out(n, k);
    polar.compute(a, out);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
    EXPECT_LT((out - svd.matrixU() * svd.matrixV().transpose()).norm(), 1e-9);
  }
}

}  // namespace
