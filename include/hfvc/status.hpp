/// @file
/// @brief The outcome of a solve: a status enum for the hot path (no exceptions there).
#pragma once

#include <ostream>

namespace hfvc {

/// Outcome of Solver::solve() (and of each stage). Values are stable; 0 is success.
enum class Status : int {
  kSolved = 0,              ///< every guarantee of the action holds
  kInfeasibleVelocity = 1,  ///< eq. 14 fails, or the goal G v = b_G contradicts N v = 0
  kInfeasibleForce = 2,     ///< no force command satisfies Newton's law and the guards
  kInvalidProblem = 3,      ///< the problem does not match the solver's dimensions
  kNumericalFailure = 4,    ///< an internal step broke down (reported, never silent)
  kNotRun = 5,              ///< no solve has been run into this action yet
};

/// The spec's lower-case name of a status ("solved", "infeasible_velocity", ...).
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::kSolved:
      return "solved";
    case Status::kInfeasibleVelocity:
      return "infeasible_velocity";
    case Status::kInfeasibleForce:
      return "infeasible_force";
    case Status::kInvalidProblem:
      return "invalid_problem";
    case Status::kNumericalFailure:
      return "numerical_failure";
    case Status::kNotRun:
      return "not_run";
  }
  return "unknown";
}

inline std::ostream& operator<<(std::ostream& os, Status s) {
  return os << to_string(s);
}

}  // namespace hfvc
