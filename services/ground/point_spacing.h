#ifndef SCANFORGE_SERVICES_GROUND_POINT_SPACING_H_
#define SCANFORGE_SERVICES_GROUND_POINT_SPACING_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/survey/survey_reader.h"
#include "services/ground/virtual_points.h"

namespace scanforge {

// How densely one scan samples the floor it has to connect.
//
// A scanner h above the floor with angular step ω puts its floor points on rings: at horizontal
// distance ρ successive rings lie (ρ² + h²) ω / h apart radially (the beam meets the floor at
// elevation atan(h / ρ)), points on a ring ρ ω apart. The region grow must step from ring to ring
// out to the farthest floor the scan is the nearest station for, its reach: the farthest point
// of its cell in the survey's footprint (StationReach).
struct ScanSpacing {
  uint32_t scan = 0;
  std::string scan_name;
  double step_rad = 0;          // ω
  bool step_from_grid = false;  // from the scan's columns (2π / columns), else its point count
  double scanner_height = 0;    // h: the scanner above its virtual point (or the survey's median)
  double reach = 0;             // ρ_max
  double ring_spacing = 0;      // (ρ_max² + h²) ω / h
};

struct SpacingRule {
  // The grow step (but see min_grow_radius) and the normal radius are ring_factor × the
  // largest ring spacing (1: reach the next ring at the far edge of every station's cell),
  // never below the thesis's 5 cm and never above max_radius: a longer step reaches past
  // objects' feet more than it connects floor (simulator, F1 at 10 / 15 mrad: 0.9932 / 0.9911
  // with 1 m, 0.9934 / 0.9925 with 0.5 m, 0.9941 / 0.9922 with 0.35 m).
  double ring_factor = 2.5;
  double min_radius = 0.05;
  double max_radius = 0.35;
  // Where ring_factor × the largest ring spacing passes max_radius, the step grows with the
  // rings place by place (GrowStepMap: only far from every station) up to this. 15 mrad
  // matrix row: floor not reached 275 -> 111 points, F1 0.9957 -> 0.9967 (one 0.7 m step
  // everywhere took precision from 0.9985 to 0.9973).
  double max_sparse_radius = 0.7;
  // The grow step never falls below this however dense the scans: it must also cross the
  // shadows that small things on the floor cast (a rack upright's foot, a pallet's block, a
  // cable), which do not shrink with the scan's step, and the floor behind them is reached
  // through them or not at all. The slope and step tests, not the step's length, keep the grow
  // off what stands there. 1.2 mrad matrix row (derived step 0.13 m): floor not reached in a
  // rack's flue 4091 -> 792 points, F1 0.9987 -> 0.9991, the same precision.
  double min_grow_radius = 0.25;
  // The normal radius stops here: a fit over a metre mixes a pallet's top with the floor around
  // it and calls it a slope; points with too few neighbours are left to the grow (thesis). On the
  // simulator at 15 mrad: F1 0.910 at 1 m, 0.977 at 0.3 m, 0.990 at 0.15 m, 0.991 at 0.1 m.
  double max_normal_radius = 0.1;
  // Voxel = radius / radius_per_voxel within [5 mm, 2.5 cm]: a neighbourhood holds about the
  // same number of voxels whatever the scan's step, so a sparse survey costs no more per point.
  double radius_per_voxel = 10;
  double min_voxel = 0.005;
  double max_voxel = 0.025;
  // Grid cell = ring_factor × the median over the scans of the ring spacing at ρ_max / √2 (half
  // of a station's cell lies nearer: where most of its floor is measured) / radius_per_cell,
  // rounded to 5 mm, within [1 cm, 5 cm]. The widest ring spacing sets the grow step, but a
  // grid that coarse would blur the joints and gutters measured densely everywhere else.
  double radius_per_cell = 8;
  double min_cell = 0.01;
  double max_cell = 0.05;
  double lone_reach_m = 8;        // a scan without an origin, or a survey without bounds
  double default_height_m = 1.5;  // when no scan has a virtual point
};

// The lengths the ground segmentation derives from the survey's spacing (thesis values as the
// floor), and the per-scan figures they came from.
struct DerivedLengths {
  double grow_radius = 0.05;
  double sparse_grow_radius = 0;  // 0: none needed (GroundOptions::sparse_grow_radius)
  double grow_ring_factor = 2.5;
  double normal_radius = 0.05;
  double voxel_size = 0.005;
  double grid_resolution = 0.01;
  std::vector<ScanSpacing> scans;
};

// Each scan's reach ρ_max: the farthest point of the survey's footprint `bounds` (x, y) that the
// scan is the nearest station for (scans of one station share its cell), within the scan's own
// bounds (a station in a side room does not reach the whole hall's box); sampled on a grid of
// at most 200 × 200. `lone_reach_m` for a scan without an origin. The far corners of a station
// grid's cells, the hall's corners and aisles only one station sees are what the grow must reach:
// 3/4 of the way to the nearest station (the rule before) left a 16 × 12 m hall's corners
// unreached.
std::vector<double> StationReach(const std::vector<v1::ScanRecord>& scans,
                                 const v1::BoundingBox& bounds, const SpacingRule& rule);

// A scanner's height over the floor its virtual point found (0: none, the floor above it).
double ScannerHeight(const VirtualPoint& floor);
// Each scan's scanner height: `measured[i]` where above 0, else the median of those measured
// (SpacingRule::default_height_m where none is).
std::vector<double> ScannerHeights(std::vector<double> measured, const SpacingRule& rule);

// The radial distance between a scanner's floor rings at horizontal distance `rho`, the scanner
// `h` above the floor with angular step `step_rad`.
double RingSpacing(double rho, double h, double step_rad);

// One scan's angular step: 2π / columns for a gridded scan (E57 grids, PTX), else from its
// point count over the scanner's field of view (360° × 150°), which overestimates it by the
// share of rays without a return (a safe side: a larger reach).
double ScanAngularStep(const v1::ScanRecord& scan);

// Reads the scan records only (no points).
absl::StatusOr<DerivedLengths> DeriveLengths(const SurveyReader& survey,
                                             const VirtualPointOptions& virtual_points,
                                             const SpacingRule& rule = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_POINT_SPACING_H_
