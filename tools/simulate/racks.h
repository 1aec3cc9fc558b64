#ifndef SCANFORGE_TOOLS_SIMULATE_RACKS_H_
#define SCANFORGE_TOOLS_SIMULATE_RACKS_H_

#include "tools/simulate/random.h"
#include "tools/simulate/scene_builder.h"

namespace scanforge::simulate {

// Selective pallet racking: rows along x in back-to-back pairs with aisles between, each row a
// run of bays with uprights, beam levels, frame braces and pallets with loads.
struct RackOptions {
  int rows = 6;  // 0: no racks
  // The zone the rows fill, as fractions of the hall length (x) and width (y).
  double zone_x0 = 0.05;
  double zone_x1 = 0.50;
  double zone_y0 = 0.10;
  double zone_y1 = 0.80;
  double depth = 1.1;      // front to back of one row, m
  double bay_width = 2.7;  // upright to upright, holding two pallets
  double flue = 0.3;       // gap between the rows of a back-to-back pair
  double aisle = 3.2;      // between pairs: a reach truck's aisle
  int levels = 4;          // beam levels above the floor level
  double level_height = 1.5;
  double upright_size = 0.1;
  double beam_height = 0.12;
  double beam_depth = 0.05;
  double pallet_fill = 0.75;  // probability that a pallet position is occupied
  double min_load_height = 0.5;
  double max_load_height = 1.2;
};

void AddRacks(const RackOptions& options, double hall_length, double hall_width, Random& rng,
              SceneBuilder* scene);

// A pallet (deck boards on three stringers, fork openings facing ±y) at `centre`, bottom at z,
// with a load box of a random height up to `max_top`; labels kPallet. Also used for goods on the
// floor and on the mezzanine.
void AddPallet(const Eigen::Vector2d& centre, double z, double max_top, double min_load,
               double max_load, Random& rng, TriangleMesh* mesh);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_RACKS_H_
