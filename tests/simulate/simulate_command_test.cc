#include "tools/simulate/simulate_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "tests/testing/temp_dir.h"
#include "tools/simulate/simulate_flags.h"

namespace scanforge::simulate {
namespace {

int RunCommand(std::vector<std::string> args) {
  args.insert(args.begin(), "scanforge-simulate");
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  return RunSimulateCommand(static_cast<int>(argv.size()), argv.data());
}

TEST(SimulateFlagsTest, ParsesEveryFlag) {
  std::vector<std::string> args = {"p",
                                   "--out=/tmp/x",
                                   "--seed",
                                   "7",
                                   "--hall=30x20x8",
                                   "--stations=1,2;3.5,4",
                                   "--step-mrad=15",
                                   "--threads=1",
                                   "--grid_resolution=0.02",
                                   "--format=none"};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  absl::StatusOr<SimulateFlags> flags =
      ParseSimulateFlags(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(flags.ok()) << flags.status();
  EXPECT_EQ(flags->out_dir, "/tmp/x");
  EXPECT_EQ(flags->survey.seed, 7u);
  EXPECT_EQ(flags->survey.scene.hall.length, 30);
  EXPECT_EQ(flags->survey.scene.hall.width, 20);
  EXPECT_EQ(flags->survey.scene.hall.height, 8);
  ASSERT_EQ(flags->survey.stations.positions.size(), 2u);
  EXPECT_EQ(flags->survey.stations.positions[1], Eigen::Vector2d(3.5, 4));
  EXPECT_EQ(flags->survey.scanner.step_mrad, 15);
  EXPECT_EQ(flags->survey.threads, 1);
  EXPECT_EQ(flags->ground_truth.grid_resolution, 0.02);
  EXPECT_EQ(flags->format, "none");
}

TEST(SimulateCommandTest, WritesASurveyDirectory) {
  TempDir dir;
  const std::string out = absl::StrCat(dir.path(), "/survey");
  ASSERT_EQ(RunCommand({"--out", out, "--hall=20x15", "--stations=2", "--step_mrad=30",
                        "--grid_resolution=0.1"}),
            0);
  for (const char* file : {"points.e57", "labels.bin", "floor_height.f32", "floor_height.json",
                           "floor_plan.json", "survey.json"}) {
    EXPECT_TRUE(std::filesystem::exists(absl::StrCat(out, "/", file))) << file;
  }
}

TEST(SimulateCommandTest, UsageErrorsExitTwo) {
  EXPECT_EQ(RunCommand({}), 2);  // no --out
  EXPECT_EQ(RunCommand({"--out=/tmp/x", "--bogus=1"}), 2);
  EXPECT_EQ(RunCommand({"--out=/tmp/x", "--hall=60"}), 2);
  EXPECT_EQ(RunCommand({"--out=/tmp/x", "--stations=0"}), 2);
  TempDir dir;
  const std::string out = absl::StrCat(dir.path(), "/not-created");
  EXPECT_EQ(RunCommand({"--out", out, "--format=dwg"}), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(RunCommand({"--help"}), 0);
}

}  // namespace
}  // namespace scanforge::simulate
