#include "tools/simulate/scan_simulator.h"

#include <algorithm>
#include <array>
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

// Artefact streams are numbered after any block index, so they never meet a noise stream.
constexpr uint64_t kArtefactStreamBase = uint64_t{1} << 32;

enum class RayKind : uint8_t { kPlain, kMixed, kOutlier };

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

  const bool artefacts = options_.mixed_pixel_fraction > 0 || options_.outlier_fraction > 0;
  const auto world_direction = [&](double elevation, double azimuth) {
    const double ce = std::cos(elevation);
    return Eigen::Vector3d(setup.tilt * Eigen::Vector3d(ce * std::cos(azimuth + setup.yaw),
                                                        ce * std::sin(azimuth + setup.yaw),
                                                        std::sin(elevation)));
  };

  const auto produce = [&](int index, int slot) {
    Block& block = blocks[slot];
    block.points.Reset(kFieldIntensity | kFieldRowColumn);
    block.labels.clear();
    const int64_t c0 = index * columns_per_block;
    const int64_t c1 = std::min(grid_.columns(), c0 + columns_per_block);
    block.rays = (c1 - c0) * rows;
    block.points.Reserve(block.rays);
    Random noise(StreamSeed(setup.seed, index));
    Random artefact(StreamSeed(setup.seed, kArtefactStreamBase + index));
    RayPacket packet, beside;
    packet.origin = beside.origin = origin;
    std::array<RayKind, RayPacket::kSize> kind;
    std::array<int, RayPacket::kSize> beside_lane;
    const auto emit = [&](int64_t row, int64_t c, double cos_scan, double sin_scan,
                          const Measurement& m, Label label) {
      // In the scan frame the point is the range along the beam's own direction.
      const double horizontal = m.range * grid_.cos_elevation(row);
      block.points.x.push_back(horizontal * cos_scan);
      block.points.y.push_back(horizontal * sin_scan);
      block.points.z.push_back(m.range * grid_.sin_elevation(row));
      block.points.intensity.push_back(m.intensity);
      block.points.row.push_back(static_cast<int32_t>(row));
      block.points.column.push_back(static_cast<int32_t>(c));
      block.labels.push_back(static_cast<uint8_t>(label));
    };
    for (int64_t c = c0; c < c1; ++c) {
      const double azimuth = grid_.Azimuth(c);
      const double cos_scan = std::cos(azimuth), sin_scan = std::sin(azimuth);
      const double cos_world = std::cos(azimuth + setup.yaw);
      const double sin_world = std::sin(azimuth + setup.yaw);
      for (int64_t r0 = 0; r0 < rows; r0 += RayPacket::kSize) {
        packet.count = static_cast<int>(std::min<int64_t>(RayPacket::kSize, rows - r0));
        for (int i = 0; i < packet.count; ++i) {
          const double ce = grid_.cos_elevation(r0 + i);
          const Eigen::Vector3d d = setup.tilt * Eigen::Vector3d(ce * cos_world, ce * sin_world,
                                                                 grid_.sin_elevation(r0 + i));
          packet.dir_x[i] = Component(d.x());
          packet.dir_y[i] = Component(d.y());
          packet.dir_z[i] = static_cast<float>(d.z());
          packet.t[i] = max_range;
          packet.label[i] = Label::kUnlabelled;
        }
        scene_.Intersect(&packet);
        if (moving != nullptr) moving->Intersect(&packet);
        kind.fill(RayKind::kPlain);
        if (artefacts) {
          // A mixed pixel's second surface is the one a grid step beside it (any of the four
          // neighbours), cast as a packet of its own.
          beside.count = 0;
          for (int i = 0; i < packet.count; ++i) {
            const double u = artefact.Uniform();
            if (u < options_.outlier_fraction) {
              kind[i] = RayKind::kOutlier;
            } else if (u < options_.outlier_fraction + options_.mixed_pixel_fraction &&
                       packet.label[i] != Label::kUnlabelled) {
              kind[i] = RayKind::kMixed;
              const size_t side = artefact.Index(4);
              const int64_t row = r0 + i + (side == 0 ? -1 : side == 1 ? 1 : 0);
              const int64_t column = c + (side == 2 ? -1 : side == 3 ? 1 : 0);
              const Eigen::Vector3d d =
                  world_direction(grid_.Elevation(row), grid_.Azimuth(column));
              const int lane = beside.count++;
              beside.dir_x[lane] = Component(d.x());
              beside.dir_y[lane] = Component(d.y());
              beside.dir_z[lane] = static_cast<float>(d.z());
              beside.t[lane] = max_range;
              beside.label[lane] = Label::kUnlabelled;
              beside_lane[i] = lane;
            }
          }
          if (beside.count > 0) {
            scene_.Intersect(&beside);
            if (moving != nullptr) moving->Intersect(&beside);
          }
        }
        for (int i = 0; i < packet.count; ++i) {
          const int64_t row = r0 + i;
          if (kind[i] == RayKind::kOutlier) {
            // The noise stream still advances as for a plain return, so the points after it
            // keep the noise they have without artefacts.
            if (packet.label[i] != Label::kUnlabelled) {
              returns_.Measure(packet.t[i], packet.cos_incidence[i], packet.label[i], noise);
            }
            emit(row, c, cos_scan, sin_scan, returns_.MeasureOutlier(artefact), Label::kOutlier);
            continue;
          }
          if (packet.label[i] == Label::kUnlabelled) continue;
          const std::optional<Measurement> m =
              returns_.Measure(packet.t[i], packet.cos_incidence[i], packet.label[i], noise);
          // Across one surface the footprint's return is that surface's own: a blend needs an
          // edge, another surface a grid step beside (none there: the sky, a plain return too).
          if (kind[i] == RayKind::kMixed && beside.label[beside_lane[i]] != Label::kUnlabelled &&
              beside.label[beside_lane[i]] != packet.label[i]) {
            const int lane = beside_lane[i];
            const double weight = artefact.Uniform();
            const std::optional<Measurement> mixed = returns_.MeasureMixed(
                packet.t[i], packet.cos_incidence[i], packet.label[i], beside.t[lane],
                beside.cos_incidence[lane], beside.label[lane], weight, artefact);
            if (mixed.has_value()) emit(row, c, cos_scan, sin_scan, *mixed, Label::kMixedPixel);
            continue;
          }
          if (m.has_value()) emit(row, c, cos_scan, sin_scan, *m, packet.label[i]);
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
