#include "tools/evaluate/ground_quality.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/raster/grid_file.h"
#include "common/store/local_store.h"
#include "common/survey/survey_reader.h"
#include "common/survey/survey_writer.h"
#include "common/util/clock.h"
#include "services/ground/point_spacing.h"
#include "tools/simulate/labels.h"

namespace scanforge {
namespace {

using simulate::Label;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

bool IsGroundLabel(uint8_t label) {
  return label == static_cast<uint8_t>(Label::kFloor) ||
         label == static_cast<uint8_t>(Label::kRamp);
}

// Tiles simulated scans the way ingest does, each point's label in its classification column.
class LabelledTilingSink : public simulate::ScanSink {
 public:
  explicit LabelledTilingSink(SurveyWriter* writer) : writer_(writer) {}
  absl::Status BeginScan(const ScanInfo& scan) override {
    ScanInfo labelled = scan;
    labelled.fields |= kFieldClassification;
    return writer_->BeginScan(labelled, "simulated");
  }
  absl::Status Write(const PointBlock& block, absl::Span<const uint8_t> labels) override {
    block_ = block;
    block_.fields |= kFieldClassification;
    block_.classification.assign(labels.begin(), labels.end());
    return writer_->Add(block_);
  }
  absl::Status EndScan() override { return writer_->EndScan(); }
  absl::Status Finish() override { return absl::OkStatus(); }

 private:
  SurveyWriter* writer_;
  PointBlock block_;
};

// Horizontal distance to the nearest surface standing on the floor, from the scene's
// triangles: each is cut to its part within ErrorBreakdown::kFootBand of the floor and
// projected onto the plane (a vertical face becomes a segment), and filed in the cells of a
// coarse grid that lie within kReach of it.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const simulate::Warehouse& scene) : scene_(scene) {
    const Eigen::AlignedBox2d hall = simulate::Bounds(scene.hall);
    origin_ = hall.min() - Eigen::Vector2d::Constant(kMargin);
    const Eigen::Vector2d size = hall.sizes() + Eigen::Vector2d::Constant(2 * kMargin);
    width_ = static_cast<int>(std::ceil(size.x() / kCell));
    height_ = static_cast<int>(std::ceil(size.y() / kCell));
    cells_.resize(static_cast<size_t>(width_) * height_);
    AddMesh(scene.mesh);
    for (const simulate::MovingObject& object : scene.moving_objects) AddMesh(object.mesh);
  }

  // Infinity beyond kReach.
  double At(double x, double y) const {
    const Eigen::Vector2d p(x, y);
    const int i = static_cast<int>(std::floor((x - origin_.x()) / kCell));
    const int j = static_cast<int>(std::floor((y - origin_.y()) / kCell));
    double best = std::numeric_limits<double>::infinity();
    if (i < 0 || j < 0 || i >= width_ || j >= height_) return best;
    for (uint32_t k : cells_[static_cast<size_t>(j) * width_ + i]) {
      best = std::min(best, Distance(shapes_[k], p));
    }
    return best <= kReach ? best : std::numeric_limits<double>::infinity();
  }

 private:
  static constexpr double kCell = 0.05;
  static constexpr double kReach = 0.1;
  static constexpr double kMargin = 1.0;  // walls stand outside the hall's interior outline
  struct Shape {
    std::array<Eigen::Vector2d, 4> v;  // a triangle cut by one plane has at most 4 corners
    int n = 0;
  };

  static double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const Eigen::Vector2d& p) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
  }

  static double Distance(const Shape& s, const Eigen::Vector2d& p) {
    double best = std::numeric_limits<double>::infinity();
    int positive = 0, negative = 0;
    for (int k = 0; k < s.n; ++k) {
      const Eigen::Vector2d& a = s.v[k];
      const Eigen::Vector2d& b = s.v[(k + 1) % s.n];
      best = std::min(best, SegmentDistance(a, b, p));
      const Eigen::Vector2d ab = b - a, ap = p - a;
      const double cross = ab.x() * ap.y() - ab.y() * ap.x();
      positive += cross > 0;
      negative += cross < 0;
    }
    // Inside a face seen from above (a box's bottom or a low top): on the surface. Edges of no
    // length, where a vertical face's corners coincide in plan, take neither side.
    return (positive == 0 || negative == 0) && positive + negative > 0 ? 0.0 : best;
  }

  void AddMesh(const simulate::TriangleMesh& mesh) {
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const Label label = mesh.labels[t];
      if (label == Label::kFloor || label == Label::kRamp || label == Label::kCeiling) continue;
      std::array<Eigen::Vector3d, 3> corner;
      for (int k = 0; k < 3; ++k) corner[k] = mesh.vertices[mesh.triangles[t][k]].cast<double>();
      // Bottom faces are never seen from above, and in plan they would cover floor that is
      // seen (under a moving object, from the other scans).
      if ((corner[1] - corner[0]).cross(corner[2] - corner[0]).z() < 0) continue;
      std::array<double, 3> above;  // height above the floor under the corner, less the band
      for (int k = 0; k < 3; ++k) {
        above[k] = corner[k].z() - scene_.FloorHeight(corner[k].x(), corner[k].y()) -
                   ErrorBreakdown::kFootBand;
      }
      Shape shape;
      for (int k = 0; k < 3; ++k) {
        const int next = (k + 1) % 3;
        if (above[k] <= 0) shape.v[shape.n++] = corner[k].head<2>();
        if ((above[k] <= 0) != (above[next] <= 0)) {
          const double f = above[k] / (above[k] - above[next]);
          shape.v[shape.n++] = (corner[k] + f * (corner[next] - corner[k])).head<2>();
        }
      }
      if (shape.n == 0) continue;
      Eigen::AlignedBox2d box;
      for (int k = 0; k < shape.n; ++k) box.extend(shape.v[k]);
      const int i0 = std::max(0, static_cast<int>((box.min().x() - kReach - origin_.x()) / kCell));
      const int j0 = std::max(0, static_cast<int>((box.min().y() - kReach - origin_.y()) / kCell));
      const int i1 =
          std::min(width_ - 1, static_cast<int>((box.max().x() + kReach - origin_.x()) / kCell));
      const int j1 =
          std::min(height_ - 1, static_cast<int>((box.max().y() + kReach - origin_.y()) / kCell));
      const uint32_t index = static_cast<uint32_t>(shapes_.size());
      shapes_.push_back(shape);
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) cells_[static_cast<size_t>(j) * width_ + i].push_back(index);
      }
    }
  }

  const simulate::Warehouse& scene_;
  Eigen::Vector2d origin_;
  int width_ = 0, height_ = 0;
  std::vector<Shape> shapes_;
  std::vector<std::vector<uint32_t>> cells_;
};

template <size_t N>
size_t Bin(const std::array<double, N>& edges, double value) {
  return static_cast<size_t>(std::upper_bound(edges.begin(), edges.end(), value) - edges.begin());
}

template <size_t N>
std::string BinName(const std::array<double, N>& edges, size_t bin) {
  if (bin == 0) return absl::StrFormat("<%g", edges[0] * 1e3);
  if (bin == N) return absl::StrFormat(">=%g", edges[N - 1] * 1e3);
  return absl::StrFormat("%g..%g", edges[bin - 1] * 1e3, edges[bin] * 1e3);
}

// |grid - true floor| over the cells with data where the floor is exposed, the grid read a band
// of rows at a time and the p99 taken from a 0.01 mm histogram, so measuring takes no memory
// that grows with the floor.
absl::StatusOr<GridError> MeasureGridError(const std::string& path, const GridFrame& frame,
                                           const simulate::Warehouse& warehouse) {
  constexpr double kBin = 1e-5;
  constexpr int kBins = 100000;  // up to 1 m, the rest in the last bin
  constexpr int kBandRows = 256;
  GridError error;
  absl::StatusOr<std::unique_ptr<GridFile>> file = GridFile::Open(path, frame);
  if (!file.ok()) return file.status();
  std::vector<int64_t> histogram(kBins, 0);
  double sum = 0;
  for (int row0 = 0; row0 < frame.height; row0 += kBandRows) {
    absl::StatusOr<HeightGrid> band = ReadWindow(**file, 0, row0, frame.width, kBandRows);
    if (!band.ok()) return band.status();
    for (int row = 0; row < kBandRows && row0 + row < frame.height; ++row) {
      for (int col = 0; col < frame.width; ++col) {
        if (!band->has(col, row)) continue;
        const double x = frame.CenterX(col), y = frame.CenterY(row0 + row);
        if (!warehouse.IsFloorAt(x, y)) continue;
        const double e = std::abs(band->at(col, row) - warehouse.FloorHeight(x, y));
        ++error.cells;
        sum += e * e;
        error.max = std::max(error.max, e);
        ++histogram[std::min<int64_t>(kBins - 1, static_cast<int64_t>(e / kBin))];
      }
    }
  }
  if (error.cells == 0) return error;
  error.rms = std::sqrt(sum / error.cells);
  const int64_t rank = static_cast<int64_t>(0.99 * (error.cells - 1));
  int64_t seen = 0;
  for (int bin = 0; bin < kBins; ++bin) {
    seen += histogram[bin];
    if (seen > rank) {
      error.p99 = (bin + 1) * kBin;
      break;
    }
  }
  return error;
}

}  // namespace

void ErrorBreakdown::Add(bool truth, uint8_t label, PointVerdict verdict, double height,
                         double distance) {
  const bool predicted_ground = verdict == PointVerdict::kGround;
  const size_t d = Bin(kDistanceEdges, distance);
  if (truth) {
    ++ground_by_distance[d];
    if (!predicted_ground) ++ground_lost_by_distance[d];
  } else if (predicted_ground) {
    const size_t h = Bin(kHeightEdges, height);
    ++false_positive_by_height[label % 32][h];
    ++false_positive_by_distance[label % 32][d];
    ++false_positive[h][d];
  }
}

std::string ErrorBreakdown::Format() const {
  std::string out = "false positives by height above the floor (mm), per label:\n  label";
  for (size_t h = 0; h < kHeightBins; ++h) {
    absl::StrAppendFormat(&out, " %8s", BinName(kHeightEdges, h));
  }
  for (int label = 0; label < 32; ++label) {
    uint64_t any = 0;
    for (uint64_t n : false_positive_by_height[label]) any += n;
    if (any == 0) continue;
    absl::StrAppendFormat(&out, "\n  %5d", label);
    for (uint64_t n : false_positive_by_height[label]) absl::StrAppendFormat(&out, " %8d", n);
  }
  absl::StrAppend(&out, "\nfalse positives by distance to a surface (mm), per label:\n  label");
  for (size_t d = 0; d < kDistanceBins; ++d) {
    absl::StrAppendFormat(&out, " %8s", BinName(kDistanceEdges, d));
  }
  for (int label = 0; label < 32; ++label) {
    uint64_t any = 0;
    for (uint64_t n : false_positive_by_distance[label]) any += n;
    if (any == 0) continue;
    absl::StrAppendFormat(&out, "\n  %5d", label);
    for (uint64_t n : false_positive_by_distance[label]) absl::StrAppendFormat(&out, " %8d", n);
  }
  absl::StrAppend(&out, "\nfalse positives, height (rows) by distance (columns), mm:\n  height");
  for (size_t d = 0; d < kDistanceBins; ++d) {
    absl::StrAppendFormat(&out, " %8s", BinName(kDistanceEdges, d));
  }
  for (size_t h = 0; h < kHeightBins; ++h) {
    absl::StrAppendFormat(&out, "\n  %6s", BinName(kHeightEdges, h));
    for (uint64_t n : false_positive[h]) absl::StrAppendFormat(&out, " %8d", n);
  }
  absl::StrAppend(&out, "\nground points (lost) by distance to a surface, mm:");
  for (size_t d = 0; d < kDistanceBins; ++d) {
    absl::StrAppendFormat(&out, "\n  %8s %10d (%d)", BinName(kDistanceEdges, d),
                          ground_by_distance[d], ground_lost_by_distance[d]);
  }
  return out;
}

void Confusion::Add(bool truth, uint8_t label, PointVerdict verdict) {
  ++points_by_label[label % 32];
  const bool predicted_ground = verdict == PointVerdict::kGround;
  if (truth && !predicted_ground) ++false_negative_by_phase[static_cast<int>(verdict)];
  if (truth && predicted_ground) {
    ++true_positive;
  } else if (truth) {
    ++false_negative;
    ++false_negative_by_label[label % 32];
  } else if (predicted_ground) {
    ++false_positive;
    ++false_positive_by_label[label % 32];
  } else {
    ++true_negative;
  }
}

std::string Confusion::LostSummary() const {
  return absl::StrFormat(
      "ground points lost: %d outside the cones, %d by normals, %d not reached, %d as a wall's "
      "foot",
      false_negative_by_phase[0], false_negative_by_phase[1], false_negative_by_phase[2],
      false_negative_by_phase[4]);
}

uint64_t Confusion::total() const {
  return true_positive + false_positive + false_negative + true_negative;
}
double Confusion::precision() const {
  return static_cast<double>(true_positive) / std::max<uint64_t>(1, true_positive + false_positive);
}
double Confusion::recall() const {
  return static_cast<double>(true_positive) / std::max<uint64_t>(1, true_positive + false_negative);
}
double Confusion::f1() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0;
}
double Confusion::accuracy() const {
  return static_cast<double>(true_positive + true_negative) / std::max<uint64_t>(1, total());
}

simulate::SurveyOptions QualityScene(double length, double width, double step_mrad) {
  simulate::SurveyOptions options;
  options.scene.hall.length = length;
  options.scene.hall.width = width;
  // Sections up to 1.5 % with a 0.5 % ramp on top: up to 2 % where they add up, the slope the
  // method is rated for (thesis §3.5). Joints of 1-3 mm, as on a sound slab.
  options.scene.floor.max_slope = 0.015;
  options.scene.floor.ramp_slope = 0.005;
  options.scene.floor.ramp_rise = 0.03;
  options.scene.floor.min_step = 0.001;
  options.scene.floor.max_step = 0.003;
  // A 3 cm dished drain has 20 % flanks: not ground by the method's I_max.
  options.scene.floor.gutter_width = 0;
  options.scanner.step_mrad = step_mrad;
  return options;
}

absl::StatusOr<simulate::SurveyResult> SimulateIntoStore(const simulate::SurveyOptions& scene,
                                                         Store* store,
                                                         const std::string& survey_id) {
  SurveyWriter writer(store, Fence{}, survey_id, "g", SurveyWriterOptions());
  LabelledTilingSink sink(&writer);
  absl::StatusOr<simulate::SurveyResult> survey = simulate::SimulateSurvey(scene, sink);
  if (!survey.ok()) return survey.status();
  absl::StatusOr<v1::SurveyRecord> record = writer.Finish(survey_id, 0);
  if (!record.ok()) return record.status();
  const StoreWrite commit = SurveyWriter::Commit(*record);
  if (absl::Status s = store->Write(Fence{}, {&commit, 1}); !s.ok()) return s;
  return survey;
}

absl::StatusOr<GroundQuality> EvaluateGround(const simulate::SurveyOptions& scene,
                                             const GroundOptions& options,
                                             const std::string& work_dir, bool keep_lost,
                                             bool derive_lengths) {
  std::filesystem::create_directories(work_dir);
  GroundQuality quality;
  absl::StatusOr<std::unique_ptr<RocksDatabase>> db =
      RocksDatabase::Open(work_dir + "/db", RocksDatabaseOptions());
  if (!db.ok()) return db.status();
  BlobStore blobs(db->get(), Clock::Real());
  LocalStore store(db->get(), &blobs, nullptr);

  auto start = std::chrono::steady_clock::now();
  absl::StatusOr<simulate::SurveyResult> survey = SimulateIntoStore(scene, &store, "quality");
  if (!survey.ok()) return survey.status();
  quality.survey = *std::move(survey);
  quality.ingest_seconds = Seconds(start);

  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(&store, "quality");
  if (!reader.ok()) return reader.status();
  quality.options = options;
  if (derive_lengths) {
    absl::StatusOr<DerivedLengths> lengths = DeriveLengths(*reader, options.virtual_points);
    if (!lengths.ok()) return lengths.status();
    quality.options.voxel_size = lengths->voxel_size;
    quality.options.normal_radius = lengths->normal_radius;
    quality.options.grow_radius = lengths->grow_radius;
    quality.options.sparse_grow_radius = lengths->sparse_grow_radius;
    quality.options.grow_ring_factor = lengths->grow_ring_factor;
    quality.options.grid_resolution = lengths->grid_resolution;
  }
  absl::StatusOr<std::unique_ptr<GroundSegmentation>> segmentation =
      GroundSegmentation::Create(&*reader, quality.options, work_dir + "/scratch");
  if (!segmentation.ok()) return segmentation.status();
  start = std::chrono::steady_clock::now();
  const std::string grid_path = work_dir + "/lowest.f32";
  absl::StatusOr<GroundResult> result = (*segmentation)->Run(GroundMonitor(), grid_path);
  if (!result.ok()) return result.status();
  quality.result = *std::move(result);
  quality.segment_seconds = Seconds(start);

  // The classification pass alone, then again to score it (the truth lookups cost as much).
  start = std::chrono::steady_clock::now();
  absl::Status timed = (*segmentation)
                           ->Classify(GroundMonitor(), [](uint32_t, const PointBlock&,
                                                          absl::Span<const PointVerdict>) {
                             return absl::OkStatus();
                           });
  if (!timed.ok()) return timed;
  quality.classify_seconds = Seconds(start);
  const simulate::Warehouse& floor = quality.survey->warehouse;
  const SurfaceDistance surfaces(floor);
  absl::Status classified =
      (*segmentation)
          ->Classify(GroundMonitor(), [&](uint32_t, const PointBlock& block,
                                          absl::Span<const PointVerdict> verdicts) {
            for (size_t i = 0; i < block.size(); ++i) {
              const uint8_t label = block.classification[i];
              quality.confusion.Add(IsGroundLabel(label), label, verdicts[i]);
              const double height = block.z[i] - floor.FloorHeight(block.x[i], block.y[i]);
              const bool near_floor = std::abs(height) <= kSurfaceTolerance;
              quality.tolerant.Add(IsGroundLabel(label) || near_floor, label, verdicts[i]);
              // The distance only where the breakdown counts it: ground truth or a false positive.
              if (IsGroundLabel(label) || verdicts[i] == PointVerdict::kGround) {
                quality.breakdown.Add(IsGroundLabel(label), label, verdicts[i], height,
                                      surfaces.At(block.x[i], block.y[i]));
              }
              if (keep_lost && (verdicts[i] == PointVerdict::kGround) !=
                                   IsGroundLabel(block.classification[i])) {
                quality.lost.push_back({static_cast<float>(block.x[i]),
                                        static_cast<float>(block.y[i]),
                                        static_cast<float>(block.z[i]), verdicts[i]});
              }
            }
            return absl::OkStatus();
          });
  if (!classified.ok()) return classified;

  absl::StatusOr<GridError> grid =
      MeasureGridError(grid_path, quality.result.grid, quality.survey->warehouse);
  if (!grid.ok()) return grid.status();
  quality.grid = *grid;
  return quality;
}

}  // namespace scanforge
