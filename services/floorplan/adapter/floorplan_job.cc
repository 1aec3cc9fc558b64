#include "services/floorplan/adapter/floorplan_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/formats/dxf/dxf_drawing.h"
#include "common/formats/las/las_writer.h"
#include "common/raster/canvas.h"
#include "common/raster/map_layout.h"
#include "common/raster/scale_bar.h"
#include "common/util/json.h"
#include "common/util/output_staging.h"
#include "services/floorplan/voxel_size.h"

namespace scanforge {
namespace {

double Or(double value, double fallback) { return value != 0 ? value : fallback; }

// AutoCAD colour indices: the plans in red, yellow, green, ... and the structure in blue.
int LayerColor(size_t index) { return 1 + static_cast<int>(index % 4); }

absl::Status WriteDxf(const FloorPlan& plan, const std::string& path) {
  DxfDrawing dxf;
  for (size_t l = 0; l < plan.layers.size(); ++l) dxf.AddLayer(plan.layers[l].name, LayerColor(l));
  dxf.AddLayer(plan.structural_layer.name, 5);
  auto add = [&](const FloorplanLayer& layer) {
    for (const Polyline& line : layer.polylines) {
      dxf.AddPolyline(layer.name, line.points, line.closed);
    }
  };
  for (const FloorplanLayer& layer : plan.layers) add(layer);
  add(plan.structural_layer);
  return dxf.Write(path);
}

std::string FloorplanJson(const FloorPlan& plan) {
  std::string json = absl::StrCat("{\n  \"units\": \"m\",\n  \"voxel_size\": ", plan.frame.size,
                                  ",\n  \"layers\": [");
  auto layer_json = [&](const FloorplanLayer& layer, bool first) {
    absl::StrAppend(&json, first ? "\n" : ",\n", "    {\"name\": \"", layer.name,
                    "\", \"height_limit\": ", layer.height_limit, ", \"polylines\": [");
    for (size_t i = 0; i < layer.polylines.size(); ++i) {
      const Polyline& line = layer.polylines[i];
      absl::StrAppend(&json, i == 0 ? "\n" : ",\n",
                      "      {\"closed\": ", line.closed ? "true" : "false", ", \"points\": [");
      for (size_t p = 0; p < line.points.size(); ++p) {
        absl::StrAppendFormat(&json, "%s[%.4f, %.4f]", p == 0 ? "" : ", ", line.points[p].x(),
                              line.points[p].y());
      }
      absl::StrAppend(&json, "]}");
    }
    absl::StrAppend(&json, layer.polylines.empty() ? "]}" : "\n    ]}");
  };
  for (size_t l = 0; l < plan.layers.size(); ++l) layer_json(plan.layers[l], l == 0);
  layer_json(plan.structural_layer, plan.layers.empty());
  absl::StrAppend(&json, "\n  ]\n}\n");
  return json;
}

// The plan image (occupied black, free white) with the refined polylines in `line_rgb`, north
// up, with a scale bar.
absl::StatusOr<std::string> PreviewPng(const FloorPlan& plan, const FloorplanLayer& layer,
                                       const std::array<uint8_t, 3>& line_rgb) {
  const GridFrame frame = plan.frame.Columns();
  MapLayoutOptions options;
  options.legend = false;
  if (absl::Status s = ValidateMapLayoutOptions(frame, options); !s.ok()) return s;
  const MapLayout layout = PlanMapLayout(frame, options);
  Canvas canvas(layout.image_width_px, layout.image_height_px);
  const int cpp = layout.cells_per_pixel;
  const BinaryImage& image = layer.image;
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      if (!image.at(col, row)) continue;
      int x, y;
      CellToPixel(layout, col, row, &x, &y);
      canvas.SetPixel(x, y, {0, 0, 0});
    }
  }
  auto pixel = [&](const Eigen::Vector2d& p, int* x, int* y) {
    *x = static_cast<int>(std::floor((p.x() - frame.origin_x) / frame.resolution / cpp));
    *y = layout.map_height_px - 1 -
         static_cast<int>(std::floor((p.y() - frame.origin_y) / frame.resolution / cpp));
  };
  Canvas map = canvas.Crop(0, 0, layout.map_width_px, layout.map_height_px);
  for (const Polyline& line : layer.polylines) {
    const size_t n = line.points.size();
    for (size_t i = 0; i + (line.closed ? 0 : 1) < n; ++i) {
      int x0, y0, x1, y1;
      pixel(line.points[i], &x0, &y0);
      pixel(line.points[(i + 1) % n], &x1, &y1);
      map.Line(x0, y0, x1, y1, line_rgb);
    }
  }
  DrawScaleBar(canvas, layout, options, MetresPerPixel(frame, layout));
  return canvas.EncodePng();
}

void FillLayerReport(const FloorplanLayer& layer, v1::FloorplanLayerReport& out) {
  out.set_name(layer.name);
  out.set_height_limit(layer.height_limit);
  out.set_polylines(static_cast<int32_t>(layer.polylines.size()));
  out.set_vertices_refined(layer.vertices_refined);
  out.set_vertices(layer.vertices);
  out.set_projected_points(layer.projected_points);
  out.set_occupied_cells(std::count(layer.image.pixels.begin(), layer.image.pixels.end(), 1));
}

const char* UnknownName(UnknownSpace unknown) {
  switch (unknown) {
    case UnknownSpace::kStructural:
      return "structural";
    case UnknownSpace::kEmpty:
      return "empty";
    case UnknownSpace::kOccupied:
      return "occupied";
  }
  return "structural";
}

}  // namespace

std::string FloorplanPreviewFile(const std::string& layer) {
  return absl::StrCat("floorplan_", layer, ".png");
}

absl::StatusOr<FloorplanJobOptions> FloorplanOptionsFromParams(const v1::FloorplanParams& p) {
  FloorplanJobOptions job;
  FloorplanOptions& o = job.plan;
  if (p.voxel_size() < 0) return absl::InvalidArgumentError("voxel: 0 (from the spacing) or more");
  job.derive_voxel = p.voxel_size() == 0;
  if (p.height_limits_size() > 0) {
    o.height_limits.assign(p.height_limits().begin(), p.height_limits().end());
    std::sort(o.height_limits.begin(), o.height_limits.end());
    o.height_limits.erase(std::unique(o.height_limits.begin(), o.height_limits.end()),
                          o.height_limits.end());
  }
  o.voxel_size = Or(p.voxel_size(), o.voxel_size);
  o.structural_fraction = Or(p.structural_fraction(), o.structural_fraction);
  o.closing_m = Or(p.closing(), o.closing_m);
  o.region_fill_m2 = Or(p.region_fill(), o.region_fill_m2);
  o.empty_fraction = Or(p.empty_fraction(), o.empty_fraction);
  if (p.unknown().empty() || p.unknown() == "structural") {
    o.unknown = UnknownSpace::kStructural;
  } else if (p.unknown() == "empty") {
    o.unknown = UnknownSpace::kEmpty;
  } else if (p.unknown() == "occupied") {
    o.unknown = UnknownSpace::kOccupied;
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown: '", p.unknown(), "' is not structural, empty or occupied"));
  }
  o.refine_step_m = Or(p.refine_step(), o.refine_step_m);
  o.snap_factor = Or(p.snap_factor(), o.snap_factor);
  o.simplify_tolerance_m = Or(p.simplify_tolerance(), o.simplify_tolerance_m);
  o.remove_moving = !p.keep_moving();
  o.moving_witness_range_m = Or(p.moving_witness_range(), o.moving_witness_range_m);
  o.moving_witnesses = p.moving_witnesses() != 0 ? p.moving_witnesses() : o.moving_witnesses;
  o.range_image_mib = p.range_image_mib() != 0 ? p.range_image_mib() : o.range_image_mib;
  if (p.saturated_run() < -1) return absl::InvalidArgumentError("saturated_run: -1 or more");
  o.saturated_run_voxels = p.saturated_run() == 0    ? o.saturated_run_voxels
                           : p.saturated_run() == -1 ? 0
                                                     : p.saturated_run();
  o.subgrid_voxels = p.subgrid_voxels() != 0 ? p.subgrid_voxels() : o.subgrid_voxels;
  o.trace_batch_rays = p.trace_batch_rays() != 0 ? p.trace_batch_rays() : o.trace_batch_rays;
  o.threads = p.threads() != 0 ? p.threads() : o.threads;
  if (o.threads > 256) return absl::InvalidArgumentError("threads: 1 to 256");
  if (absl::Status s = ValidateFloorplanOptions(o); !s.ok()) return s;
  return job;
}

absl::StatusOr<FloorplanJobResult> RunFloorplanJob(const SurveyReader& survey,
                                                   const GroundDeliverables& ground,
                                                   const FloorplanJobOptions& job,
                                                   const std::string& out_dir,
                                                   const FloorplanMonitor& monitor) {
  const auto start = std::chrono::steady_clock::now();
  FloorplanOptions options = job.plan;
  if (job.derive_voxel) {
    absl::StatusOr<double> voxel = DeriveVoxelSize(survey);
    if (!voxel.ok()) return voxel.status();
    options.voxel_size = *voxel;
    if (absl::Status s = ValidateFloorplanOptions(options); !s.ok()) return s;
  }
  // f_g finer than the voxels, so (4.1) sees the floor's slope within a column.
  absl::StatusOr<FloorSurface> floor = LoadFloorSurface(ground, options.voxel_size / 2);
  if (!floor.ok()) return floor.status();
  absl::StatusOr<OutputStaging> staging = OutputStaging::Create(out_dir, "floorplan");
  if (!staging.ok()) return staging.status();

  absl::StatusOr<std::unique_ptr<PointWriter>> moving_las =
      OpenLasWriter(staging->Add(kMovingPointsFile), {.point_format = 0});
  if (!moving_las.ok()) return moving_las.status();
  if (absl::Status s = (*moving_las)->BeginScan(ScanInfo{}); !s.ok()) return s;
  FloorplanMonitor job_monitor = monitor;
  job_monitor.moving_points = [&](uint32_t scan, const PointBlock& moving) -> absl::Status {
    if (monitor.moving_points) {
      if (absl::Status s = monitor.moving_points(scan, moving); !s.ok()) return s;
    }
    return (*moving_las)->Write(moving);
  };
  absl::StatusOr<FloorPlan> plan =
      GenerateFloorPlan(survey, *floor, options, staging->ScratchDir(), job_monitor);
  if (!plan.ok()) return plan.status();
  if (absl::Status s = (*moving_las)->Finish(); !s.ok()) return s;

  if (monitor.progress) monitor.progress("deliverables", 0, "");
  if (absl::Status s = WriteDxf(*plan, staging->Add(kFloorplanDxfFile)); !s.ok()) return s;
  if (absl::Status s = staging->Write(kFloorplanJsonFile, FloorplanJson(*plan)); !s.ok()) return s;
  for (size_t l = 0; l < plan->layers.size(); ++l) {
    absl::StatusOr<std::string> png = PreviewPng(*plan, plan->layers[l], {220, 0, 0});
    if (!png.ok()) return png.status();
    if (absl::Status s = staging->Write(FloorplanPreviewFile(plan->layers[l].name), *png);
        !s.ok()) {
      return s;
    }
  }
  absl::StatusOr<std::string> structural = PreviewPng(*plan, plan->structural_layer, {0, 0, 220});
  if (!structural.ok()) return structural.status();
  if (absl::Status s = staging->Write(kStructuralPngFile, *structural); !s.ok()) return s;

  FloorplanJobResult result;
  v1::FloorplanReport& report = result.report;
  report.set_survey_id(survey.record().id());
  report.set_ground_job_id(ground.job_id);
  report.set_unknown(UnknownName(options.unknown));
  report.set_voxel_size(plan->frame.size);
  report.set_voxel_derived(job.derive_voxel);
  report.set_origin_x(plan->frame.min.x());
  report.set_origin_y(plan->frame.min.y());
  report.set_origin_z(plan->frame.min.z());
  report.set_width(plan->frame.nx);
  report.set_length(plan->frame.ny);
  report.set_height(plan->frame.nz);
  report.set_voxels_full(plan->voxels_full);
  report.set_voxels_empty(plan->voxels_empty);
  report.set_voxels_unknown(plan->voxels_unknown);
  report.set_points(plan->points);
  report.set_rays(plan->rays);
  report.set_moving_points(plan->moving_points);
  for (uint32_t scan = 0; scan < plan->moving_points_per_scan.size(); ++scan) {
    v1::FloorplanScanMoving& m = *report.add_moving();
    m.set_scan(scan);
    absl::StatusOr<v1::ScanRecord> record = survey.Scan(scan);
    if (record.ok()) m.set_scan_name(record->name());
    m.set_moving_points(plan->moving_points_per_scan[scan]);
  }
  for (const FloorplanLayer& layer : plan->layers) FillLayerReport(layer, *report.add_layers());
  FillLayerReport(plan->structural_layer, *report.mutable_structural());
  for (const FloorplanPhase& phase : plan->phases) {
    v1::FloorplanPhaseReport& out = *report.add_phases();
    out.set_name(phase.name);
    out.set_seconds(phase.seconds);
    out.set_peak_memory_mib(phase.peak_resident_bytes / (1024.0 * 1024.0));
  }
  for (const FloorplanLayer& layer : plan->layers) {
    if (layer.polylines.empty()) {
      report.add_warnings(absl::StrCat(layer.name, ": no contour below ", layer.height_limit,
                                       " m (an empty slab?)"));
    }
  }
  if (plan->moving_points > 0) {
    report.add_warnings(absl::StrCat(plan->moving_points,
                                     " points of moving objects were left out of the plan (",
                                     kMovingPointsFile, ")"));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.set_seconds(seconds);
  report.set_points_per_second(seconds > 0 ? plan->points / seconds : 0);
  for (const std::string& name : staging->files()) report.add_files(name);
  report.add_files(kFloorplanReportFile);
  if (absl::Status s = staging->Write(kFloorplanReportFile, ToReportJson(report)); !s.ok()) {
    return s;
  }
  if (absl::Status s = staging->Publish(); !s.ok()) return s;
  v1::MovingVoxels& moving = result.moving;
  moving.set_origin_x(plan->frame.min.x());
  moving.set_origin_y(plan->frame.min.y());
  moving.set_origin_z(plan->frame.min.z());
  moving.set_voxel_size(plan->frame.size);
  moving.set_nx(plan->frame.nx);
  moving.set_ny(plan->frame.ny);
  moving.set_nz(plan->frame.nz);
  for (const auto& [key, scan] : plan->moving_voxels) {
    moving.add_voxel_keys(key);
    moving.add_scans(scan);
  }
  return result;
}

}  // namespace scanforge
