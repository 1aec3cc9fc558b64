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

absl::StatusOr<SimulateFlags> Parse(const std::vector<std::string>& args) {
  SimulateFlags flags;
  const cli::FlagSet set = SimulateFlagSet("scanforge simulate", &flags);
  absl::StatusOr<std::vector<std::string>> positional = set.ParseArgs(args);
  if (!positional.ok()) return positional.status();
  if (absl::Status status = CheckSimulateCommandLine(*positional, flags); !status.ok()) {
    return status;
  }
  return flags;
}

TEST(SimulateFlagsTest, ParsesEveryFlag) {
  absl::StatusOr<SimulateFlags> flags = Parse({"--out=/tmp/x",
                                               "--seed",
                                               "7",
                                               "--hall=30x20x8",
                                               "--stations=1,2;3.5,4",
                                               "--step-mrad=15",
                                               "--threads=1",
                                               "--grid_resolution=0.02",
                                               "--format=none",
                                               "--station_spacing=12",
                                               "--mixed_pixels=0.05",
                                               "--outliers=1e-4",
                                               "--tilt_deg=0.03",
                                               "--registration_mm=2",
                                               "--registration_deg=0.005",
                                               "--range_noise_mm=2",
                                               "--range_noise_ppm=10",
                                               "--mezzanine_stations=2",
                                               "--pit_depth=0.5",
                                               "--pit_side_run=0.2",
                                               "--ramp_slope=0.15",
                                               "--ramp_rise=0.6"});
  ASSERT_TRUE(flags.ok()) << flags.status();
  EXPECT_EQ(flags->out_dir, "/tmp/x");
  const SurveyOptions& survey = flags->survey;
  EXPECT_EQ(survey.seed, 7u);
  EXPECT_EQ(survey.scene.hall.length, 30);
  EXPECT_EQ(survey.scene.hall.width, 20);
  EXPECT_EQ(survey.scene.hall.height, 8);
  ASSERT_EQ(survey.stations.positions.size(), 2u);
  EXPECT_EQ(survey.stations.positions[1], Eigen::Vector2d(3.5, 4));
  EXPECT_EQ(survey.stations.spacing, 12);
  EXPECT_EQ(survey.scanner.step_mrad, 15);
  EXPECT_TRUE(survey.station_steps_mrad.empty());
  EXPECT_EQ(survey.threads, 1);
  EXPECT_EQ(flags->ground_truth.grid_resolution, 0.02);
  EXPECT_EQ(flags->format, "none");
  EXPECT_EQ(survey.scanner.mixed_pixel_fraction, 0.05);
  EXPECT_EQ(survey.scanner.outlier_fraction, 1e-4);
  EXPECT_EQ(survey.scanner.max_tilt_deg, 0.03);
  EXPECT_DOUBLE_EQ(survey.max_registration_shift, 0.002);
  EXPECT_EQ(survey.max_registration_turn_deg, 0.005);
  EXPECT_DOUBLE_EQ(survey.scanner.range_noise, 0.002);
  EXPECT_DOUBLE_EQ(survey.scanner.range_noise_per_m, 1e-5);
  EXPECT_EQ(survey.stations.mezzanine_count, 2);
  EXPECT_EQ(survey.scene.floor.pit_depth, 0.5);
  EXPECT_EQ(survey.scene.floor.pit_side_run, 0.2);
  EXPECT_EQ(survey.scene.floor.ramp_slope, 0.15);
  EXPECT_EQ(survey.scene.floor.ramp_rise, 0.6);
}

TEST(SimulateFlagsTest, DefaultsAreTheLibrarysDefaults) {
  absl::StatusOr<SimulateFlags> flags = Parse({"--out=/tmp/x"});
  ASSERT_TRUE(flags.ok()) << flags.status();
  const SurveyOptions defaults;
  EXPECT_EQ(flags->survey.scanner.step_mrad, defaults.scanner.step_mrad);
  EXPECT_EQ(flags->survey.scanner.range_noise, defaults.scanner.range_noise);
  EXPECT_EQ(flags->survey.scanner.range_noise_per_m, defaults.scanner.range_noise_per_m);
  EXPECT_EQ(flags->survey.scanner.mixed_pixel_fraction, 0);
  EXPECT_EQ(flags->survey.scene.racks.rows, defaults.scene.racks.rows);
  EXPECT_EQ(flags->format, "e57");
}

TEST(SimulateFlagsTest, StepListIsCycledOverTheStations) {
  absl::StatusOr<SimulateFlags> flags = Parse({"--out=/tmp/x", "--step_mrad=2.5,10"});
  ASSERT_TRUE(flags.ok()) << flags.status();
  EXPECT_EQ(flags->survey.scanner.step_mrad, 2.5);
  EXPECT_EQ(flags->survey.station_steps_mrad, (std::vector<double>{2.5, 10}));
}

TEST(SimulateFlagsTest, LayoutSetsFixturesWhateverTheOrder) {
  absl::StatusOr<SimulateFlags> before = Parse({"--layout=high_bay", "--hall=80x50", "--out=x"});
  absl::StatusOr<SimulateFlags> after = Parse({"--hall=80x50", "--layout=high_bay", "--out=x"});
  ASSERT_TRUE(before.ok()) << before.status();
  ASSERT_TRUE(after.ok()) << after.status();
  for (const SimulateFlags* flags : {&*before, &*after}) {
    EXPECT_EQ(flags->survey.scene.hall.length, 80);
    EXPECT_EQ(flags->survey.scene.racks.aisle, 1.8);
    EXPECT_FALSE(flags->survey.scene.mezzanine.enabled);
  }
}

TEST(SimulateFlagsTest, BadValuesNameTheirFlag) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--out=x", "--mixed_pixels=1.5"},
                                             {"--out=x", "--outliers=-0.1"},
                                             {"--out=x", "--step_mrad=2.5,0"},
                                             {"--out=x", "--layout=castle"},
                                             {"--out=x", "--mezzanine_stations=-1"},
                                             {"--out=x", "--tilt_deg=abc"}}) {
    absl::StatusOr<SimulateFlags> flags = Parse(args);
    ASSERT_FALSE(flags.ok()) << args[1];
    const std::string name = args[1].substr(0, args[1].find('='));
    EXPECT_NE(flags.status().message().find(name), std::string::npos) << flags.status();
  }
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
  EXPECT_EQ(RunCommand({"--out=/tmp/x", "stray"}), 2);  // no positional arguments
  TempDir dir;
  const std::string out = absl::StrCat(dir.path(), "/not-created");
  EXPECT_EQ(RunCommand({"--out", out, "--format=dwg"}), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(RunCommand({"--help"}), 0);
}

}  // namespace
}  // namespace scanforge::simulate
