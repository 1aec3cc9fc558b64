// The survey through every format of the registry, read back with the repository's readers.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/formats/byte_source.h"
#include "common/formats/registry.h"
#include "tests/testing/temp_dir.h"
#include "tools/simulate/simulate_command.h"

namespace scanforge::simulate {
namespace {

struct Read {
  int scans = 0;
  uint64_t points = 0;
  std::vector<ScanInfo> infos;
};

class PointFormatsTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PointFormatsTest, ReadsBackWhatWasSimulated) {
  const std::string& format = GetParam();
  TempDir dir;
  std::vector<std::string> args = {"scanforge-simulate",
                                   "--out",
                                   dir.path(),
                                   "--hall=20x15",
                                   "--stations=2",
                                   "--step_mrad=30",
                                   "--grid_resolution=0.1",
                                   "--format=" + format};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  ASSERT_EQ(RunSimulateCommand(static_cast<int>(argv.size()), argv.data()), 0);

  // labels.bin's header holds the count of points written.
  absl::StatusOr<std::unique_ptr<ByteSource>> labels =
      OpenFileSource(absl::StrCat(dir.path(), "/labels.bin"));
  ASSERT_TRUE(labels.ok());
  uint64_t expected = 0;
  ASSERT_TRUE((*labels)->ReadAt(16, absl::MakeSpan(reinterpret_cast<char*>(&expected), 8)).ok());
  ASSERT_GT(expected, 10000u);

  absl::StatusOr<std::unique_ptr<PointReader>> reader =
      OpenPointReader(absl::StrCat(dir.path(), "/points.", format));
  ASSERT_TRUE(reader.ok()) << reader.status();
  Read read;
  PointBlock block;
  while (true) {
    absl::StatusOr<std::optional<ScanInfo>> scan = (*reader)->NextScan();
    ASSERT_TRUE(scan.ok()) << scan.status();
    if (!scan->has_value()) break;
    read.infos.push_back(**scan);
    ++read.scans;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(65536, &block);
      ASSERT_TRUE(n.ok()) << n.status();
      if (*n == 0) break;
      read.points += *n;
    }
  }
  // Structured formats keep the scans, their grids and poses; the others hold one cloud.
  if (format == "e57" || format == "ptx") {
    ASSERT_EQ(read.scans, 2);
    for (const ScanInfo& info : read.infos) {
      EXPECT_GT(info.rows, 0);
      EXPECT_GT(info.columns, 0);
      EXPECT_NEAR(info.pose.translation.z(), 1.5, 0.5);
    }
  }
  // PTX stores whole grids, but the reader skips the placeholders of rays without a return.
  EXPECT_EQ(read.points, expected);
}

INSTANTIATE_TEST_SUITE_P(Formats, PointFormatsTest,
                         ::testing::Values("e57", "ptx", "las", "ply", "pcd", "xyz"));

}  // namespace
}  // namespace scanforge::simulate
