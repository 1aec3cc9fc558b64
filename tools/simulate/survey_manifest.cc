#include "tools/simulate/survey_manifest.h"

#include <cmath>

#include "common/util/atomic_file.h"
#include "tools/simulate/json_writer.h"
#include "tools/simulate/scan_grid.h"

namespace scanforge::simulate {
namespace {

void WriteRotation(const Eigen::Quaterniond& q, JsonWriter* json) {
  json->BeginArray().Number(q.w()).Number(q.x()).Number(q.y()).Number(q.z()).EndArray();
}

}  // namespace

absl::Status WriteSurveyManifest(const SurveyResult& survey, const SurveyOptions& options,
                                 const std::string& path) {
  const ScannerOptions& s = options.scanner;
  const ScanGrid grid(s);
  JsonWriter json;
  json.BeginObject().Key("seed").Int(static_cast<int64_t>(options.seed));
  json.Key("scanner")
      .BeginObject()
      .Key("step_mrad")
      .Number(s.step_mrad)
      .Key("rows")
      .Int(grid.rows())
      .Key("columns")
      .Int(grid.columns())
      .Key("tripod_height")
      .Number(s.tripod_height)
      .Key("min_elevation_deg")
      .Number(s.min_elevation_deg)
      .Key("max_elevation_deg")
      .Number(s.max_elevation_deg)
      .Key("min_range")
      .Number(s.min_range)
      .Key("max_range")
      .Number(s.max_range)
      .Key("range_noise")
      .Number(s.range_noise)
      .Key("range_noise_per_m")
      .Number(s.range_noise_per_m)
      .Key("max_incidence_deg")
      .Number(s.max_incidence_deg)
      .Key("mixed_pixel_fraction")
      .Number(s.mixed_pixel_fraction)
      .Key("outlier_fraction")
      .Number(s.outlier_fraction)
      .Key("max_tilt_deg")
      .Number(s.max_tilt_deg)
      .EndObject();
  json.Key("registration_error")
      .BeginObject()
      .Key("max_shift")
      .Number(options.max_registration_shift)
      .Key("max_turn_deg")
      .Number(options.max_registration_turn_deg)
      .EndObject();

  json.Key("labels").BeginArray();
  for (int i = 0; i < kLabelCount; ++i) {
    json.BeginObject().Key("value").Int(i).Key("name").String(LabelName(static_cast<Label>(i)));
    json.EndObject();
  }
  json.EndArray();

  json.Key("scans").BeginArray();
  int64_t first_point = 0;
  for (size_t i = 0; i < survey.stations.size(); ++i) {
    const Station& station = survey.stations[i];
    const ScanStats& stats = survey.scans[i];
    const Eigen::Quaterniond rotation(Eigen::AngleAxisd(station.yaw, Eigen::Vector3d::UnitZ()));
    ScannerOptions scanner = s;
    scanner.step_mrad = station.step_mrad;
    const ScanGrid scan_grid(scanner);
    json.BeginObject()
        .Key("index")
        .Int(static_cast<int64_t>(i))
        .Key("station")
        .Point(station.xy)
        .Key("floor_z")
        .Number(station.floor_z)
        .Key("origin")
        .Point(station.origin)
        .Key("yaw_deg")
        .Number(station.yaw * 180 / M_PI)
        .Key("rotation_wxyz");
    WriteRotation(rotation, &json);
    json.Key("surface")
        .String(station.on_mezzanine ? "mezzanine" : "floor")
        .Key("base_z")
        .Number(station.base_z)
        .Key("step_mrad")
        .Number(station.step_mrad)
        .Key("rows")
        .Int(scan_grid.rows())
        .Key("columns")
        .Int(scan_grid.columns())
        .Key("tilt_deg")
        .Number(Eigen::AngleAxisd(station.tilt).angle() * 180 / M_PI)
        .Key("true_rotation_wxyz");
    WriteRotation(station.TruePose().rotation, &json);
    json.Key("registered_origin").Point(station.registered.translation);
    json.Key("registered_rotation_wxyz");
    WriteRotation(station.registered.rotation, &json);
    json.Key("rays")
        .Int(stats.rays)
        .Key("points")
        .Int(stats.points)
        .Key("first_point")
        .Int(first_point)
        .EndObject();
    first_point += stats.points;
  }
  json.EndArray();

  json.Key("moving_objects").BeginArray();
  for (size_t j = 0; j < survey.warehouse.moving_objects.size(); ++j) {
    const MovingObject& object = survey.warehouse.moving_objects[j];
    json.BeginObject()
        .Key("kind")
        .String(object.kind)
        .Key("scan")
        .Int(survey.moving_object_scan[j])
        .Key("z_min")
        .Number(object.footprint.z_min)
        .Key("z_max")
        .Number(object.footprint.z_max)
        .Key("polygon")
        .Points(object.footprint.polygon)
        .EndObject();
  }
  json.EndArray().EndObject();
  return WriteFileAtomically(path, json.Finish(), 0644);
}

}  // namespace scanforge::simulate
