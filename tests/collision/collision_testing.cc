#include "tests/collision/collision_testing.h"

#include <numbers>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"

namespace scanforge::testing {

FloorSurface PlaneFloor(double a, double b, double c, double half, double resolution) {
  const int cells = static_cast<int>(2 * half / resolution);
  HeightGrid grid(GridFrame{.origin_x = -half,
                            .origin_y = -half,
                            .resolution = resolution,
                            .width = cells,
                            .height = cells});
  for (int row = 0; row < cells; ++row) {
    for (int col = 0; col < cells; ++col) {
      grid.at(col, row) =
          static_cast<float>(a * grid.frame().CenterX(col) + b * grid.frame().CenterY(row) + c);
    }
  }
  return FloorSurface(std::move(grid));
}

PartSpec BoxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  PartSpec part{.name = name};
  for (int i = 0; i < 8; ++i) {
    part.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                               (i & 4) ? hi.z() : lo.z());
  }
  return part;
}

Vehicle RandomVehicle(std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  const int parts = 2 + static_cast<int>(random() % 5);
  std::vector<PartSpec> specs;
  for (int k = 0; k < parts; ++k) {
    const Eigen::Vector3d centre(-1 + 3 * unit(random), -0.8 + 1.6 * unit(random),
                                 0.3 + 1.5 * unit(random));
    const Eigen::Vector3d size(0.2 + 0.8 * unit(random), 0.2 + 0.8 * unit(random),
                               0.2 + 0.8 * unit(random));
    PartSpec part{.name = absl::StrCat("part", k)};
    for (int v = 0; v < 12; ++v) {
      part.vertices.push_back(
          centre + Eigen::Vector3d(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5)
                       .cwiseProduct(size));
    }
    specs.push_back(std::move(part));
  }
  // Star-shaped about (0.5, 0): vertices at increasing angles, random radii.
  SafetyZoneSpec zone{.name = "zone", .z_min = 0.1, .z_max = 0.15};
  const int vertices = 5 + static_cast<int>(random() % 8);
  for (int i = 0; i < vertices; ++i) {
    const double angle = 2 * std::numbers::pi * (i + 0.8 * unit(random)) / vertices;
    const double radius = 1.0 + 2.0 * unit(random);
    zone.polygon.emplace_back(0.5 + radius * std::cos(angle), radius * std::sin(angle));
  }
  absl::StatusOr<Vehicle> vehicle = BuildVehicle("random", specs, {zone});
  EXPECT_TRUE(vehicle.ok()) << vehicle.status();
  return *std::move(vehicle);
}

}  // namespace scanforge::testing
