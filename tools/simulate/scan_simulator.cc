#include "tools/simulate/scan_simulator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "tools/simulate/ordered_blocks.h"
#include "tools/simulate/random.h"

namespace scanforge::simulate {
namespace {

// About 1 MiB of points a block: big enough that per-block costs vanish, small enough that a
// few blocks in flight per thread stay a few MiB.
constexpr int64_t kRaysPerBlock = 32768;
constexpr int kSlotsPerThread = 2;

// A direction component for Embree. Near the zenith cos(pi/2) times a small sine comes to
// ~1e-19, and Embree 3.13's packet traversal was seen to miss every hit of a packet holding such
// a component (the closed-room test catches it); an exact zero is handled. 1e-9 rad is 0.1 um at
// 100 m, so nothing a scanner resolves changes.
float Component(double value) { return std::abs(value) < 1e-9 ? 0.0f : static_cast<float>(value); }

struct Block {
  PointBlock points;
  std::vector<uint8_t> labels;
  int64_t rays = 0;
};

}  // namespace

ScanSimulator::ScanSimulator(const ScannerOptions& options, const RayScene& scene, int threads)
    : options_(options),
      grid_(options),
      returns_(options),
      scene_(scene),
      threads_(std::max(1, threads)) {}

absl::StatusOr<ScanStats> ScanSimulator::Scan(const ScanSetup& setup, const RayScene* moving,
                                              const ScanInfo& info, ScanSink& sink) const {
  if (absl::Status status = sink.BeginScan(info); !status.ok()) return status;
  const int64_t rows = grid_.rows();
  const int64_t columns_per_block = std::max<int64_t>(1, kRaysPerBlock / rows);
  const auto block_count =
      static_cast<int>((grid_.columns() + columns_per_block - 1) / columns_per_block);
  const int slots = kSlotsPerThread * threads_;
  std::vector<Block> blocks(slots);
  const Eigen::Vector3f origin = setup.origin.cast<float>();
  const auto max_range = static_cast<float>(options_.max_range);

  const auto produce = [&](int index, int slot) {
    Block& block = blocks[slot];
    block.points.Reset(kFieldIntensity | kFieldRowColumn);
    block.labels.clear();
    const int64_t c0 = index * columns_per_block;
    const int64_t c1 = std::min(grid_.columns(), c0 + columns_per_block);
    block.rays = (c1 - c0) * rows;
    block.points.Reserve(block.rays);
    Random noise(StreamSeed(setup.seed, index));
    RayPacket packet;
    packet.origin = origin;
    for (int64_t c = c0; c < c1; ++c) {
      const double azimuth = grid_.Azimuth(c);
      const double cos_scan = std::cos(azimuth), sin_scan = std::sin(azimuth);
      const double cos_world = std::cos(azimuth + setup.yaw);
      const double sin_world = std::sin(azimuth + setup.yaw);
      for (int64_t r0 = 0; r0 < rows; r0 += RayPacket::kSize) {
        packet.count = static_cast<int>(std::min<int64_t>(RayPacket::kSize, rows - r0));
        for (int i = 0; i < packet.count; ++i) {
          const double ce = grid_.cos_elevation(r0 + i);
          packet.dir_x[i] = Component(ce * cos_world);
          packet.dir_y[i] = Component(ce * sin_world);
          packet.dir_z[i] = static_cast<float>(grid_.sin_elevation(r0 + i));
          packet.t[i] = max_range;
          packet.label[i] = Label::kUnlabelled;
        }
        scene_.Intersect(&packet);
        if (moving != nullptr) moving->Intersect(&packet);
        for (int i = 0; i < packet.count; ++i) {
          if (packet.label[i] == Label::kUnlabelled) continue;
          const std::optional<Measurement> m =
              returns_.Measure(packet.t[i], packet.cos_incidence[i], packet.label[i], noise);
          if (!m.has_value()) continue;
          // In the scan frame the point is the range along the beam's own direction.
          const int64_t row = r0 + i;
          const double horizontal = m->range * grid_.cos_elevation(row);
          block.points.x.push_back(horizontal * cos_scan);
          block.points.y.push_back(horizontal * sin_scan);
          block.points.z.push_back(m->range * grid_.sin_elevation(row));
          block.points.intensity.push_back(m->intensity);
          block.points.row.push_back(static_cast<int32_t>(row));
          block.points.column.push_back(static_cast<int32_t>(c));
          block.labels.push_back(static_cast<uint8_t>(packet.label[i]));
        }
      }
    }
  };
  ScanStats stats;
  const auto consume = [&](int, int slot) {
    const Block& block = blocks[slot];
    stats.rays += block.rays;
    stats.points += static_cast<int64_t>(block.points.size());
    // Blocks that saw nothing (everything out of range) send nothing.
    if (block.points.size() == 0) return absl::OkStatus();
    return sink.Write(block.points, block.labels);
  };
  if (absl::Status status = RunOrdered(block_count, threads_, slots, produce, consume);
      !status.ok()) {
    return status;
  }
  if (absl::Status status = sink.EndScan(); !status.ok()) return status;
  return stats;
}

}  // namespace scanforge::simulate
