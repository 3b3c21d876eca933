/// @file
/// @brief Umbrella header of the hfvc core: Problem -> Solver -> Action.
#pragma once

#include "hfvc/action.hpp"
#include "hfvc/dense_qp.hpp"
#include "hfvc/dimensions.hpp"
#include "hfvc/problem.hpp"
#include "hfvc/settings.hpp"
#include "hfvc/solver.hpp"
#include "hfvc/status.hpp"
