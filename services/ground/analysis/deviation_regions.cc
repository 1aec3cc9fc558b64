#include "services/ground/analysis/deviation_regions.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

// Rows of the deviation raster held at a time.
constexpr int kBandRows = 256;

// The largest clearance in whole cells that is still within `distance_m`.
int GapCells(const GridFrame& frame, double distance_m) {
  if (!(distance_m > 0) || !(frame.resolution > 0)) return 0;
  const double cells = std::floor(distance_m / frame.resolution + 1e-9);
  return static_cast<int>(std::min(cells, 4096.0));
}

// Path halving; roots are the smallest index of their set (see Join).
int32_t FindRoot(std::vector<int32_t>& parent, int32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void Join(std::vector<int32_t>& parent, int32_t a, int32_t b) {
  a = FindRoot(parent, a);
  b = FindRoot(parent, b);
  if (a < b) {
    parent[b] = a;
  } else if (b < a) {
    parent[a] = b;
  }
}

// The statistics of one run of out-of-tolerance cells, kept small since there is one per run.
struct RunStats {
  double sum = 0;
  float worst = 0;  // the run's first cell of largest |deviation| (which is > 0)
  int worst_col = 0;
};

}  // namespace

void ExtendCellRange(CellBox& box, const CellRun& run) {
  if (box.max_col < box.min_col) {
    box.min_col = run.col_begin;
    box.max_col = run.col_end - 1;
    box.min_row = box.max_row = run.row;
    return;
  }
  box.min_col = std::min(box.min_col, run.col_begin);
  box.max_col = std::max(box.max_col, run.col_end - 1);
  box.max_row = run.row;
}

CellBox MakeCellBox(const GridFrame& frame, int min_col, int min_row, int max_col, int max_row) {
  CellBox box;
  box.min_col = min_col;
  box.min_row = min_row;
  box.max_col = max_col;
  box.max_row = max_row;
  box.min_x = frame.origin_x + min_col * frame.resolution;
  box.min_y = frame.origin_y + min_row * frame.resolution;
  box.max_x = frame.origin_x + (max_col + 1) * frame.resolution;
  box.max_y = frame.origin_y + (max_row + 1) * frame.resolution;
  return box;
}

std::vector<int32_t> ClusterRuns(const GridFrame& frame, const std::vector<CellRun>& runs,
                                 double merge_distance_m, int* count) {
  const int gap = GapCells(frame, merge_distance_m);
  const int32_t n = static_cast<int32_t>(runs.size());
  std::vector<int32_t> parent(runs.size());
  std::iota(parent.begin(), parent.end(), 0);
  // The earlier rows within reach of the current one, at most gap + 1 of them. A run of such a row
  // is within clearance of the current run when its columns reach [col_begin - gap,
  // col_end + gap); `cursor` skips the runs of the row that end west of that, and only moves on
  // since the current row's runs come from west to east.
  struct RowInReach {
    int row;
    int32_t begin, cursor, end;
  };
  std::deque<RowInReach> reach;
  int32_t row_begin = 0;
  for (int32_t i = 0; i < n; ++i) {
    const CellRun& run = runs[i];
    if (i > 0 && run.row != runs[i - 1].row) {
      reach.push_back({runs[i - 1].row, row_begin, row_begin, i});
      row_begin = i;
      while (!reach.empty() && reach.front().row < run.row - gap - 1) reach.pop_front();
      for (RowInReach& row : reach) row.cursor = row.begin;
    }
    // Runs of one row within clearance of their western neighbour are joined to it here, so the
    // first run of a row that is in reach stands for the ones after it up to the next wider gap.
    if (i > row_begin && run.col_begin - runs[i - 1].col_end <= gap) Join(parent, i, i - 1);
    for (RowInReach& row : reach) {
      while (row.cursor < row.end && runs[row.cursor].col_end < run.col_begin - gap) ++row.cursor;
      for (int32_t j = row.cursor; j < row.end && runs[j].col_begin <= run.col_end + gap; ++j) {
        if (j == row.cursor || runs[j].col_begin - runs[j - 1].col_end > gap) Join(parent, i, j);
      }
    }
  }
  // A root is its cluster's first run, so numbering the roots in run order numbers the clusters by
  // their first runs, and every other run's root already has its number when the run is reached.
  for (int32_t i = 0; i < n; ++i) parent[i] = FindRoot(parent, i);
  *count = 0;
  for (int32_t i = 0; i < n; ++i) parent[i] = parent[i] == i ? (*count)++ : parent[parent[i]];
  return parent;
}

absl::StatusOr<std::vector<DeviationRegion>> FindDeviationRegions(
    const GridSource& deviation, const DeviationRegionOptions& options) {
  if (!std::isfinite(options.tolerance_m) || options.tolerance_m < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("tolerance_m must be finite and >= 0, got ", options.tolerance_m));
  }
  if (!std::isfinite(options.min_region_area_m2) || options.min_region_area_m2 < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "min_region_area_m2 must be finite and >= 0, got ", options.min_region_area_m2));
  }
  if (!std::isfinite(options.merge_distance_m) || options.merge_distance_m < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("merge_distance_m must be finite and >= 0, got ", options.merge_distance_m));
  }
  const GridFrame& frame = deviation.frame();
  if (frame.width <= 0 || frame.height <= 0) return std::vector<DeviationRegion>();
  auto out_of_tolerance = [&](float d) {
    return std::isfinite(d) && std::abs(static_cast<double>(d)) > options.tolerance_m;
  };
  std::vector<CellRun> runs;
  std::vector<RunStats> stats;
  std::vector<float> band(static_cast<size_t>(frame.width) * std::min(kBandRows, frame.height));
  for (int row0 = 0; row0 < frame.height; row0 += kBandRows) {
    const int rows = std::min(kBandRows, frame.height - row0);
    if (absl::Status s = deviation.Read(0, row0, frame.width, rows, band.data()); !s.ok()) {
      return s;
    }
    for (int r = 0; r < rows; ++r) {
      const float* values = band.data() + static_cast<size_t>(r) * frame.width;
      for (int col = 0; col < frame.width;) {
        if (!out_of_tolerance(values[col])) {
          ++col;
          continue;
        }
        CellRun& run = runs.emplace_back();
        RunStats& stat = stats.emplace_back();
        run.row = row0 + r;
        run.col_begin = col;
        for (; col < frame.width && out_of_tolerance(values[col]); ++col) {
          stat.sum += values[col];
          if (std::abs(values[col]) > std::abs(stat.worst)) {
            stat.worst = values[col];
            stat.worst_col = col;
          }
        }
        run.col_end = col;
      }
    }
  }
  int count = 0;
  const std::vector<int32_t> cluster = ClusterRuns(frame, runs, options.merge_distance_m, &count);

  struct Accumulator {
    CellBox cells_box;
    int64_t cells = 0;
    double sum = 0;
    double worst_abs = -1;
    int worst_col = 0, worst_row = 0;
    double worst = 0;
  };
  std::vector<Accumulator> acc(static_cast<size_t>(count));
  for (size_t i = 0; i < runs.size(); ++i) {
    const CellRun& run = runs[i];
    const RunStats& stat = stats[i];
    Accumulator& a = acc[cluster[i]];
    ExtendCellRange(a.cells_box, run);
    a.cells += run.col_end - run.col_begin;
    a.sum += stat.sum;
    // Runs come in row-major order, so the strict comparison keeps the first worst cell.
    if (std::abs(static_cast<double>(stat.worst)) > a.worst_abs) {
      a.worst_abs = std::abs(static_cast<double>(stat.worst));
      a.worst = stat.worst;
      a.worst_col = stat.worst_col;
      a.worst_row = run.row;
    }
  }

  const double cell_area = frame.resolution * frame.resolution;
  std::vector<DeviationRegion> regions;
  for (const Accumulator& a : acc) {
    const double area = static_cast<double>(a.cells) * cell_area;
    if (area < options.min_region_area_m2) continue;
    DeviationRegion region;
    const CellBox& c = a.cells_box;
    region.box = MakeCellBox(frame, c.min_col, c.min_row, c.max_col, c.max_row);
    region.cell_count = a.cells;
    region.area_m2 = area;
    region.max_abs_deviation_m = a.worst_abs;
    region.mean_deviation_m = a.sum / static_cast<double>(a.cells);
    region.worst_col = a.worst_col;
    region.worst_row = a.worst_row;
    region.worst_x = frame.CenterX(a.worst_col);
    region.worst_y = frame.CenterY(a.worst_row);
    region.worst_deviation_m = a.worst;
    regions.push_back(region);
  }
  // Worst first; ties by position (south to north, west to east, then the first cell) so the
  // numbering is stable.
  std::stable_sort(regions.begin(), regions.end(),
                   [](const DeviationRegion& a, const DeviationRegion& b) {
                     if (a.max_abs_deviation_m != b.max_abs_deviation_m) {
                       return a.max_abs_deviation_m > b.max_abs_deviation_m;
                     }
                     if (a.box.min_row != b.box.min_row) return a.box.min_row < b.box.min_row;
                     return a.box.min_col < b.box.min_col;
                   });
  for (size_t i = 0; i < regions.size(); ++i) regions[i].id = static_cast<int>(i) + 1;
  return regions;
}

}  // namespace scanforge
