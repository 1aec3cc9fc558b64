// The ground job keeps its memory flat in the survey size: `scanforge simulate`, `ingest` and
// `ground` run as child processes on a 28 x 14 m hall (8 stations, 1.3 M points, 0.18 M
// down-sampled candidates) and a 56 x 56 m one (64 stations, 10.5 M points, 2.5 M candidates) at
// 10 mrad, with a 16 MiB candidate cache that the larger survey's candidates (~70 MB) overflow.
// The job's peak resident set (wait4) must not grow by more than about half of what holding the
// larger survey's candidates would add (with a cache that holds them all it peaks at ~230 MiB),
// let alone its points (250 MB as doubles). The grid is at 5 cm so that the PNG images, which
// follow the floor up to MapRenderOptions::max_map_pixels, stay small next to that.
#include <cstdio>
#include <fstream>
#include <string>

#include "gtest/gtest.h"
#include "tests/testing/cli_process.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

// The survey id `scanforge ingest` printed last.
std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// Peak RSS in MiB of the ground job on a simulated LxW hall; fails the test if a step fails.
long GroundPeakMiB(const std::string& dir, const std::string& hall) {
  const std::string root = dir + "/" + hall;
  EXPECT_TRUE(RunProcess({SCANFORGE_CLI_BIN, "simulate", "--out=" + root + "/sim", "--hall=" + hall,
                          "--station_spacing=7", "--step_mrad=10", "--format=e57"})
                  .ok)
      << "simulate " << hall;
  EXPECT_TRUE(RunProcess({SCANFORGE_CLI_BIN, "ingest", root + "/sim/points.e57",
                          "--data_dir=" + root + "/data"},
                         root + "/ingest.out")
                  .ok)
      << "ingest " << hall;
  const ProcessRun ground =
      RunProcess({SCANFORGE_CLI_BIN, "ground", "--survey=" + LastLine(root + "/ingest.out"),
                  "--data_dir=" + root + "/data", "--out=" + root + "/out", "--cache_mib=16",
                  "--grid_resolution=0.05"});
  EXPECT_TRUE(ground.ok) << "ground " << hall;
  return ground.peak_mib;
}

TEST(GroundMemoryTest, PeakMemoryIsFlatInTheSurveySize) {
  TempDir dir;
  const long small_mib = GroundPeakMiB(dir.path(), "28x14");
  const long large_mib = GroundPeakMiB(dir.path(), "56x56");
  std::printf("peak RSS of scanforge ground: 8 stations %ld MiB, 64 stations %ld MiB\n", small_mib,
              large_mib);
  EXPECT_GT(small_mib, 0);
  // Here (Debian 12, 2 threads) 134-141 and 157 MiB: the cache filling up and denser tiles.
  EXPECT_LT(large_mib, small_mib + 40)
      << "8 stations: " << small_mib << " MiB, 64 stations: " << large_mib << " MiB";
}

}  // namespace
}  // namespace scanforge
