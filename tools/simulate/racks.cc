#include "tools/simulate/racks.h"

#include <algorithm>
#include <cmath>

namespace scanforge::simulate {
namespace {

// A 1.0 m x 1.2 m pallet; the long side across the row, overhanging front and back slightly as
// real pallets do on 1.1 m deep racks.
constexpr double kPalletX = 1.0;
constexpr double kPalletY = 1.2;
constexpr double kPalletHeight = 0.144;
constexpr double kDeckThickness = 0.022;
constexpr double kStringerWidth = 0.1;
// Frame braces between front and back uprights, every this many metres up.
constexpr double kBracePitch = 1.2;
constexpr double kBraceSize = 0.04;
// Uprights stand this far above the top beam, as real frames do.
constexpr double kUprightOverrun = 0.4;
// Space kept between a load and the beam above it.
constexpr double kLiftClearance = 0.1;

}  // namespace

void AddPallet(const Eigen::Vector2d& centre, double z, double max_top, double min_load,
               double max_load, Random& rng, TriangleMesh* mesh) {
  const double x0 = centre.x() - kPalletX / 2, x1 = centre.x() + kPalletX / 2;
  const double y0 = centre.y() - kPalletY / 2, y1 = centre.y() + kPalletY / 2;
  const double deck = z + kPalletHeight - kDeckThickness;
  for (const double sx : {x0, centre.x() - kStringerWidth / 2, x1 - kStringerWidth}) {
    mesh->AddBox({sx, y0, z}, {sx + kStringerWidth, y1, deck}, Label::kPallet);
  }
  mesh->AddBox({x0, y0, deck}, {x1, y1, z + kPalletHeight}, Label::kPallet);
  const double base = z + kPalletHeight;
  const double height = std::min(rng.Uniform(min_load, max_load), max_top - base);
  if (height <= 0.1) return;
  // Loads sit a little inside the pallet, unevenly.
  double inset[4];
  for (double& d : inset) d = rng.Uniform(0.0, 0.06);
  mesh->AddBox({x0 + inset[0], y0 + inset[1], base}, {x1 - inset[2], y1 - inset[3], base + height},
               Label::kPallet);
}

void AddRacks(const RackOptions& options, double hall_length, double hall_width, Random& rng,
              SceneBuilder* scene) {
  const double x0 = options.zone_x0 * hall_length;
  const double x1 = options.zone_x1 * hall_length;
  const auto bays = static_cast<int>(std::floor((x1 - x0) / options.bay_width));
  if (options.rows <= 0 || bays < 1) return;
  const double u = options.upright_size;
  const double top = options.levels * options.level_height + kUprightOverrun;
  const double pair_pitch = 2 * options.depth + options.flue + options.aisle;
  TriangleMesh& mesh = scene->mesh;

  for (int row = 0; row < options.rows; ++row) {
    const double y0 = options.zone_y0 * hall_width + options.aisle + (row / 2) * pair_pitch +
                      (row % 2) * (options.depth + options.flue);
    const double y1 = y0 + options.depth;
    if (y1 > options.zone_y1 * hall_width) break;
    const double end = x0 + bays * options.bay_width;
    Polygon outline = AxisRectangle(x0 - u / 2, y0, end + u / 2, y1);
    const double floor_low = scene->FloorUnder(outline);
    // Racks are levelled with shims: the beams clear the highest point of the floor under them.
    const double base = scene->FloorOver(outline);
    // Rows are spaced by construction; the clearance only keeps them off earlier fixtures.
    if (!scene->Fits(outline, floor_low, base + top, 0.5, 0.1)) continue;
    scene->footprints.push_back({Label::kRack, outline, floor_low, base + top, false});

    for (int k = 0; k <= bays; ++k) {
      const double x = x0 + k * options.bay_width;
      for (const double y : {y0, y1 - u}) {
        Polygon upright = AxisRectangle(x - u / 2, y, x + u / 2, y + u);
        const double foot = scene->FloorUnder(upright) - 0.02;
        mesh.AddPrism(upright, foot, base + top, Label::kRack);
        scene->footprints.push_back({Label::kRack, std::move(upright), foot, base + top, true});
      }
      for (double z = base + kBracePitch / 2; z < base + top; z += kBracePitch) {
        mesh.AddBox({x - kBraceSize / 2, y0 + u, z}, {x + kBraceSize / 2, y1 - u, z + kBraceSize},
                    Label::kRack);
      }
      if (k == bays) break;
      const double bx0 = x + u / 2, bx1 = x + options.bay_width - u / 2;
      for (int level = 1; level <= options.levels; ++level) {
        const double z = base + level * options.level_height;
        mesh.AddBox({bx0, y0, z - options.beam_height}, {bx1, y0 + options.beam_depth, z},
                    Label::kRack);
        mesh.AddBox({bx0, y1 - options.beam_depth, z - options.beam_height}, {bx1, y1, z},
                    Label::kRack);
      }
      for (int level = 0; level <= options.levels; ++level) {
        const double ceiling = level < options.levels ? base + (level + 1) * options.level_height -
                                                            options.beam_height - kLiftClearance
                                                      : base + top + options.level_height;
        for (int slot = 0; slot < 2; ++slot) {
          if (!rng.Chance(options.pallet_fill)) continue;
          const Eigen::Vector2d centre(bx0 + (slot + 0.5) * (bx1 - bx0) / 2, (y0 + y1) / 2);
          const double z =
              level == 0 ? scene->FloorUnder(Rectangle(centre, {kPalletX / 2, kPalletY / 2}, 0))
                         : base + level * options.level_height;
          AddPallet(centre, z, ceiling, options.min_load_height, options.max_load_height, rng,
                    &mesh);
        }
      }
    }
  }
}

}  // namespace scanforge::simulate
