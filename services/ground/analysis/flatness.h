#ifndef SCANFORGE_SERVICES_GROUND_ANALYSIS_FLATNESS_H_
#define SCANFORGE_SERVICES_GROUND_ANALYSIS_FLATNESS_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/raster/grid_source.h"
#include "services/ground/analysis/deviation_regions.h"

namespace scanforge {

// ---------------------------------------------------------------------------------------------
// Limit tables: measuring-point distance → allowed straightedge deviation ("Stichmaß").

struct LimitRow {
  double distance_m = 0;       // distance between the two measuring points
  double max_deviation_m = 0;  // allowed deviation at that distance
};

struct LimitTable {
  std::string name;
  std::vector<LimitRow> rows;  // distances strictly increasing, at least one row

  // The allowed deviation at `distance_m`: linear interpolation between the rows (as DIN 18202
  // prescribes for intermediate distances); below the first row the first limit, beyond the last
  // row the last limit.
  double AllowedDeviation(double distance_m) const;
};

// OK when the table has a row, distances are finite, > 0 and strictly increasing and deviations
// are finite and >= 0; InvalidArgument naming the offending row otherwise.
absl::Status ValidateLimitTable(const LimitTable& table);

// Parses CSV text: a header line "distance_m,max_deviation_mm" (case and spaces ignored), then one
// "distance,deviation" row per line (distance in metres, deviation in millimetres). Blank lines
// and lines starting with '#' are skipped; ',' ';' and tab separate. Errors are InvalidArgument
// with the 1-based line number: "line 4: distance 1 is not greater than 4 on line 3".
absl::StatusOr<LimitTable> ParseLimitTableCsv(absl::string_view text, absl::string_view name);

// DIN 18202:2019-07 Table 3 (flatness tolerances, "Ebenheitstoleranzen"), limits in mm at
// measuring-point distances 0.1 / 1 / 4 / 10 / 15 m:
//   row 1  unfinished tops of slabs, sub-concrete, sub-floors        10 / 15 / 20 / 25 / 30
//   row 2  as row 1 with higher requirements (e.g. to receive floating screeds, industrial
//          floors, tiles; finished surfaces for minor purposes, e.g. storage rooms)
//                                                                      5 /  8 / 12 / 15 / 20
//   row 3  finished floors (screeds as wearing surface or to receive coverings, coverings,
//          tiles, filled and glued coverings)                          2 /  4 / 10 / 12 / 15
//   row 4  as row 3 with higher requirements                           1 /  3 /  9 / 12 / 15
// `row` must be 1..4; other rows are walls and ceilings. Returns an empty table otherwise.
LimitTable Din18202Table3(int row);

// Named presets: "din18202-row1" … "din18202-row4". NotFound lists the known names otherwise.
// No TR34 preset: TR34 (4th ed.) free-movement classes FM1–FM4 limit elevational differences
// between points 3 m apart (property E: 4.5 / 6.5 / 8 / 10 mm) and the change of the elevational
// difference over 300 mm (property F: 1.8 / 2.0 / 2.2 / 2.4 mm), measured statistically (95th
// percentile). Those are not straightedge deviations, so mapping them onto this check would report
// a compliance it does not measure; give such a table as CSV if a comparable proxy is wanted.
absl::StatusOr<LimitTable> LimitTablePreset(absl::string_view name);
std::vector<std::string> LimitTablePresetNames();

// ---------------------------------------------------------------------------------------------
// Lanes: the paths AGVs drive along, in world xy.

struct Lane {
  std::string name;
  std::vector<Eigen::Vector2d> points;  // polyline, at least two distinct points
  double width_m = 0;                   // 0: only the centreline
};

// JSON: either {"lanes": [...]} or a bare array of lane objects
//   {"name": "A1", "width_m": 1.2, "points": [[x, y], [x, y], ...]}
// where a point may also be {"x": .., "y": ..}; width_m is optional (0).
absl::StatusOr<std::vector<Lane>> ParseLanesJson(absl::string_view text);
// CSV: header "lane,x,y" or "lane,x,y,width_m", then one point per line; the points of a lane are
// taken in file order (lanes in order of first appearance). A lane's width is its first non-empty
// width cell; a different width later is an error. Errors carry the 1-based line number.
absl::StatusOr<std::vector<Lane>> ParseLanesCsv(absl::string_view text);
// JSON when the text starts with '{' or '[', CSV otherwise.
absl::StatusOr<std::vector<Lane>> ParseLanes(absl::string_view text);

// ---------------------------------------------------------------------------------------------
// The check.
//
// A profile is a sequence of heights z[0..n) spaced `s` apart along a line (NaN = no data). For a
// measuring-point distance L, let k = round(L / s) (k >= 2; shorter distances are skipped). A
// check is a pair of samples (i, i + k) that both have data and at least one sample with data in
// between; its deviation is
//     max over i < j < i + k with data of | z[j] - (z[i] + (z[i + k] - z[i]) · (j - i) / k) |,
// i.e. the largest distance, above or below, of the floor from the straight chord resting on the
// two measuring points (the straightedge / "Stichmaß" measurement of DIN 18202, generalised to
// bumps as well as dips so that a rocking straightedge is caught too). It fails when the
// deviation exceeds table.AllowedDeviation(L); its excess is deviation − allowed (negative when it
// passes). Start positions i advance by max(1, round(start_step_fraction · k)) samples: 0 checks
// every placement (exact, O(n · k) per distance), 0.05 places the straightedge every 5 % of its
// length, which changes the result little because every intermediate sample is still examined.

struct FlatnessOptions {
  // Measuring-point distances to check; empty: the distances of the table's rows. Other distances
  // get the interpolated limit.
  std::vector<double> distances_m;
  // Lanes: number of parallel profiles across the lane's width (evenly spaced from edge to edge;
  // 1 = the centreline only). Profiles are sampled every grid resolution along the polyline (arc
  // length; the straightedge follows the path through bends), each sample taking the height of
  // the cell it falls in.
  int tracks_per_lane = 1;
  double lane_start_step_fraction = 0;
  // Whole floor: every floor_line_step_cells-th grid row and column (starting half a step in) is a
  // profile.
  int floor_line_step_cells = 10;
  double floor_start_step_fraction = 0.05;
  // Whole floor: the worst sample of each failing check marks its cell; marked cells are grouped
  // like deviation regions (see ClusterRuns).
  double merge_distance_m = 0.25;
  double min_region_area_m2 = 0;
};

// One straightedge placement.
struct FlatnessFinding {
  bool valid = false;  // false when no check was possible
  double distance_m = 0;
  double deviation_m = 0;
  double allowed_m = 0;
  double excess_m = 0;    // deviation − allowed
  Eigen::Vector2d start;  // world xy of the two measuring points
  Eigen::Vector2d end;
  Eigen::Vector2d worst;  // world xy of the sample farthest from the chord
  double station_m = 0;   // lanes: arc length of `worst` along the lane's centreline
  double offset_m = 0;    // lanes: signed offset of the track from the centreline (left > 0)
};

// Result of one profile, in sample indices (for callers with their own sampling).
struct ProfileFlatness {
  int64_t checks = 0;
  int64_t failed_checks = 0;
  bool valid = false;  // a check was made; then the fields below describe the worst one
  int start = 0;
  int end = 0;
  int worst = 0;
  double distance_m = 0;
  double deviation_m = 0;
  double allowed_m = 0;
  double excess_m = 0;
};

// Checks one profile; `heights` in metres spaced `spacing_m` apart.
ProfileFlatness CheckProfile(const std::vector<double>& heights, double spacing_m,
                             const LimitTable& table, const std::vector<double>& distances_m,
                             double start_step_fraction = 0);

struct LaneFlatnessReport {
  std::string lane;
  bool pass = true;  // no check failed (also true when no check was possible: see checks)
  int64_t checks = 0;
  int64_t failed_checks = 0;
  FlatnessFinding worst;  // the check with the largest excess (closest to failing when passing)
  double length_m = 0;
  int64_t samples = 0;  // over all tracks
  int64_t samples_without_data = 0;
};

struct FlatnessRegion {
  int id = 0;  // 1-based, largest excess first
  CellBox box;
  int64_t cell_count = 0;  // marked cells
  double area_m2 = 0;
  int64_t failed_checks = 0;  // failing checks whose worst sample lies in the region
  FlatnessFinding worst;
};

struct FloorFlatnessReport {
  bool pass = true;
  int64_t checks = 0;
  int64_t failed_checks = 0;
  FlatnessFinding worst;
  std::vector<FlatnessRegion> regions;
};

// Both checks: InvalidArgument for an invalid table, lane (fewer than two distinct points, negative
// width) or option; a read error of `heights` as it is.

// Fetches each track's samples in windows of at most 256 × 256 cells along the lane, so memory is
// O(lane length / resolution + 256²) whatever the size of the floor.
absl::StatusOr<std::vector<LaneFlatnessReport>> CheckLaneFlatness(
    const GridSource& heights, const LimitTable& table, const std::vector<Lane>& lanes,
    const FlatnessOptions& options = {});

// Reads the row profiles one row at a time and the column profiles in bands of 256 columns (256
// rows per read, keeping only the profile columns): memory O(max(width, height) × 256) plus the
// marked cells, never the whole grid.
absl::StatusOr<FloorFlatnessReport> CheckFloorFlatness(const GridSource& heights,
                                                       const LimitTable& table,
                                                       const FlatnessOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ANALYSIS_FLATNESS_H_
