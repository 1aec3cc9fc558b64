#include "services/ground/ground_segmentation.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "absl/container/flat_hash_map.h"
#include "absl/container/inlined_vector.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/util/memory.h"
#include "common/util/parallel_for.h"
#include "services/ground/normal_filter.h"
#include "services/ground/point_spacing.h"
#include "services/ground/tile_window.h"
#include "services/ground/voxel_columns.h"
#include "services/ground/voxel_downsampler.h"

namespace scanforge {
namespace {

constexpr double kRegionCell = 1.0;  // m: the cone set is pruned per square of this size
constexpr uint64_t kTrimAfterPoints = uint64_t{1} << 20;
constexpr int64_t kMaxGridCells = int64_t{1} << 31;
// Index cells are the larger of the normal radius and τ over this: halos at least this deep.
constexpr int kHaloCells = 4;

// Index cells are sized for the normal fit and the step most of the floor takes; the halos are
// as deep as the longest step reaches (a sparse survey's far steps: GrowStepMap), so that one
// member far from the stations does not make every query scan cells twice as wide.
double IndexCell(const GroundOptions& options) {
  return std::max(options.normal_radius, options.grow_radius) / kHaloCells;
}
int HaloCells(const GroundOptions& options) {
  return std::max(kHaloCells,
                  static_cast<int>(std::ceil(options.query_radius() / IndexCell(options) - 1e-9)));
}

// Warn when more than 1 / kUnreachedWarning of the level candidates are not reached, in areas
// of at least kUnreachedFloorCells cells of kRegionCell² (a pallet's or a box's top covers up
// to 4).
constexpr uint64_t kUnreachedWarning = 50;
constexpr uint64_t kUnreachedFloorCells = 9;
constexpr double kWallFootReach = 0.05;  // m above a ground voxel searched for what is not ground
// The foot strip is up to 3 voxels wide (a foot voxel and its neighbours, each way), so the floor
// under a foot is fitted over at least this many voxels: with coarse voxels wall_foot_floor_radius
// reaches only other foot voxels, and the fit falls back to the voxel's own centroid, which the
// wall lifts.
constexpr double kWallFootFitVoxels = 4;
// The most a riser's voxel centroids may scatter across the line through them for it to be a
// face (m, rms): a flat side's centroids lie on it within their points' noise.
constexpr double kFaceRms = 0.003;

class PhaseTimer {
 public:
  explicit PhaseTimer(GroundPhase& phase) : phase_(phase), start_(Clock::now()) {}
  ~PhaseTimer() { phase_.seconds = std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  GroundPhase& phase_;
  Clock::time_point start_;
};

// Phases report from their worker threads; the monitor sees one call at a time.
void Report(const GroundMonitor& monitor, absl::string_view phase, double fraction,
            const std::string& message) {
  static absl::Mutex mu(absl::kConstInit);
  absl::MutexLock lock(&mu);
  if (monitor.progress) monitor.progress(phase, fraction, message);
}

absl::Status CheckStop(const GroundMonitor& monitor) {
  return monitor.check_stop ? monitor.check_stop() : absl::OkStatus();
}

std::string StationList(const std::vector<RemovedVirtualPoint>& removed) {
  std::vector<std::string> parts;
  for (const RemovedVirtualPoint& r : removed) {
    parts.push_back(absl::StrCat("scan ", r.point.scan, " '", r.point.scan_name, "': ", r.reason));
  }
  return absl::StrJoin(parts, "; ");
}

// The cones that decide V in each kRegionCell square of a tile.
class TileCones {
 public:
  TileCones(const ConeVolume& volume, TileCoord tile, double tile_size)
      : origin_x_(tile.tx * tile_size),
        origin_y_(tile.ty * tile_size),
        side_(std::max(1, static_cast<int>(std::ceil(tile_size / kRegionCell)))) {
    regions_.reserve(static_cast<size_t>(side_) * side_);
    for (int j = 0; j < side_; ++j) {
      for (int i = 0; i < side_; ++i) {
        const double x = origin_x_ + i * kRegionCell, y = origin_y_ + j * kRegionCell;
        regions_.push_back(volume.RegionFor(x, y, x + kRegionCell, y + kRegionCell));
      }
    }
  }
  bool Contains(double x, double y, double z) const {
    const int i = std::clamp(static_cast<int>((x - origin_x_) / kRegionCell), 0, side_ - 1);
    const int j = std::clamp(static_cast<int>((y - origin_y_) / kRegionCell), 0, side_ - 1);
    return regions_[static_cast<size_t>(j) * side_ + i].Contains(x, y, z);
  }

 private:
  double origin_x_, origin_y_;
  int side_;
  std::vector<ConeVolume::Region> regions_;
};

// A foot voxel: a ground voxel with something not ground beside it or above it (a wall, a box, a
// rack foot, a person), whose lowest millimetres share the voxel with the floor; the floor there
// is the plane z + gx (x - cx) + gy (y - cy), (cx, cy) relative to the tile's origin, and its
// points scatter about it with `variance` (m²), as the floor's voxels around it measured it.
// Where the riser's face is known (its voxels' centroids line up in xy), the face is the
// vertical plane through (px, py) along the unit (ux, uy), spanning [t0, t1] along it.
struct FootFloor {
  float cx, cy, z, gx, gy;
  float variance;
  bool has_face = false;
  float px = 0, py = 0, ux = 0, uy = 0, t0 = 0, t1 = 0;
};

// What the classification knows of one candidate voxel.
struct VoxelClass {
  static constexpr uint32_t kNoFoot = ~uint32_t{0};
  PointVerdict verdict;
  uint32_t foot = kNoFoot;  // index into TileClasses::feet
};

struct TileClasses {
  std::vector<VoxelClass> voxels;  // by the centre tile's voxel index
  std::vector<FootFloor> feet;
};

// The centre tile's voxel of a survey point, through chains of its voxels under VoxelColumns.
class VoxelFinder {
 public:
  explicit VoxelFinder(const CandidateTile& tile)
      : tile_(tile), columns_(tile.layout), next_(tile.size()) {
    for (uint32_t i = 0; i < tile.size(); ++i) {
      uint32_t& head = columns_.head(CandidateLayout::Unpack(tile.voxel[i]));
      next_[i] = head;
      head = i;
    }
  }
  // VoxelColumns::kEnd where the point's voxel holds no candidate.
  uint32_t Find(double x, double y, double z) const {
    const VoxelIndex k = tile_.layout.IndexOf(x, y, z);
    const uint64_t key = CandidateLayout::Pack(k);
    uint32_t i = columns_.head(k);
    while (i != VoxelColumns::kEnd && tile_.voxel[i] != key) i = next_[i];
    return i;
  }

 private:
  const CandidateTile& tile_;
  VoxelColumns columns_;
  std::vector<uint32_t> next_;
};

// The floor under the foot voxel `i` of the window's centre tile: the plane through the clean
// ground voxels (`clean`) within `radius`, weighted by their points, no steeper than I_max (a
// steeper fit leans on what stands there); flat where they span no plane; the voxel's own
// centroid where there are none. The variance is theirs pooled (none: 0).
template <typename Clean>
FootFloor FitFloor(const TileWindow& window, uint32_t i, double radius, double max_slope,
                   Clean&& clean) {
  const CandidateTile& center = window.center();
  const double voxel = center.layout.voxel_size;
  FootFloor floor{center.x[i], center.y[i], center.z[i], 0, 0, 0};
  double w = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, svar = 0;
  window.ForEachWithin(center.WorldX(i), center.WorldY(i), center.z[i], radius,
                       [&](int slot, uint32_t j, float dx, float dy, float dz) {
                         if (!clean(slot, j)) return;
                         const CandidateTile& t = *window.tile(slot);
                         const double n = t.count[j];
                         w += n, sx += n * dx, sy += n * dy, sz += n * dz;
                         svar += n * t.z_variance[j];
                         sxx += n * dx * dx, sxy += n * dx * dy, syy += n * dy * dy;
                         sxz += n * dx * dz, syz += n * dy * dz;
                       });
  if (w == 0) return floor;
  const double mx = sx / w, my = sy / w, mz = sz / w;
  const double cxx = sxx / w - mx * mx, cxy = sxy / w - mx * my, cyy = syy / w - my * my;
  const double cxz = sxz / w - mx * mz, cyz = syz / w - my * mz;
  const double det = cxx * cyy - cxy * cxy;
  double gx = 0, gy = 0;
  // A tilt only from support spread at least a voxel's width each way.
  if (det > std::pow(voxel * voxel / 12, 2)) {
    gx = (cxz * cyy - cyz * cxy) / det;
    gy = (cyz * cxx - cxz * cxy) / det;
    const double slope = std::hypot(gx, gy);
    if (slope > max_slope) gx *= max_slope / slope, gy *= max_slope / slope;
  }
  floor.z = static_cast<float>(center.z[i] + mz - gx * mx - gy * my);
  floor.gx = static_cast<float>(gx);
  floor.gy = static_cast<float>(gy);
  floor.variance = static_cast<float>(svar / w);
  return floor;
}

// A candidate voxel that is not ground: its voxel z and its centroid in the centre tile's frame.
struct Riser {
  int64_t z;
  float x, y, n;
};

// The face of what rises beside foot voxel k: the line through the centroids of the risers in
// its 3 × 3 columns within `reach` voxels above it, weighted by their points, where they line
// up (spread along it at least a voxel, across it less than kFaceRms) -- a wall's or a box's
// side; a corner, a rack foot or a person spans no line and keeps only the height test.
template <typename Others>
void FitFace(const Others& others, const VoxelIndex& k, int64_t reach, double voxel,
             FootFloor& floor) {
  double w = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (int64_t dy = -1; dy <= 1; ++dy) {
    for (int64_t dx = -1; dx <= 1; ++dx) {
      auto it = others.find({k.x + dx, k.y + dy});
      if (it == others.end()) continue;
      for (const Riser& r : it->second) {
        if (r.z < k.z || r.z > k.z + reach) continue;
        w += r.n, sx += r.n * r.x, sy += r.n * r.y;
        sxx += r.n * r.x * r.x, sxy += r.n * r.x * r.y, syy += r.n * r.y * r.y;
      }
    }
  }
  if (w == 0) return;
  const double mx = sx / w, my = sy / w;
  const double cxx = sxx / w - mx * mx, cxy = sxy / w - mx * my, cyy = syy / w - my * my;
  // The eigenvalues of the 2 × 2 covariance: along the line (major) and across it (minor).
  const double mean = (cxx + cyy) / 2, half = std::hypot((cxx - cyy) / 2, cxy);
  const double along = mean + half, across = std::max(0.0, mean - half);
  if (along < voxel * voxel / 12 || across > kFaceRms * kFaceRms) return;
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  const double ux = std::cos(angle), uy = std::sin(angle);
  const double extent = std::sqrt(3 * along) + voxel / 2;  // a uniform spread's half-length
  floor.has_face = true;
  floor.px = static_cast<float>(mx), floor.py = static_cast<float>(my);
  floor.ux = static_cast<float>(ux), floor.uy = static_cast<float>(uy);
  floor.t0 = static_cast<float>(-extent), floor.t1 = static_cast<float>(extent);
}

// The verdicts of the window's centre tile's voxels, and the floor under each foot voxel. The
// window's halos let a wall just across a tile border, or the floor beyond it, count.
TileClasses ClassifyVoxels(const TileWindow& window, const GroundTiles& tiles,
                           const GroundOptions& options) {
  const CandidateTile& center = window.center();
  const double voxel = center.layout.voxel_size;
  const int64_t reach = std::max<int64_t>(1, std::lround(kWallFootReach / voxel));
  // Within the halos (radius + voxel ≤ the larger query radius, as Validate checks).
  const double fit_radius =
      std::min(std::max(options.wall_foot_floor_radius, kWallFootFitVoxels * voxel),
               options.query_radius() - voxel);
  std::array<const GroundTileState*, 9> states{};
  for (int slot = 0; slot < 9; ++slot) {
    if (window.tile(slot) != nullptr) states[slot] = tiles.Find(window.tile(slot)->layout.tile);
  }
  auto ground = [&](int slot, uint32_t i) {
    return states[slot] != nullptr && states[slot]->member.Test(window.tile(slot)->Source(i));
  };
  // Voxel indices in one frame for all the window's tiles.
  auto world_voxel = [&](const CandidateTile& t, uint32_t i) {
    VoxelIndex k = CandidateLayout::Unpack(t.voxel[i]);
    k.x += std::lround(t.layout.origin_x() / voxel);
    k.y += std::lround(t.layout.origin_y() / voxel);
    return k;
  };
  // The heights (voxel z) of the voxels not ground in each voxel column: steep ones, and level
  // ones the grow did not reach (a wall near a station, where V holds only its lowest
  // centimetre, fits level).
  absl::flat_hash_map<std::pair<int64_t, int64_t>, absl::InlinedVector<Riser, 4>> others;
  for (int slot = 0; slot < 9; ++slot) {
    const CandidateTile* t = window.tile(slot);
    for (uint32_t i = 0; t != nullptr && i < t->size(); ++i) {
      if (ground(slot, i)) continue;
      const VoxelIndex k = world_voxel(*t, i);
      others[{k.x, k.y}].push_back(
          Riser{k.z, static_cast<float>(t->WorldX(i) - center.layout.origin_x()),
                static_cast<float>(t->WorldY(i) - center.layout.origin_y()),
                static_cast<float>(t->count[i])});
    }
  }
  std::array<std::vector<bool>, 9> foot;
  for (int slot = 0; slot < 9; ++slot) {
    const CandidateTile* t = window.tile(slot);
    if (t == nullptr) continue;
    foot[slot].resize(t->size());
    for (uint32_t i = 0; i < t->size(); ++i) {
      if (!ground(slot, i)) continue;
      const VoxelIndex k = world_voxel(*t, i);
      bool rises = false;
      for (int64_t dy = -1; dy <= 1 && !rises; ++dy) {
        for (int64_t dx = -1; dx <= 1 && !rises; ++dx) {
          auto it = others.find({k.x + dx, k.y + dy});
          if (it == others.end()) continue;
          for (const Riser& r : it->second) rises |= r.z >= k.z && r.z <= k.z + reach;
        }
      }
      foot[slot][i] = rises;
    }
  }
  const GroundTileState& state = *states[TileWindow::kCenter];
  TileClasses classes;
  classes.voxels.resize(center.size());
  for (uint32_t i = 0; i < center.size(); ++i) {
    VoxelClass v;
    v.verdict = state.member.Test(i) ? PointVerdict::kGround
                : state.keep.Test(i) ? PointVerdict::kNotReached
                                     : PointVerdict::kSteepNormal;
    if (foot[TileWindow::kCenter][i]) {
      v.foot = static_cast<uint32_t>(classes.feet.size());
      FootFloor floor =
          FitFloor(window, i, fit_radius, options.floor_slope(),
                   [&](int slot, uint32_t j) { return ground(slot, j) && !foot[slot][j]; });
      FitFace(others, world_voxel(center, i), reach, voxel, floor);
      classes.feet.push_back(floor);
    }
    classes.voxels[i] = v;
  }
  return classes;
}

}  // namespace

absl::StatusOr<std::unique_ptr<GroundSegmentation>> GroundSegmentation::Create(
    const SurveyReader* survey, const GroundOptions& options, const std::string& scratch_dir) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (options.query_radius() > survey->record().tile_size()) {
    return absl::InvalidArgumentError(
        "normal_radius, grow_radius, sparse_grow_radius: larger than a survey tile");
  }
  if (survey->record().tile_size() / options.voxel_size >= CandidateLayout::kMaxVoxelsPerSide) {
    return absl::InvalidArgumentError(absl::StrCat(
        "voxel_size: ", options.voxel_size, " m cuts a ", survey->record().tile_size(),
        " m tile into more than ", CandidateLayout::kMaxVoxelsPerSide, " voxels a side"));
  }
  absl::StatusOr<std::unique_ptr<CandidateCache>> cache =
      CandidateCache::Create(scratch_dir, options.tile_cache_bytes, HaloCells(options));
  if (!cache.ok()) return cache.status();
  return std::unique_ptr<GroundSegmentation>(
      new GroundSegmentation(survey, options, *std::move(cache)));
}

absl::StatusOr<GroundResult> GroundSegmentation::Run(const GroundMonitor& monitor,
                                                     const std::string& grid_path) {
  GroundResult result;
  for (const v1::TileSummary& tile : survey_->record().tiles()) {
    result.survey_points += tile.point_count();
  }
  if (absl::Status s = FindVirtualPoints(result); !s.ok()) return s;
  for (auto phase : {&GroundSegmentation::CoarseSegmentation, &GroundSegmentation::FilterNormals,
                     &GroundSegmentation::GrowGround}) {
    if (absl::Status s = CheckStop(monitor); !s.ok()) return s;
    if (absl::Status s = (this->*phase)(monitor, result); !s.ok()) return s;
    ReleaseFreeMemory();
  }
  if (absl::Status s = Rasterize(grid_path, result); !s.ok()) return s;
  return result;
}

absl::Status GroundSegmentation::FindVirtualPoints(GroundResult& result) {
  GroundPhase& phase = result.phases.emplace_back(GroundPhase{"virtual_points"});
  PhaseTimer timer(phase);
  const v1::SurveyRecord& record = survey_->record();
  if (!record.has_origins()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "survey ", record.id(),
        " has no scanner origins: ground segmentation starts from the "
        "floor below each station; ingest it again with an origins sidecar (--origins)"));
  }
  std::vector<VirtualPoint> found(record.scan_count());
  std::vector<absl::Status> errors(record.scan_count());
  absl::Status status = ParallelFor(record.scan_count(), options_.threads, [&](size_t i) {
    absl::StatusOr<v1::ScanRecord> scan = survey_->Scan(static_cast<uint32_t>(i));
    if (!scan.ok()) return scan.status();
    absl::StatusOr<VirtualPoint> point = ExtractVirtualPoint(*scan, options_.virtual_points);
    found[i].scan = scan->index();
    found[i].scan_name = scan->name();
    if (point.ok()) {
      found[i] = *std::move(point);
    } else {
      errors[i] = point.status();
    }
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  for (size_t i = 0; i < found.size(); ++i) {
    if (errors[i].ok()) {
      result.virtual_points.push_back(found[i]);
    } else {
      result.failed_scans.push_back({found[i], std::string(errors[i].message())});
    }
  }
  ScoreVirtualPoints(result.virtual_points);
  result.selection = FilterVirtualPoints(result.virtual_points, options_.virtual_point_filter);
  phase.points_in = record.scan_count();
  phase.points_out = result.selection.inliers.size();
  for (const RemovedVirtualPoint& failed : result.failed_scans) {
    result.warnings.push_back(absl::StrCat("no virtual point: ", failed.reason));
  }
  if (result.selection.inliers.empty()) {
    std::vector<RemovedVirtualPoint> all = result.failed_scans;
    all.insert(all.end(), result.selection.removed.begin(), result.selection.removed.end());
    return absl::FailedPreconditionError(absl::StrCat("no virtual point on the floor survived (",
                                                      record.scan_count(),
                                                      " scans): ", StationList(all)));
  }
  for (const RemovedVirtualPoint& removed : result.selection.removed) {
    result.warnings.push_back(absl::StrCat("virtual point of scan ", removed.point.scan, " '",
                                           removed.point.scan_name, "' removed: ", removed.reason));
  }
  volume_ = std::make_unique<ConeVolume>(result.selection.inliers,
                                         ConeVolume::Slopes{.max_slope = options_.max_slope(),
                                                            .floor_slope = options_.floor_slope(),
                                                            .ramp_rise = options_.max_ramp_rise});
  return absl::OkStatus();
}

absl::Status GroundSegmentation::CoarseSegmentation(const GroundMonitor& monitor,
                                                    GroundResult& result) {
  GroundPhase& phase = result.phases.emplace_back(GroundPhase{"coarse_segmentation"});
  PhaseTimer timer(phase);
  const v1::SurveyRecord& record = survey_->record();
  const double tile_size = record.tile_size();
  const double cell = IndexCell(options_);
  std::atomic<uint64_t> points_in{0}, points_kept{0}, candidates{0};
  std::atomic<size_t> tiles_done{0};
  absl::Mutex mu;
  const int tile_count = record.tiles_size();
  absl::Status status = ParallelFor(tile_count, options_.threads, [&](size_t t) -> absl::Status {
    if (absl::Status s = CheckStop(monitor); !s.ok()) return s;
    const TileCoord coord{record.tiles(t).tx(), record.tiles(t).ty()};
    const TileCones cones(*volume_, coord, tile_size);
    VoxelDownsampler downsampler(CandidateLayout{coord, tile_size, options_.voxel_size, cell});
    uint64_t seen = 0;
    absl::Status s = survey_->ReadTile(coord, [&](uint32_t, const PointBlock& block) {
      seen += block.size();
      for (size_t i = 0; i < block.size(); ++i) {
        if (cones.Contains(block.x[i], block.y[i], block.z[i])) {
          downsampler.Add(block.x[i], block.y[i], block.z[i]);
        }
      }
      return absl::OkStatus();
    });
    if (!s.ok()) return s;
    points_in += seen;
    points_kept += downsampler.points();
    CandidateTile tile = std::move(downsampler).Build();
    const size_t n = tile.size();
    if (n > 0) {
      candidates += n;
      auto [min_x, max_x] = std::minmax_element(tile.x.begin(), tile.x.end());
      auto [min_y, max_y] = std::minmax_element(tile.y.begin(), tile.y.end());
      {
        absl::MutexLock lock(&mu);
        GroundTileState& state = tiles_.Add(coord, n);
        state.min_x = tile.layout.origin_x() + *min_x;
        state.max_x = tile.layout.origin_x() + *max_x;
        state.min_y = tile.layout.origin_y() + *min_y;
        state.max_y = tile.layout.origin_y() + *max_y;
      }
      if (absl::Status put = cache_->Put(std::move(tile)); !put.ok()) return put;
    }
    // A tile's working set grows with its points: hand a large one back before the next, but not
    // each of a sparse survey's hundreds of small tiles (a trim walks the heap, and the next
    // tile faults the pages back in).
    if (seen >= kTrimAfterPoints) ReleaseFreeMemory();
    const size_t done = ++tiles_done;
    Report(monitor, "coarse_segmentation", static_cast<double>(done) / tile_count,
           absl::StrCat(done, "/", tile_count, " tiles"));
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  phase.points_in = points_in;
  phase.points_out = candidates;
  result.points_in_volume = points_kept;
  return absl::OkStatus();
}

absl::Status GroundSegmentation::FilterNormals(const GroundMonitor& monitor, GroundResult& result) {
  GroundPhase& phase = result.phases.emplace_back(GroundPhase{"normal_filter"});
  PhaseTimer timer(phase);
  NormalFilterOptions options;
  options.radius = options_.normal_radius;
  options.level_angle_rad = std::atan(options_.normal_nu * options_.max_slope());
  options.max_angle_rad =
      std::max(options.level_angle_rad, std::atan(2 * options_.max_floor_slope));
  options.min_neighbours = options_.normal_min_neighbours;
  options.crease_margin = options_.normal_crease_margin;
  std::atomic<uint64_t> kept{0}, dropped{0}, without{0}, creases{0};
  std::atomic<size_t> done{0};
  const CandidateCache::Traffic traffic = cache_->traffic();
  // Phase 5's seeds are searched here, on each tile as its keep bits are set, while it is in
  // memory: a pass of their own would read a cache smaller than the survey back once more.
  SeedFinder seeds(result.selection.inliers, survey_->record().tile_size(), options_.grow_radius);
  const std::vector<GroundTileState*> states = ResidentFirst();
  absl::Status status = ParallelFor(states.size(), options_.threads, [&](size_t t) {
    if (absl::Status s = CheckStop(monitor); !s.ok()) return s;
    absl::StatusOr<TileWindow> window = TileWindow::Load(*cache_, states[t]->coord);
    if (!window.ok()) return window.status();
    const NormalFilterCounts counts =
        scanforge::FilterNormals(*window, options, states[t]->keep, states[t]->sloped);
    seeds.Add(*states[t], window->center());
    kept += counts.kept + counts.without_normal;
    dropped += counts.dropped;
    without += counts.without_normal;
    creases += counts.creases;
    const size_t n = ++done;
    Report(monitor, "normal_filter", static_cast<double>(n) / states.size(),
           absl::StrCat(n, "/", states.size(), " tiles"));
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  phase.points_in = kept + dropped;
  phase.points_out = kept;
  phase.cache = cache_->traffic() - traffic;
  result.seeds = std::move(seeds).Result();
  result.crease_points = creases;
  if (without > 0) {
    result.warnings.push_back(
        absl::StrCat(without.load(), " down-sampled points had too few neighbours within ",
                     options_.normal_radius, " m for a normal and were left to the region grow"));
  }
  return absl::OkStatus();
}

absl::Status GroundSegmentation::GrowGround(const GroundMonitor& monitor, GroundResult& result) {
  GroundPhase& phase = result.phases.emplace_back(GroundPhase{"region_grow"});
  PhaseTimer timer(phase);
  const CandidateCache::Traffic traffic = cache_->traffic();
  for (const RemovedVirtualPoint& unseeded : result.seeds.unseeded) {
    result.warnings.push_back(absl::StrCat("no seed for scan ", unseeded.point.scan, " '",
                                           unseeded.point.scan_name, "': ", unseeded.reason));
  }
  if (result.seeds.seeds.empty()) {
    return absl::FailedPreconditionError(absl::StrCat("no seed reachable for the region grow: ",
                                                      StationList(result.seeds.unseeded)));
  }
  uint64_t kept = 0;
  for (const auto& state : tiles_.all()) kept += state->keep.Count();
  RegionGrowOptions options;
  options.radius = options_.grow_radius;
  std::optional<GrowStepMap> steps;
  if (options_.sparse_grow_radius > options_.grow_radius) {
    absl::StatusOr<GrowStepMap> map = SparseGrowSteps(result);
    if (!map.ok()) return map.status();
    steps = *std::move(map);
    options.steps = &*steps;
  }
  options.max_slope = options_.max_slope();
  options.floor_slope = options_.floor_slope();
  options.max_step = options_.max_floor_step;
  options.threads = options_.threads;
  options.check_stop = monitor.check_stop;
  options.progress = [&](uint64_t members) {
    Report(monitor, "region_grow", kept > 0 ? static_cast<double>(members) / kept : 1,
           absl::StrCat(members, " points"));
  };
  absl::StatusOr<uint64_t> members = GrowRegion(result.seeds.seeds, tiles_, *cache_, options);
  if (!members.ok()) return members.status();
  phase.points_in = kept;
  phase.points_out = *members;
  phase.cache = cache_->traffic() - traffic;
  result.ground_candidates = *members;
  return WarnUnreached(kept, result);
}

absl::StatusOr<GrowStepMap> GroundSegmentation::SparseGrowSteps(const GroundResult& result) const {
  std::vector<double> measured(survey_->record().scan_count(), 0);
  for (const VirtualPoint& g : result.virtual_points) {
    if (g.scan < measured.size()) measured[g.scan] = ScannerHeight(g);
  }
  const std::vector<double> height = ScannerHeights(std::move(measured), SpacingRule());
  std::vector<GrowStepMap::Station> stations;
  for (uint32_t i = 0; i < height.size(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey_->Scan(i);
    if (!scan.ok()) return scan.status();
    if (!scan->has_origin()) continue;
    stations.push_back({scan->origin().x(), scan->origin().y(), height[i], ScanAngularStep(*scan)});
  }
  const v1::BoundingBox& bounds = survey_->record().bounds();
  GrowStepMap::Options options;
  options.ring_factor = options_.grow_ring_factor;
  options.min_step = options_.grow_radius;
  options.max_step = options_.sparse_grow_radius;
  return GrowStepMap(stations, bounds.min().x(), bounds.min().y(), bounds.max().x(),
                     bounds.max().y(), options);
}

std::vector<GroundTileState*> GroundSegmentation::ResidentFirst() const {
  std::vector<GroundTileState*> order;
  for (const auto& state : tiles_.all()) order.push_back(state.get());
  std::stable_partition(order.begin(), order.end(),
                        [&](const GroundTileState* s) { return cache_->Resident(s->coord); });
  return order;
}

absl::Status GroundSegmentation::WarnUnreached(uint64_t kept, GroundResult& result) const {
  // Level points in the cones that no seed reached are floor beyond a step or a gap that no
  // station stands on, or the tops of pallets, boxes and docks. An object's top is a patch of a
  // few square metres, a cut-off floor section larger, and amid reached floor an object's top
  // leaves most of a cell's level points reached: only areas of at least kUnreachedFloorCells
  // square cells where most level points were not reached count.
  const uint64_t unreached = kept - result.ground_candidates;
  if (unreached * kUnreachedWarning <= kept) return absl::OkStatus();
  using Cell = std::pair<int64_t, int64_t>;
  struct Level {
    uint64_t kept = 0, unreached = 0;
  };
  absl::flat_hash_map<Cell, Level> levels;
  for (const auto& state : tiles_.all()) {
    if (state->keep.Count() == state->member.Count()) continue;
    absl::StatusOr<std::shared_ptr<const CandidateTile>> tile = cache_->Get(state->coord);
    if (!tile.ok()) return tile.status();
    const CandidateTile& t = **tile;
    for (uint32_t i = 0; i < t.size(); ++i) {
      if (!state->keep.Test(i)) continue;
      Level& level = levels[{static_cast<int64_t>(std::floor(t.WorldX(i) / kRegionCell)),
                             static_cast<int64_t>(std::floor(t.WorldY(i) / kRegionCell))}];
      ++level.kept;
      level.unreached += !state->member.Test(i);
    }
  }
  absl::flat_hash_map<Cell, uint64_t> counts;
  for (const auto& [cell, level] : levels) {
    if (2 * level.unreached > level.kept) counts[cell] = level.unreached;
  }
  struct Area {
    uint64_t points = 0, cells = 0;
    int64_t min_x, min_y, max_x, max_y;
  };
  std::vector<Area> areas;
  absl::flat_hash_map<Cell, bool> seen;
  for (const auto& [start, n] : counts) {
    if (seen.contains(start)) continue;
    Area area{
        .min_x = start.first, .min_y = start.second, .max_x = start.first, .max_y = start.second};
    std::vector<Cell> stack = {start};
    seen[start] = true;
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      area.points += counts.at(c), ++area.cells;
      area.min_x = std::min(area.min_x, c.first), area.max_x = std::max(area.max_x, c.first);
      area.min_y = std::min(area.min_y, c.second), area.max_y = std::max(area.max_y, c.second);
      for (int64_t dy = -1; dy <= 1; ++dy) {
        for (int64_t dx = -1; dx <= 1; ++dx) {
          const Cell next{c.first + dx, c.second + dy};
          if (counts.contains(next) && seen.emplace(next, true).second) stack.push_back(next);
        }
      }
    }
    if (area.cells >= kUnreachedFloorCells) areas.push_back(area);
  }
  uint64_t in_areas = 0;
  for (const Area& a : areas) in_areas += a.points;
  if (in_areas * kUnreachedWarning <= kept) return absl::OkStatus();
  std::sort(areas.begin(), areas.end(),
            [](const Area& a, const Area& b) { return a.points > b.points; });
  std::vector<std::string> where;
  for (size_t i = 0; i < areas.size() && i < 3; ++i) {
    const Area& a = areas[i];
    where.push_back(absl::StrFormat("%d in x %.1f..%.1f, y %.1f..%.1f m", a.points,
                                    a.min_x * kRegionCell, (a.max_x + 1) * kRegionCell,
                                    a.min_y * kRegionCell, (a.max_y + 1) * kRegionCell));
  }
  result.warnings.push_back(absl::StrFormat(
      "%d of %d level points (%.1f %%), in %d areas of %d m² or more, were not reached from any "
      "seed: floor behind a step or gap with no station on it? Most: %s",
      in_areas, kept, 100.0 * in_areas / kept, areas.size(), kUnreachedFloorCells,
      absl::StrJoin(where, "; ")));
  return absl::OkStatus();
}

absl::Status GroundSegmentation::Rasterize(const std::string& grid_path, GroundResult& result) {
  GroundPhase& phase = result.phases.emplace_back(GroundPhase{"height_grid"});
  PhaseTimer timer(phase);
  // Framed by the extent of the tiles that hold ground, written one tile's window at a time.
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  std::vector<GroundTileState*> ground_tiles;
  for (GroundTileState* state : ResidentFirst()) {
    if (state->member.Count() == 0) continue;
    ground_tiles.push_back(state);
    min_x = std::min(min_x, state->min_x), max_x = std::max(max_x, state->max_x);
    min_y = std::min(min_y, state->min_y), max_y = std::max(max_y, state->max_y);
  }
  phase.points_in = result.ground_candidates;
  const double res = options_.grid_resolution;
  GridFrame frame;
  frame.resolution = res;
  if (!ground_tiles.empty()) {
    frame.origin_x = std::floor(min_x / res) * res;
    frame.origin_y = std::floor(min_y / res) * res;
    frame.width = static_cast<int>(std::floor((max_x - frame.origin_x) / res)) + 1;
    frame.height = static_cast<int>(std::floor((max_y - frame.origin_y) / res)) + 1;
  }
  if (frame.cells() > kMaxGridCells) {
    return absl::InvalidArgumentError(absl::StrCat("grid_resolution: ", res, " m gives ",
                                                   frame.cells(),
                                                   " cells over the floor; use a coarser grid"));
  }
  absl::StatusOr<std::unique_ptr<GridFile>> file = GridFile::Create(grid_path, frame);
  if (!file.ok()) return file.status();
  result.grid = frame;
  uint64_t cells = 0;
  for (GroundTileState* state : ground_tiles) {
    absl::StatusOr<std::shared_ptr<const CandidateTile>> tile = cache_->Get(state->coord);
    if (!tile.ok()) return tile.status();
    const CandidateTile& t = **tile;
    // The tile's cells, read back first: a cell on the tile's edge may hold a neighbour's point.
    const int col0 = std::clamp(frame.ColumnOf(state->min_x), 0, frame.width - 1);
    const int row0 = std::clamp(frame.RowOf(state->min_y), 0, frame.height - 1);
    const int cols = std::clamp(frame.ColumnOf(state->max_x), 0, frame.width - 1) - col0 + 1;
    const int rows = std::clamp(frame.RowOf(state->max_y), 0, frame.height - 1) - row0 + 1;
    absl::StatusOr<HeightGrid> window = ReadWindow(**file, col0, row0, cols, rows);
    if (!window.ok()) return window.status();
    for (uint32_t i = 0; i < t.size(); ++i) {
      if (!state->member.Test(i)) continue;
      const float z = t.z[i];
      const int col = std::clamp(frame.ColumnOf(t.WorldX(i)) - col0, 0, cols - 1);
      const int row = std::clamp(frame.RowOf(t.WorldY(i)) - row0, 0, rows - 1);
      float& cell = window->at(col, row);
      // The lowest point: moving objects on the floor only ever lift a cell (§3.3.5).
      if (std::isnan(cell)) {
        ++cells;
        cell = z;
      } else {
        cell = std::min(cell, z);
      }
    }
    if (absl::Status s = (*file)->WriteWindow(*window, col0, row0, 0, 0, cols, rows); !s.ok()) {
      return s;
    }
  }
  phase.points_out = cells;
  return absl::OkStatus();
}

absl::Status GroundSegmentation::Classify(const GroundMonitor& monitor,
                                          ClassifiedBlockVisitor visit) {
  if (volume_ == nullptr) return absl::FailedPreconditionError("Classify before Run");
  const v1::SurveyRecord& record = survey_->record();
  std::vector<std::array<double, 3>> origins;
  for (uint32_t i = 0; i < static_cast<uint32_t>(record.scan_count()); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey_->Scan(i);
    if (!scan.ok()) return scan.status();
    origins.push_back({scan->origin().x(), scan->origin().y(), scan->origin().z()});
  }
  // Tiles on `threads` threads; the visitor is called by one thread at a time.
  absl::Mutex visit_mu;
  std::atomic<int> done{0};
  std::vector<TileCoord> order;
  for (const v1::TileSummary& tile : record.tiles()) order.push_back({tile.tx(), tile.ty()});
  std::stable_partition(order.begin(), order.end(),
                        [&](TileCoord c) { return cache_->Resident(c); });
  return ParallelFor(order.size(), options_.threads, [&](size_t t) -> absl::Status {
    if (absl::Status s = CheckStop(monitor); !s.ok()) return s;
    const TileCoord coord = order[t];
    std::vector<PointVerdict> verdict;
    TileClasses classes;
    std::optional<TileWindow> window;
    std::optional<VoxelFinder> finder;
    if (tiles_.Find(coord) != nullptr) {
      absl::StatusOr<TileWindow> loaded = TileWindow::Load(*cache_, coord);
      if (!loaded.ok()) return loaded.status();
      window = *std::move(loaded);
      classes = ClassifyVoxels(*window, tiles_, options_);
      finder.emplace(window->center());
    }
    const TileCones cones(*volume_, coord, record.tile_size());
    absl::Status s = survey_->ReadTile(coord, [&](uint32_t scan, const PointBlock& block) {
      verdict.assign(block.size(), PointVerdict::kOutsideVolume);
      for (size_t i = 0; i < block.size() && finder.has_value(); ++i) {
        const double x = block.x[i], y = block.y[i], z = block.z[i];
        if (!cones.Contains(x, y, z)) continue;
        const uint32_t voxel = finder->Find(x, y, z);
        if (voxel == VoxelColumns::kEnd) continue;
        const VoxelClass& c = classes.voxels[voxel];
        verdict[i] = c.verdict;
        if (c.foot == VoxelClass::kNoFoot) continue;
        const CandidateLayout& layout = window->center().layout;
        const FootFloor& f = classes.feet[c.foot];
        const double above = z - (f.z + f.gx * (x - layout.origin_x() - f.cx) +
                                  f.gy * (y - layout.origin_y() - f.cy));
        // How far the floor's points scatter about the plane here, with the plane's own error:
        // the range noise along the ray projected on z (the datasheet's), or what the floor's
        // voxels around it measured, whichever is more (a noisier scanner than rated, offsets
        // between the scans).
        const std::array<double, 3>& o = origins[scan];
        const double range =
            std::sqrt((x - o[0]) * (x - o[0]) + (y - o[1]) * (y - o[1]) + (z - o[2]) * (z - o[2]));
        // The range noise (1σ) per metre of the ray's length, to project on z or the horizontal.
        const double noise_per_range =
            (options_.range_noise + options_.range_noise_per_m * range) / std::max(range, 1e-6);
        const double sigma_z = noise_per_range * std::abs(z - o[2]);
        const double scatter = std::max(sigma_z * sigma_z, static_cast<double>(f.variance));
        const double tolerance2 = options_.wall_foot_tolerance * options_.wall_foot_tolerance;
        if (above > options_.wall_foot_sigmas * std::sqrt(tolerance2 + scatter)) {
          verdict[i] = PointVerdict::kWallFoot;
          continue;
        }
        if (!f.has_face) continue;
        // The lowest millimetres of a face lie as low as the floor beside it, but on the face:
        // a point there, off the face by less than its range noise projected on the
        // horizontal, is the riser's. The floor within that of the face is a sliver of a ring
        // spacing; the face's lowest millimetres are as many of its points as the rings give a
        // millimetre of height. (Floor farther behind the line was seen through an opening:
        // under a pallet, through a rack's bottom.)
        const double lx = x - layout.origin_x() - f.px, ly = y - layout.origin_y() - f.py;
        const double along = lx * f.ux + ly * f.uy;
        if (along < f.t0 || along > f.t1) continue;
        const double across = lx * -f.uy + ly * f.ux;
        const double sigma_h = noise_per_range * std::hypot(x - o[0], y - o[1]);
        if (std::abs(across) <
            options_.wall_face_sigmas * std::sqrt(tolerance2 + sigma_h * sigma_h)) {
          verdict[i] = PointVerdict::kWallFoot;
        }
      }
      absl::MutexLock lock(&visit_mu);
      return visit(scan, block, verdict);
    });
    if (!s.ok()) return s;
    const int n = ++done;
    Report(monitor, "classify", static_cast<double>(n) / record.tiles_size(),
           absl::StrCat(n, "/", record.tiles_size(), " tiles"));
    return absl::OkStatus();
  });
}

}  // namespace scanforge
