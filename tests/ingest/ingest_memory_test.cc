// Ingest streams: peak memory stays flat however large the survey. The real `scanforge ingest`
// runs in a child process on E57 files of 3 M and 9 M points; its peak resident set (from
// wait4) must not grow with the input, and must stay under a cap far below what holding the
// larger survey would take. Tiles buffer up to SurveyWriterOptions::block_points points each, so
// memory grows with the input only until every tile's buffer has filled once (a 60 x 40 m floor
// has 24 tiles: 1.6 M points); both sizes are past that.
#include <cmath>
#include <cstdio>

#include "common/formats/e57/e57_writer.h"
#include "gtest/gtest.h"
#include "tests/testing/cli_process.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

// A scan of `points` points on a 60 m x 40 m floor, written in blocks.
void WriteSurvey(const std::string& path, int points) {
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
  ASSERT_TRUE(writer.ok()) << writer.status();
  ScanInfo scan;
  scan.name = "station";
  scan.pose.translation = Eigen::Vector3d(30, 20, 1.5);
  scan.origin = scan.pose.translation;
  scan.fields = kFieldIntensity;
  ASSERT_TRUE((*writer)->BeginScan(scan).ok());
  constexpr int kBlock = 100'000;
  for (int start = 0; start < points; start += kBlock) {
    PointBlock block;
    block.Reset(kFieldIntensity);
    for (int i = start; i < std::min(points, start + kBlock); ++i) {
      const double angle = i * 0.618034 * 2 * M_PI;
      const double radius = 1.0 + 29.0 * std::fmod(i * 0.0001234, 1.0);
      block.x.push_back(radius * std::cos(angle));
      block.y.push_back(radius * std::sin(angle) * 0.66);
      block.z.push_back(-1.5 + 0.001 * (i % 5));
      block.intensity.push_back(static_cast<float>(i % 100) / 100.f);
    }
    ASSERT_TRUE((*writer)->Write(block).ok());
  }
  ASSERT_TRUE((*writer)->Finish().ok());
}

// Peak RSS in MiB of `scanforge ingest FILE --data_dir=DIR`; fails the test if it fails.
long IngestPeakMiB(const std::string& file, const std::string& data_dir) {
  const ProcessRun run = RunProcess({SCANFORGE_CLI_BIN, "ingest", file, "--data_dir=" + data_dir});
  EXPECT_TRUE(run.ok) << "ingest of " << file << " failed";
  return run.peak_mib;
}

TEST(IngestMemoryTest, PeakMemoryIsFlatInTheSurveySize) {
  TempDir dir;
  const std::string small = dir.path() + "/small.e57", large = dir.path() + "/large.e57";
  WriteSurvey(small, 3'000'000);
  WriteSurvey(large, 9'000'000);
  const long small_mib = IngestPeakMiB(small, dir.path() + "/data-small");
  const long large_mib = IngestPeakMiB(large, dir.path() + "/data-large");
  std::printf("peak RSS of scanforge ingest: 3 M points %ld MiB, 9 M points %ld MiB\n", small_mib,
              large_mib);
  // Holding 9 M points as doubles alone would take 206 MiB.
  constexpr long kCapMiB = 160;
  EXPECT_LT(large_mib, kCapMiB) << "9 M points peaked at " << large_mib << " MiB";
  EXPECT_LT(large_mib, small_mib + 24)
      << "3 M points: " << small_mib << " MiB, 9 M points: " << large_mib << " MiB";
}

}  // namespace
}  // namespace scanforge
