// The spec's guarantees on the paper problems and on seeded random problems of every category,
// the Solver's dense QP of Algorithm 2 against the independent Ipopt formulation, and determinism.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/ipopt_force_solver.hpp"
#include "hfvc/solver.hpp"
#include "utils/guarantees.hpp"
#include "utils/random_problem.hpp"

namespace hfvc::test {
namespace {

/// 250 draws per category: 1000 built to be solvable, 250 with a load no contact can carry.
constexpr std::uint64_t kRandomDraws = 250 * kNumCategories;
/// Every how many seeds the determinism test re-solves a draw.
constexpr std::uint64_t kDeterminismStride = 5;
/// Every how many seeds the maximum-margin comparison takes a draw.
constexpr std::uint64_t kMarginStride = 5;
/// Relative agreement of ||eta_af|| at the largest margin (see MaximumMarginMatchesIpopt).
constexpr double kMarginNormTolerance = 1e-4;

Problem paper_problem(const std::string& file) {
  return io::read_problem_file(std::string(HFVC_PROBLEMS_DIR) + "/" + file);
}

/// Whether two ||eta_af|| optima agree to the spec's tolerance; stores |difference|.
::testing::AssertionResult same_optimum(double dense, double ipopt, double& difference) {
  difference = std::abs(dense - ipopt);
  if (difference <= kSpecTolerance * std::max(1.0, ipopt)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "||eta_af||: dense QP " << dense << ", Ipopt " << ipopt
                                       << " (difference " << difference << ")";
}

template <typename M>
bool same_bits(const M& a, const M& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// Every field of two actions, bit for bit, except info.solve_time_us.
::testing::AssertionResult identical(const Action& a, const Action& b) {
  const Info &i = a.info, &j = b.info;
  const bool same =
      a.n_av == b.n_av && a.n_af == b.n_af && same_bits(a.R_a, b.R_a) &&
      same_bits(a.w_av, b.w_av) && same_bits(a.eta_af, b.eta_af) && same_bits(a.lambda, b.lambda) &&
      same_bits(a.f, b.f) && same_bits(a.v_star, b.v_star) && same_bits(a.cost, b.cost) &&
      i.status == j.status && i.samples == j.samples &&
      i.refine_iterations == j.refine_iterations && i.qp_iterations == j.qp_iterations &&
      same_bits(i.velocity_residual, j.velocity_residual) &&
      same_bits(i.newton_residual, j.newton_residual) &&
      same_bits(i.guard_violation, j.guard_violation) &&
      same_bits(i.equality_residual, j.equality_residual) &&
      same_bits(i.min_guard_slack, j.min_guard_slack);
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "two solves of the same input differ (status " << i.status << " / " << j.status
         << ", cost " << a.cost << " / " << b.cost << ")";
}

TEST(Crosscheck, PaperProblemsKeepEveryGuaranteeAndMatchIpopt) {
  struct Case {
    const char* file;
    int n_av;
  };
  for (const Case& c :
       {Case{"block_tilting_00deg.json", 1}, Case{"bottle_rotation_200mrad.json", 3}}) {
    SCOPED_TRACE(c.file);
    const Problem p = paper_problem(c.file);
    Solver solver(p);
    Action dense = solver.make_action();
    ASSERT_EQ(solver.solve(p, dense), Status::kSolved);
    EXPECT_EQ(dense.n_av, c.n_av);
    EXPECT_TRUE(satisfies_guarantees(p, dense));

    IpoptForceSolver ipopt;
    Action independent = dense, again = dense;
    ASSERT_EQ(ipopt.solve_force(p, independent), Status::kSolved) << ipopt.message();
    EXPECT_TRUE(satisfies_guarantees(p, independent));
    double difference = 0;
    EXPECT_TRUE(same_optimum(dense.eta_af.norm(), independent.eta_af.norm(), difference));
    EXPECT_TRUE(has_no_larger_force(dense, independent.eta_af.norm()));
    ASSERT_EQ(ipopt.solve_force(p, again), Status::kSolved);
    EXPECT_TRUE(identical(independent, again)) << "Ipopt";
    std::printf(
        "[ paper    ] %-30s n_av %d  cost %.4f  ||eta_af|| dense %.9g  Ipopt %.9g  "
        "|diff| %.2e\n",
        c.file, dense.n_av, dense.cost, dense.eta_af.norm(), independent.eta_af.norm(), difference);
  }
}

/// Outcomes of one category of random draws.
struct Tally {
  int draws = 0, solved = 0, infeasible_force = 0, infeasible_velocity = 0, invalid = 0;
  int compared = 0;           ///< solved by both the dense QP and Ipopt
  double max_difference = 0;  ///< largest | ||eta_af|| dense - ||eta_af|| Ipopt |
};

TEST(Crosscheck, RandomProblemsKeepEveryGuaranteeAndMatchIpopt) {
  std::array<Tally, kNumCategories> tally{};
  IpoptForceSolver ipopt;
  for (std::uint64_t seed = 0; seed < kRandomDraws; ++seed) {
    const RandomProblem d = random_problem(seed);
    const Problem& p = d.problem;
    Tally& t = tally[static_cast<int>(d.category)];
    ++t.draws;
    if (d.expected == Expected::kInvalid) {
      EXPECT_THAT([&] { Solver solver(p); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                 ::testing::StartsWith(d.invalid_key + ":")))
          << d.describe();
      ++t.invalid;
      continue;
    }
    Solver solver(p);
    Action dense = solver.make_action();
    const Status s = solver.solve(p, dense);
    t.solved += s == Status::kSolved;
    t.infeasible_force += s == Status::kInfeasibleForce;
    t.infeasible_velocity += s == Status::kInfeasibleVelocity;
    if (d.expected == Expected::kInfeasibleVelocity) {
      EXPECT_EQ(s, Status::kInfeasibleVelocity) << d.describe();
      continue;
    }
    if (d.expected == Expected::kInfeasibleForce) {
      EXPECT_EQ(s, Status::kInfeasibleForce) << d.describe();
    } else {
      EXPECT_TRUE(s == Status::kSolved || s == Status::kInfeasibleForce)
          << d.describe() << ": " << s;
      EXPECT_EQ(dense.n_av, d.n_av) << d.describe();
    }
    if (s != Status::kSolved && s != Status::kInfeasibleForce) continue;
    // The same velocity directions through the authors' formulation in Ipopt.
    Action independent = dense;
    const Status si = ipopt.solve_force(p, independent);
    EXPECT_EQ(si, s) << d.describe() << ": " << ipopt.message();
    if (s != Status::kSolved) continue;
    EXPECT_TRUE(satisfies_guarantees(p, dense)) << d.describe();
    if (si != Status::kSolved) continue;
    EXPECT_TRUE(satisfies_guarantees(p, independent)) << d.describe() << " (Ipopt)";
    double difference = 0;
    EXPECT_TRUE(same_optimum(dense.eta_af.norm(), independent.eta_af.norm(), difference))
        << d.describe();
    ++t.compared;
    t.max_difference = std::max(t.max_difference, difference);
  }

  std::printf("[ random   ] %-18s %5s %6s %6s %6s %6s %8s %10s\n", "category", "draws", "solved",
              "inf_f", "inf_v", "invalid", "vs_ipopt", "max|diff|");
  for (int c = 0; c < kNumCategories; ++c) {
    const Tally& t = tally[c];
    std::printf("[ random   ] %-18s %5d %6d %6d %6d %6d %8d %10.2e\n",
                to_string(static_cast<ProblemCategory>(c)), t.draws, t.solved, t.infeasible_force,
                t.infeasible_velocity, t.invalid, t.compared, t.max_difference);
  }
  // The minimum-norm free forces of Algorithm 2 make some physically feasible draws infeasible
  // (Ipopt agrees on each, above); a third of every solvable category must still solve, so that
  // the optimum comparison covers each of them.
  for (ProblemCategory c : {ProblemCategory::kSticking, ProblemCategory::kSliding,
                            ProblemCategory::kNoVelocity, ProblemCategory::kFullVelocity}) {
    const Tally& t = tally[static_cast<int>(c)];
    EXPECT_GE(3 * t.compared, t.draws) << to_string(c);
  }
}

TEST(Crosscheck, MaximumMarginMatchesIpopt) {
  Settings settings;
  settings.force_objective = ForceObjective::kMaximumMargin;
  IpoptForceSolver ipopt(settings);
  std::vector<std::pair<std::string, Problem>> problems = {
      {"block_tilting", paper_problem("block_tilting_00deg.json")},
      {"bottle_rotation", paper_problem("bottle_rotation_200mrad.json")}};
  for (std::uint64_t seed = 0; seed < kRandomDraws; seed += kMarginStride) {
    RandomProblem d = random_problem(seed);
    if (d.expected == Expected::kSolvable || d.expected == Expected::kInfeasibleForce)
      problems.emplace_back(d.describe(), std::move(d.problem));
  }
  int compared = 0;
  double max_margin_difference = 0, max_norm_difference = 0;
  for (const auto& [what, p] : problems) {
    Solver solver(p, settings);
    Action dense = solver.make_action();
    const Status s = solver.solve(p, dense);
    if (s != Status::kSolved && s != Status::kInfeasibleForce) {
      ADD_FAILURE() << what << ": " << s;
      continue;
    }
    if (s == Status::kSolved) {
      EXPECT_TRUE(satisfies_guarantees(p, dense)) << what;
    }
    Action independent = dense;
    EXPECT_EQ(ipopt.solve_force(p, independent), s) << what << ": " << ipopt.message();
    if (s != Status::kSolved || !independent.solved()) continue;
    EXPECT_TRUE(satisfies_guarantees(p, independent)) << what << " (Ipopt)";
    const double t = independent.info.min_guard_slack, norm = independent.eta_af.norm();
    const double margin_difference = std::abs(dense.info.min_guard_slack - t);
    EXPECT_LE(margin_difference, kSpecTolerance * std::max(1.0, std::abs(t))) << what;
    // Among the largest-margin commands both take the smallest ||eta_af|| (the dense QP through
    // an exact regularization, Ipopt lexicographically): the same up to the regularization.
    const double norm_difference = std::abs(dense.eta_af.norm() - norm);
    EXPECT_LE(norm_difference, kMarginNormTolerance * std::max(1.0, norm)) << what;
    max_margin_difference = std::max(max_margin_difference, margin_difference);
    max_norm_difference = std::max(max_norm_difference, norm_difference);
    ++compared;
  }
  std::printf(
      "[ margin   ] %zu problems, %d solved by both: max |margin diff| %.2e, max "
      "| ||eta_af|| diff| %.2e\n",
      problems.size(), compared, max_margin_difference, max_norm_difference);
  EXPECT_GE(3 * compared, static_cast<int>(problems.size()));
}

TEST(Crosscheck, SameInputSameActionBitForBit) {
  std::vector<Problem> problems = {paper_problem("block_tilting_00deg.json"),
                                   paper_problem("bottle_rotation_200mrad.json")};
  for (std::uint64_t seed = 0; seed < kRandomDraws; seed += kDeterminismStride) {
    RandomProblem d = random_problem(seed);
    if (d.expected != Expected::kInvalid) problems.push_back(std::move(d.problem));
  }
  for (const Problem& p : problems) {
    Solver first(p), second(p);
    Action a = first.make_action(), b = second.make_action(), c = first.make_action();
    first.solve(p, a);
    second.solve(p, b);
    first.solve(p, c);  // the same solver object once more: no state carried over
    EXPECT_TRUE(identical(a, b)) << p.name << ": two solvers";
    EXPECT_TRUE(identical(a, c)) << p.name << ": one solver twice";
  }
}

}  // namespace
}  // namespace hfvc::test
