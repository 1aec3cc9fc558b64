#include "tools/simulate/machines.h"

#include <algorithm>
#include <cmath>

namespace scanforge::simulate {
namespace {

constexpr double kCabinetDepth = 0.4;
constexpr double kCabinetWidth = 0.6;
constexpr double kCabinetHeight = 1.8;
constexpr double kConveyorWidth = 0.6;
constexpr double kConveyorTop = 0.9;  // working height
constexpr double kConveyorThickness = 0.05;
constexpr double kLegSize = 0.06;
constexpr double kLegPitch = 1.5;
constexpr int kAttemptsPerMachine = 50;

}  // namespace

void AddMachines(const MachineOptions& options, Random& rng, SceneBuilder* scene) {
  const Eigen::AlignedBox2d box = Bounds(scene->hall);
  TriangleMesh& mesh = scene->mesh;
  int placed = 0;
  for (int attempt = 0; placed < options.count && attempt < kAttemptsPerMachine * options.count;
       ++attempt) {
    // One draw a statement, so the seed's meaning does not depend on argument order.
    const double cx = rng.Uniform(box.min().x(), box.max().x());
    const double cy = rng.Uniform(box.min().y(), box.max().y());
    const double length = rng.Uniform(options.min_length, options.max_length);
    const double width = rng.Uniform(options.min_width, options.max_width);
    const double height = rng.Uniform(options.min_height, options.max_height);
    // Machines stand square to the hall, along x or along y.
    const bool along_x = rng.Chance(0.5);
    const bool conveyor = rng.Chance(options.conveyor_fraction);
    const double conveyor_length = rng.Uniform(3.0, 6.0);
    const Eigen::Vector2d u = along_x ? Eigen::Vector2d::UnitX() : Eigen::Vector2d::UnitY();
    const Eigen::Vector2d v(-u.y(), u.x());
    const Eigen::Vector2d centre(cx, cy);
    const auto rectangle = [&](const Eigen::Vector2d& c, double along, double across) {
      const Eigen::Vector2d half = (u * along + v * across).cwiseAbs() / 2;
      return AxisRectangle(c.x() - half.x(), c.y() - half.y(), c.x() + half.x(), c.y() + half.y());
    };
    const Polygon body = rectangle(centre, length, width);
    const Eigen::Vector2d cabinet_centre =
        centre + u * (length / 2 - kCabinetWidth / 2) + v * (width / 2 + kCabinetDepth / 2);
    const Polygon cabinet = rectangle(cabinet_centre, kCabinetWidth, kCabinetDepth);
    const Eigen::Vector2d conveyor_centre = centre + u * (length / 2 + conveyor_length / 2);
    const Polygon table = rectangle(conveyor_centre, conveyor_length, kConveyorWidth);
    // The whole machine must fit, or none of it is placed.
    const double z = std::min(scene->FloorUnder(body), scene->FloorUnder(cabinet));
    const double table_floor = scene->FloorUnder(table);
    if (!scene->Fits(body, z, z + height, options.clearance, options.clearance) ||
        !scene->Fits(cabinet, z, z + kCabinetHeight, options.clearance, options.clearance) ||
        (conveyor && !scene->Fits(table, table_floor, table_floor + kConveyorTop, options.clearance,
                                  options.clearance))) {
      continue;
    }
    mesh.AddPrism(body, z, z + height, Label::kClutter);
    scene->footprints.push_back({Label::kClutter, body, z, z + height, false});
    mesh.AddPrism(cabinet, z, z + kCabinetHeight, Label::kClutter);
    scene->footprints.push_back({Label::kClutter, cabinet, z, z + kCabinetHeight, false});
    if (conveyor) {
      const double top = table_floor + kConveyorTop;
      mesh.AddPrism(table, top - kConveyorThickness, top, Label::kClutter);
      const int legs = std::max(1, static_cast<int>(std::ceil(conveyor_length / kLegPitch)));
      for (int i = 0; i <= legs; ++i) {
        const double along = (static_cast<double>(i) / legs - 0.5) * (conveyor_length - kLegSize);
        for (const double side : {-1.0, 1.0}) {
          const Eigen::Vector2d at =
              conveyor_centre + u * along + v * side * (kConveyorWidth - kLegSize) / 2;
          const Polygon leg = rectangle(at, kLegSize, kLegSize);
          mesh.AddPrism(leg, scene->FloorUnder(leg), top - kConveyorThickness, Label::kClutter);
        }
      }
      scene->footprints.push_back({Label::kClutter, table, table_floor, top, false});
    }
    ++placed;
  }
}

}  // namespace scanforge::simulate
