/// @file
/// @brief Solver settings: every knob of Algorithms 1 and 2 with its default.
#pragma once

#include <cstdint>

namespace hfvc {

/// How Algorithm 1 searches for the velocity-controlled directions.
enum class VelocityMethod : int {
  kSampling = 0,         ///< the paper's plain sampling with the eq. 15 cost (Hou & Mason, IV-A)
  kSamplingRefined = 1,  ///< sampling, then a projected-gradient refinement of the best samples
};

/// What Algorithm 2 optimizes over the force-controlled magnitudes eta_af.
enum class ForceObjective : int {
  /// The authors' problem: the smallest ||eta_af|| whose minimum-norm free forces keep every guard.
  kMinimumForce = 0,
  /// The largest smallest guard slack (row-normalized, in N), with |eta_af_i| <= max_force.
  kMaximumMargin = 1,
};

/// Settings of Solver. Plain data; the defaults reproduce the spec's `hfvc solve`.
struct Settings {
  // ---- Algorithm 1 --------------------------------------------------------------------------
  VelocityMethod velocity_method = VelocityMethod::kSamplingRefined;
  int num_samples = 500;       ///< N_s, the number of random candidate C (paper: 500)
  std::uint64_t seed = 0;      ///< the sampler is re-seeded with this at every solve
  int num_refined = 4;         ///< how many of the best samples are refined
  int refine_iterations = 30;  ///< most projected-gradient iterations per refined sample
  /// A refinement stops when sum_i ||U^T c_i|| grows by less than this, relative.
  double refine_tolerance = 1e-9;
  /// Rank decisions: a pivot of the row-normalized matrix counts when |R_ii| > rank_tolerance *
  /// max(1, |R_00|). Rows are scaled to unit length first, so the decision does not depend on the
  /// units of a constraint.
  double rank_tolerance = 1e-9;
  /// With a previous action, candidates whose cost is within this of the best are ranked by their
  /// distance to the previous directions (continuity, resolving sign and order ambiguities).
  double continuity_cost_tolerance = 1e-3;

  // ---- Algorithm 2 --------------------------------------------------------------------------
  ForceObjective force_objective = ForceObjective::kMinimumForce;
  double max_force = 100.0;  ///< bound on each |eta_af_i| for kMaximumMargin [N or Nm]
  int qp_max_iterations = 200;
  /// Feasibility tolerance of the force QP, relative: violations below
  /// feasibility_tolerance * max(1, |b|) count as satisfied.
  double feasibility_tolerance = 1e-9;
};

}  // namespace hfvc
