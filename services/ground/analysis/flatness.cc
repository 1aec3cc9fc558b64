#include "services/ground/analysis/flatness.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/util/numbers.h"

namespace scanforge {
namespace {

// Splits a CSV line into stripped fields.
std::vector<absl::string_view> SplitFields(absl::string_view line) {
  std::vector<absl::string_view> fields = absl::StrSplit(line, absl::ByAnyChar(",;\t"));
  for (absl::string_view& field : fields) field = absl::StripAsciiWhitespace(field);
  return fields;
}

// A header field compared without case and surrounding spaces.
bool FieldIs(absl::string_view field, absl::string_view expected) {
  return absl::EqualsIgnoreCase(absl::StripAsciiWhitespace(field), expected);
}

bool Finite(double v) { return std::isfinite(v); }

// Calls on_check(start, end, worst, distance_m, deviation_m, allowed_m) for every check of the
// profile z[0..n) as defined in flatness.h.
template <typename OnCheck>
void ForEachCheck(const double* z, int n, double spacing_m, const LimitTable& table,
                  const std::vector<double>& distances_m, double start_step_fraction,
                  OnCheck&& on_check) {
  if (n < 3 || !(spacing_m > 0)) return;
  for (const double distance : distances_m) {
    const double k_real = std::round(distance / spacing_m);
    if (!(k_real >= 2) || k_real > n - 1) continue;
    const int k = static_cast<int>(k_real);
    const int step = std::max(1, static_cast<int>(std::lround(start_step_fraction * k)));
    const double allowed = table.AllowedDeviation(distance);
    const double inv_k = 1.0 / k;
    for (int i = 0; i + k < n; i += step) {
      const double a = z[i];
      const double b = z[i + k];
      if (!Finite(a) || !Finite(b)) continue;
      const double slope = (b - a) * inv_k;
      double best = -1;
      int best_j = -1;
      for (int t = 1; t < k; ++t) {
        const double h = z[i + t];
        if (!Finite(h)) continue;
        const double d = std::abs(h - (a + slope * t));
        if (d > best) {
          best = d;
          best_j = i + t;
        }
      }
      if (best_j < 0) continue;
      on_check(i, i + k, best_j, distance, best, allowed);
    }
  }
}

absl::Status ValidateOptions(const FlatnessOptions& options) {
  for (double d : options.distances_m) {
    if (!Finite(d) || d <= 0) {
      return absl::InvalidArgumentError(absl::StrCat("check distance must be > 0, got ", d));
    }
  }
  if (options.tracks_per_lane < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("tracks_per_lane must be >= 1, got ", options.tracks_per_lane));
  }
  if (options.floor_line_step_cells < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("floor_line_step_cells must be >= 1, got ", options.floor_line_step_cells));
  }
  for (double f : {options.lane_start_step_fraction, options.floor_start_step_fraction}) {
    if (!Finite(f) || f < 0 || f > 1) {
      return absl::InvalidArgumentError(
          absl::StrCat("start step fraction must be in [0, 1], got ", f));
    }
  }
  if (!Finite(options.merge_distance_m) || options.merge_distance_m < 0 ||
      !Finite(options.min_region_area_m2) || options.min_region_area_m2 < 0) {
    return absl::InvalidArgumentError("merge_distance_m and min_region_area_m2 must be >= 0");
  }
  return absl::OkStatus();
}

std::vector<double> CheckDistances(const LimitTable& table, const FlatnessOptions& options) {
  if (!options.distances_m.empty()) return options.distances_m;
  std::vector<double> distances;
  for (const LimitRow& row : table.rows) distances.push_back(row.distance_m);
  return distances;
}

// The side of the windows read from the height grid: a lane's samples are fetched in windows of
// at most kBlockCells × kBlockCells cells, the floor's column profiles in bands of kBlockCells
// columns read kBlockCells rows at a time.
constexpr int kBlockCells = 256;

// The cell containing `p`; false outside the frame.
bool CellAt(const GridFrame& f, const Eigen::Vector2d& p, int* col, int* row) {
  const double c = std::floor((p.x() - f.origin_x) / f.resolution);
  const double r = std::floor((p.y() - f.origin_y) / f.resolution);
  if (!(c >= 0 && r >= 0 && c < f.width && r < f.height)) return false;
  *col = static_cast<int>(c);
  *row = static_cast<int>(r);
  return true;
}

// The heights of the cells containing `points` (NaN outside the grid or without data). Each stretch
// of consecutive points whose cells fit in a kBlockCells square is fetched as one window: a lane's
// samples are a resolution apart, so a window serves about kBlockCells of them.
absl::Status SampleHeights(const GridSource& source, const std::vector<Eigen::Vector2d>& points,
                           std::vector<double>& z) {
  const GridFrame& frame = source.frame();
  z.assign(points.size(), std::nan(""));
  std::vector<float> window;
  for (size_t begin = 0; begin < points.size();) {
    int min_col = 0, min_row = 0, max_col = -1, max_row = -1;
    size_t end = begin;
    for (; end < points.size(); ++end) {
      int col = 0, row = 0;
      if (!CellAt(frame, points[end], &col, &row)) continue;
      if (max_col < min_col) {
        min_col = max_col = col;
        min_row = max_row = row;
        continue;
      }
      if (std::max(max_col, col) - std::min(min_col, col) >= kBlockCells ||
          std::max(max_row, row) - std::min(min_row, row) >= kBlockCells) {
        break;
      }
      min_col = std::min(min_col, col);
      max_col = std::max(max_col, col);
      min_row = std::min(min_row, row);
      max_row = std::max(max_row, row);
    }
    if (max_col >= min_col) {
      const int cols = max_col - min_col + 1;
      const int rows = max_row - min_row + 1;
      window.resize(static_cast<size_t>(cols) * rows);
      if (absl::Status s = source.Read(min_col, min_row, cols, rows, window.data()); !s.ok()) {
        return s;
      }
      for (size_t i = begin; i < end; ++i) {
        int col = 0, row = 0;
        if (!CellAt(frame, points[i], &col, &row)) continue;
        z[i] = window[static_cast<size_t>(row - min_row) * cols + (col - min_col)];
      }
    }
    begin = end;
  }
  return absl::OkStatus();
}

bool Worse(const FlatnessFinding& candidate, const FlatnessFinding& current) {
  return candidate.valid && (!current.valid || candidate.excess_m > current.excess_m);
}

absl::Status ValidateLane(const Lane& lane, absl::string_view where) {
  if (lane.name.empty()) return absl::InvalidArgumentError(absl::StrCat(where, ": no name"));
  if (!Finite(lane.width_m) || lane.width_m < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, " '", lane.name, "': width must be >= 0, got ", lane.width_m));
  }
  double length = 0;
  for (size_t i = 0; i < lane.points.size(); ++i) {
    if (!lane.points[i].allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, " '", lane.name, "': point ", i + 1, " is not finite"));
    }
    if (i > 0) length += (lane.points[i] - lane.points[i - 1]).norm();
  }
  if (lane.points.size() < 2 || !(length > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, " '", lane.name, "': needs at least two distinct points"));
  }
  return absl::OkStatus();
}

absl::StatusOr<Eigen::Vector2d> JsonPoint(const google::protobuf::Value& value) {
  if (value.has_list_value()) {
    const auto& list = value.list_value().values();
    if (list.size() == 2 && list[0].has_number_value() && list[1].has_number_value()) {
      return Eigen::Vector2d(list[0].number_value(), list[1].number_value());
    }
  } else if (value.has_struct_value()) {
    const auto& fields = value.struct_value().fields();
    const auto x = fields.find("x");
    const auto y = fields.find("y");
    if (x != fields.end() && y != fields.end() && x->second.has_number_value() &&
        y->second.has_number_value()) {
      return Eigen::Vector2d(x->second.number_value(), y->second.number_value());
    }
  }
  return absl::InvalidArgumentError("a point must be [x, y] or {\"x\": .., \"y\": ..}");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Limit tables.

double LimitTable::AllowedDeviation(double distance_m) const {
  if (rows.empty()) return 0;
  if (!(distance_m > rows.front().distance_m)) return rows.front().max_deviation_m;
  if (distance_m >= rows.back().distance_m) return rows.back().max_deviation_m;
  const auto upper =
      std::upper_bound(rows.begin(), rows.end(), distance_m,
                       [](double d, const LimitRow& row) { return d < row.distance_m; });
  const LimitRow& hi = *upper;
  const LimitRow& lo = *(upper - 1);
  const double f = (distance_m - lo.distance_m) / (hi.distance_m - lo.distance_m);
  return lo.max_deviation_m + f * (hi.max_deviation_m - lo.max_deviation_m);
}

absl::Status ValidateLimitTable(const LimitTable& table) {
  if (table.rows.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("limit table '", table.name, "' has no rows"));
  }
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const LimitRow& row = table.rows[i];
    if (!Finite(row.distance_m) || row.distance_m <= 0 || !Finite(row.max_deviation_m) ||
        row.max_deviation_m < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("limit table '", table.name, "' row ", i + 1,
                       ": distance must be > 0 and deviation >= 0, got ", row.distance_m, ", ",
                       row.max_deviation_m));
    }
    if (i > 0 && row.distance_m <= table.rows[i - 1].distance_m) {
      return absl::InvalidArgumentError(
          absl::StrCat("limit table '", table.name, "' row ", i + 1, ": distances must increase"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<LimitTable> ParseLimitTableCsv(absl::string_view text, absl::string_view name) {
  LimitTable table;
  table.name = std::string(name);
  bool have_header = false;
  int previous_line = 0;
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++line_number;
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || absl::StartsWith(line, "#")) continue;
    const std::vector<absl::string_view> fields = SplitFields(line);
    if (!have_header) {
      if (fields.size() != 2 || !FieldIs(fields[0], "distance_m") ||
          !FieldIs(fields[1], "max_deviation_mm")) {
        return absl::InvalidArgumentError(
            absl::StrCat("line ", line_number,
                         ": expected the header 'distance_m,max_deviation_mm', got '", line, "'"));
      }
      have_header = true;
      continue;
    }
    if (fields.size() != 2) {
      return absl::InvalidArgumentError(absl::StrCat("line ", line_number,
                                                     ": expected 'distance_m,max_deviation_mm', "
                                                     "got ",
                                                     fields.size(), " fields"));
    }
    LimitRow row;
    double deviation_mm = 0;
    if (!ParseNumber(fields[0], &row.distance_m)) {
      return absl::InvalidArgumentError(
          absl::StrCat("line ", line_number, ": distance '", fields[0], "' is not a number"));
    }
    if (!ParseNumber(fields[1], &deviation_mm)) {
      return absl::InvalidArgumentError(
          absl::StrCat("line ", line_number, ": deviation '", fields[1], "' is not a number"));
    }
    if (row.distance_m <= 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("line ", line_number, ": distance must be > 0, got ", row.distance_m));
    }
    if (deviation_mm < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("line ", line_number, ": deviation must be >= 0, got ", deviation_mm));
    }
    if (!table.rows.empty() && row.distance_m <= table.rows.back().distance_m) {
      return absl::InvalidArgumentError(
          absl::StrCat("line ", line_number, ": distance ", row.distance_m, " is not greater than ",
                       table.rows.back().distance_m, " on line ", previous_line));
    }
    row.max_deviation_m = deviation_mm / 1000.0;
    table.rows.push_back(row);
    previous_line = line_number;
  }
  if (!have_header) {
    return absl::InvalidArgumentError("empty limit table: expected 'distance_m,max_deviation_mm'");
  }
  if (table.rows.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("line ", line_number, ": limit table has a header but no rows"));
  }
  return table;
}

LimitTable Din18202Table3(int row) {
  static constexpr double kDistances[] = {0.1, 1.0, 4.0, 10.0, 15.0};
  static constexpr double kLimitsMm[4][5] = {
      {10, 15, 20, 25, 30},
      {5, 8, 12, 15, 20},
      {2, 4, 10, 12, 15},
      {1, 3, 9, 12, 15},
  };
  LimitTable table;
  if (row < 1 || row > 4) return table;
  table.name = absl::StrCat("DIN 18202 Table 3 row ", row);
  for (int i = 0; i < 5; ++i) table.rows.push_back({kDistances[i], kLimitsMm[row - 1][i] / 1000.0});
  return table;
}

std::vector<std::string> LimitTablePresetNames() {
  return {"din18202-row1", "din18202-row2", "din18202-row3", "din18202-row4"};
}

absl::StatusOr<LimitTable> LimitTablePreset(absl::string_view name) {
  const std::vector<std::string> names = LimitTablePresetNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (absl::EqualsIgnoreCase(name, names[i])) return Din18202Table3(static_cast<int>(i) + 1);
  }
  return absl::NotFoundError(
      absl::StrCat("no limit table preset '", name, "'; known: ", absl::StrJoin(names, ", ")));
}

// ---------------------------------------------------------------------------------------------
// Lanes.

absl::StatusOr<std::vector<Lane>> ParseLanesJson(absl::string_view text) {
  google::protobuf::Value root;
  if (!google::protobuf::util::JsonStringToMessage(std::string(text), &root).ok()) {
    return absl::InvalidArgumentError("lanes: not valid JSON");
  }
  const google::protobuf::ListValue* list = nullptr;
  if (root.has_list_value()) {
    list = &root.list_value();
  } else if (root.has_struct_value()) {
    const auto& fields = root.struct_value().fields();
    const auto it = fields.find("lanes");
    if (it != fields.end() && it->second.has_list_value()) list = &it->second.list_value();
  }
  if (list == nullptr) {
    return absl::InvalidArgumentError("lanes: expected {\"lanes\": [...]} or an array of lanes");
  }
  std::vector<Lane> lanes;
  for (int i = 0; i < list->values_size(); ++i) {
    const std::string where = absl::StrCat("lane ", i + 1);
    const google::protobuf::Value& item = list->values(i);
    if (!item.has_struct_value()) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": not an object"));
    }
    const auto& fields = item.struct_value().fields();
    Lane lane;
    if (const auto it = fields.find("name"); it != fields.end()) {
      if (!it->second.has_string_value()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": name must be a string"));
      }
      lane.name = it->second.string_value();
    }
    if (const auto it = fields.find("width_m"); it != fields.end()) {
      if (!it->second.has_number_value()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": width_m must be a number"));
      }
      lane.width_m = it->second.number_value();
    }
    const auto points = fields.find("points");
    if (points == fields.end() || !points->second.has_list_value()) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": points must be an array"));
    }
    for (int p = 0; p < points->second.list_value().values_size(); ++p) {
      absl::StatusOr<Eigen::Vector2d> point = JsonPoint(points->second.list_value().values(p));
      if (!point.ok()) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, " point ", p + 1, ": ", point.status().message()));
      }
      lane.points.push_back(*point);
    }
    if (absl::Status status = ValidateLane(lane, where); !status.ok()) return status;
    for (const Lane& other : lanes) {
      if (other.name == lane.name) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": duplicate lane name '", lane.name, "'"));
      }
    }
    lanes.push_back(std::move(lane));
  }
  if (lanes.empty()) return absl::InvalidArgumentError("lanes: no lanes");
  return lanes;
}

absl::StatusOr<std::vector<Lane>> ParseLanesCsv(absl::string_view text) {
  std::vector<Lane> lanes;
  std::map<std::string, size_t> index;
  std::vector<bool> width_given;
  bool have_header = false;
  bool have_width = false;
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++line_number;
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || absl::StartsWith(line, "#")) continue;
    const std::vector<absl::string_view> fields = SplitFields(line);
    if (!have_header) {
      const bool ok = (fields.size() == 3 || fields.size() == 4) && FieldIs(fields[0], "lane") &&
                      FieldIs(fields[1], "x") && FieldIs(fields[2], "y") &&
                      (fields.size() == 3 || FieldIs(fields[3], "width_m"));
      if (!ok) {
        return absl::InvalidArgumentError(absl::StrCat(
            "line ", line_number, ": expected the header 'lane,x,y' or 'lane,x,y,width_m'"));
      }
      have_header = true;
      have_width = fields.size() == 4;
      continue;
    }
    const size_t expected = have_width ? 4 : 3;
    if (fields.size() != expected && !(have_width && fields.size() == 3)) {
      return absl::InvalidArgumentError(absl::StrCat("line ", line_number, ": expected ", expected,
                                                     " fields, got ", fields.size()));
    }
    if (fields[0].empty()) {
      return absl::InvalidArgumentError(absl::StrCat("line ", line_number, ": empty lane name"));
    }
    Eigen::Vector2d point;
    if (!ParseNumber(fields[1], &point.x()) || !ParseNumber(fields[2], &point.y())) {
      return absl::InvalidArgumentError(
          absl::StrCat("line ", line_number, ": x and y must be numbers"));
    }
    const std::string name(fields[0]);
    auto [it, inserted] = index.emplace(name, lanes.size());
    if (inserted) {
      lanes.push_back(Lane{name, {}, 0});
      width_given.push_back(false);
    }
    Lane& lane = lanes[it->second];
    lane.points.push_back(point);
    if (fields.size() == 4 && !fields[3].empty()) {
      double width = 0;
      if (!ParseNumber(fields[3], &width) || width < 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("line ", line_number, ": width_m must be a number >= 0"));
      }
      if (width_given[it->second] && width != lane.width_m) {
        return absl::InvalidArgumentError(absl::StrCat("line ", line_number, ": lane '", name,
                                                       "' width ", width, " differs from ",
                                                       lane.width_m, " given before"));
      }
      lane.width_m = width;
      width_given[it->second] = true;
    }
  }
  if (!have_header) return absl::InvalidArgumentError("lanes: empty CSV");
  if (lanes.empty()) return absl::InvalidArgumentError("lanes: no points");
  for (const Lane& lane : lanes) {
    if (absl::Status status = ValidateLane(lane, "lane"); !status.ok()) return status;
  }
  return lanes;
}

absl::StatusOr<std::vector<Lane>> ParseLanes(absl::string_view text) {
  const absl::string_view start = absl::StripLeadingAsciiWhitespace(text);
  if (absl::StartsWith(start, "{") || absl::StartsWith(start, "[")) return ParseLanesJson(text);
  return ParseLanesCsv(text);
}

// ---------------------------------------------------------------------------------------------
// The check.

ProfileFlatness CheckProfile(const std::vector<double>& heights, double spacing_m,
                             const LimitTable& table, const std::vector<double>& distances_m,
                             double start_step_fraction) {
  ProfileFlatness result;
  ForEachCheck(
      heights.data(), static_cast<int>(heights.size()), spacing_m, table, distances_m,
      start_step_fraction,
      [&](int start, int end, int worst, double distance, double deviation, double allowed) {
        ++result.checks;
        const double excess = deviation - allowed;
        if (excess > 0) ++result.failed_checks;
        if (!result.valid || excess > result.excess_m) {
          result.valid = true;
          result.start = start;
          result.end = end;
          result.worst = worst;
          result.distance_m = distance;
          result.deviation_m = deviation;
          result.allowed_m = allowed;
          result.excess_m = excess;
        }
      });
  return result;
}

absl::StatusOr<std::vector<LaneFlatnessReport>> CheckLaneFlatness(const GridSource& heights,
                                                                  const LimitTable& table,
                                                                  const std::vector<Lane>& lanes,
                                                                  const FlatnessOptions& options) {
  if (absl::Status status = ValidateLimitTable(table); !status.ok()) return status;
  if (absl::Status status = ValidateOptions(options); !status.ok()) return status;
  const double spacing = heights.frame().resolution;
  if (!(spacing > 0)) return absl::InvalidArgumentError("grid resolution must be > 0");
  const std::vector<double> distances = CheckDistances(table, options);

  std::vector<LaneFlatnessReport> reports;
  for (const Lane& lane : lanes) {
    if (absl::Status status = ValidateLane(lane, "lane"); !status.ok()) return status;
    LaneFlatnessReport report;
    report.lane = lane.name;

    // Centreline samples every `spacing` of arc length, with the local left normal.
    std::vector<double> cumulative(lane.points.size(), 0.0);
    for (size_t i = 1; i < lane.points.size(); ++i) {
      cumulative[i] = cumulative[i - 1] + (lane.points[i] - lane.points[i - 1]).norm();
    }
    report.length_m = cumulative.back();
    const int n = static_cast<int>(std::floor(report.length_m / spacing + 1e-9)) + 1;
    std::vector<Eigen::Vector2d> centre(n);
    std::vector<Eigen::Vector2d> normal(n);
    size_t segment = 0;
    for (int m = 0; m < n; ++m) {
      const double t = m * spacing;
      while (segment + 2 < lane.points.size() &&
             (cumulative[segment + 1] < t || cumulative[segment + 1] == cumulative[segment])) {
        ++segment;
      }
      // Skip zero-length segments at the end too.
      size_t s = segment;
      while (s > 0 && cumulative[s + 1] == cumulative[s]) --s;
      const Eigen::Vector2d a = lane.points[s];
      const Eigen::Vector2d b = lane.points[s + 1];
      const double length = cumulative[s + 1] - cumulative[s];
      const Eigen::Vector2d direction = (b - a) / length;
      const double f = std::clamp((t - cumulative[s]) / length, 0.0, 1.0);
      centre[m] = a + f * (b - a);
      normal[m] = Eigen::Vector2d(-direction.y(), direction.x());
    }

    std::vector<Eigen::Vector2d> track_points(n);
    std::vector<double> z;
    for (int track = 0; track < options.tracks_per_lane; ++track) {
      const double offset =
          options.tracks_per_lane == 1
              ? 0.0
              : lane.width_m * (-0.5 + static_cast<double>(track) / (options.tracks_per_lane - 1));
      for (int m = 0; m < n; ++m) track_points[m] = centre[m] + offset * normal[m];
      if (absl::Status s = SampleHeights(heights, track_points, z); !s.ok()) return s;
      report.samples += n;
      report.samples_without_data +=
          std::count_if(z.begin(), z.end(), [](double h) { return !Finite(h); });
      ForEachCheck(
          z.data(), n, spacing, table, distances, options.lane_start_step_fraction,
          [&](int start, int end, int worst, double distance, double deviation, double allowed) {
            ++report.checks;
            const double excess = deviation - allowed;
            if (excess > 0) ++report.failed_checks;
            if (report.worst.valid && excess <= report.worst.excess_m) return;
            FlatnessFinding& w = report.worst;
            w.valid = true;
            w.distance_m = distance;
            w.deviation_m = deviation;
            w.allowed_m = allowed;
            w.excess_m = excess;
            w.start = track_points[start];
            w.end = track_points[end];
            w.worst = track_points[worst];
            w.station_m = worst * spacing;
            w.offset_m = offset;
          });
    }
    report.pass = report.failed_checks == 0;
    reports.push_back(std::move(report));
  }
  return reports;
}

absl::StatusOr<FloorFlatnessReport> CheckFloorFlatness(const GridSource& heights,
                                                       const LimitTable& table,
                                                       const FlatnessOptions& options) {
  if (absl::Status status = ValidateLimitTable(table); !status.ok()) return status;
  if (absl::Status status = ValidateOptions(options); !status.ok()) return status;
  const GridFrame& frame = heights.frame();
  if (!(frame.resolution > 0)) return absl::InvalidArgumentError("grid resolution must be > 0");
  const std::vector<double> distances = CheckDistances(table, options);
  const int step = options.floor_line_step_cells;

  struct CellMark {
    FlatnessFinding worst;
    int64_t failed_checks = 0;
  };
  // By row-major cell index, so that the marked cells come out sorted into runs.
  std::map<int64_t, CellMark> marks;
  FloorFlatnessReport report;

  // One profile z[0..n) along row `line` (along_rows) or column `line`.
  auto check_line = [&](const double* z, int n, bool along_rows, int line) {
    auto xy = [&](int j) {
      return along_rows ? Eigen::Vector2d(frame.CenterX(j), frame.CenterY(line))
                        : Eigen::Vector2d(frame.CenterX(line), frame.CenterY(j));
    };
    ForEachCheck(
        z, n, frame.resolution, table, distances, options.floor_start_step_fraction,
        [&](int start, int end, int worst, double distance, double deviation, double allowed) {
          ++report.checks;
          FlatnessFinding finding;
          finding.valid = true;
          finding.distance_m = distance;
          finding.deviation_m = deviation;
          finding.allowed_m = allowed;
          finding.excess_m = deviation - allowed;
          const bool failed = finding.excess_m > 0;
          if (!failed && report.worst.valid && finding.excess_m <= report.worst.excess_m) return;
          finding.start = xy(start);
          finding.end = xy(end);
          finding.worst = xy(worst);
          if (Worse(finding, report.worst)) report.worst = finding;
          if (!failed) return;
          ++report.failed_checks;
          const int col = along_rows ? worst : line;
          const int row = along_rows ? line : worst;
          CellMark& mark = marks[static_cast<int64_t>(row) * frame.width + col];
          ++mark.failed_checks;
          if (Worse(finding, mark.worst)) mark.worst = finding;
        });
  };

  std::vector<float> window(static_cast<size_t>(frame.width));
  std::vector<double> z(static_cast<size_t>(frame.width));
  for (int row = step / 2; row < frame.height; row += step) {
    if (absl::Status s = heights.Read(0, row, frame.width, 1, window.data()); !s.ok()) return s;
    std::copy(window.begin(), window.end(), z.begin());
    check_line(z.data(), frame.width, true, row);
  }
  // The column profiles a band of kBlockCells columns at a time, in column order as the rows are.
  std::vector<double> profiles;
  for (int first = step / 2; first < frame.width;) {
    const int columns = (std::min(frame.width, first + kBlockCells) - 1 - first) / step + 1;
    const int span = (columns - 1) * step + 1;
    profiles.resize(static_cast<size_t>(columns) * frame.height);
    for (int row0 = 0; row0 < frame.height; row0 += kBlockCells) {
      const int rows = std::min(kBlockCells, frame.height - row0);
      window.resize(static_cast<size_t>(span) * rows);
      if (absl::Status s = heights.Read(first, row0, span, rows, window.data()); !s.ok()) return s;
      for (int k = 0; k < columns; ++k) {
        for (int r = 0; r < rows; ++r) {
          profiles[static_cast<size_t>(k) * frame.height + row0 + r] =
              window[static_cast<size_t>(r) * span + k * step];
        }
      }
    }
    for (int k = 0; k < columns; ++k) {
      check_line(profiles.data() + static_cast<size_t>(k) * frame.height, frame.height, false,
                 first + k * step);
    }
    first += columns * step;
  }
  report.pass = report.failed_checks == 0;
  if (marks.empty()) return report;

  std::vector<CellRun> runs;
  for (const auto& [index, mark] : marks) {
    const int row = static_cast<int>(index / frame.width);
    const int col = static_cast<int>(index % frame.width);
    if (!runs.empty() && runs.back().row == row && runs.back().col_end == col) {
      ++runs.back().col_end;
    } else {
      runs.push_back(CellRun{row, col, col + 1});
    }
  }
  int count = 0;
  const std::vector<int32_t> cluster = ClusterRuns(frame, runs, options.merge_distance_m, &count);
  std::vector<FlatnessRegion> regions(static_cast<size_t>(count));
  auto mark = marks.begin();
  for (size_t i = 0; i < runs.size(); ++i) {
    const CellRun& run = runs[i];
    FlatnessRegion& region = regions[cluster[i]];
    ExtendCellRange(region.box, run);
    region.cell_count += run.col_end - run.col_begin;
    for (int col = run.col_begin; col < run.col_end; ++col, ++mark) {
      region.failed_checks += mark->second.failed_checks;
      if (Worse(mark->second.worst, region.worst)) region.worst = mark->second.worst;
    }
  }
  const double cell_area = frame.resolution * frame.resolution;
  for (FlatnessRegion& region : regions) {
    region.box = MakeCellBox(frame, region.box.min_col, region.box.min_row, region.box.max_col,
                             region.box.max_row);
    region.area_m2 = static_cast<double>(region.cell_count) * cell_area;
    if (region.area_m2 >= options.min_region_area_m2) report.regions.push_back(region);
  }
  // Ties keep the clusters' order (by their first cell) so the numbering is stable.
  std::stable_sort(report.regions.begin(), report.regions.end(),
                   [](const FlatnessRegion& a, const FlatnessRegion& b) {
                     if (a.worst.excess_m != b.worst.excess_m) {
                       return a.worst.excess_m > b.worst.excess_m;
                     }
                     if (a.box.min_row != b.box.min_row) return a.box.min_row < b.box.min_row;
                     return a.box.min_col < b.box.min_col;
                   });
  for (size_t i = 0; i < report.regions.size(); ++i) report.regions[i].id = static_cast<int>(i) + 1;
  return report;
}

}  // namespace scanforge
