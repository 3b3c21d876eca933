#include "hfvc/abb/egm_types.hpp"

namespace hfvc::abb {

const char* to_string(MotorState s) noexcept {
  switch (s) {
    case MotorState::kUndefined:
      return "undefined";
    case MotorState::kOn:
      return "on";
    case MotorState::kOff:
      return "off";
  }
  return "unknown";
}

const char* to_string(MciState s) noexcept {
  switch (s) {
    case MciState::kUndefined:
      return "undefined";
    case MciState::kError:
      return "error";
    case MciState::kStopped:
      return "stopped";
    case MciState::kRunning:
      return "running";
  }
  return "unknown";
}

const char* to_string(RapidState s) noexcept {
  switch (s) {
    case RapidState::kUndefined:
      return "undefined";
    case RapidState::kStopped:
      return "stopped";
    case RapidState::kRunning:
      return "running";
  }
  return "unknown";
}

}  // namespace hfvc::abb
