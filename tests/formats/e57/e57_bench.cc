// Read throughput of the E57 reader: writes a scan of 5 million scaled-integer points (with
// intensity and colour when --attributes is given), then reads it back several times from the
// page cache and prints the best points per second. One thread.
//
//   e57_bench [--points=N] [--attributes] [--dir=DIR]

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "common/formats/byte_source.h"
#include "common/formats/e57/e57_reader.h"
#include "common/formats/e57/e57_writer.h"
#include "tests/formats/e57/e57_test_util.h"

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

void Check(const absl::Status& s) {
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.ToString().c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace scanforge;
  size_t points = 5'000'000;
  uint32_t fields = 0;
  std::string dir = "/tmp";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--points=", 9) == 0)
      points = std::strtoull(argv[i] + 9, nullptr, 10);
    if (std::strcmp(argv[i], "--attributes") == 0) fields = kFieldIntensity | kFieldColor;
    if (std::strncmp(argv[i], "--dir=", 6) == 0) dir = argv[i] + 6;
  }
  const std::string path = dir + "/e57_bench_" + std::to_string(getpid()) + ".e57";

  const Clock::time_point write_start = Clock::now();
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
  Check(writer.status());
  ScanInfo info;
  info.fields = fields;
  Check((*writer)->BeginScan(info));
  constexpr size_t kBlock = 1 << 16;
  for (size_t done = 0; done < points; done += kBlock) {
    const size_t n = std::min(kBlock, points - done);
    Check((*writer)->Write(e57_test::SyntheticPoints(n, fields, 1, static_cast<uint32_t>(done))));
  }
  Check((*writer)->Finish());
  const double write_seconds = Seconds(write_start);

  double best = 1e300;
  size_t read = 0;
  for (int run = 0; run < 5; ++run) {
    const Clock::time_point start = Clock::now();
    absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
    Check(source.status());
    absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenE57Reader(*std::move(source));
    Check(reader.status());
    Check((*reader)->NextScan().status());
    PointBlock block;
    read = 0;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(kBlock, &block);
      Check(n.status());
      if (*n == 0) break;
      read += *n;
    }
    best = std::min(best, Seconds(start));
  }
  unlink(path.c_str());
  if (read != points) {
    std::fprintf(stderr, "read %zu points, wrote %zu\n", read, points);
    return 1;
  }
  std::printf(
      "e57 %s: %zu points, write %.2f s (%.1f M points/s), read best of 5 %.3f s "
      "(%.1f M points/s)\n",
      fields != 0 ? "xyz+intensity+rgb" : "xyz", points, write_seconds,
      points / write_seconds / 1e6, best, points / best / 1e6);
  return 0;
}
