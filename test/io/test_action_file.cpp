// Tests of hfvc/io/action_file.hpp: which keys an action file has for each status, and that its
// numbers read back bit for bit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "hfvc/io/action_file.hpp"

namespace {

using hfvc::Action;
using hfvc::Status;
using nlohmann::json;
using ::testing::HasSubstr;

std::set<std::string> keys_of(const json& doc) {
  std::set<std::string> keys;
  for (const auto& item : doc.items()) keys.insert(item.key());
  return keys;
}

/// A solved action for n_u = 2, n_a = 3, n_av = 1, n_af = 2, n_lambda = 2, with numbers that a
/// printer with too few digits would change.
Action solved_action() {
  Action a;
  a.n_av = 1;
  a.n_af = 2;
  a.R_a.resize(3, 3);
  a.R_a << 0.6, 0.8, 0.0,  //
      0.0, 0.0, 1.0,       //
      0.8, -0.6, 1.0 / 3.0;
  a.w_av.resize(1);
  a.w_av << 0.1;
  a.eta_af.resize(2);
  a.eta_af << -2.0 / 3.0, 1e-300;
  a.lambda = Eigen::VectorXd{{12.345678901234567, -0.0}};
  a.f = Eigen::VectorXd{{0.0, 0.0, 3.0e17, 4.9e-324, -7.0}};
  a.cost = -0.07523456789012345;
  a.info.status = Status::kSolved;
  a.info.solve_time_us = 123.5;
  return a;
}

std::vector<double> numbers(const json& array) {
  return array.get<std::vector<double>>();
}

TEST(ActionFile, SolvedActionHasEveryKeyAndExactNumbers) {
  const Action a = solved_action();
  const json doc = json::parse(hfvc::io::format_action(a));
  EXPECT_EQ(keys_of(doc),
            (std::set<std::string>{"format", "status", "message", "n_av", "n_af", "R_a", "C",
                                   "w_av", "eta_af", "lambda", "f", "cost", "solve_time_us"}));
  EXPECT_EQ(doc["format"], "hfvc-action-1");
  EXPECT_EQ(doc["status"], "solved");
  EXPECT_EQ(doc["message"], "");
  EXPECT_EQ(doc["n_av"], 1);
  EXPECT_EQ(doc["n_af"], 2);
  ASSERT_EQ(doc["R_a"].size(), 3u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(doc["R_a"][i][j].get<double>(), a.R_a(i, j));
  // C = [0, R_a(n_af:, :)], n_av x n.
  ASSERT_EQ(doc["C"].size(), 1u);
  EXPECT_EQ(numbers(doc["C"][0]), (std::vector<double>{0.0, 0.0, 0.8, -0.6, 1.0 / 3.0}));
  EXPECT_EQ(numbers(doc["w_av"]), (std::vector<double>{0.1}));
  EXPECT_EQ(numbers(doc["eta_af"]), (std::vector<double>{-2.0 / 3.0, 1e-300}));
  EXPECT_EQ(numbers(doc["lambda"]), (std::vector<double>{12.345678901234567, -0.0}));
  EXPECT_TRUE(std::signbit(doc["lambda"][1].get<double>()));
  EXPECT_EQ(numbers(doc["f"]), (std::vector<double>{0.0, 0.0, 3.0e17, 4.9e-324, -7.0}));
  EXPECT_EQ(doc["cost"].get<double>(), -0.07523456789012345);
  EXPECT_EQ(doc["solve_time_us"].get<double>(), 123.5);
}

TEST(ActionFile, EqualActionsGiveEqualText) {
  EXPECT_EQ(hfvc::io::format_action(solved_action()), hfvc::io::format_action(solved_action()));
}

TEST(ActionFile, InfeasibleForceKeepsTheDimensions) {
  Action a = solved_action();
  a.info.status = Status::kInfeasibleForce;
  const json doc = json::parse(hfvc::io::format_action(a));
  EXPECT_EQ(keys_of(doc), (std::set<std::string>{"format", "status", "message", "n_av", "n_af"}));
  EXPECT_EQ(doc["status"], "infeasible_force");
  EXPECT_THAT(doc["message"].get<std::string>(), HasSubstr("guards"));
  EXPECT_EQ(doc["n_av"], 1);
  EXPECT_EQ(doc["n_af"], 2);
}

TEST(ActionFile, UndeterminedDimensionsAreLeftOut) {
  Action a = solved_action();
  a.info.status = Status::kInfeasibleVelocity;
  a.n_av = 0;
  a.n_af = 0;  // n_av + n_af != n_a: Algorithm 1 stopped before eq. 10
  const json doc = json::parse(hfvc::io::format_action(a));
  EXPECT_EQ(keys_of(doc), (std::set<std::string>{"format", "status", "message"}));
  EXPECT_EQ(doc["status"], "infeasible_velocity");
  EXPECT_THAT(doc["message"].get<std::string>(), HasSubstr("goal"));
}

TEST(ActionFile, ActionNeverSolvedHasOnlyItsStatus) {
  const json doc = json::parse(hfvc::io::format_action(Action{}));
  EXPECT_EQ(keys_of(doc), (std::set<std::string>{"format", "status", "message"}));
  EXPECT_EQ(doc["status"], "not_run");
}

TEST(ActionFile, ReasonIsAppendedToTheMessage) {
  Action a = solved_action();
  a.info.status = Status::kNumericalFailure;
  EXPECT_EQ(hfvc::io::action_message(a, "Ipopt: Maximum_Iterations_Exceeded"),
            "a numerical step of the solver broke down: Ipopt: Maximum_Iterations_Exceeded");
  const json doc = json::parse(hfvc::io::format_action(a, "Ipopt: Maximum_Iterations_Exceeded"));
  EXPECT_THAT(doc["message"].get<std::string>(), HasSubstr("Maximum_Iterations_Exceeded"));
  // A solved action's message stays empty whatever the back end said.
  EXPECT_EQ(hfvc::io::action_message(solved_action(), "anything"), "");
}

TEST(ActionFile, NonFiniteSolvedActionIsRefusedByName) {
  Action a = solved_action();
  a.lambda(1) = std::numeric_limits<double>::quiet_NaN();
  try {
    hfvc::io::format_action(a);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "lambda[1]: not a finite number");
  }
}

TEST(ActionFile, InconsistentSolvedActionIsRefusedByName) {
  Action a = solved_action();
  a.w_av.resize(2);
  a.w_av.setZero();
  try {
    hfvc::io::format_action(a);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("w_av: has 2 entries, expected 1"));
  }
}

}  // namespace
