#include "services/ground/adapter/ground_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/formats/las/las_writer.h"
#include "common/formats/registry.h"
#include "common/raster/color_scale.h"
#include "common/util/json.h"
#include "common/util/memory.h"
#include "common/util/output_staging.h"
#include "services/ground/analysis/deviation_map.h"
#include "services/ground/fill/provenance.h"
#include "services/ground/point_spacing.h"

namespace scanforge {
namespace {

double Or(double value, double fallback) { return value != 0 ? value : fallback; }

uint32_t CommonFields(const SurveyReader& survey) {
  uint32_t fields = kFieldIntensity | kFieldColor;
  for (uint32_t i = 0; i < survey.record().scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey.Scan(i);
    fields &= scan.ok() ? scan->fields() : 0;
  }
  return fields;
}

// The frame beside the height grid and its provenance raster (both written in place by the gap
// filling), and what the provenance codes mean.
absl::Status WriteHeightGridMeta(const GridFrame& f, double max_gap_width_m,
                                 OutputStaging& staging) {
  return staging.Write(
      kHeightGridMetaFile,
      absl::StrCat(
          "{\n  \"format\": \"float32 little-endian, row-major, row 0 = south (lowest y)\",\n",
          "  \"nodata\": \"NaN\",\n  \"origin_x\": ", f.origin_x, ",\n  \"origin_y\": ", f.origin_y,
          ",\n  \"resolution\": ", f.resolution, ",\n  \"width\": ", f.width, ",\n  \"height\": ",
          f.height, ",\n  \"provenance\": {\n    \"file\": \"", kHeightGridProvenanceFile,
          "\",\n    \"format\": \"uint8, one byte a cell, row-major, row 0 = south, the height "
          "grid's frame\",\n    \"max_gap_width_m\": ",
          max_gap_width_m, ",\n    \"codes\": {\n      \"", int{kProvenanceNoData},
          "\": \"no data\",\n      \"", int{kProvenanceMeasured},
          "\": \"measured: a ground point fell in the cell\",\n      \"",
          int{kProvenanceInterpolated},
          "\": \"interpolated: filled inside a gap no wider than max_gap_width_m (scan-line gaps, "
          "a station's blind disk, small shadows)\",\n      \"",
          int{kProvenanceFilled},
          "\": \"filled: inside a gap enclosed by floor, where it is wider than "
          "max_gap_width_m\"\n    }\n  }\n}\n"));
}

void AddFinding(const FlatnessFinding& worst, v1::GroundFlatnessFinding& out) {
  if (!worst.valid) return;
  out.set_distance_m(worst.distance_m);
  out.set_deviation_mm(worst.deviation_m * 1e3);
  out.set_allowed_mm(worst.allowed_m * 1e3);
  out.set_worst_x(worst.worst.x());
  out.set_worst_y(worst.worst.y());
}

absl::Status CheckFlatness(const GridSource& grid, const GroundJobOptions& options,
                           v1::GroundReport& report) {
  const LimitTable& table = *options.flatness_limits;
  report.set_flatness_table(table.name);
  if (!options.lanes.empty()) {
    absl::StatusOr<std::vector<LaneFlatnessReport>> lanes =
        CheckLaneFlatness(grid, table, options.lanes, options.flatness);
    if (!lanes.ok()) return lanes.status();
    bool pass = true;
    for (const LaneFlatnessReport& lane : *lanes) {
      v1::GroundFlatnessFinding& out = *report.add_flatness();
      out.set_where(lane.lane);
      out.set_pass(lane.pass);
      out.set_checks(lane.checks);
      out.set_failed_checks(lane.failed_checks);
      AddFinding(lane.worst, out);
      pass = pass && lane.pass;
    }
    report.set_flatness_pass(pass);
    return absl::OkStatus();
  }
  absl::StatusOr<FloorFlatnessReport> floor = CheckFloorFlatness(grid, table, options.flatness);
  if (!floor.ok()) return floor.status();
  report.set_flatness_pass(floor->pass);
  v1::GroundFlatnessFinding& whole = *report.add_flatness();
  whole.set_where("floor");
  whole.set_pass(floor->pass);
  whole.set_checks(floor->checks);
  whole.set_failed_checks(floor->failed_checks);
  AddFinding(floor->worst, whole);
  for (const FlatnessRegion& region : floor->regions) {
    v1::GroundFlatnessFinding& out = *report.add_flatness();
    out.set_where(absl::StrCat("region ", region.id, " (", region.box.min_x, ", ", region.box.min_y,
                               ") - (", region.box.max_x, ", ", region.box.max_y, ")"));
    out.set_pass(false);
    out.set_failed_checks(region.failed_checks);
    AddFinding(region.worst, out);
  }
  return absl::OkStatus();
}

void ReportVirtualPoints(const GroundResult& result, v1::GroundReport& report) {
  auto add = [&](const VirtualPoint& p, const std::string& removed) {
    v1::GroundVirtualPoint& out = *report.add_virtual_points();
    out.set_scan(p.scan);
    out.set_scan_name(p.scan_name);
    out.set_x(p.point.x());
    out.set_y(p.point.y());
    out.set_z(p.point.z());
    out.set_accuracy(p.accuracy);
    out.set_peak_width(p.peak_width);
    out.set_peak_count(p.peak_count);
    out.set_band_low_deg(p.band_low_deg);
    out.set_removed(removed);
    return &out;
  };
  for (const GroundSeed& seed : result.seeds.seeds) add(seed.virtual_point, "")->set_seeded(true);
  for (const RemovedVirtualPoint& r : result.seeds.unseeded) add(r.point, r.reason);
  for (const RemovedVirtualPoint& r : result.selection.removed) add(r.point, r.reason);
  for (const RemovedVirtualPoint& r : result.failed_scans) add(r.point, r.reason);
  std::sort(report.mutable_virtual_points()->begin(), report.mutable_virtual_points()->end(),
            [](const auto& a, const auto& b) { return a.scan() < b.scan(); });
}

}  // namespace

absl::StatusOr<GroundJobOptions> GroundJobOptionsFromParams(const v1::GroundParams& p) {
  GroundJobOptions o;
  GroundOptions& g = o.segmentation;
  if (p.phi1_deg() != 0) {
    g.virtual_points.auto_band = false;
    g.virtual_points.phi1_deg = p.phi1_deg();
  }
  g.virtual_points.band_width_deg = Or(p.band_width_deg(), g.virtual_points.band_width_deg);
  g.virtual_points.beta = Or(p.beta(), g.virtual_points.beta);
  g.virtual_point_filter.max_slope = Or(p.max_slope(), g.virtual_point_filter.max_slope);
  for (auto [value, name] : {std::pair{p.voxel_size(), "voxel_size"},
                             {p.normal_radius(), "normal_radius"},
                             {p.grow_radius(), "grow_radius"},
                             {p.grid_resolution(), "grid_resolution"}}) {
    if (value < 0)
      return absl::InvalidArgumentError(absl::StrCat(name, ": 0 (from the spacing) or more"));
  }
  o.derive = {.voxel_size = p.voxel_size() == 0,
              .normal_radius = p.normal_radius() == 0,
              .grow_radius = p.grow_radius() == 0,
              .grid_resolution = p.grid_resolution() == 0};
  g.voxel_size = Or(p.voxel_size(), g.voxel_size);
  g.normal_radius = Or(p.normal_radius(), g.normal_radius);
  g.normal_nu = Or(p.nu(), g.normal_nu);
  g.grow_radius = Or(p.grow_radius(), g.grow_radius);
  g.max_floor_slope = Or(p.max_floor_slope(), g.max_floor_slope);
  g.max_floor_step = Or(p.max_floor_step(), g.max_floor_step);
  g.max_ramp_rise = Or(p.max_ramp_rise(), g.max_ramp_rise);
  if (p.range_noise_mm() < 0 || p.range_noise_ppm() < 0) {
    return absl::InvalidArgumentError("range_noise_mm, range_noise_ppm: must be >= 0");
  }
  g.range_noise = Or(p.range_noise_mm() * 1e-3, g.range_noise);
  g.range_noise_per_m = Or(p.range_noise_ppm() * 1e-6, g.range_noise_per_m);
  g.grid_resolution = Or(p.grid_resolution(), g.grid_resolution);
  if (absl::Status s = g.Validate(); !s.ok()) return s;
  if (p.max_hole_area_m2() < 0) return absl::InvalidArgumentError("max_hole_area_m2: must be >= 0");
  o.fill.gaps.max_hole_area_m2 = p.max_hole_area_m2();
  // Up to 10 m: the closing's blocks carry a halo of the width, so their memory grows with its
  // square (10 m at 1 cm: 2.5 k² cells a thread).
  if (!(p.max_gap_width_m() >= 0 && p.max_gap_width_m() <= 10)) {
    return absl::InvalidArgumentError("max_gap_width_m: 0 (the default, 2 m) to 10 m");
  }
  o.fill.gaps.max_gap_width_m = Or(p.max_gap_width_m(), o.fill.gaps.max_gap_width_m);
  o.deviation_window_m = Or(p.deviation_window(), o.deviation_window_m);
  if (o.deviation_window_m < 2 * g.grid_resolution || o.deviation_window_m > 100) {
    return absl::InvalidArgumentError("deviation_window: two grid cells to 100 m");
  }
  if (p.tolerance_mm() < 0) return absl::InvalidArgumentError("tolerance_mm: must be >= 0");
  o.regions.tolerance_m = Or(p.tolerance_mm() * 1e-3, o.regions.tolerance_m);
  if (!p.flatness_preset().empty() && !p.flatness_table_csv().empty()) {
    return absl::InvalidArgumentError("flatness_preset, flatness_table_csv: give one");
  }
  if (!p.flatness_preset().empty()) {
    absl::StatusOr<LimitTable> table = LimitTablePreset(p.flatness_preset());
    if (!table.ok())
      return absl::InvalidArgumentError(
          absl::StrCat("flatness_preset: ", table.status().message()));
    o.flatness_limits = *std::move(table);
  } else if (!p.flatness_table_csv().empty()) {
    absl::StatusOr<LimitTable> table = ParseLimitTableCsv(p.flatness_table_csv(), "custom");
    if (!table.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("flatness_table_csv: ", table.status().message()));
    }
    o.flatness_limits = *std::move(table);
  }
  if (!p.lanes().empty()) {
    if (!o.flatness_limits) {
      return absl::InvalidArgumentError("lanes: need a flatness_preset or flatness_table_csv");
    }
    absl::StatusOr<std::vector<Lane>> lanes = ParseLanes(p.lanes());
    if (!lanes.ok())
      return absl::InvalidArgumentError(absl::StrCat("lanes: ", lanes.status().message()));
    o.lanes = *std::move(lanes);
  }
  if (p.threads() < 0 || p.threads() > 256) return absl::InvalidArgumentError("threads: 1 to 256");
  if (p.threads() > 0) g.threads = p.threads();
  o.fill.threads = g.threads;
  if (p.cache_mib() < 0 || p.cache_mib() > (int64_t{1} << 20)) {
    return absl::InvalidArgumentError("cache_mib: 1 to 1048576");
  }
  if (p.cache_mib() > 0) g.tile_cache_bytes = p.cache_mib() << 20;
  o.classified_las = !p.skip_classified_las();
  o.ground_e57 = !p.skip_ground_e57();
  return o;
}

// The segmentation's options with the lengths left to the spacing derived from it, reported.
absl::StatusOr<GroundOptions> WithDerivedLengths(const SurveyReader& survey,
                                                 const GroundJobOptions& options,
                                                 v1::GroundLengths& report) {
  GroundOptions g = options.segmentation;
  const GroundJobOptions::Derived& d = options.derive;
  if (d.voxel_size || d.normal_radius || d.grow_radius || d.grid_resolution) {
    absl::StatusOr<DerivedLengths> lengths = DeriveLengths(survey, g.virtual_points);
    if (!lengths.ok()) return lengths.status();
    auto take = [&](bool derive, double& field, double value, const char* name) {
      if (!derive) return;
      field = value;
      report.add_derived(name);
    };
    take(d.voxel_size, g.voxel_size, lengths->voxel_size, "voxel_size");
    take(d.normal_radius, g.normal_radius, lengths->normal_radius, "normal_radius");
    take(d.grow_radius, g.grow_radius, lengths->grow_radius, "grow_radius");
    take(d.grow_radius, g.sparse_grow_radius, lengths->sparse_grow_radius, "sparse_grow_radius");
    if (d.grow_radius) g.grow_ring_factor = lengths->grow_ring_factor;
    take(d.grid_resolution, g.grid_resolution, lengths->grid_resolution, "grid_resolution");
    for (const ScanSpacing& s : lengths->scans) {
      v1::GroundScanSpacing* out = report.add_scans();
      out->set_scan(s.scan);
      out->set_scan_name(s.scan_name);
      out->set_step_mrad(s.step_rad * 1e3);
      out->set_step_from_grid(s.step_from_grid);
      out->set_scanner_height_m(s.scanner_height);
      out->set_reach_m(s.reach);
      out->set_ring_spacing_m(s.ring_spacing);
    }
  }
  if (absl::Status s = g.Validate(); !s.ok()) return s;
  report.set_voxel_size(g.voxel_size);
  report.set_normal_radius(g.normal_radius);
  report.set_grow_radius(g.grow_radius);
  report.set_sparse_grow_radius(g.sparse_grow_radius);
  report.set_grid_resolution(g.grid_resolution);
  return g;
}

absl::StatusOr<v1::GroundReport> RunGroundJob(const SurveyReader& survey,
                                              const GroundJobOptions& options,
                                              const std::string& out_dir,
                                              const GroundMonitor& monitor) {
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<OutputStaging> staging = OutputStaging::Create(out_dir, "ground");
  if (!staging.ok()) return staging.status();
  v1::GroundReport report;
  absl::StatusOr<GroundOptions> segmentation_options =
      WithDerivedLengths(survey, options, *report.mutable_lengths());
  if (!segmentation_options.ok()) return segmentation_options.status();
  absl::StatusOr<std::unique_ptr<GroundSegmentation>> segmentation =
      GroundSegmentation::Create(&survey, *segmentation_options, staging->Path("scratch"));
  if (!segmentation.ok()) return segmentation.status();
  // Phase 6's lowest points, the filled grid (a deliverable) and the deviation map live in files
  // and are passed over a block or a band at a time.
  const std::string lowest_path = staging->Path("lowest.f32");
  absl::StatusOr<GroundResult> result = (*segmentation)->Run(monitor, lowest_path);
  if (!result.ok()) return result.status();

  report.set_survey_id(survey.record().id());
  report.set_survey_points(result->survey_points);
  report.set_points_in_volume(result->points_in_volume);
  report.set_ground_candidates(result->ground_candidates);
  report.set_crease_points(result->crease_points);
  ReportVirtualPoints(*result, report);
  for (const std::string& w : result->warnings) report.add_warnings(w);

  // The job's own steps after phases 1-6, timed like them: what a small or sparse survey pays
  // for its area (the grid passes, the gap filling, the maps) rather than for its points.
  std::vector<GroundPhase> steps;
  auto step_start = std::chrono::steady_clock::now();
  // Ends the step begun at step_start; returns its seconds.
  auto end_step = [&](const char* name, uint64_t in, uint64_t out) {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - step_start).count();
    steps.push_back(GroundPhase{name, in, out, seconds});
    step_start = now;
    return seconds;
  };

  // The colour scale of the ground E57 and the height map: the measured cells' heights, so that
  // the points can be written while the candidates are still in memory, before the gap filling.
  const GridFrame& frame = result->grid;
  absl::StatusOr<std::unique_ptr<GridFile>> lowest = GridFile::Open(lowest_path, frame);
  if (!lowest.ok()) return lowest.status();
  absl::StatusOr<std::pair<double, double>> range = HeightColorRange(**lowest, 0.005, 0.995);
  if (!range.ok()) return range.status();
  const auto [low, high] = *range;

  // The survey points with their verdicts: the classified LAS and the coloured ground E57.
  const uint32_t fields = CommonFields(survey);
  std::unique_ptr<PointWriter> las, e57;
  if (options.classified_las) {
    // Points carry no GPS time: formats 0 and 2 spare the 8 bytes a point that 1 and 3 fill with 0.
    LasWriterOptions las_options;
    las_options.point_format = (fields & kFieldColor) != 0 ? 2 : 0;
    absl::StatusOr<std::unique_ptr<PointWriter>> writer =
        OpenLasWriter(staging->Add(kClassifiedLasFile), las_options);
    if (!writer.ok()) return writer.status();
    las = *std::move(writer);
    ScanInfo info;
    info.name = survey.record().name();
    info.fields = (fields & (kFieldIntensity | kFieldColor)) | kFieldClassification;
    if (absl::Status s = las->BeginScan(info); !s.ok()) return s;
  }
  if (options.ground_e57) {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer =
        OpenPointWriter(staging->Add(kGroundE57File), PointFormat::kE57);
    if (!writer.ok()) return writer.status();
    e57 = *std::move(writer);
    ScanInfo info;
    info.name = absl::StrCat(survey.record().name(), " ground");
    info.fields = (fields & kFieldIntensity) | kFieldColor;
    if (absl::Status s = e57->BeginScan(info); !s.ok()) return s;
  }
  uint64_t ground_points = 0;
  PointBlock las_block, e57_block;
  absl::Status classified =
      (*segmentation)
          ->Classify(monitor, [&](uint32_t, const PointBlock& block,
                                  absl::Span<const PointVerdict> verdicts) {
            if (las != nullptr) {
              las_block = block;
              las_block.fields =
                  (block.fields & (kFieldIntensity | kFieldColor)) | kFieldClassification;
              las_block.row.clear();
              las_block.column.clear();
              las_block.classification.resize(block.size());
            }
            if (e57 != nullptr) e57_block.Reset((block.fields & kFieldIntensity) | kFieldColor);
            for (size_t i = 0; i < block.size(); ++i) {
              const bool ground = verdicts[i] == PointVerdict::kGround;
              ground_points += ground;
              if (las != nullptr) las_block.classification[i] = ground ? 2 : 1;  // ASPRS
              if (e57 == nullptr || !ground) continue;
              e57_block.x.push_back(block.x[i]);
              e57_block.y.push_back(block.y[i]);
              e57_block.z.push_back(block.z[i]);
              if (e57_block.has(kFieldIntensity)) e57_block.intensity.push_back(block.intensity[i]);
              const std::array<uint8_t, 3> rgb = CoolToWarm((block.z[i] - low) / (high - low));
              e57_block.red.push_back(rgb[0]);
              e57_block.green.push_back(rgb[1]);
              e57_block.blue.push_back(rgb[2]);
            }
            if (las != nullptr) {
              if (absl::Status s = las->Write(las_block); !s.ok()) return s;
            }
            if (e57 != nullptr && e57_block.size() > 0) return e57->Write(e57_block);
            return absl::OkStatus();
          });
  if (!classified.ok()) return classified;
  for (PointWriter* writer : {las.get(), e57.get()}) {
    if (writer == nullptr) continue;
    if (absl::Status s = writer->Finish(); !s.ok()) return s;
  }
  report.set_ground_points(ground_points);
  end_step("classify", result->survey_points, ground_points);
  // The candidates are not needed past the classification; the maps get their memory.
  segmentation->reset();
  ReleaseFreeMemory();

  // Gap filling (§3.3.5).
  if (monitor.progress) monitor.progress("gap_filling", 0, "");
  absl::StatusOr<std::unique_ptr<GridFile>> filled =
      GridFile::Create(staging->Add(kHeightGridFile), frame);
  if (!filled.ok()) return filled.status();
  absl::StatusOr<std::unique_ptr<ByteGridFile>> provenance =
      ByteGridFile::Create(staging->Add(kHeightGridProvenanceFile), frame);
  if (!provenance.ok()) return provenance.status();
  absl::StatusOr<GapFillStats> fill = FillGapsTiled(**lowest, **filled, **provenance, options.fill);
  if (!fill.ok()) return fill.status();
  lowest->reset();
  std::filesystem::remove(lowest_path);
  v1::GroundGridReport& grid = *report.mutable_grid();
  grid.set_origin_x(frame.origin_x);
  grid.set_origin_y(frame.origin_y);
  grid.set_resolution(frame.resolution);
  grid.set_width(frame.width);
  grid.set_height(frame.height);
  grid.set_cells_measured(fill->cells_measured);
  grid.set_cells_interpolated(fill->cells_interpolated);
  grid.set_cells_filled(fill->cells_filled - fill->cells_interpolated);
  grid.set_cells_empty(fill->cells_left_empty);
  grid.set_holes_filled(fill->holes_filled);
  grid.set_fill_seconds(fill->seconds);
  const uint64_t cells = static_cast<uint64_t>(frame.width) * frame.height;
  const uint64_t floor_cells = static_cast<uint64_t>(fill->cells_measured + fill->cells_filled);
  const double fill_seconds = end_step("gap_filling", cells, floor_cells);
  grid.set_min_z(low);
  grid.set_max_z(high);

  // The grid and the maps (thesis §2.5.1).
  if (monitor.progress) monitor.progress("maps", 0, "");
  if (absl::Status s = (*filled)->Sync(); !s.ok()) return s;
  if (absl::Status s = (*provenance)->Sync(); !s.ok()) return s;
  provenance->reset();
  if (absl::Status s = WriteHeightGridMeta(frame, options.fill.gaps.max_gap_width_m, *staging);
      !s.ok()) {
    return s;
  }
  absl::StatusOr<std::unique_ptr<GridFile>> deviation =
      GridFile::Create(staging->Path("deviation.f32"), frame);
  if (!deviation.ok()) return deviation.status();
  if (absl::Status s = DeviationMapTiled(**filled, **deviation, options.deviation_window_m,
                                         options.fill.threads);
      !s.ok()) {
    return s;
  }
  absl::StatusOr<std::vector<DeviationRegion>> regions =
      FindDeviationRegions(**deviation, options.regions);
  if (!regions.ok()) return regions.status();
  report.set_tolerance_mm(options.regions.tolerance_m * 1e3);
  report.set_deviation_window_m(options.deviation_window_m);
  for (const DeviationRegion& r : *regions) {
    v1::GroundRegion& out = *report.add_regions();
    out.set_id(r.id);
    out.set_min_x(r.box.min_x);
    out.set_min_y(r.box.min_y);
    out.set_max_x(r.box.max_x);
    out.set_max_y(r.box.max_y);
    out.set_area_m2(r.area_m2);
    out.set_max_abs_deviation_mm(r.max_abs_deviation_m * 1e3);
    out.set_worst_x(r.worst_x);
    out.set_worst_y(r.worst_y);
    out.set_worst_deviation_mm(r.worst_deviation_m * 1e3);
  }
  MapRenderOptions render = options.render;
  render.tolerance_m = options.regions.tolerance_m;  // the analysis shades what the regions box
  render.min_height_m = low;
  render.max_height_m = high;
  // Rendered and written one at a time: each holds its pixels and its PNG bytes.
  const std::pair<const char*, std::function<absl::StatusOr<std::string>()>> maps[] = {
      {kHeightMapFile, [&] { return RenderHeightMap(**filled, render); }},
      {kDeviationMapFile, [&] { return RenderDeviationMap(**deviation, render); }},
      {kAnalysisMapFile, [&] { return RenderAnalysisMap(**deviation, *regions, render); }}};
  for (const auto& [name, draw] : maps) {
    const absl::StatusOr<std::string> png = draw();
    if (!png.ok()) return png.status();
    if (absl::Status s = staging->Write(name, *png); !s.ok()) return s;
  }
  if (options.flatness_limits) {
    if (absl::Status s = CheckFlatness(**filled, options, report); !s.ok()) return s;
  }

  const double maps_seconds = end_step("maps", cells, cells);
  const double floor_m2 = static_cast<double>(floor_cells) * frame.resolution * frame.resolution;
  grid.set_floor_area_m2(floor_m2);
  if (floor_m2 > 0) {
    grid.set_area_seconds_per_1000_m2((fill_seconds + maps_seconds) / floor_m2 * 1e3);
  }
  result->phases.insert(result->phases.end(), steps.begin(), steps.end());
  for (const GroundPhase& phase : result->phases) {
    v1::GroundPhaseReport& out = *report.add_phases();
    out.set_name(phase.name);
    out.set_points_in(phase.points_in);
    out.set_points_out(phase.points_out);
    out.set_seconds(phase.seconds);
    out.set_tiles_loaded(phase.cache.loads);
    out.set_bytes_loaded(phase.cache.bytes_loaded);
    out.set_tiles_stored(phase.cache.stores);
    out.set_bytes_stored(phase.cache.bytes_stored);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.set_seconds(seconds);
  report.set_points_per_second(seconds > 0 ? result->survey_points / seconds : 0);
  for (const std::string& name : staging->files()) report.add_files(name);
  report.add_files(kGroundReportFile);
  if (absl::Status s = staging->Write(kGroundReportFile, ToReportJson(report)); !s.ok()) return s;
  if (absl::Status s = staging->Publish(); !s.ok()) return s;
  return report;
}

}  // namespace scanforge
