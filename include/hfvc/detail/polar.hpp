/// @file
/// @brief The orthonormal polar factor of a small tall matrix, without allocating.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace hfvc::detail {

/// polar(A) = A (A^T A)^(-1/2): the matrix with orthonormal columns nearest to A, which also
/// maximizes <A, K> over all K with orthonormal columns. The k x k eigenproblem is solved by
/// cyclic Jacobi rotations. Sized once for at most max_k columns; compute() is real-time safe.
class PolarFactor {
 public:
  using Index = Eigen::Index;

  PolarFactor() = default;
  explicit PolarFactor(Index max_k) : S_(max_k, max_k), V_(max_k, max_k), W_(max_k, max_k) {}

  /// out = polar(a), a: n x k with k <= max_k; eigenvalues of a^T a below 1e-14 of the largest are
  /// clamped (a rank-deficient a has no unique polar factor; the result still has orthonormal
  /// columns on a's range).
  template <typename MA, typename MO>
  void compute(const Eigen::MatrixBase<MA>& a, const Eigen::MatrixBase<MO>& out_) noexcept {
    auto& out = const_cast<Eigen::MatrixBase<MO>&>(out_);
    const Index k = a.cols();
    auto S = S_.topLeftCorner(k, k);
    auto V = V_.topLeftCorner(k, k);
    auto W = W_.topLeftCorner(k, k);
    S.noalias() = a.transpose() * a;
    V.setIdentity();
    const double scale = std::max(S.diagonal().maxCoeff(), 1e-300);
    for (int sweep = 0; sweep < 50; ++sweep) {
      double off = 0;
      for (Index p = 0; p < k; ++p)
        for (Index q = p + 1; q < k; ++q) off += S(p, q) * S(p, q);
      if (off <= 1e-30 * scale * scale) break;
      for (Index p = 0; p < k; ++p)
        for (Index q = p + 1; q < k; ++q) rotate(S, V, p, q);
    }
    for (Index i = 0; i < k; ++i) {
      const double lambda = std::max(S(i, i), 1e-14 * scale);
      V.col(i) /= std::sqrt(std::sqrt(lambda));  // V diag(lambda^-1/4)
    }
    W.noalias() = V * V.transpose();  // (a^T a)^(-1/2)
    out.noalias() = a * W;
  }

 private:
  template <typename MS, typename MV>
  static void rotate(MS& S, MV& V, Index p, Index q) noexcept {
    const double spq = S(p, q);
    if (spq == 0.0) return;
    const double theta = (S(q, q) - S(p, p)) / (2.0 * spq);
    const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
    const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
    const Index k = S.rows();
    for (Index r = 0; r < k; ++r) {
      if (r == p || r == q) continue;
      const double srp = S(r, p), srq = S(r, q);
      S(r, p) = S(p, r) = c * srp - s * srq;
      S(r, q) = S(q, r) = s * srp + c * srq;
    }
    S(p, p) -= t * spq;
    S(q, q) += t * spq;
    S(p, q) = S(q, p) = 0.0;
    for (Index r = 0; r < k; ++r) {
      const double vrp = V(r, p), vrq = V(r, q);
      V(r, p) = c * vrp - s * vrq;
      V(r, q) = s * vrp + c * vrq;
    }
  }

  Eigen::MatrixXd S_, V_, W_;
};

}  // namespace hfvc::detail
