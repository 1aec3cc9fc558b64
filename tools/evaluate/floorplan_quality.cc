#include "tools/evaluate/floorplan_quality.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/store/blob_store.h"
#include "common/store/local_store.h"
#include "common/store/rocks_database.h"
#include "common/util/clock.h"
#include "services/floorplan/voxel_size.h"
#include "services/ground/adapter/ground_deliverables.h"
#include "services/ground/adapter/ground_job.h"
#include "tools/evaluate/ground_quality.h"
#include "tools/simulate/labels.h"

namespace scanforge {
namespace {

using simulate::Label;

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Pixels of the evaluation raster over the hall's bounds.
struct Raster {
  Eigen::Vector2d origin;
  double cell;
  int width, height;

  cv::Point Pixel(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround((p.x() - origin.x()) / cell)),
            static_cast<int>(std::lround((p.y() - origin.y()) / cell))};
  }
  cv::Mat Blank() const { return cv::Mat(height, width, CV_8U, cv::Scalar(0)); }
};

void Fill(cv::Mat& mask, const Raster& raster, const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<cv::Point> points;
  for (const Eigen::Vector2d& p : polygon) points.push_back(raster.Pixel(p));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(1));
}

double Iou(const cv::Mat& a, const cv::Mat& b, const cv::Mat& within) {
  const double both = cv::countNonZero(a & b & within);
  const double either = cv::countNonZero((a | b) & within);
  return either > 0 ? both / either : 1.0;
}

LayerQuality ScoreLayer(const simulate::Warehouse& w, const FloorplanLayer& layer,
                        double voxel_size, double cell, const std::string& error_maps) {
  LayerQuality q;
  q.layer = layer.name;
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& p : w.hall) box.extend(p);
  const Raster raster{.origin = box.min(),
                      .cell = cell,
                      .width = static_cast<int>(std::ceil(box.sizes().x() / cell)) + 1,
                      .height = static_cast<int>(std::ceil(box.sizes().y() / cell)) + 1};
  cv::Mat hall = raster.Blank();
  Fill(hall, raster, w.hall);
  cv::Mat occupied_truth = raster.Blank();
  for (const simulate::Footprint& f : w.footprints) {
    if (f.label == Label::kMovingObject) continue;
    const Eigen::Vector2d centre = simulate::Bounds(f.polygon).center();
    const double floor = w.FloorHeight(centre.x(), centre.y());
    if (f.z_max < floor + voxel_size || f.z_min > floor + layer.height_limit) continue;
    Fill(occupied_truth, raster, f.polygon);
  }
  // Ours: the polylines filled even-odd are the free floor (the hall's inner outline holds it,
  // the obstacles' outlines cut it out, and their holes put it back).
  cv::Mat free_ours = raster.Blank();
  std::vector<std::vector<cv::Point>> rings;
  for (const Polyline& line : layer.polylines) {
    std::vector<cv::Point> ring;
    for (const Eigen::Vector2d& p : line.points) ring.push_back(raster.Pixel(p));
    rings.push_back(std::move(ring));
  }
  for (const std::vector<cv::Point>& ring : rings) {
    cv::Mat one = raster.Blank();
    cv::fillPoly(one, std::vector<std::vector<cv::Point>>{ring}, cv::Scalar(1));
    free_ours ^= one;
  }
  const cv::Mat free_truth = (1 - occupied_truth) & hall;
  const cv::Mat occupied_ours = (1 - free_ours) & hall;
  if (!error_maps.empty()) {
    cv::Mat rgb(raster.height, raster.width, CV_8UC3, cv::Scalar(255, 255, 255));
    rgb.setTo(cv::Scalar(0, 0, 0), occupied_ours & occupied_truth);
    rgb.setTo(cv::Scalar(0, 0, 255), occupied_ours & (1 - occupied_truth));
    rgb.setTo(cv::Scalar(255, 0, 0), (1 - occupied_ours) & occupied_truth & hall);
    cv::flip(rgb, rgb, 0);
    cv::imwrite(error_maps + layer.name + "_errors.png", rgb);
    cv::Mat p(layer.image.height, layer.image.width, CV_8U,
              const_cast<uint8_t*>(layer.image.pixels.data()));
    cv::Mat shown = (1 - p) * 255;
    cv::flip(shown, shown, 0);
    cv::imwrite(error_maps + layer.name + "_image.png", shown);
  }
  q.obstacle_iou = Iou(occupied_ours, occupied_truth, hall);
  q.free_iou = Iou(free_ours & hall, free_truth, hall);

  auto add_key = [&](const std::string& kind, const Eigen::Vector2d& xy) {
    double best = std::numeric_limits<double>::infinity();
    for (const Polyline& line : layer.polylines) {
      for (const Eigen::Vector2d& v : line.points) best = std::min(best, (v - xy).norm());
    }
    q.key_points.push_back({kind, xy, best});
  };
  for (const Eigen::Vector2d& corner : w.hall) add_key("wall_corner", corner);
  for (const simulate::Footprint& f : w.footprints) {
    const bool column = f.label == Label::kColumn;
    const bool rack = f.label == Label::kRack && !f.solid;  // the rack's outline: its uprights'
    if (!column && !rack) continue;
    for (const Eigen::Vector2d& corner : f.polygon) {
      add_key(column ? "column_corner" : "rack_corner", corner);
    }
  }
  int within = 0;
  for (const KeyPointError& k : q.key_points) {
    q.key_mean += k.error;
    q.key_max = std::max(q.key_max, k.error);
    within += k.error <= 0.02;
  }
  if (!q.key_points.empty()) {
    q.key_mean /= q.key_points.size();
    q.key_within_2cm = static_cast<double>(within) / q.key_points.size();
  }
  return q;
}

}  // namespace

absl::StatusOr<FloorplanQuality> EvaluateFloorplan(const simulate::SurveyOptions& scene,
                                                   const FloorplanOptions& requested,
                                                   const std::string& work_dir, bool derive_voxel,
                                                   double raster, const std::string& error_maps) {
  std::filesystem::create_directories(work_dir);
  FloorplanQuality quality;
  absl::StatusOr<std::unique_ptr<RocksDatabase>> db =
      RocksDatabase::Open(work_dir + "/db", RocksDatabaseOptions());
  if (!db.ok()) return db.status();
  BlobStore blobs(db->get(), Clock::Real());
  LocalStore store(db->get(), &blobs, nullptr);
  absl::StatusOr<simulate::SurveyResult> survey = SimulateIntoStore(scene, &store, "plan");
  if (!survey.ok()) return survey.status();
  quality.survey = *std::move(survey);
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(&store, "plan");
  if (!reader.ok()) return reader.status();
  quality.options = requested;
  if (derive_voxel) {
    absl::StatusOr<double> voxel = DeriveVoxelSize(*reader);
    if (!voxel.ok()) return voxel.status();
    quality.options.voxel_size = *voxel;
  }
  const FloorplanOptions& options = quality.options;

  auto start = std::chrono::steady_clock::now();
  absl::StatusOr<GroundJobOptions> ground_options = GroundJobOptionsFromParams({});
  if (!ground_options.ok()) return ground_options.status();
  ground_options->classified_las = false;
  ground_options->ground_e57 = false;
  const std::string ground_dir = work_dir + "/ground";
  if (absl::StatusOr<v1::GroundReport> g = RunGroundJob(*reader, *ground_options, ground_dir, {});
      !g.ok()) {
    return g.status();
  }
  absl::StatusOr<GroundDeliverables> ground = ReadGroundDeliverables(ground_dir);
  if (!ground.ok()) return ground.status();
  absl::StatusOr<FloorSurface> floor = LoadFloorSurface(*ground, options.voxel_size / 2);
  if (!floor.ok()) return floor.status();
  quality.ground_seconds = Seconds(start);

  start = std::chrono::steady_clock::now();
  FloorplanMonitor monitor;
  monitor.moving_points = [&](uint32_t, const PointBlock& moving) {
    for (uint8_t label : moving.classification) {
      if (label == static_cast<uint8_t>(Label::kMovingObject)) {
        ++quality.moving_found;
      } else {
        ++quality.moving_false;
        ++quality.moving_false_by_label[label & 31];
      }
    }
    return absl::OkStatus();
  };
  absl::StatusOr<FloorPlan> plan =
      GenerateFloorPlan(*reader, *floor, options, work_dir + "/scratch", monitor);
  if (!plan.ok()) return plan.status();
  quality.plan = *std::move(plan);
  quality.plan_seconds = Seconds(start);
  for (const TileCoord& tile : reader->Tiles()) {
    absl::Status s = reader->ReadTile(tile, [&](uint32_t, const PointBlock& block) {
      quality.moving_labelled +=
          std::count(block.classification.begin(), block.classification.end(),
                     static_cast<uint8_t>(Label::kMovingObject));
      return absl::OkStatus();
    });
    if (!s.ok()) return s;
  }
  for (const FloorplanLayer& layer : quality.plan.layers) {
    quality.layers.push_back(
        ScoreLayer(quality.survey->warehouse, layer, options.voxel_size, raster, error_maps));
  }
  return quality;
}

}  // namespace scanforge
