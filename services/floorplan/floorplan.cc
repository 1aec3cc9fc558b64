#include "services/floorplan/floorplan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <tuple>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/container/inlined_vector.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "common/util/memory.h"
#include "common/util/parallel_for.h"
#include "services/floorplan/column_rasters.h"
#include "services/floorplan/contour_refinement.h"
#include "services/floorplan/floor_columns.h"
#include "services/floorplan/moving_voxels.h"
#include "services/floorplan/range_images.h"
#include "services/floorplan/ray_buckets.h"
#include "services/floorplan/subgrid_voxels.h"
#include "services/ground/point_spacing.h"

namespace scanforge {
namespace {

using Clock = std::chrono::steady_clock;

// Dynamic voxels of the whole grid: voxel key -> the scans whose points there are moving.
using DynamicVoxels = absl::flat_hash_map<uint64_t, absl::InlinedVector<uint32_t, 1>>;

class PhaseTimer {
 public:
  explicit PhaseTimer(std::vector<FloorplanPhase>& phases) : phases_(phases) {}
  void End(std::string name) {
    const Clock::time_point now = Clock::now();
    phases_.push_back({.name = std::move(name),
                       .seconds = std::chrono::duration<double>(now - start_).count(),
                       .peak_resident_bytes = PeakResidentBytes()});
    start_ = now;
  }

 private:
  std::vector<FloorplanPhase>& phases_;
  Clock::time_point start_ = Clock::now();
};

absl::Status CheckStop(const FloorplanMonitor& monitor) {
  return monitor.check_stop ? monitor.check_stop() : absl::OkStatus();
}

void Progress(const FloorplanMonitor& monitor, absl::string_view phase, double fraction,
              const std::string& message = "") {
  if (monitor.progress) monitor.progress(phase, fraction, message);
}

// The workspace (§4.2.1): the survey's bounds and its scanners, one voxel of margin around.
absl::StatusOr<VoxelFrame> WorkspaceOf(const SurveyReader& survey,
                                       const std::vector<Eigen::Vector3d>& origins, double r) {
  const v1::BoundingBox& b = survey.record().bounds();
  Eigen::Vector3d lo(b.min().x(), b.min().y(), b.min().z());
  Eigen::Vector3d hi(b.max().x(), b.max().y(), b.max().z());
  if (!(hi.array() >= lo.array()).all() || survey.record().point_count() == 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("survey ", survey.record().id(), " has no points: nothing to draw a plan of"));
  }
  for (const Eigen::Vector3d& o : origins) {
    lo = lo.cwiseMin(o);
    hi = hi.cwiseMax(o);
  }
  VoxelFrame frame;
  frame.size = r;
  frame.min = lo - Eigen::Vector3d::Constant(r);
  const Eigen::Vector3d extent = (hi - frame.min) / r;
  frame.nx = static_cast<int>(std::ceil(extent.x())) + 1;
  frame.ny = static_cast<int>(std::ceil(extent.y())) + 1;
  frame.nz = static_cast<int>(std::ceil(extent.z())) + 1;
  if (frame.nz > 65535 || static_cast<double>(frame.nx) * frame.ny > 2e9) {
    const Eigen::Vector3d size = hi - lo;
    return absl::InvalidArgumentError(absl::StrCat(
        "voxel: ", r, " m cuts the survey's ", size.x(), " x ", size.y(), " x ", size.z(),
        " m extent into ", frame.nx, " x ", frame.ny, " x ", frame.nz, " voxels: too many"));
  }
  return frame;
}

absl::StatusOr<std::vector<Eigen::Vector3d>> ScanOrigins(const SurveyReader& survey) {
  std::vector<Eigen::Vector3d> origins;
  std::vector<std::string> missing;
  for (uint32_t i = 0; i < survey.record().scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey.Scan(i);
    if (!scan.ok()) return scan.status();
    if (!scan->has_origin())
      missing.push_back(scan->name().empty() ? absl::StrCat(i) : scan->name());
    origins.emplace_back(scan->origin().x(), scan->origin().y(), scan->origin().z());
  }
  if (!missing.empty()) {
    return absl::FailedPreconditionError(
        absl::StrCat("the ray tracing needs every scan's origin; ", missing.size(),
                     " scan(s) have none: ", missing.front(), missing.size() > 1 ? ", ..." : ""));
  }
  return origins;
}

// Phase 1, first half: one ray per scan and voxel its points fall in, filed by sub-grid.
absl::Status CollectRays(const SurveyReader& survey, const VoxelFrame& frame, int threads,
                         RayBuckets& buckets, RangeImages* ranges, uint64_t& points,
                         const FloorplanMonitor& monitor) {
  const std::vector<TileCoord> tiles = survey.Tiles();
  std::atomic<uint64_t> read{0};
  std::atomic<size_t> done{0};
  absl::Mutex progress_mu;
  absl::Status status = ParallelFor(tiles.size(), threads, [&](size_t t) -> absl::Status {
    if (absl::Status s = CheckStop(monitor); !s.ok()) return s;
    // Per scan, each point's voxel and the point: one ray per scan and voxel, to its first point.
    absl::flat_hash_map<uint32_t, std::vector<std::pair<uint64_t, Eigen::Vector3f>>> keys;
    absl::Status s = survey.ReadTile(tiles[t], [&](uint32_t scan, const PointBlock& block) {
      std::vector<std::pair<uint64_t, Eigen::Vector3f>>& out = keys[scan];
      for (size_t p = 0; p < block.size(); ++p) {
        const int i = frame.IndexX(block.x[p]), j = frame.IndexY(block.y[p]),
                  k = frame.IndexZ(block.z[p]);
        if (!frame.Contains(i, j, k)) continue;
        const Eigen::Vector3d point(block.x[p], block.y[p], block.z[p]);
        if (ranges != nullptr) ranges->Add(scan, point);
        // A scan's neighbouring returns mostly share a voxel: only the first of such a run can be
        // the first of its voxel, so the sort below sees a fraction of the points.
        const uint64_t key = frame.Key(i, j, k);
        if (!out.empty() && out.back().first == key) continue;
        out.emplace_back(key, (point - frame.min).cast<float>());
      }
      read += block.size();
      return absl::OkStatus();
    });
    if (!s.ok()) return s;
    for (auto& [scan, scan_points] : keys) {
      std::stable_sort(scan_points.begin(), scan_points.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      for (size_t p = 0; p < scan_points.size(); ++p) {
        if (p > 0 && scan_points[p].first == scan_points[p - 1].first) continue;
        const Eigen::Vector3f& point = scan_points[p].second;
        if (absl::Status a = buckets.Add({point.x(), point.y(), point.z(), scan}); !a.ok()) {
          return a;
        }
      }
    }
    absl::MutexLock lock(&progress_mu);
    Progress(monitor, "rays", static_cast<double>(++done) / tiles.size(),
             absl::StrCat(read.load(), " points"));
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  points = read.load();
  return buckets.Flush();
}

// Phase 1, second half, for one sub-grid: the voxels' states, the moving objects in it, and its
// columns added to the rasters.
absl::Status TraceSubgrid(int index, const RayBuckets& buckets, const HeightGrid& floor,
                          const RangeImages* ranges, const FloorplanOptions& options,
                          ColumnRasters& rasters, DynamicVoxels& dynamic) {
  const SubgridLayout& layout = buckets.layout();
  const VoxelFrame& frame = layout.frame;
  SubgridVoxels voxels(frame, layout.col0(index), layout.row0(index), layout.cols(index),
                       layout.rows(index));
  SubgridMotion motion;
  // A seen plane per thread, taken by a chunk of rays and cleared after it.
  absl::Mutex planes_mu;
  std::vector<std::unique_ptr<SeenPlane>> planes;
  auto trace_batch = [&](std::vector<TracedRay>& rays) -> absl::Status {
    // The threads that filed them interleaved; in a fixed order (each scan's rays together, by
    // where they end) a chunk's rays converge, and the saturated stop gives the same grid on
    // every run.
    std::sort(rays.begin(), rays.end(), [](const TracedRay& a, const TracedRay& b) {
      return std::tie(a.scan, a.z, a.y, a.x) < std::tie(b.scan, b.z, b.y, b.x);
    });
    for (const TracedRay& ray : rays) {
      const int i = static_cast<int>(ray.x / frame.size), j = static_cast<int>(ray.y / frame.size),
                k = static_cast<int>(ray.z / frame.size);
      if (!voxels.InSubgrid(i, j, k)) continue;
      const uint32_t local = voxels.Local(i - voxels.col0(), j - voxels.row0(), k);
      voxels.SetFull(local);
      if (options.remove_moving) motion.AddPoint(local, ray.scan, {ray.x, ray.y, ray.z});
    }
    const size_t chunk = 1 << 14;
    const size_t chunks = (rays.size() + chunk - 1) / chunk;
    return ParallelFor(chunks, options.threads, [&](size_t c) {
      std::unique_ptr<SeenPlane> seen;
      if (options.saturated_run_voxels > 0) {
        absl::MutexLock lock(&planes_mu);
        if (planes.empty()) {
          seen = std::make_unique<SeenPlane>(voxels);
        } else {
          seen = std::move(planes.back());
          planes.pop_back();
        }
      }
      const size_t end = std::min(rays.size(), (c + 1) * chunk);
      for (size_t r = c * chunk; r < end; ++r) {
        const TracedRay& ray = rays[r];
        voxels.Trace(buckets.origins()[ray.scan], {ray.x, ray.y, ray.z},
                     options.saturated_run_voxels, seen.get());
      }
      if (seen != nullptr) {
        seen->Clear();
        absl::MutexLock lock(&planes_mu);
        planes.push_back(std::move(seen));
      }
      return absl::OkStatus();
    });
  };
  // Whole rays give the same grid in any order, and full bits are only set, so the rays are
  // traced a batch at a time (FloorplanOptions::trace_batch_rays). Where a saturated run stops
  // depends on the order of every ray before it (the file's order is the filing threads'
  // interleaving), so that mode sorts them all at once.
  const size_t batch = options.saturated_run_voxels > 0
                           ? std::numeric_limits<size_t>::max()
                           : static_cast<size_t>(options.trace_batch_rays);
  if (absl::Status traced = buckets.ReadBatches(index, batch, trace_batch); !traced.ok()) {
    return traced;
  }
  if (options.remove_moving) {
    auto column_of = [&](uint32_t local, int* i, int* j, int* k) {
      voxels.Unpack(local, i, j, k);
      *i += voxels.col0();
      *j += voxels.row0();
    };
    // Who may have seen through a place: the options.moving_witnesses stations nearest to it
    // within moving_witness_range_m, per block of 32 × 32 columns.
    constexpr int kBlock = 32;
    const int blocks_x = (voxels.cols() + kBlock - 1) / kBlock;
    const int blocks_y = (voxels.rows() + kBlock - 1) / kBlock;
    std::vector<std::vector<uint32_t>> witnesses(static_cast<size_t>(blocks_x) * blocks_y);
    for (int by = 0; by < blocks_y; ++by) {
      for (int bx = 0; bx < blocks_x; ++bx) {
        const Eigen::Vector2d centre((voxels.col0() + (bx + 0.5) * kBlock) * frame.size,
                                     (voxels.row0() + (by + 0.5) * kBlock) * frame.size);
        std::vector<std::pair<double, uint32_t>> near;
        for (uint32_t scan = 0; scan < buckets.origins().size(); ++scan) {
          const double d = (buckets.origins()[scan].head<2>().cast<double>() - centre).norm();
          if (d <= options.moving_witness_range_m) near.emplace_back(d, scan);
        }
        std::sort(near.begin(), near.end());
        near.resize(std::min<size_t>(near.size(), options.moving_witnesses));
        for (const auto& [d, scan] : near) witnesses[by * blocks_x + bx].push_back(scan);
      }
    }
    const std::vector<VoxelScan> moving = motion.Dynamic(
        voxels,
        [&](uint32_t local) -> absl::Span<const uint32_t> {
          int li, lj, k;
          voxels.Unpack(local, &li, &lj, &k);
          return witnesses[(lj / kBlock) * blocks_x + li / kBlock];
        },
        [&](uint32_t local) {
          int i, j, k;
          column_of(local, &i, &j, &k);
          return std::abs(frame.CenterZ(k) - floor.at(i, j)) < frame.size;
        },
        [&](const Eigen::Vector3f& point, uint32_t scan, bool strict) {
          // Strict: returns a voxel beyond the point (past the object's own depth in its voxel)
          // from rays no farther apart there than a voxel. Loose: any distance beyond, rays up to
          // two voxels apart.
          return ranges->SawThrough(scan, point.cast<double>() + frame.min,
                                    strict ? frame.size : 0.0, (strict ? 1 : 2) * frame.size);
        });
    for (size_t m = 0; m < moving.size();) {
      const uint32_t local = moving[m].first;
      int i, j, k;
      column_of(local, &i, &j, &k);
      absl::InlinedVector<uint32_t, 1>& scans = dynamic[frame.Key(i, j, k)];
      for (; m < moving.size() && moving[m].first == local; ++m) scans.push_back(moving[m].second);
      // Only moving points in it: the voxel is what the other scans saw, empty.
      if (scans.size() == motion.ScansIn(local)) voxels.ClearFull(local);
    }
  }
  rasters.Add(voxels, floor);
  return absl::OkStatus();
}

// The range images' bin: twice the coarsest scan's step, so that every bin a scan covers holds a
// return, at least 4 mrad, and coarser still where the survey's scans would not fit in
// options.range_image_mib.
double MovingBin(const std::vector<double>& steps, uint32_t scan_count,
                 const FloorplanOptions& options) {
  const double step = steps.empty() ? 0 : *std::max_element(steps.begin(), steps.end());
  const double budget = options.range_image_mib * 1024.0 * 1024.0;
  const double scans = std::max<uint32_t>(1, scan_count);
  const double memory_bin = std::sqrt(scans * 2 * std::numbers::pi * std::numbers::pi * 2 / budget);
  return std::max({2 * step, 0.004, memory_bin});
}

struct LayerPoints {
  const BinaryImage* band;
  double height_limit;  // above f_g; infinite for the structural layer
  ProjectedPoints points;
};

// Phase 4's pass over the points: A^⊥ near each layer's contours, and the moving points.
absl::Status CollectProjectedPoints(const SurveyReader& survey, const VoxelFrame& frame,
                                    const HeightGrid& floor, const DynamicVoxels& dynamic,
                                    int threads, std::vector<LayerPoints>& layers, FloorPlan& plan,
                                    const FloorplanMonitor& monitor) {
  const std::vector<TileCoord> tiles = survey.Tiles();
  plan.moving_points_per_scan.assign(survey.record().scan_count(), 0);
  absl::Mutex mu;
  size_t done = 0;
  return ParallelFor(tiles.size(), threads, [&](size_t t) -> absl::Status {
    if (absl::Status s = CheckStop(monitor); !s.ok()) return s;
    std::vector<std::vector<Eigen::Vector2d>> found(layers.size());
    absl::Status s = survey.ReadTile(tiles[t], [&](uint32_t scan, const PointBlock& block) {
      PointBlock moving;
      moving.Reset(block.fields & kFieldClassification);
      for (size_t p = 0; p < block.size(); ++p) {
        const double x = block.x[p], y = block.y[p], z = block.z[p];
        const int i = frame.IndexX(x), j = frame.IndexY(y), k = frame.IndexZ(z);
        if (!frame.Contains(i, j, k)) continue;
        if (!dynamic.empty()) {
          auto it = dynamic.find(frame.Key(i, j, k));
          if (it != dynamic.end() &&
              std::find(it->second.begin(), it->second.end(), scan) != it->second.end()) {
            moving.x.push_back(x);
            moving.y.push_back(y);
            moving.z.push_back(z);
            if (moving.has(kFieldClassification)) {
              moving.classification.push_back(block.classification[p]);
            }
            continue;
          }
        }
        const double above = z - floor.at(i, j);
        if (above < frame.size) continue;
        const size_t cell = static_cast<size_t>(j) * frame.nx + i;
        for (size_t l = 0; l < layers.size(); ++l) {
          if (above <= layers[l].height_limit && layers[l].band->pixels[cell]) {
            found[l].emplace_back(x, y);
          }
        }
      }
      absl::MutexLock lock(&mu);
      plan.moving_points_per_scan[scan] += moving.size();
      plan.moving_points += moving.size();
      if (moving.size() > 0 && monitor.moving_points) return monitor.moving_points(scan, moving);
      return absl::OkStatus();
    });
    if (!s.ok()) return s;
    absl::MutexLock lock(&mu);
    for (size_t l = 0; l < layers.size(); ++l) {
      for (const Eigen::Vector2d& p : found[l]) layers[l].points.Add(p.x(), p.y());
    }
    Progress(monitor, "refinement", static_cast<double>(++done) / tiles.size() / 2);
    return absl::OkStatus();
  });
}

void RefineLayer(const std::vector<Polyline>& contours, const LayerPoints& points,
                 const FloorplanOptions& options, FloorplanLayer& layer) {
  const double radius = options.snap_factor * options.voxel_size;
  layer.projected_points = points.points.size();
  for (const Polyline& contour : contours) {
    Polyline refined =
        SharpenCorners(RefineContour(contour, points.points, options.refine_step_m, radius),
                       options.simplify_tolerance_m, 2 * options.voxel_size, options.voxel_size / 2,
                       2 * options.voxel_size);
    layer.vertices_refined += static_cast<int64_t>(refined.points.size());
    Polyline simple = SimplifyPolyline(refined, options.simplify_tolerance_m);
    layer.vertices += static_cast<int64_t>(simple.points.size());
    if (simple.points.size() >= 3) layer.polylines.push_back(std::move(simple));
  }
}

}  // namespace

std::string LayerName(double height_limit) {
  return absl::StrCat("H", std::llround(height_limit * 1000));
}

absl::StatusOr<FloorPlan> GenerateFloorPlan(const SurveyReader& survey, const FloorSurface& floor,
                                            const FloorplanOptions& options,
                                            const std::string& scratch_dir,
                                            const FloorplanMonitor& monitor) {
  if (absl::Status s = ValidateFloorplanOptions(options); !s.ok()) return s;
  absl::StatusOr<std::vector<Eigen::Vector3d>> origins = ScanOrigins(survey);
  if (!origins.ok()) return origins.status();
  absl::StatusOr<VoxelFrame> frame = WorkspaceOf(survey, *origins, options.voxel_size);
  if (!frame.ok()) return frame.status();
  FloorPlan plan;
  plan.frame = *frame;
  PhaseTimer timer(plan.phases);

  // Phase 1 (§4.2.1): the tri-state voxel grid, sub-grid by sub-grid, and the moving objects.
  absl::StatusOr<HeightGrid> floor_columns = FloorColumns(floor, *frame);
  if (!floor_columns.ok()) return floor_columns.status();
  std::error_code error;
  std::filesystem::create_directories(scratch_dir, error);
  if (error) return absl::UnavailableError(absl::StrCat(scratch_dir, ": ", error.message()));
  std::vector<Eigen::Vector3f> relative;
  for (const Eigen::Vector3d& o : *origins) relative.push_back((o - frame->min).cast<float>());
  RayBuckets buckets({.frame = *frame, .side = options.subgrid_voxels}, std::move(relative),
                     scratch_dir);
  std::optional<RangeImages> ranges;
  if (options.remove_moving) {
    std::vector<double> steps;
    for (uint32_t i = 0; i < survey.record().scan_count(); ++i) {
      absl::StatusOr<v1::ScanRecord> scan = survey.Scan(i);
      if (!scan.ok()) return scan.status();
      steps.push_back(ScanAngularStep(*scan));
    }
    const double bin = MovingBin(steps, survey.record().scan_count(), options);
    ranges.emplace(*origins, std::move(steps), bin);
  }
  if (absl::Status s = CollectRays(survey, *frame, options.threads, buckets,
                                   ranges ? &*ranges : nullptr, plan.points, monitor);
      !s.ok()) {
    return s;
  }
  plan.rays = buckets.rays();
  plan.ray_records = buckets.records();
  timer.End("rays");
  ColumnRasters rasters(*frame, options.height_limits);
  DynamicVoxels dynamic;
  const int subgrids = buckets.layout().count();
  for (int index = 0; index < subgrids; ++index) {
    if (absl::Status s = CheckStop(monitor); !s.ok()) return s;
    if (absl::Status s = TraceSubgrid(index, buckets, *floor_columns, ranges ? &*ranges : nullptr,
                                      options, rasters, dynamic);
        !s.ok()) {
      return s;
    }
    Progress(monitor, "ray_tracing", static_cast<double>(index + 1) / subgrids,
             absl::StrCat("sub-grid ", index + 1, " of ", subgrids));
  }
  for (const auto& [key, scans] : dynamic) {
    for (uint32_t scan : scans) plan.moving_voxels.emplace_back(key, scan);
  }
  std::sort(plan.moving_voxels.begin(), plan.moving_voxels.end());
  plan.voxels_full = rasters.voxels_full;
  plan.voxels_empty = rasters.voxels_empty;
  plan.voxels_unknown = rasters.voxels_unknown;
  ReleaseFreeMemory();
  timer.End("ray_tracing");

  // Phase 2 (§4.2.2) and phase 3 (§4.2.3).
  Progress(monitor, "structural_elements", 0);
  plan.structural = StructuralElements(rasters, options);
  timer.End("structural_elements");
  Progress(monitor, "plan_images", 0);
  for (size_t l = 0; l < options.height_limits.size(); ++l) {
    FloorplanLayer layer;
    layer.height_limit = options.height_limits[l];
    layer.name = LayerName(layer.height_limit);
    layer.image = PlanImage(rasters, l, plan.structural, options);
    plan.layers.push_back(std::move(layer));
  }
  timer.End("plan_images");

  // Phase 4 (§4.2.4): contours, refined on the measured points near them, simplified.
  const GridFrame columns = frame->Columns();
  const int band_px = static_cast<int>(std::ceil(options.snap_factor)) + 1;
  const double cell = std::max(options.snap_factor * options.voxel_size, options.voxel_size);
  std::vector<std::vector<Polyline>> contours;
  std::vector<BinaryImage> bands;
  bands.reserve(plan.layers.size() + 1);
  for (const FloorplanLayer& layer : plan.layers) {
    contours.push_back(TraceContours(layer.image, columns));
    bands.push_back(BorderBand(layer.image, band_px));
  }
  contours.push_back(TraceContours(plan.structural, columns));
  bands.push_back(BorderBand(plan.structural, band_px));
  std::vector<LayerPoints> points;
  for (size_t l = 0; l < plan.layers.size(); ++l) {
    points.push_back({&bands[l], plan.layers[l].height_limit, ProjectedPoints(cell, 0.001)});
  }
  points.push_back(
      {&bands.back(), std::numeric_limits<double>::infinity(), ProjectedPoints(cell, 0.001)});
  if (absl::Status s = CollectProjectedPoints(survey, *frame, *floor_columns, dynamic,
                                              options.threads, points, plan, monitor);
      !s.ok()) {
    return s;
  }
  for (size_t l = 0; l < plan.layers.size(); ++l) {
    RefineLayer(contours[l], points[l], options, plan.layers[l]);
  }
  plan.structural_layer.name = "STRUCTURAL";
  plan.structural_layer.height_limit = frame->nz * frame->size;
  plan.structural_layer.image = plan.structural;
  RefineLayer(contours.back(), points.back(), options, plan.structural_layer);
  Progress(monitor, "refinement", 1);
  timer.End("refinement");
  return plan;
}

}  // namespace scanforge
