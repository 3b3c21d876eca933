// Solver::solve() on the paper's problems at N_s = 500 (the paper's timing set-up).
//   build/bench/core/bench_solver --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <string>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/solver.hpp"

namespace {

void solve_problem(benchmark::State& state, const char* name, hfvc::VelocityMethod method,
                   hfvc::ForceObjective objective) {
  const hfvc::Problem p =
      hfvc::io::read_problem_file(std::string(HFVC_PROBLEMS_DIR) + "/" + name + ".json");
  hfvc::Settings settings;
  settings.num_samples = 500;
  settings.velocity_method = method;
  settings.force_objective = objective;
  hfvc::Solver solver(p, settings);
  hfvc::Action action = solver.make_action();
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(p, action));
    benchmark::ClobberMemory();
  }
  state.counters["cost"] = action.cost;
  state.counters["eta_norm"] = action.eta_af.norm();
  if (!action.solved()) state.SkipWithError(hfvc::to_string(action.info.status));
}

using hfvc::ForceObjective;
using hfvc::VelocityMethod;
BENCHMARK_CAPTURE(solve_problem, block_tilting, "block_tilting_00deg",
                  VelocityMethod::kSamplingRefined, ForceObjective::kMinimumForce)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_problem, bottle_rotation, "bottle_rotation_200mrad",
                  VelocityMethod::kSamplingRefined, ForceObjective::kMinimumForce)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_problem, block_tilting_plain_sampling, "block_tilting_00deg",
                  VelocityMethod::kSampling, ForceObjective::kMinimumForce)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_problem, bottle_rotation_plain_sampling, "bottle_rotation_200mrad",
                  VelocityMethod::kSampling, ForceObjective::kMinimumForce)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_problem, block_tilting_max_margin, "block_tilting_00deg",
                  VelocityMethod::kSamplingRefined, ForceObjective::kMaximumMargin)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
