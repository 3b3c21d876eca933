/// @file
/// @brief Private: short number formatting for set-up error messages.
#pragma once

#include <cstdio>
#include <string>

namespace hfvc::ati::detail {

/// @p value with up to 6 significant digits and no trailing zeros ("0.1", "1").
inline std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace hfvc::ati::detail
