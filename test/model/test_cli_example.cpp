// `hfvc example` (apps/hfvc/cmd_example.cpp), run as the real built program: it writes the problem
// file of one step, the same problem as the builders, and nothing else; bad command lines get one
// line on standard error and exit status 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hfvc/io/problem_file.hpp"
#include "hfvc/model/block_tilting.hpp"
#include "hfvc/model/bottle_rotation.hpp"
#include "hfvc/model/flip_against_corner.hpp"
#include "hfvc/model/scene_model.hpp"
#include "io/run_command.hpp"

namespace hfvc::model {
namespace {

using ::testing::HasSubstr;

const double kDeg = std::acos(-1.0) / 180.0;

class CliExample : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "hfvc_cli_example_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  hfvc::test::CommandResult hfvc(std::vector<std::string> args) const {
    args.insert(args.begin(), {HFVC_CLI, "example"});
    return hfvc::test::run_command(args, dir_);
  }

  /// The command writes the problem of @p scene (and nothing else: the whole output parses).
  void expect_problem(const std::vector<std::string>& args, const Scene& scene) const {
    const auto r = hfvc(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const Problem printed = io::parse_problem(r.out);
    const Problem built = build_problem(scene);
    EXPECT_EQ(printed.name, built.name);
    EXPECT_EQ(printed.n_u, built.n_u);
    EXPECT_EQ(printed.n_a, built.n_a);
    EXPECT_EQ(printed.n_lambda, built.n_lambda);
    EXPECT_EQ(printed.n_sliding, built.n_sliding);
    const auto near = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
      return a.rows() == b.rows() && a.cols() == b.cols() &&
             (a.size() == 0 || (a - b).cwiseAbs().maxCoeff() < 1e-12);
    };
    EXPECT_TRUE(near(printed.N_all, built.N_all));
    EXPECT_TRUE(near(printed.G, built.G));
    EXPECT_TRUE(near(printed.b_G, built.b_G));
    EXPECT_TRUE(near(printed.F, built.F));
    EXPECT_TRUE(near(printed.A, built.A));
    EXPECT_TRUE(near(printed.b_A, built.b_A));
    EXPECT_TRUE(near(printed.Aeq, built.Aeq));
    EXPECT_TRUE(near(printed.beq, built.beq));
  }

  void expect_unusable(const std::vector<std::string>& args, const std::string& what) const {
    const auto r = hfvc(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_THAT(r.err, HasSubstr(what));
  }

  std::string dir_;
};

TEST_F(CliExample, WritesTheBuildersProblems) {
  expect_problem({"block-tilting", "--angle", "30"}, block_tilting_scene({}, 30 * kDeg));
  BlockTiltingSetup com;
  com.gravity_at_com = true;
  com.cone_sides = 8;
  expect_problem({"block-tilting", "--angle", "12.5", "--gravity-at-com", "--cone-sides", "8"},
                 block_tilting_scene(com, 12.5 * kDeg));
  com.cone_sides = 6;
  expect_problem({"block-tilting", "--angle", "20", "--scene",
                  std::string(HFVC_SOURCE_DIR) + "/examples/scenes/block_tilting_com.json"},
                 [&] {
                   Scene s = block_tilting_scene(com, 20 * kDeg);
                   s.name = "block_tilting_com";
                   return s;
                 }());
  expect_problem({"bottle-rotation", "--angle", "11.459"},
                 bottle_rotation_scene({}, 11.459 * kDeg));
  BottleRotationSetup authors;
  authors.pressing = false;
  authors.gravity_at_com = false;
  expect_problem({"bottle-rotation", "--angle", "5", "--pull", "--gravity-at-origin"},
                 bottle_rotation_scene(authors, 5 * kDeg));
  expect_problem({"flip-against-corner"}, flip_against_corner_scene({}, 45 * kDeg));
  expect_problem({"flip-against-corner", "--angle", "50"},
                 flip_against_corner_scene({}, 50 * kDeg));
}

TEST_F(CliExample, BadCommandLinesAreRefused) {
  expect_unusable({"block-tilting"}, "--angle");
  expect_unusable({"block-tilting", "--angle", "91"}, "--angle");
  expect_unusable({"block-tilting", "--angle", "ten"}, "--angle");
  expect_unusable({"bottle-rotation", "--angle", "nan"}, "--angle");
  expect_unusable({"flip-against-corner", "--angle", "0"}, "--angle");
  expect_unusable({"block-tilting", "--angle", "5", "--scene", dir_ + "/missing.json"},
                  "--scene: cannot read");
  expect_unusable({"block-tilting", "--angle", "5", "--gravity-at-com", "--scene", "x.json"},
                  "excludes");
  expect_unusable({"spinning-top"}, "subcommand");
}

}  // namespace
}  // namespace hfvc::model
