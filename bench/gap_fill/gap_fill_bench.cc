// Gap-filling benchmark (bench/gap_fill/README.md): builds a synthetic 40 x 30 m warehouse floor
// with holes where pallets, columns, racks and scan shadows hide the floor, fills it with
// scanforge::FillGaps and prints time and errors in the holes against the true surface.
//
//   gap_fill_bench --resolution=0.01 [--out_dir=DIR]
//       builds the floor, runs FillGaps, prints one table row; with --out_dir it also writes the
//       holed grid as DIR/holes.sgrd (SAGA GIS native grid) for saga_cmd and DIR/ours.sgrd.
//   gap_fill_bench --resolution=0.01 --evaluate=FILLED.sgrd --method=NAME --seconds=T
//       rebuilds the same floor and prints the row for a grid some other tool filled.
//   gap_fill_bench --resolution=0.01 --pattern=rings
//       the same floor seen by a sparse survey (rings of data around 12 stations): the enclosed
//       rule alone, then the narrow-gap rule whole and block by block.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "common/raster/grid_file.h"
#include "common/raster/height_grid.h"
#include "services/ground/fill/byte_grid_file.h"
#include "services/ground/fill/gap_fill.h"
#include "services/ground/fill/tiled_gap_fill.h"

ABSL_FLAG(double, resolution, 0.01, "grid resolution in metres");
ABSL_FLAG(uint64_t, seed, 7, "seed of the hole layout and the noise");
ABSL_FLAG(double, noise_mm, 0, "standard deviation of Gaussian noise added to the data cells (mm)");
ABSL_FLAG(std::string, out_dir, "", "if set, write holes.sgrd and ours.sgrd (SAGA grids) there");
ABSL_FLAG(std::string, evaluate, "", "SAGA grid filled by another tool to evaluate instead");
ABSL_FLAG(std::string, method, "other", "name printed for --evaluate");
ABSL_FLAG(double, seconds, 0, "wall time printed for --evaluate");
ABSL_FLAG(bool, header, false, "print the table header first");
ABSL_FLAG(std::string, pattern, "holes",
          "holes: the floor with holes (SAGA comparison); rings: a sparse survey's scan rings");

namespace scanforge {
namespace {

constexpr double kFloorWidth = 40;   // m, x
constexpr double kFloorHeight = 30;  // m, y
constexpr float kSagaNoData = -99999.0f;

// The true floor: a slight tilt, a gentle undulation of a couple of centimetres and
// millimetre bumps; the steepest slope is printed by the bench (below 2 %).
double TrueFloor(double x, double y) {
  constexpr double k2Pi = 2 * std::numbers::pi;
  return 0.002 * x - 0.001 * y +
         0.02 * std::sin(k2Pi * x / 17 + 0.3) * std::cos(k2Pi * y / 13 + 1.1) +
         0.0008 * std::sin(k2Pi * x / 1.3) * std::sin(k2Pi * y / 1.7);
}

struct Box {  // axis-aligned, metres
  double x0, y0, x1, y1;
  bool Contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  bool Near(const Box& o, double margin) const {
    return x0 - margin < o.x1 && o.x0 - margin < x1 && y0 - margin < o.y1 && o.y0 - margin < y1;
  }
};

struct Disc {
  double x, y, r;
  bool Contains(double px, double py) const {
    return (px - x) * (px - x) + (py - y) * (py - y) < r * r;
  }
};

// Where the scanner saw no floor. Geometry is in metres, so every resolution gets the same
// layout; a cell is a hole cell when its centre lies in a shape.
struct Layout {
  std::vector<Box> boxes;   // columns, rack bays, pallets
  std::vector<Disc> blobs;  // small shadows: unions of 1-3 discs
  int columns = 0, rack_bays = 0, pallets = 0, blob_count = 0;

  // Marks the cells whose centre lies in a shape, visiting each shape's bounding cells only.
  void Rasterize(const GridFrame& frame, std::vector<bool>& hole) const {
    const auto mark = [&](double x0, double y0, double x1, double y1, const auto& inside) {
      const int c0 = std::max(0, frame.ColumnOf(x0)),
                c1 = std::min(frame.width - 1, frame.ColumnOf(x1));
      const int r0 = std::max(0, frame.RowOf(y0)), r1 = std::min(frame.height - 1, frame.RowOf(y1));
      for (int row = r0; row <= r1; ++row) {
        for (int col = c0; col <= c1; ++col) {
          if (inside(frame.CenterX(col), frame.CenterY(row))) {
            hole[static_cast<size_t>(row) * frame.width + col] = true;
          }
        }
      }
    };
    for (const Box& b : boxes) {
      mark(b.x0, b.y0, b.x1, b.y1, [&](double x, double y) { return b.Contains(x, y); });
    }
    for (const Disc& d : blobs) {
      mark(d.x - d.r, d.y - d.r, d.x + d.r, d.y + d.r,
           [&](double x, double y) { return d.Contains(x, y); });
    }
  }
};

Layout MakeLayout(uint64_t seed) {
  Layout layout;
  // Columns, 0.3 x 0.3 m on a 10 m grid.
  for (double x : {5.0, 15.0, 25.0, 35.0}) {
    for (double y : {5.0, 15.0, 25.0}) {
      layout.boxes.push_back({x, y, x + 0.3, y + 0.3});
      ++layout.columns;
    }
  }
  // Four double rack rows of six 2.7 x 1 m bays each, 0.15 m of floor visible between bays.
  for (double row_y : {2.0, 9.0, 20.0, 26.5}) {
    for (double row_x : {2.0, 21.0}) {
      for (int bay = 0; bay < 6; ++bay) {
        const double x = row_x + bay * 2.85;
        layout.boxes.push_back({x, row_y, x + 2.7, row_y + 1.0});
        ++layout.rack_bays;
      }
    }
  }
  const auto free = [&](const Box& candidate, double margin) {
    if (candidate.x0 < 0.5 || candidate.y0 < 0.5 || candidate.x1 > kFloorWidth - 0.5 ||
        candidate.y1 > kFloorHeight - 0.5) {
      return false;
    }
    for (const Box& b : layout.boxes) {
      if (b.Near(candidate, margin)) return false;
    }
    for (const Disc& d : layout.blobs) {
      if (candidate.Near({d.x - d.r, d.y - d.r, d.x + d.r, d.y + d.r}, margin)) return false;
    }
    return true;
  };
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> ux(0, kFloorWidth), uy(0, kFloorHeight), unit(0, 1);
  // 60 pallets of 1.2 x 0.8 m in either orientation, at least 0.3 m apart from anything.
  for (int tries = 0; layout.pallets < 60 && tries < 100000; ++tries) {
    const bool turned = unit(random) < 0.5;
    const double w = turned ? 0.8 : 1.2, h = turned ? 1.2 : 0.8;
    const Box box{ux(random), uy(random), 0, 0};
    const Box pallet{box.x0, box.y0, box.x0 + w, box.y0 + h};
    if (!free(pallet, 0.3)) continue;
    layout.boxes.push_back(pallet);
    ++layout.pallets;
  }
  // 400 small shadow blobs, 3-15 cm discs with up to two overlapping satellites.
  for (int tries = 0; layout.blob_count < 400 && tries < 100000; ++tries) {
    const double x = ux(random), y = uy(random), r = 0.03 + 0.12 * unit(random);
    if (!free({x - 2 * r, y - 2 * r, x + 2 * r, y + 2 * r}, 0.05)) continue;
    layout.blobs.push_back({x, y, r});
    const int satellites = static_cast<int>(unit(random) * 3);
    for (int s = 0; s < satellites; ++s) {
      const double angle = 2 * std::numbers::pi * unit(random);
      layout.blobs.push_back(
          {x + r * std::cos(angle), y + r * std::sin(angle), r * (0.4 + 0.5 * unit(random))});
    }
    ++layout.blob_count;
  }
  return layout;
}

struct Floor {
  HeightGrid holes;        // data cells with heights (and noise), hole cells NaN
  std::vector<bool> hole;  // per cell
  int64_t hole_cells = 0;
  double max_slope = 0;  // of the true surface, sampled at the cells
};

Floor MakeFloor(double resolution, uint64_t seed, double noise_mm) {
  GridFrame frame;
  frame.resolution = resolution;
  frame.width = static_cast<int>(std::lround(kFloorWidth / resolution));
  frame.height = static_cast<int>(std::lround(kFloorHeight / resolution));
  const Layout layout = MakeLayout(seed);
  Floor floor{HeightGrid(frame), std::vector<bool>(frame.cells(), false)};
  layout.Rasterize(frame, floor.hole);
  std::mt19937_64 random(seed + 1);
  std::normal_distribution<double> noise(0, noise_mm / 1000);
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const double x = frame.CenterX(col), y = frame.CenterY(row);
      const size_t index = static_cast<size_t>(row) * frame.width + col;
      if (row % 5 == 0 && col % 5 == 0) {  // slope on a 5-cell lattice is plenty
        constexpr double kStep = 1e-4;
        const double gx = (TrueFloor(x + kStep, y) - TrueFloor(x - kStep, y)) / (2 * kStep);
        const double gy = (TrueFloor(x, y + kStep) - TrueFloor(x, y - kStep)) / (2 * kStep);
        floor.max_slope = std::max(floor.max_slope, std::hypot(gx, gy));
      }
      if (floor.hole[index]) {
        ++floor.hole_cells;
      } else {
        floor.holes.values()[index] =
            static_cast<float>(TrueFloor(x, y) + (noise_mm > 0 ? noise(random) : 0.0));
      }
    }
  }
  static bool described = false;
  if (!described) {
    described = true;
    absl::FPrintF(stderr,
                  "floor %.0f x %.0f m: %d columns, %d rack bays, %d pallets, %d blobs; "
                  "steepest slope %.2f %%\n",
                  kFloorWidth, kFloorHeight, layout.columns, layout.rack_bays, layout.pallets,
                  layout.blob_count, 100 * floor.max_slope);
  }
  return floor;
}

// SAGA's native grid: a text header (.sgrd) next to raw cells (.sdat), here 32-bit floats,
// little endian, the south row first (TOPTOBOTTOM = FALSE), positions of the cell centres.
absl::Status WriteSagaGrid(const HeightGrid& grid, const std::string& sgrd_path) {
  const std::string base = sgrd_path.substr(0, sgrd_path.size() - 5);
  const GridFrame& f = grid.frame();
  std::ofstream header(sgrd_path);
  header << absl::StrFormat(
      "NAME\t= %s\nDESCRIPTION\t= \nUNIT\t= m\nDATAFORMAT\t= FLOAT\nDATAFILE_OFFSET\t= 0\n"
      "BYTEORDER_BIG\t= FALSE\nTOPTOBOTTOM\t= FALSE\nPOSITION_XMIN\t= %.10f\n"
      "POSITION_YMIN\t= %.10f\nCELLCOUNT_X\t= %d\nCELLCOUNT_Y\t= %d\nCELLSIZE\t= %.10f\n"
      "Z_FACTOR\t= 1.000000\nZ_OFFSET\t= 0.000000\nNODATA_VALUE\t= %f\n",
      base.substr(base.find_last_of('/') + 1), f.CenterX(0), f.CenterY(0), f.width, f.height,
      f.resolution, kSagaNoData);
  std::vector<float> raw = grid.values();
  for (float& v : raw) {
    if (std::isnan(v)) v = kSagaNoData;
  }
  std::ofstream data(base + ".sdat", std::ios::binary);
  data.write(reinterpret_cast<const char*>(raw.data()),
             static_cast<std::streamsize>(raw.size() * sizeof(float)));
  if (!header || !data) return absl::InternalError(absl::StrCat("cannot write ", sgrd_path));
  return absl::OkStatus();
}

absl::StatusOr<HeightGrid> ReadSagaGrid(const std::string& sgrd_path, const GridFrame& frame) {
  std::ifstream header(sgrd_path);
  if (!header) return absl::NotFoundError(absl::StrCat("cannot read ", sgrd_path));
  std::map<std::string, std::string> keys;
  for (std::string line; std::getline(header, line);) {
    const std::vector<absl::string_view> parts = absl::StrSplit(line, absl::MaxSplits('=', 1));
    if (parts.size() != 2) continue;
    keys[std::string(absl::StripAsciiWhitespace(parts[0]))] =
        std::string(absl::StripAsciiWhitespace(parts[1]));
  }
  int width = 0, height = 0;
  int64_t offset = 0;
  double z_factor = 1, z_offset = 0;
  if (!absl::SimpleAtoi(keys["CELLCOUNT_X"], &width) ||
      !absl::SimpleAtoi(keys["CELLCOUNT_Y"], &height) || width != frame.width ||
      height != frame.height) {
    return absl::InvalidArgumentError(
        absl::StrCat(sgrd_path, ": not a ", frame.width, "x", frame.height, " grid"));
  }
  if (!absl::SimpleAtoi(keys["DATAFILE_OFFSET"], &offset)) offset = 0;
  if (!absl::SimpleAtod(keys["Z_FACTOR"], &z_factor)) z_factor = 1;
  if (!absl::SimpleAtod(keys["Z_OFFSET"], &z_offset)) z_offset = 0;
  const std::vector<std::string> no_data_range = absl::StrSplit(keys["NODATA_VALUE"], ';');
  double no_data_low = kSagaNoData, no_data_high = kSagaNoData;
  if (!no_data_range.empty() && absl::SimpleAtod(no_data_range[0], &no_data_low)) {
    no_data_high = no_data_low;
    if (no_data_range.size() > 1) absl::SimpleAtod(no_data_range[1], &no_data_high);
  }
  const std::string format = keys["DATAFORMAT"];
  if ((format != "FLOAT" && format != "DOUBLE") || keys["BYTEORDER_BIG"] == "TRUE") {
    return absl::UnimplementedError(
        absl::StrCat(sgrd_path, ": only little-endian FLOAT or DOUBLE, got ", format));
  }
  const bool top_to_bottom = keys["TOPTOBOTTOM"] == "TRUE";
  std::ifstream data(sgrd_path.substr(0, sgrd_path.size() - 5) + ".sdat", std::ios::binary);
  data.seekg(offset);
  HeightGrid grid(frame);
  std::vector<double> row_values(width);
  std::vector<float> row_floats(width);
  for (int r = 0; r < height; ++r) {
    if (format == "FLOAT") {
      data.read(reinterpret_cast<char*>(row_floats.data()), width * sizeof(float));
      std::copy(row_floats.begin(), row_floats.end(), row_values.begin());
    } else {
      data.read(reinterpret_cast<char*>(row_values.data()), width * sizeof(double));
    }
    if (!data) return absl::DataLossError(absl::StrCat(sgrd_path, ": short data file"));
    const int row = top_to_bottom ? height - 1 - r : r;
    for (int col = 0; col < width; ++col) {
      const double v = row_values[col];
      const bool no_data = std::isnan(v) || (v >= no_data_low && v <= no_data_high);
      grid.at(col, row) =
          no_data ? HeightGrid::kNoData : static_cast<float>(z_offset + z_factor * v);
    }
  }
  return grid;
}

void PrintRow(const std::string& method, const Floor& floor, const HeightGrid& filled,
              double seconds) {
  const GridFrame& f = filled.frame();
  double sum2 = 0, worst = 0;
  int64_t filled_cells = 0;
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const size_t index = static_cast<size_t>(row) * f.width + col;
      if (!floor.hole[index] || !filled.has(col, row)) continue;
      const double e = filled.at(col, row) - TrueFloor(f.CenterX(col), f.CenterY(row));
      sum2 += e * e;
      worst = std::max(worst, std::abs(e));
      ++filled_cells;
    }
  }
  const double rmse = filled_cells > 0 ? std::sqrt(sum2 / filled_cells) : 0;
  absl::PrintF("| %-28s | %4.0f cm | %9d x %-5d | %10d | %10d | %8.2f | %8.3f | %8.3f |\n", method,
               100 * f.resolution, f.width, f.height, floor.hole_cells, filled_cells, seconds,
               1000 * rmse, 1000 * worst);
  std::fflush(stdout);
}

// The same floor seen by a sparse survey (about 10 mrad): 12 stations on a 10 m lattice each see
// it as one-cell rings from the blind disk's edge at 0.9 m out to 10 m, 10 cm apart there and
// widening to 50 cm, in every direction but where the floor's holes hide it and along a 6 cm break
// east of each station, which opens the gaps between the rings to the border.
Floor MakeRingFloor(double resolution, uint64_t seed) {
  Floor floor = MakeFloor(resolution, seed, 0);
  const GridFrame& frame = floor.holes.frame();
  std::vector<double> radii;
  for (double r = 0.9; r <= 10; r += 0.1 + 0.4 * std::min(1.0, (r - 0.9) / 6)) radii.push_back(r);
  std::vector<bool> seen(frame.cells(), false);
  for (double sx = 5; sx < kFloorWidth; sx += 10) {
    for (double sy = 5; sy < kFloorHeight; sy += 10) {
      for (int row = 0; row < frame.height; ++row) {
        for (int col = 0; col < frame.width; ++col) {
          const double dx = frame.CenterX(col) - sx, dy = frame.CenterY(row) - sy;
          const double d = std::hypot(dx, dy);
          // A 6 cm occlusion break east of each station (a pipe, a cable): it runs through the
          // next station's rings to the border and opens the gaps between them.
          if (d > 10.01 || (dx > 0 && std::abs(dy) < 0.03)) continue;
          const auto ring = std::lower_bound(radii.begin(), radii.end(), d - 0.75 * resolution);
          if (ring != radii.end() && std::abs(*ring - d) < 0.75 * resolution) {
            seen[static_cast<size_t>(row) * frame.width + col] = true;
          }
        }
      }
    }
  }
  floor.hole_cells = 0;
  for (size_t i = 0; i < seen.size(); ++i) {
    const bool hole = floor.hole[i] || !seen[i];
    if (hole) floor.holes.values()[i] = HeightGrid::kNoData;
    floor.hole[i] = hole;
    floor.hole_cells += hole;
  }
  return floor;
}

// Rows for the ring floor: the enclosed rule alone (as before max_gap_width_m), then the default
// narrow-gap rule on the whole grid and block by block as the ground job runs it.
int RingRows(double resolution) {
  const Floor floor = MakeRingFloor(resolution, absl::GetFlag(FLAGS_seed));
  GapFillOptions enclosed_only;
  enclosed_only.max_gap_width_m = 0;
  for (const GapFillOptions& options : {enclosed_only, GapFillOptions{}}) {
    HeightGrid filled = floor.holes;
    absl::StatusOr<GapFillStats> stats = FillGaps(filled, options);
    if (!stats.ok()) {
      absl::FPrintF(stderr, "FillGaps: %s\n", stats.status().ToString());
      return 1;
    }
    PrintRow(options.max_gap_width_m > 0 ? "FillGaps rings, 2 m" : "FillGaps rings, enclosed only",
             floor, filled, stats->seconds);
  }
  const std::string base =
      std::filesystem::temp_directory_path() / absl::StrCat("gap_fill_bench.", getpid());
  absl::StatusOr<std::unique_ptr<GridFile>> out =
      GridFile::Create(base + ".f32", floor.holes.frame());
  absl::StatusOr<std::unique_ptr<ByteGridFile>> provenance =
      ByteGridFile::Create(base + ".u8", floor.holes.frame());
  absl::StatusOr<GapFillStats> stats = out.ok() && provenance.ok()
                                           ? FillGapsTiled(InMemoryGridSource(floor.holes), **out,
                                                           **provenance, TiledGapFillOptions{})
                                           : (out.ok() ? provenance.status() : out.status());
  absl::StatusOr<HeightGrid> tiled =
      stats.ok() ? ReadWindow(**out, 0, 0, floor.holes.width(), floor.holes.height())
                 : stats.status();
  std::filesystem::remove(base + ".f32");
  std::filesystem::remove(base + ".u8");
  if (!tiled.ok()) {
    absl::FPrintF(stderr, "FillGapsTiled: %s\n", tiled.status().ToString());
    return 1;
  }
  absl::FPrintF(stderr,
                "FillGapsTiled rings: %d measured, %d interpolated, %d filled in wide enclosed "
                "gaps, %d empty\n",
                stats->cells_measured, stats->cells_interpolated,
                stats->cells_filled - stats->cells_interpolated, stats->cells_left_empty);
  PrintRow("FillGapsTiled rings, 2 m", floor, *tiled, stats->seconds);
  return 0;
}

int Main() {
  const double resolution = absl::GetFlag(FLAGS_resolution);
  if (!(resolution >= 0.005 && resolution <= 1)) {
    absl::FPrintF(stderr, "--resolution must be in [0.005, 1] m\n");
    return 2;
  }
  if (absl::GetFlag(FLAGS_header)) {
    absl::PrintF("| %-28s | %7s | %17s | %10s | %10s | %8s | %8s | %8s |\n", "method", "cell",
                 "grid", "hole cells", "filled", "time s", "RMSE mm", "max mm");
    absl::PrintF("|%s|%s|%s|%s|%s|%s|%s|%s|\n", std::string(30, '-'), std::string(9, '-'),
                 std::string(19, '-'), std::string(12, '-'), std::string(12, '-'),
                 std::string(10, '-'), std::string(10, '-'), std::string(10, '-'));
  }
  if (absl::GetFlag(FLAGS_pattern) == "rings") return RingRows(resolution);
  if (absl::GetFlag(FLAGS_pattern) != "holes") {
    absl::FPrintF(stderr, "--pattern must be holes or rings\n");
    return 2;
  }
  const Floor floor =
      MakeFloor(resolution, absl::GetFlag(FLAGS_seed), absl::GetFlag(FLAGS_noise_mm));

  const std::string evaluate = absl::GetFlag(FLAGS_evaluate);
  if (!evaluate.empty()) {
    absl::StatusOr<HeightGrid> filled = ReadSagaGrid(evaluate, floor.holes.frame());
    if (!filled.ok()) {
      absl::FPrintF(stderr, "%s\n", filled.status().ToString());
      return 1;
    }
    PrintRow(absl::GetFlag(FLAGS_method), floor, *filled, absl::GetFlag(FLAGS_seconds));
    return 0;
  }

  const std::string out_dir = absl::GetFlag(FLAGS_out_dir);
  if (!out_dir.empty()) {
    if (absl::Status s = WriteSagaGrid(floor.holes, out_dir + "/holes.sgrd"); !s.ok()) {
      absl::FPrintF(stderr, "%s\n", s.ToString());
      return 1;
    }
  }
  HeightGrid filled = floor.holes;
  absl::StatusOr<GapFillStats> stats = FillGaps(filled, GapFillOptions{});
  if (!stats.ok()) {
    absl::FPrintF(stderr, "FillGaps: %s\n", stats.status().ToString());
    return 1;
  }
  absl::FPrintF(stderr,
                "scanforge FillGaps: %d holes found, %d filled, %d cells filled, %d left empty, "
                "at most %d iterations\n",
                stats->holes_found, stats->holes_filled, stats->cells_filled,
                stats->cells_left_empty, stats->max_iterations);
  PrintRow("scanforge FillGaps", floor, filled, stats->seconds);

  // The same floor block by block through a file, as the ground job fills it.
  const std::string tiled_path =
      std::filesystem::temp_directory_path() / absl::StrCat("gap_fill_bench.", getpid(), ".f32");
  absl::StatusOr<std::unique_ptr<GridFile>> tiled_file =
      GridFile::Create(tiled_path, floor.holes.frame());
  absl::StatusOr<std::unique_ptr<ByteGridFile>> provenance_file =
      ByteGridFile::Create(tiled_path + ".u8", floor.holes.frame());
  absl::StatusOr<GapFillStats> tiled_stats =
      tiled_file.ok() && provenance_file.ok()
          ? FillGapsTiled(InMemoryGridSource(floor.holes), **tiled_file, **provenance_file,
                          TiledGapFillOptions{})
          : (tiled_file.ok() ? provenance_file.status() : tiled_file.status());
  absl::StatusOr<HeightGrid> tiled =
      tiled_stats.ok() ? ReadWindow(**tiled_file, 0, 0, floor.holes.width(), floor.holes.height())
                       : tiled_stats.status();
  std::filesystem::remove(tiled_path);
  std::filesystem::remove(tiled_path + ".u8");
  if (!tiled.ok()) {
    absl::FPrintF(stderr, "FillGapsTiled: %s\n", tiled.status().ToString());
    return 1;
  }
  double largest_difference = 0;
  for (size_t i = 0; i < filled.values().size(); ++i) {
    const float a = filled.values()[i], b = tiled->values()[i];
    if (std::isnan(a) != std::isnan(b)) largest_difference = INFINITY;
    if (!std::isnan(a) && !std::isnan(b)) {
      largest_difference = std::max(largest_difference, static_cast<double>(std::abs(a - b)));
    }
  }
  absl::FPrintF(stderr, "scanforge FillGapsTiled: %d cells filled, %.3g mm at most from FillGaps\n",
                tiled_stats->cells_filled, largest_difference * 1e3);
  PrintRow("scanforge FillGapsTiled", floor, *tiled, tiled_stats->seconds);
  if (!out_dir.empty()) {
    if (absl::Status s = WriteSagaGrid(filled, out_dir + "/ours.sgrd"); !s.ok()) {
      absl::FPrintF(stderr, "%s\n", s.ToString());
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  return scanforge::Main();
}
