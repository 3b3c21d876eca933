/// @file
/// @brief Eigen-decomposition of a small symmetric matrix by cyclic Jacobi rotations, in place.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace hfvc::detail {

/// Diagonalizes the symmetric k x k matrix @p S in place (S <- diag(eigenvalues)) and accumulates
/// the rotations in @p V (V <- V J, so starting from the identity V holds the eigenvectors as
/// columns). Accurate to rounding for the small matrices of Algorithm 1; no allocation.
template <typename MS, typename MV>
void jacobi_eigen(MS&& S, MV&& V) noexcept {
  using Index = Eigen::Index;
  const Index k = S.rows();
  const double scale = std::max(S.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0;
    for (Index p = 0; p < k; ++p)
      for (Index q = p + 1; q < k; ++q) off += S(p, q) * S(p, q);
    if (off <= 1e-30 * scale * scale) return;
    for (Index p = 0; p < k; ++p)
      for (Index q = p + 1; q < k; ++q) {
        const double spq = S(p, q);
        if (spq == 0.0) continue;
        const double theta = (S(q, q) - S(p, p)) / (2.0 * spq);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (Index r = 0; r < k; ++r) {
          if (r == p || r == q) continue;
          const double srp = S(r, p), srq = S(r, q);
          S(r, p) = S(p, r) = c * srp - s * srq;
          S(r, q) = S(q, r) = s * srp + c * srq;
        }
        S(p, p) -= t * spq;
        S(q, q) += t * spq;
        S(p, q) = S(q, p) = 0.0;
        for (Index r = 0; r < V.rows(); ++r) {
          const double vrp = V(r, p), vrq = V(r, q);
          V(r, p) = c * vrp - s * vrq;
          V(r, q) = s * vrp + c * vrq;
        }
      }
  }
}

}  // namespace hfvc::detail
