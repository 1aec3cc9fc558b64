// PTX read speed: writes a gridded, coloured scan of about N points (default 3 M; 1 cell in 20 a
// placeholder) to a temporary file, reads it once to fill the page cache, then times full reads
// on this thread and prints the best as points/s.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "common/formats/ptx/ptx_reader.h"
#include "common/formats/ptx/ptx_writer.h"

namespace scanforge {
namespace {

constexpr int kRows = 1000;
constexpr size_t kBlock = 65536;

absl::Status WriteScan(const std::string& path, int64_t points) {
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPtxWriter(path);
  if (!writer.ok()) return writer.status();
  ScanInfo info;
  info.rows = kRows;
  info.columns = (points * 20 / 19 + kRows - 1) / kRows;
  info.fields = kFieldIntensity | kFieldColor | kFieldRowColumn;
  info.pose.translation = Eigen::Vector3d(512345.25, 5412345.5, 210.125);
  if (absl::Status s = (*writer)->BeginScan(info); !s.ok()) return s;
  std::mt19937 random(1);
  std::uniform_real_distribution<double> range(1, 60);
  PointBlock block;
  for (int64_t column = 0; column < info.columns; ++column) {
    block.Reset(info.fields);
    const double azimuth = 2 * M_PI * column / info.columns;
    for (int row = 0; row < kRows; ++row) {
      if (random() % 20 == 0) continue;
      const double elevation = M_PI * (row - kRows / 2) / kRows * 0.8;
      const double r = range(random);
      block.x.push_back(r * std::cos(elevation) * std::cos(azimuth));
      block.y.push_back(r * std::cos(elevation) * std::sin(azimuth));
      block.z.push_back(r * std::sin(elevation));
      block.intensity.push_back(static_cast<float>(random() % 4096) / 4095);
      block.red.push_back(static_cast<uint8_t>(random()));
      block.green.push_back(static_cast<uint8_t>(random()));
      block.blue.push_back(static_cast<uint8_t>(random()));
      block.row.push_back(row);
      block.column.push_back(static_cast<int32_t>(column));
    }
    if (absl::Status s = (*writer)->Write(block); !s.ok()) return s;
  }
  return (*writer)->Finish();
}

absl::StatusOr<uint64_t> ReadAll(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenPtxReader(std::move(*source));
  if (!reader.ok()) return reader.status();
  uint64_t points = 0;
  PointBlock block;
  while (true) {
    absl::StatusOr<std::optional<ScanInfo>> scan = (*reader)->NextScan();
    if (!scan.ok()) return scan.status();
    if (!*scan) return points;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(kBlock, &block);
      if (!n.ok()) return n.status();
      if (*n == 0) break;
      points += *n;
    }
  }
}

int Main(int argc, char** argv) {
  const int64_t points = argc > 1 ? std::atoll(argv[1]) : 3'000'000;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ptx_bench_" + std::to_string(getpid()) + ".ptx"))
          .string();
  if (absl::Status s = WriteScan(path, points); !s.ok()) {
    std::fprintf(stderr, "write: %s\n", s.ToString().c_str());
    return 1;
  }
  const auto bytes = std::filesystem::file_size(path);
  double best = 0;
  uint64_t read = 0;
  for (int pass = 0; pass < 4; ++pass) {
    const auto start = std::chrono::steady_clock::now();
    absl::StatusOr<uint64_t> n = ReadAll(path);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!n.ok()) {
      std::fprintf(stderr, "read: %s\n", n.status().ToString().c_str());
      std::filesystem::remove(path);
      return 1;
    }
    read = *n;
    if (pass > 0) best = std::max(best, static_cast<double>(*n) / seconds);
  }
  std::filesystem::remove(path);
  std::printf("%llu points, %.1f MB: %.2f M points/s (%.0f MB/s), best of 3 warm reads\n",
              static_cast<unsigned long long>(read), bytes / 1e6, best / 1e6,
              best * bytes / read / 1e6);
  return 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) { return scanforge::Main(argc, argv); }
