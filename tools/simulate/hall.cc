#include "tools/simulate/hall.h"

#include <cmath>

namespace scanforge::simulate {
namespace {

constexpr double kDegrees = M_PI / 180;
// Columns keep this far from walls and other footprints: room for a person to pass.
constexpr double kColumnWallMargin = 0.8;
constexpr double kColumnClearance = 0.3;

}  // namespace

Polygon HallPolygon(const HallOptions& options) {
  const double length = options.length, width = options.width;
  const double east = std::tan(options.east_wall_skew_deg * kDegrees);
  const double north = std::tan(options.north_wall_skew_deg * kDegrees);
  // East wall: x = length + y * east; north wall: y = width + x * north.
  const double qy = (width + length * north) / (1 - east * north);
  const Eigen::Vector2d corner(length + qy * east, qy);
  const Eigen::Vector2d south_east(length, 0), north_west(0, width);
  Polygon polygon = {{0, 0}, south_east};
  if (options.corner_chamfer > 0) {
    polygon.push_back(corner + options.corner_chamfer * (south_east - corner).normalized());
    polygon.push_back(corner + options.corner_chamfer * (north_west - corner).normalized());
  } else {
    polygon.push_back(corner);
  }
  polygon.push_back(north_west);
  return polygon;
}

double CeilingHeight(const HallOptions& options, double y) {
  return options.height + options.roof_rise * (1 - std::abs(2 * y / options.width - 1));
}

void AddShell(const HallOptions& options, SceneBuilder* scene) {
  const double t = options.wall_thickness;
  const double z0 = scene->lowest_floor - 0.5;
  const Polygon& hall = scene->hall;
  for (size_t i = 0; i < hall.size(); ++i) {
    const Eigen::Vector2d& a = hall[i];
    const Eigen::Vector2d& b = hall[(i + 1) % hall.size()];
    const Eigen::Vector2d d = (b - a).normalized();
    const Eigen::Vector2d out(d.y(), -d.x());
    // Each wall runs a thickness past both corners so neighbouring walls overlap there.
    Polygon wall = {a - d * t, a - d * t + out * t, b + d * t + out * t, b + d * t};
    scene->mesh.AddPrism(wall, z0, scene->roof_top, Label::kWall);
    scene->footprints.push_back({Label::kWall, std::move(wall), z0, scene->roof_top, true});
  }

  Eigen::AlignedBox2d box = Bounds(hall);
  box.extend(box.min() - Eigen::Vector2d::Constant(2 * t));
  box.extend(box.max() + Eigen::Vector2d::Constant(2 * t));
  const double x0 = box.min().x(), x1 = box.max().x();
  const double ridge = options.width / 2;
  TriangleMesh& mesh = scene->mesh;
  for (const auto& [ya, yb] : {std::pair(box.min().y(), ridge), std::pair(ridge, box.max().y())}) {
    const double za = CeilingHeight(options, ya), zb = CeilingHeight(options, yb);
    mesh.AddQuad(mesh.AddVertex({x0, ya, za}), mesh.AddVertex({x1, ya, za}),
                 mesh.AddVertex({x1, yb, zb}), mesh.AddVertex({x0, yb, zb}), Label::kCeiling);
  }
}

void AddColumns(const HallOptions& options, SceneBuilder* scene) {
  if (options.column_spacing_x <= 0 || options.column_spacing_y <= 0) return;
  const Eigen::AlignedBox2d box = Bounds(scene->hall);
  const double z0 = scene->lowest_floor - 0.5, z1 = scene->roof_top;
  const Eigen::Vector2d half = Eigen::Vector2d::Constant(options.column_size / 2);
  for (double x = options.column_spacing_x; x < box.max().x(); x += options.column_spacing_x) {
    for (double y = options.column_spacing_y; y < box.max().y(); y += options.column_spacing_y) {
      Polygon column = Rectangle({x, y}, half, 0);
      if (!scene->Fits(column, z0, z1, kColumnWallMargin, kColumnClearance)) continue;
      scene->mesh.AddPrism(column, z0, z1, Label::kColumn);
      scene->footprints.push_back({Label::kColumn, std::move(column), z0, z1, true});
    }
  }
}

}  // namespace scanforge::simulate
