// The seeded generator (test/utils/random_problem.hpp): deterministic, and each draw is what its
// category says it is.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

#include "utils/random_problem.hpp"

namespace hfvc::test {
namespace {

constexpr std::uint64_t kDraws = 400;

bool identical(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::equal(a.data(), a.data() + a.size(), b.data(),
                    [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); });
}

TEST(RandomProblem, SameSeedSameProblem) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const RandomProblem a = random_problem(seed), b = random_problem(seed);
    const Problem &p = a.problem, &q = b.problem;
    EXPECT_TRUE(p.n_u == q.n_u && p.n_a == q.n_a && p.n_lambda == q.n_lambda &&
                p.n_sliding == q.n_sliding && identical(p.N_all, q.N_all) && identical(p.G, q.G) &&
                identical(p.b_G, q.b_G) && identical(p.F, q.F) && identical(p.A, q.A) &&
                identical(p.b_A, q.b_A) && identical(p.Aeq, q.Aeq) && identical(p.beq, q.beq))
        << a.describe();
  }
  EXPECT_FALSE(identical(random_problem(8).problem.N_all, random_problem(16).problem.N_all));
}

TEST(RandomProblem, CategoriesCycleWithinTheRanges) {
  std::array<int, kNumCategories> count{};
  for (std::uint64_t seed = 0; seed < kDraws; ++seed) {
    const RandomProblem d = random_problem(seed);
    ++count[static_cast<int>(d.category)];
    EXPECT_EQ(static_cast<int>(d.category), static_cast<int>(seed % kNumCategories));
    EXPECT_TRUE(d.problem.n_u >= 0 && d.problem.n_u <= 6) << d.describe();
    EXPECT_TRUE(d.problem.n_a >= 1 && d.problem.n_a <= 6) << d.describe();
  }
  for (int c : count) EXPECT_EQ(c, static_cast<int>(kDraws / kNumCategories));
}

TEST(RandomProblem, SolvableDrawsCarryAFeasibleForce) {
  int sliding_with_f_equality = 0, n_av_zero = 0, n_av_full = 0;
  for (std::uint64_t seed = 0; seed < kDraws; ++seed) {
    const RandomProblem d = random_problem(seed);
    if (d.expected != Expected::kSolvable) continue;
    const Problem& p = d.problem;
    ASSERT_NO_THROW(p.validate()) << d.describe();
    const Eigen::VectorXd& z = d.witness;
    ASSERT_EQ(z.size(), p.n_force()) << d.describe();
    const Eigen::VectorXd lambda = z.head(p.n_contact()), f = z.tail(p.n());
    EXPECT_LT((p.N_all.transpose() * lambda + f + p.F).cwiseAbs().maxCoeff(), 1e-9) << d.describe();
    EXPECT_EQ(f.head(p.n_u).cwiseAbs().sum(), 0.0) << d.describe();
    EXPECT_LT((p.A * z - p.b_A).maxCoeff(), 0.0) << d.describe();
    if (p.m_eq() > 0) {
      EXPECT_LT((p.Aeq * z - p.beq).cwiseAbs().maxCoeff(), 1e-9) << d.describe();
    }
    if (d.category == ProblemCategory::kSliding) {
      EXPECT_GT(p.n_sliding, 0) << d.describe();
      if (p.Aeq.rightCols(p.n()).cwiseAbs().sum() > 0.0) ++sliding_with_f_equality;
    }
    if (d.n_av == 0) ++n_av_zero;
    if (d.n_av == p.n_a) ++n_av_full;
    if (d.category == ProblemCategory::kNoVelocity) {
      EXPECT_EQ(d.n_av, 0) << d.describe();
    }
    if (d.category == ProblemCategory::kFullVelocity) {
      EXPECT_EQ(d.n_av, p.n_a) << d.describe();
    }
  }
  EXPECT_GT(sliding_with_f_equality, 0);
  EXPECT_GE(n_av_zero, static_cast<int>(kDraws / kNumCategories));
  EXPECT_GE(n_av_full, static_cast<int>(kDraws / kNumCategories));
}

TEST(RandomProblem, InfeasibleLoadPullsAwayFromEveryContact) {
  for (std::uint64_t seed = 0; seed < 80; ++seed) {
    const RandomProblem d = random_problem(seed, ProblemCategory::kInfeasibleForce);
    const Problem& p = d.problem;
    ASSERT_EQ(d.expected, Expected::kInfeasibleForce);
    const Eigen::VectorXd& e = d.certificate;
    ASSERT_EQ(e.size(), p.n()) << d.describe();
    EXPECT_EQ(e.tail(p.n_a).cwiseAbs().sum(), 0.0) << d.describe();
    EXPECT_NEAR(e.norm(), 1.0, 1e-12) << d.describe();
    for (int r = 0; r < p.n_lambda; ++r) {
      const double along = p.N_all.row(r).dot(e);
      if (r % 3 == 2) {
        EXPECT_GE(along, 0.0) << d.describe() << ", normal row " << r;
      } else {
        EXPECT_NEAR(along, 0.0, 1e-12) << d.describe() << ", tangential row " << r;
      }
    }
    EXPECT_GE(e.dot(p.F), 1.0) << d.describe();
  }
}

TEST(RandomProblem, InvalidDrawsNameTheirKey) {
  for (std::uint64_t seed = 0; seed < 80; ++seed) {
    const RandomProblem d = random_problem(seed, ProblemCategory::kInvalid);
    ASSERT_EQ(d.expected, Expected::kInvalid);
    EXPECT_THAT([&] { d.problem.validate(); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                   ::testing::StartsWith(d.invalid_key + ":")))
        << d.describe();
  }
}

}  // namespace
}  // namespace hfvc::test
