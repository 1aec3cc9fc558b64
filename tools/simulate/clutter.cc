#include "tools/simulate/clutter.h"

#include <cmath>

#include "tools/simulate/racks.h"

namespace scanforge::simulate {
namespace {

constexpr double kDrumRadius = 0.3;
constexpr double kDrumHeight = 0.9;
constexpr int kDrumSides = 12;
// Pallet footprint (racks.cc) with its load's maximum height.
constexpr double kPalletHalfX = 0.5;
constexpr double kPalletHalfY = 0.6;
constexpr double kPalletTop = 1.6;
constexpr int kAttemptsPerItem = 50;

}  // namespace

void AddClutter(const ClutterOptions& options, Random& rng, SceneBuilder* scene) {
  const Eigen::AlignedBox2d box = Bounds(scene->hall);
  int placed = 0;
  for (int attempt = 0; placed < options.count && attempt < kAttemptsPerItem * options.count;
       ++attempt) {
    const double cx = rng.Uniform(box.min().x(), box.max().x());
    const double cy = rng.Uniform(box.min().y(), box.max().y());
    const Eigen::Vector2d centre(cx, cy);
    const double kind = rng.Uniform();
    const bool drum = kind < options.drum_fraction;
    const bool pallet = !drum && kind < options.drum_fraction + options.pallet_fraction;
    Polygon outline;
    double height;
    if (drum) {
      outline = RegularPolygon(centre, kDrumRadius, kDrumSides);
      height = kDrumHeight;
    } else if (pallet) {
      // Loose pallets stand square to the aisles, as forklifts put them down.
      outline = Rectangle(centre, {kPalletHalfX, kPalletHalfY}, 0);
      height = kPalletTop;
    } else {
      const double half_x = rng.Uniform(options.min_size, options.max_size) / 2;
      const double half_y = rng.Uniform(options.min_size, options.max_size) / 2;
      const double yaw = rng.Uniform(0, M_PI);
      outline = Rectangle(centre, {half_x, half_y}, yaw);
      height = rng.Uniform(options.min_height, options.max_height);
    }
    const double z = scene->FloorUnder(outline);
    if (!scene->Fits(outline, z, z + height, options.clearance, options.clearance)) continue;
    if (pallet) {
      AddPallet(centre, z, z + height, 0.3, height, rng, &scene->mesh);
    } else {
      scene->mesh.AddPrism(outline, z, z + height, Label::kClutter);
    }
    scene->footprints.push_back(
        {pallet ? Label::kPallet : Label::kClutter, std::move(outline), z, z + height, false});
    ++placed;
  }
}

}  // namespace scanforge::simulate
