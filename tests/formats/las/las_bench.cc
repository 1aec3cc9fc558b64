// Read throughput of the LAS reader: writes a 5 M-point format 3 file (intensity, RGB,
// classification), reads it once to bring it into the page cache, then times three full reads
// and prints the best. Usage: las_bench [file.las] (default: a file in the temp directory,
// removed afterwards).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "common/formats/las/las_reader.h"
#include "common/formats/las/las_writer.h"

namespace scanforge {
namespace {

constexpr size_t kPoints = 5'000'000;
constexpr size_t kBlock = 1 << 16;

absl::Status WriteCloud(const std::string& path) {
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenLasWriter(path);
  if (!writer.ok()) return writer.status();
  ScanInfo scan;
  scan.fields = kFieldIntensity | kFieldColor | kFieldClassification;
  if (absl::Status s = (*writer)->BeginScan(scan); !s.ok()) return s;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(0, 100);
  PointBlock block;
  for (size_t done = 0; done < kPoints; done += kBlock) {
    block.Reset(scan.fields);
    for (size_t i = 0; i < kBlock && done + i < kPoints; ++i) {
      block.x.push_back(coordinate(random));
      block.y.push_back(coordinate(random));
      block.z.push_back(coordinate(random) / 10);
      block.intensity.push_back(static_cast<float>(i % 1000) / 1000);
      block.red.push_back(static_cast<uint8_t>(i));
      block.green.push_back(static_cast<uint8_t>(i >> 8));
      block.blue.push_back(static_cast<uint8_t>(done >> 16));
      block.classification.push_back(i % 7 == 0 ? 2 : 1);
    }
    if (absl::Status s = (*writer)->Write(block); !s.ok()) return s;
  }
  return (*writer)->Finish();
}

absl::StatusOr<size_t> ReadCloud(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenLasReader(*std::move(source));
  if (!reader.ok()) return reader.status();
  absl::StatusOr<std::optional<ScanInfo>> scan = (*reader)->NextScan();
  if (!scan.ok()) return scan.status();
  PointBlock block;
  size_t total = 0;
  while (true) {
    absl::StatusOr<size_t> n = (*reader)->Read(kBlock, &block);
    if (!n.ok()) return n.status();
    if (*n == 0) return total;
    total += *n;
  }
}

int Main(int argc, char** argv) {
  const bool own_file = argc < 2;
  const std::string path = own_file ? (std::filesystem::temp_directory_path() /
                                       ("las_bench_" + std::to_string(getpid()) + ".las"))
                                          .string()
                                    : argv[1];
  const auto start = std::chrono::steady_clock::now();
  if (absl::Status s = WriteCloud(path); !s.ok()) {
    std::fprintf(stderr, "write: %s\n", s.ToString().c_str());
    return 1;
  }
  const double write_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %zu points (%.0f MB) in %.2f s\n", kPoints,
              std::filesystem::file_size(path) / 1e6, write_s);
  double best = 1e9;
  for (int run = 0; run < 4; ++run) {  // run 0 warms the page cache
    const auto begin = std::chrono::steady_clock::now();
    absl::StatusOr<size_t> n = ReadCloud(path);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (!n.ok() || *n != kPoints) {
      std::fprintf(stderr, "read: %s\n", n.ok() ? "wrong count" : n.status().ToString().c_str());
      return 1;
    }
    if (run > 0) best = std::min(best, s);
  }
  std::printf("read %zu points in %.3f s: %.1f M points/s\n", kPoints, best, kPoints / best / 1e6);
  if (own_file) std::filesystem::remove(path);
  return 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) { return scanforge::Main(argc, argv); }
