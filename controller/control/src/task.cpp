#include "hfvc/control/task.hpp"

#include <stdexcept>

namespace hfvc::control {

std::unique_ptr<Task> make_builtin_task(const std::string& name) {
  if (name == "hold") return std::make_unique<HoldTask>();
  throw std::invalid_argument("unknown task '" + name + "' (built-in tasks: hold)");
}

}  // namespace hfvc::control
