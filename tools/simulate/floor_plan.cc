#include "tools/simulate/floor_plan.h"

#include "common/util/atomic_file.h"
#include "tools/simulate/hall.h"
#include "tools/simulate/json_writer.h"

namespace scanforge::simulate {
namespace {

Eigen::Vector2d Centre(const Polygon& polygon) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : polygon) sum += p;
  return sum / static_cast<double>(polygon.size());
}

void WriteJoints(const std::vector<FloorModel::Joint>& joints, const char* value,
                 JsonWriter* json) {
  json->BeginArray();
  for (const FloorModel::Joint& joint : joints) {
    json->BeginObject()
        .Key("axis")
        .String(joint.axis == Axis::kX ? "x" : "y")
        .Key("at")
        .Number(joint.at)
        .Key(value)
        .Number(joint.offset)
        .EndObject();
  }
  json->EndArray();
}

void WriteFloor(const FloorModel::Features& f, JsonWriter* json) {
  json->BeginObject().Key("sections_x").BeginArray();
  for (size_t i = 0; i < f.x_knots.size(); ++i) {
    json->BeginArray().Number(f.x_knots[i]).Number(f.x_heights[i]).EndArray();
  }
  json->EndArray().Key("sections_y").BeginArray();
  for (size_t i = 0; i < f.y_knots.size(); ++i) {
    json->BeginArray().Number(f.y_knots[i]).Number(f.y_heights[i]).EndArray();
  }
  json->EndArray();
  if (f.ramp_rise > 0) {
    json->Key("ramp").BeginObject().Key("x0").Number(f.ramp_start).Key("x1").Number(f.ramp_end);
    json->Key("rise").Number(f.ramp_rise).EndObject();
  }
  if (f.gutter_width > 0) {
    json->Key("gutter").BeginObject().Key("x").Number(f.gutter_center);
    json->Key("width").Number(f.gutter_width).Key("depth").Number(f.gutter_depth).EndObject();
  }
  if (f.pit_depth > 0) {
    json->Key("pit").BeginObject().Key("min").Point(f.pit.min()).Key("max").Point(f.pit.max());
    json->Key("depth").Number(f.pit_depth).Key("side_run").Number(f.pit_side_run).EndObject();
  }
  json->Key("steps");
  WriteJoints(f.steps, "offset", json);
  json->Key("crack_width").Number(f.crack_width).Key("cracks");
  WriteJoints(f.cracks, "depth", json);
  json->Key("bumps").BeginArray();
  for (const FloorModel::Bump& bump : f.bumps) {
    json->BeginObject().Key("xy").Point(bump.center).Key("height").Number(bump.height);
    json->Key("sigma").Number(bump.sigma).EndObject();
  }
  json->EndArray().EndObject();
}

}  // namespace

absl::Status WriteFloorPlan(const Warehouse& warehouse, const std::string& path) {
  const HallOptions& hall = warehouse.options.hall;
  JsonWriter json;
  json.BeginObject()
      .Key("frame")
      .String("world: metres, z up, origin at the inner south-west corner of the hall")
      .Key("seed")
      .Int(static_cast<int64_t>(warehouse.seed))
      .Key("hall")
      .BeginObject()
      .Key("interior")
      .Points(warehouse.hall)
      .Key("wall_thickness")
      .Number(hall.wall_thickness)
      .Key("eaves_height")
      .Number(hall.height)
      .Key("ridge_height")
      .Number(CeilingHeight(hall, hall.width / 2))
      .EndObject();

  json.Key("key_points").BeginArray();
  for (const Eigen::Vector2d& corner : warehouse.hall) {
    json.BeginObject().Key("kind").String("wall_corner").Key("xy").Point(corner).EndObject();
  }
  for (const Footprint& f : warehouse.footprints) {
    if (f.label != Label::kColumn) continue;
    json.BeginObject().Key("kind").String("column_centre").Key("xy").Point(Centre(f.polygon));
    json.EndObject();
  }
  json.EndArray();

  json.Key("obstacles").BeginArray();
  for (const Footprint& f : warehouse.footprints) {
    json.BeginObject()
        .Key("label")
        .String(LabelName(f.label))
        .Key("solid")
        .Bool(f.solid)
        .Key("z_min")
        .Number(f.z_min)
        .Key("z_max")
        .Number(f.z_max)
        .Key("polygon")
        .Points(f.polygon)
        .EndObject();
  }
  json.EndArray().Key("floor");
  WriteFloor(warehouse.floor.features(), &json);
  json.EndObject();
  return WriteFileAtomically(path, json.Finish(), 0644);
}

}  // namespace scanforge::simulate
