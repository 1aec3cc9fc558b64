#include "tools/simulate/platforms.h"

#include <algorithm>
#include <cmath>

#include "tools/simulate/racks.h"

namespace scanforge::simulate {
namespace {

// Stair steps: an 18 cm rise at most on a 28 cm going, as building codes have it.
constexpr double kMaxRise = 0.18;
constexpr double kGoing = 0.28;
constexpr double kRailSize = 0.05;
constexpr double kRailPostPitch = 2.0;
// Trailer parts, m.
constexpr double kBedThickness = 0.25;
constexpr double kPanelThickness = 0.05;
constexpr double kTruckGap = 0.4;  // between the platform and the trailer
// A pallet's footprint (racks.cc).
constexpr double kPalletHalfX = 0.5;
constexpr double kPalletHalfY = 0.6;

// A railing along a to b (axis-aligned): posts, a top rail and a knee rail.
void AddRailing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double z, double height,
                TriangleMesh* mesh) {
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(kRailSize / 2);
  for (const double rail_z : {z + height - kRailSize, z + height / 2}) {
    mesh->AddBox({lo.x() - pad.x(), lo.y() - pad.y(), rail_z},
                 {hi.x() + pad.x(), hi.y() + pad.y(), rail_z + kRailSize}, Label::kMezzanine);
  }
  const double length = (b - a).norm();
  const int posts = std::max(1, static_cast<int>(std::ceil(length / kRailPostPitch)));
  for (int i = 0; i <= posts; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / posts);
    mesh->AddBox({p.x() - pad.x(), p.y() - pad.y(), z},
                 {p.x() + pad.x(), p.y() + pad.y(), z + height}, Label::kMezzanine);
  }
}

}  // namespace

std::optional<Deck> AddMezzanine(const MezzanineOptions& options, double hall_length,
                                 double hall_width, Random& rng, SceneBuilder* scene) {
  const double x0 = options.zone_x0 * hall_length, x1 = options.zone_x1 * hall_length;
  const double y0 = options.zone_y0 * hall_width, y1 = options.zone_y1 * hall_width;
  if (!options.enabled || x1 - x0 < 3 || y1 - y0 < 3) return std::nullopt;
  const Polygon deck = AxisRectangle(x0, y0, x1, y1);
  const double top = scene->floor.Height((x0 + x1) / 2, (y0 + y1) / 2) + options.deck_height;
  const double bottom = top - options.deck_thickness;

  const double stair_floor = scene->floor.Height(x0, y0 + 1);
  const int steps = static_cast<int>(std::ceil((top - stair_floor) / kMaxRise));
  const double rise = (top - stair_floor) / steps;
  const double sy0 = y0 + 1, sy1 = sy0 + options.stair_width;
  const Polygon stair = AxisRectangle(x0 - steps * kGoing, sy0, x0, sy1);
  const double floor_low = std::min(scene->FloorUnder(deck), scene->FloorUnder(stair)) - 0.02;
  if (!scene->Fits(deck, floor_low, top + options.railing_height, 0.5, 0.5) ||
      !scene->Fits(stair, floor_low, top, 0.5, 0.5)) {
    return std::nullopt;
  }
  TriangleMesh& mesh = scene->mesh;
  mesh.AddPrism(deck, bottom, top, Label::kMezzanine);
  scene->footprints.push_back(
      {Label::kMezzanine, deck, bottom, top + options.railing_height, false});

  const double half = options.post_size / 2;
  const auto post_line = [&](double lo, double hi) {
    std::vector<double> at;
    const int n = std::max(1, static_cast<int>(std::round((hi - lo) / options.post_spacing)));
    for (int i = 0; i <= n; ++i) at.push_back(lo + (hi - lo) * i / n);
    return at;
  };
  for (const double x : post_line(x0 + half, x1 - half)) {
    for (const double y : post_line(y0 + half, y1 - half)) {
      Polygon post = Rectangle({x, y}, {half, half}, 0);
      const double foot = scene->FloorUnder(post) - 0.02;
      mesh.AddPrism(post, foot, bottom, Label::kMezzanine);
      scene->footprints.push_back({Label::kMezzanine, std::move(post), foot, bottom, true});
    }
  }

  const double h = options.railing_height;
  AddRailing({x0, y0}, {x1, y0}, top, h, &mesh);
  AddRailing({x1, y0}, {x1, y1}, top, h, &mesh);
  AddRailing({x1, y1}, {x0, y1}, top, h, &mesh);
  AddRailing({x0, y1}, {x0, sy1}, top, h, &mesh);
  AddRailing({x0, sy0}, {x0, y0}, top, h, &mesh);
  // A block stair, each step solid down to the floor, rising east to the deck edge.
  for (int i = 0; i < steps; ++i) {
    const double sx0 = x0 - (steps - i) * kGoing;
    mesh.AddBox({sx0, sy0, floor_low}, {sx0 + kGoing, sy1, stair_floor + (i + 1) * rise},
                Label::kMezzanine);
  }
  scene->footprints.push_back({Label::kMezzanine, stair, floor_low, top, true});

  Deck out{deck, top, {}};
  for (int i = 0; i < options.pallets; ++i) {
    const Eigen::Vector2d centre(x0 + 1.5 + 1.6 * i, y1 - 1.5);
    if (centre.x() > x1 - 1) break;
    AddPallet(centre, top, top + 2.0, 0.4, 1.5, rng, &mesh);
    out.goods.push_back(Rectangle(centre, {kPalletHalfX, kPalletHalfY}, 0));
  }
  return out;
}

void AddDock(const DockOptions& options, double hall_length, double hall_width,
             SceneBuilder* scene) {
  const double x0 = options.zone_x0 * hall_length, x1 = options.zone_x1 * hall_length;
  if (!options.enabled || x1 - x0 < 2) return;
  const Polygon platform = AxisRectangle(x0, 0, x1, options.depth);
  const double top = scene->floor.Height((x0 + x1) / 2, options.depth) + options.height;
  const double z0 = scene->FloorUnder(platform) - 0.05;
  // Tested a little off the wall it stands against, which it may touch.
  if (!scene->Fits(AxisRectangle(x0, 0.05, x1, options.depth), z0, top, 0, 0)) return;
  TriangleMesh& mesh = scene->mesh;
  // Built into the wall a little so no seam shows where they meet.
  mesh.AddBox({x0, -0.1, z0}, {x1, options.depth, top}, Label::kDock);
  scene->footprints.push_back({Label::kDock, platform, z0, top, true});
  if (!options.truck) return;

  const double tx0 = x1 + kTruckGap, tx1 = tx0 + options.truck_width;
  const double ty0 = 0.3, ty1 = ty0 + std::min(options.truck_length, 0.45 * hall_width);
  const Polygon outline = AxisRectangle(tx0, ty0, tx1, ty1);
  const double floor = scene->FloorUnder(outline) - 0.02;
  const double roof = top + options.truck_box_height;
  if (!scene->Fits(outline, floor, roof + kPanelThickness, 0.2, 0.2)) return;
  const double bed = top - kBedThickness;
  const double p = kPanelThickness;
  mesh.AddBox({tx0, ty0, bed}, {tx1, ty1, top}, Label::kTruckBed);
  mesh.AddBox({tx0, ty0, top}, {tx0 + p, ty1, roof}, Label::kTruckBed);
  mesh.AddBox({tx1 - p, ty0, top}, {tx1, ty1, roof}, Label::kTruckBed);
  mesh.AddBox({tx0, ty0, top}, {tx1, ty0 + p, roof}, Label::kTruckBed);
  mesh.AddBox({tx0, ty0, roof}, {tx1, ty1, roof + p}, Label::kTruckBed);
  // Rear axles, under-ride bar and the landing legs at the front.
  mesh.AddBox({tx0 + 0.1, ty1 - 3.0, floor}, {tx1 - 0.1, ty1 - 0.8, bed - 0.1}, Label::kTruckBed);
  mesh.AddBox({tx0 + 0.1, ty1 - 0.1, top - 0.7}, {tx1 - 0.1, ty1, top - 0.55}, Label::kTruckBed);
  for (const double lx : {tx0 + 0.3, tx1 - 0.45}) {
    mesh.AddBox({lx, ty0 + 2.0, floor}, {lx + 0.15, ty0 + 2.15, bed}, Label::kTruckBed);
  }
  scene->footprints.push_back({Label::kTruckBed, outline, floor, roof + p, false});
}

}  // namespace scanforge::simulate
