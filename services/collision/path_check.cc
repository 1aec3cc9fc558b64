#include "services/collision/path_check.h"

#include <chrono>

#include "absl/strings/str_format.h"
#include "common/util/parallel_for.h"

namespace scanforge {
namespace {

// Poses per unit of parallel work: large enough that threads do not contend for the next index.
constexpr size_t kChunk = 64;
// Batches (checked, then emitted) start at one unit a thread, so that a stream's first poses go
// out at once, and double up to this many units a thread: each batch starts its threads anew,
// which on a loaded machine costs more than checking a small batch.
constexpr size_t kMaxUnitsPerBatch = 32;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Area(const CorridorBounds& bounds) {
  const Eigen::Vector2d span = (bounds.max - bounds.min).cwiseMax(0.0);
  return span.x() * span.y();
}

}  // namespace

std::vector<PoseRange> CorridorRanges(const std::vector<VehiclePose>& poses, const Vehicle& vehicle,
                                      const PoseCheckOptions& options) {
  std::vector<PoseRange> ranges;
  double separate = 0;  // the summed areas of the current range's segments' corridors
  for (size_t begin = 0; begin < poses.size();) {
    size_t end = begin;
    while (end < poses.size() && poses[end].segment == poses[begin].segment) ++end;
    const double area = Area(SegmentCorridor(poses, begin, end, vehicle, options));
    if (!ranges.empty() && Area(SegmentCorridor(poses, ranges.back().begin, end, vehicle,
                                                options)) <= separate + area) {
      ranges.back().end = end;
      separate += area;
    } else {
      ranges.push_back({begin, end});
      separate = area;
    }
    begin = end;
  }
  return ranges;
}

CorridorBounds SegmentCorridor(const std::vector<VehiclePose>& poses, size_t begin, size_t end,
                               const Vehicle& vehicle, const PoseCheckOptions& options) {
  const double delta =
      vehicle.reach + (options.clearance ? options.clearance_cap : 0) + kBoundaryTolerance;
  CorridorBounds bounds;
  bounds.min = poses[begin].position.head<2>();
  bounds.max = bounds.min;
  double max_floor = poses[begin].position.z(), min_floor = max_floor;
  for (size_t i = begin; i < end; ++i) {
    bounds.min = bounds.min.cwiseMin(poses[i].position.head<2>());
    bounds.max = bounds.max.cwiseMax(poses[i].position.head<2>());
    max_floor = std::max(max_floor, poses[i].position.z());
    min_floor = std::min(min_floor, poses[i].position.z());
  }
  bounds.min.array() -= delta;
  bounds.max.array() += delta;
  bounds.max_z = max_floor + delta;
  bounds.fallback_floor = min_floor;
  return bounds;
}

absl::StatusOr<const SafetyZone*> SegmentZone(const Vehicle& vehicle,
                                              const PathSegmentSpec& segment, int index) {
  if (segment.safety_zone.empty()) return nullptr;
  const SafetyZone* zone = vehicle.FindZone(segment.safety_zone);
  if (zone == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrFormat("path segment %d: vehicle '%s' has no safety zone '%s'", index,
                        vehicle.name, segment.safety_zone));
  }
  return zone;
}

void AddToSummary(const VehiclePose& pose, const PoseResult& result, PathSummary& summary) {
  ++summary.poses;
  if (result.events.empty()) return;
  ++summary.poses_in_collision;
  if (!summary.first_collision_s.has_value()) summary.first_collision_s = pose.s;
}

absl::Status CheckPathPoses(
    const Vehicle& vehicle, const PathDocument& path, const FloorSurface& floor,
    CorridorSource& source, const PathCheckOptions& options,
    absl::FunctionRef<absl::Status(size_t index, const VehiclePose&, const PoseResult&)> emit,
    PathCheck* totals) {
  std::vector<const SafetyZone*> zones;
  for (size_t s = 0; s < path.segments.size(); ++s) {
    absl::StatusOr<const SafetyZone*> zone =
        SegmentZone(vehicle, path.segments[s], static_cast<int>(s));
    if (!zone.ok()) return zone.status();
    zones.push_back(*zone);
  }
  absl::StatusOr<std::vector<VehiclePose>> poses = PathPoses(path, floor, options.poses);
  if (!poses.ok()) return poses.status();
  for (const PoseRange& range : CorridorRanges(*poses, vehicle, options.check)) {
    const size_t begin = range.begin, end = range.end;
    auto started = std::chrono::steady_clock::now();
    absl::StatusOr<std::shared_ptr<const CorridorIndex>> corridor =
        source.Corridor(SegmentCorridor(*poses, begin, end, vehicle, options.check));
    if (!corridor.ok()) return corridor.status();
    totals->corridor_seconds += SecondsSince(started);
    totals->corridor_points += static_cast<int64_t>((*corridor)->size());

    started = std::chrono::steady_clock::now();
    const PoseChecker checker(vehicle, **corridor, options.check);
    std::vector<PoseResult> results(end - begin);
    size_t units = 1;  // a thread, in this batch
    for (size_t chunk = begin; chunk < end; chunk += kChunk * units * options.threads,
                units = std::min(2 * units, kMaxUnitsPerBatch)) {
      if (absl::Status s = options.check_stop(); !s.ok()) return s;
      const size_t chunk_end = std::min(end, chunk + kChunk * units * options.threads);
      const size_t pieces = (chunk_end - chunk + kChunk - 1) / kChunk;
      absl::Status checked = ParallelFor(pieces, options.threads, [&](size_t piece) {
        const size_t a = chunk + piece * kChunk, b = std::min(chunk_end, a + kChunk);
        for (size_t i = a; i < b; ++i) {
          results[i - begin] = checker.Check((*poses)[i], zones[(*poses)[i].segment]);
        }
        return absl::OkStatus();
      });
      if (!checked.ok()) return checked;
      for (size_t i = chunk; i < chunk_end; ++i) {
        AddToSummary((*poses)[i], results[i - begin], totals->summary);
        if (absl::Status s = emit(i, (*poses)[i], results[i - begin]); !s.ok()) return s;
      }
    }
    totals->check_seconds += SecondsSince(started);
  }
  return absl::OkStatus();
}

absl::StatusOr<PathCheck> CheckPath(const Vehicle& vehicle, const PathDocument& path,
                                    const FloorSurface& floor, CorridorSource& source,
                                    const PathCheckOptions& options) {
  PathCheck check;
  absl::Status s = CheckPathPoses(
      vehicle, path, floor, source, options,
      [&](size_t, const VehiclePose& pose, const PoseResult& result) {
        check.poses.push_back(pose);
        check.results.push_back(result);
        return absl::OkStatus();
      },
      &check);
  if (!s.ok()) return s;
  return check;
}

}  // namespace scanforge
