// polish_velocity() (include/hfvc/nlopt_polish.hpp): never a worse eq. 15 cost, every guarantee
// kept, and a real gain where plain sampling falls short.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/nlopt_polish.hpp"
#include "utils/guarantees.hpp"
#include "utils/random_problem.hpp"

namespace hfvc::test {
namespace {

/// Plain sampling with few samples leaves room for the polish.
Settings coarse() {
  Settings s;
  s.velocity_method = VelocityMethod::kSampling;
  s.num_samples = 20;
  return s;
}

TEST(NloptPolish, ClosesTheGapOfPlainSamplingOnBottleRotation) {
  const Problem p = io::read_problem_file(HFVC_PROBLEMS_DIR "/bottle_rotation_200mrad.json");
  Solver solver(p, coarse());
  Action a = solver.make_action();
  ASSERT_EQ(solver.solve(p, a), Status::kSolved);
  PolishReport report;
  ASSERT_EQ(polish_velocity(p, solver, a, PolishOptions{}, &report), Status::kSolved);
  std::printf("[ polish   ] bottle rotation: cost %.4f -> %.4f in %d evaluations\n",
              report.cost_before, report.cost_after, report.evaluations);
  EXPECT_TRUE(report.improved);
  EXPECT_LT(report.cost_after, report.cost_before - 0.1);
  EXPECT_LT(report.cost_after, -2.1);  // the best known is -2.1351 (reference/solver.md)
  EXPECT_DOUBLE_EQ(a.cost, report.cost_after);
  EXPECT_TRUE(satisfies_guarantees(p, a));
}

TEST(NloptPolish, NeverWorseAndKeepsEveryGuarantee) {
  int polished = 0, improved = 0;
  for (std::uint64_t seed = 0; seed < 320; ++seed) {
    const RandomProblem d = random_problem(seed);
    if (d.expected != Expected::kSolvable || d.n_av == 0) continue;
    const Problem& p = d.problem;
    Solver solver(p, coarse());
    Action a = solver.make_action();
    if (solver.solve(p, a) != Status::kSolved) continue;
    PolishOptions options;
    options.max_evaluations = 600;
    PolishReport report;
    const Status s = polish_velocity(p, solver, a, options, &report);
    ++polished;
    improved += report.improved;
    EXPECT_LE(report.cost_after, report.cost_before) << d.describe();
    EXPECT_TRUE(has_eq15_cost(p, a)) << d.describe();
    EXPECT_TRUE(has_valid_directions(p, a)) << d.describe();
    EXPECT_TRUE(satisfies_velocity_goal(p, a)) << d.describe();
    // Algorithm 2 re-runs on the new directions; its result may differ, but when solved it
    // keeps every guarantee.
    if (s == Status::kSolved) {
      EXPECT_TRUE(satisfies_guarantees(p, a)) << d.describe();
    } else {
      EXPECT_EQ(s, Status::kInfeasibleForce) << d.describe();
    }
  }
  std::printf("[ polish   ] %d random actions polished, %d improved\n", polished, improved);
  EXPECT_GT(polished, 20);
  EXPECT_GT(improved, 0);
}

TEST(NloptPolish, RejectsBadOptions) {
  const Problem p = io::read_problem_file(HFVC_PROBLEMS_DIR "/block_tilting_00deg.json");
  Solver solver(p);
  Action a = solver.make_action();
  PolishOptions options;
  options.max_evaluations = 0;
  EXPECT_THROW(polish_velocity(p, solver, a, options), std::invalid_argument);
}

}  // namespace
}  // namespace hfvc::test
