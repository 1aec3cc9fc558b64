#ifndef SCANFORGE_TOOLS_SIMULATE_PLATFORMS_H_
#define SCANFORGE_TOOLS_SIMULATE_PLATFORMS_H_

#include <optional>
#include <vector>

#include "tools/simulate/random.h"
#include "tools/simulate/scene_builder.h"

namespace scanforge::simulate {

// Large, dense, level surfaces above the floor that a ground segmentation must not take for
// ground (thesis §3.1): a mezzanine deck, a loading-dock platform, a truck bed.

// A steel mezzanine: deck on posts, railings on three sides, a stair on the fourth (west) side.
struct MezzanineOptions {
  bool enabled = true;
  // Its outline, as fractions of the hall length (x) and width (y).
  double zone_x0 = 0.66;
  double zone_x1 = 0.92;
  double zone_y0 = 0.62;
  double zone_y1 = 0.90;
  double deck_height = 2.8;  // top of the deck above the floor at its centre, m
  double deck_thickness = 0.25;
  double post_spacing = 4.0;
  double post_size = 0.2;
  double railing_height = 1.1;
  double stair_width = 1.0;
  int pallets = 4;  // goods stored on the deck
};

// A raised loading-dock platform against the south wall and a trailer parked beside it, its bed
// level with the platform, its rear open towards the hall.
struct DockOptions {
  bool enabled = true;
  // Platform extent along the south wall, as fractions of the hall length.
  double zone_x0 = 0.66;
  double zone_x1 = 0.86;
  double depth = 4.0;   // how far the platform reaches into the hall, m
  double height = 1.2;  // platform top (and truck bed) above the floor in front of it
  bool truck = true;
  double truck_length = 10.0;  // along y, cut to 45 % of the hall width in small halls
  double truck_width = 2.5;
  double truck_box_height = 2.6;
};

// The mezzanine's walking surface, where surveyors set up tripods too.
struct Deck {
  Polygon outline;             // the deck's edge, where the railings stand
  double top = 0;              // world z of its surface
  std::vector<Polygon> goods;  // footprints of what stands on it
};

// The deck it built, or nothing when the mezzanine is disabled or does not fit.
std::optional<Deck> AddMezzanine(const MezzanineOptions& options, double hall_length,
                                 double hall_width, Random& rng, SceneBuilder* scene);
void AddDock(const DockOptions& options, double hall_length, double hall_width,
             SceneBuilder* scene);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_PLATFORMS_H_
