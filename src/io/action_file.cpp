#include "hfvc/io/action_file.hpp"

#include <stdexcept>
#include <string>

#include "json_writer.hpp"

namespace hfvc::io {
namespace {

void check_size(const char* key, Eigen::Index size, Eigen::Index expected, const char* reason) {
  if (size != expected)
    throw std::invalid_argument(std::string(key) + ": has " + std::to_string(size) +
                                " entries, expected " + std::to_string(expected) + " (" + reason +
                                ") in a solved action");
}

/// Whether Algorithm 1 got as far as n_av and n_af (eq. 10) before the solve stopped.
bool dimensions_determined(const Action& a) {
  const Status s = a.info.status;
  return (s == Status::kInfeasibleVelocity || s == Status::kInfeasibleForce ||
          s == Status::kNumericalFailure) &&
         a.n_a() > 0 && a.n_av >= 0 && a.n_af >= 0 && a.n_av + a.n_af == a.n_a();
}

const char* status_message(Status status) {
  switch (status) {
    case Status::kSolved:
      return "";
    case Status::kInfeasibleVelocity:
      return "no velocity command reaches the goal: G v = b_G contradicts N v = 0, or eq. 14 fails";
    case Status::kInfeasibleForce:
      return "no force command satisfies Newton's law (eq. 5) and the guards A [lambda; f] <= b_A, "
             "Aeq [lambda; f] = beq";
    case Status::kInvalidProblem:
      return "the problem does not match the dimensions the solver was set up for";
    case Status::kNumericalFailure:
      return "a numerical step of the solver broke down";
    case Status::kNotRun:
      return "no solve was run";
  }
  return "unknown status";
}

}  // namespace

std::string action_message(const Action& action, std::string_view reason) {
  std::string message = status_message(action.info.status);
  if (!message.empty() && !reason.empty()) message.append(": ").append(reason);
  return message;
}

std::string format_action(const Action& action, std::string_view reason) {
  detail::JsonObjectWriter w;
  w.add_string("format", kActionFormat);
  w.add_string("status", to_string(action.info.status));
  w.add_string("message", action_message(action, reason));
  if (!action.solved()) {
    if (dimensions_determined(action)) {
      w.add_int("n_av", action.n_av);
      w.add_int("n_af", action.n_af);
    }
    return w.finish();
  }
  const Eigen::Index n_a = action.n_a();
  check_size("R_a", action.R_a.cols(), n_a, "R_a is square");
  check_size("n_av + n_af", action.n_av + action.n_af, n_a, "n_a");
  check_size("w_av", action.w_av.size(), action.n_av, "n_av");
  check_size("eta_af", action.eta_af.size(), action.n_af, "n_af");
  w.add_int("n_av", action.n_av);
  w.add_int("n_af", action.n_af);
  w.add_matrix("R_a", action.R_a);
  w.add_matrix("C", action.C());
  w.add_vector("w_av", action.w_av);
  w.add_vector("eta_af", action.eta_af);
  w.add_vector("lambda", action.lambda);
  w.add_vector("f", action.f);
  w.add_number("cost", action.cost);
  w.add_number("solve_time_us", action.info.solve_time_us);
  return w.finish();
}

}  // namespace hfvc::io
