/// @file
/// @brief A sweep of one scene parameter (an angle in degrees) over evenly spaced steps: the steps
/// an example runs and its tests check.
#pragma once

#include <cmath>

namespace hfvc::model {

/// The values first_deg, first_deg + step_deg, ..., last_deg [deg].
struct Sweep {
  double first_deg = 0;
  double last_deg = 0;
  double step_deg = 1;

  constexpr int steps() const { return static_cast<int>((last_deg - first_deg) / step_deg + 1.5); }
  constexpr double at(int k) const { return first_deg + k * step_deg; }
};

}  // namespace hfvc::model
