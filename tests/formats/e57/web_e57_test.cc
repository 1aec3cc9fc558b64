// Files from our writer read by web-e57, the Rust e57 crate built to WebAssembly and run by node
// (validate_with_web_e57.mjs): counts, world-frame bounds and colours must agree with what we
// wrote. Without node, or without the package and a way to install it, the test fails: it must
// never pass by checking nothing.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/formats/e57/e57_writer.h"
#include "tests/formats/e57/e57_test_util.h"

namespace scanforge::e57_test {
namespace {

using Coordinates = E57WriterOptions::Coordinates;

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CommandResult Run(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Empty when node and the package are ready; else what is missing. Installs the package from
// the committed lock file on first use, so a fresh checkout needs nothing done by hand.
const std::string& WebE57Problem() {
  static const std::string problem = []() -> std::string {
    if (Run("command -v node").exit_code != 0) {
      return "node is not on PATH: web-e57 validation needs Node.js 18 or later "
             "(Debian: apt-get install nodejs npm)";
    }
    const std::string wasm = std::string(WEB_E57_DIR) + "/node_modules/web-e57/e57_bg.wasm";
    struct stat st;
    if (stat(wasm.c_str(), &st) == 0) return "";
    if (Run("command -v npm").exit_code != 0) {
      return absl::StrCat(wasm, " is missing and npm is not on PATH to install it");
    }
    const CommandResult install =
        Run(absl::StrCat("npm ci --prefix '", WEB_E57_DIR, "' --no-audit --no-fund"));
    if (install.exit_code != 0 || stat(wasm.c_str(), &st) != 0) {
      return absl::StrCat("npm ci --prefix ", WEB_E57_DIR, " failed:\n", install.output);
    }
    return "";
  }();
  return problem;
}

struct Cloud {
  size_t points = 0;
  Box box;
  uint64_t color_sum[3] = {0, 0, 0};
};

// What web-e57 makes of a file, one entry per data3D.
std::vector<Cloud> ReadWithWebE57(const std::string& path) {
  const CommandResult result = Run(absl::StrCat("node '", WEB_E57_SCRIPT, "' '", path, "'"));
  EXPECT_EQ(result.exit_code, 0) << "web-e57 could not read " << path << ":\n" << result.output;
  std::vector<Cloud> clouds;
  std::istringstream lines(result.output);
  std::string word;
  while (lines >> word) {
    EXPECT_EQ(word, "cloud") << result.output;
    if (word != "cloud") break;
    size_t index;
    Cloud cloud;
    lines >> index >> cloud.points >> cloud.box.min.x() >> cloud.box.min.y() >> cloud.box.min.z() >>
        cloud.box.max.x() >> cloud.box.max.y() >> cloud.box.max.z() >> cloud.color_sum[0] >>
        cloud.color_sum[1] >> cloud.color_sum[2];
    EXPECT_EQ(index, clouds.size());
    clouds.push_back(cloud);
  }
  return clouds;
}

struct Scan {
  ScanInfo info;
  PointBlock points;
};

std::vector<Scan> Survey() {
  std::vector<Scan> scans(3);
  const uint32_t all = kFieldIntensity | kFieldColor | kFieldRowColumn;
  scans[0].info.name = "big";
  scans[0].info.fields = all;
  scans[0].info.rows = 301;
  scans[0].info.columns = 400;
  scans[0].info.pose.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.1, 1).normalized());
  scans[0].info.pose.translation = {1000.25, -2000.5, 12.125};
  scans[0].points = SyntheticPoints(120'001, all, 400, 42);
  scans[1].info.name = "empty";
  scans[1].info.fields = kFieldIntensity;
  scans[2].info.name = "small";
  scans[2].info.pose.translation = {-5, 6, -7};
  scans[2].points = SyntheticPoints(11, 0, 1, 43);
  return scans;
}

// What the file should read as: the points as stored (quantised), moved into the world frame.
Cloud Expected(const Scan& scan, Coordinates coordinates, double scale) {
  Cloud cloud;
  cloud.points = scan.points.size();
  const auto stored = [&](double v) {
    switch (coordinates) {
      case Coordinates::kFloat:
        return static_cast<double>(static_cast<float>(v));
      case Coordinates::kDouble:
        break;
      case Coordinates::kScaledInteger:
        return static_cast<double>(std::llround(v / scale)) * scale;
    }
    return v;
  };
  for (size_t i = 0; i < scan.points.size(); ++i) {
    cloud.box.Add(scan.info.pose.Apply(
        {stored(scan.points.x[i]), stored(scan.points.y[i]), stored(scan.points.z[i])}));
    if (scan.points.has(kFieldColor)) {
      cloud.color_sum[0] += scan.points.red[i];
      cloud.color_sum[1] += scan.points.green[i];
      cloud.color_sum[2] += scan.points.blue[i];
    }
  }
  return cloud;
}

class WebE57Test : public ::testing::TestWithParam<Coordinates> {};

TEST_P(WebE57Test, ReadsWhatWeWrote) {
  ASSERT_EQ(WebE57Problem(), "");
  E57WriterOptions options;
  options.coordinates = GetParam();
  const TempFile temp(absl::StrCat("web_", static_cast<int>(GetParam()), ".e57"));
  const std::string& path = temp.path();
  const std::vector<Scan> scans = Survey();
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path, options);
    ASSERT_TRUE(writer.ok()) << writer.status();
    for (const Scan& scan : scans) {
      ASSERT_TRUE((*writer)->BeginScan(scan.info).ok());
      for (size_t at = 0; at < scan.points.size(); at += 30'000) {
        const size_t end = std::min(scan.points.size(), at + 30'000);
        ASSERT_TRUE((*writer)->Write(Slice(scan.points, at, end)).ok());
      }
    }
    ASSERT_TRUE((*writer)->Finish().ok());
  }
  const std::vector<Cloud> clouds = ReadWithWebE57(path);
  ASSERT_EQ(clouds.size(), scans.size());
  for (size_t s = 0; s < scans.size(); ++s) {
    SCOPED_TRACE(scans[s].info.name);
    const Cloud expected = Expected(scans[s], GetParam(), options.scale);
    EXPECT_EQ(clouds[s].points, expected.points);
    if (expected.points == 0) continue;
    for (int k = 0; k < 3; ++k) {
      // Each side applies the pose in its own arithmetic, the crate partly in single precision
      // when the coordinates are single floats.
      const double relative = GetParam() == Coordinates::kFloat ? 4e-7 : 1e-12;
      const double tolerance =
          relative * std::max(1.0, std::abs(expected.box.max[k]) + std::abs(expected.box.min[k]));
      EXPECT_NEAR(clouds[s].box.min[k], expected.box.min[k], tolerance) << k;
      EXPECT_NEAR(clouds[s].box.max[k], expected.box.max[k], tolerance) << k;
      EXPECT_EQ(clouds[s].color_sum[k], expected.color_sum[k]) << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, WebE57Test,
                         ::testing::Values(Coordinates::kFloat, Coordinates::kDouble,
                                           Coordinates::kScaledInteger),
                         CoordinatesName);

// The validator itself, on a file written by other software.
TEST(WebE57, ReadsTheReferenceBunny) {
  ASSERT_EQ(WebE57Problem(), "");
  const std::vector<Cloud> clouds = ReadWithWebE57(SharedE57("bunnyDouble.e57"));
  ASSERT_EQ(clouds.size(), 1u);
  EXPECT_EQ(clouds[0].points, 30571u);
  EXPECT_NEAR(clouds[0].box.min.x(), -0.094689, 1e-9);
  EXPECT_NEAR(clouds[0].box.max.y(), 0.187321, 1e-9);
}

}  // namespace
}  // namespace scanforge::e57_test
