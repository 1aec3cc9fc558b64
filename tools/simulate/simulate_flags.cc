#include "tools/simulate/simulate_flags.h"

#include <limits>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "tools/simulate/layouts.h"

namespace scanforge::simulate {
namespace {

using cli::FlagSet;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

absl::Status BadValue(absl::string_view flag, absl::string_view value, absl::string_view want) {
  return absl::InvalidArgumentError(absl::StrCat("--", flag, "=", value, ": expected ", want));
}

// A number in the flag's own unit, stored as `*target = value * scale` (millimetres as metres,
// ppm as a fraction). `positive`: > lo rather than >= lo.
struct Range {
  double lo = 0;
  double hi = kInfinity;
  bool positive = false;
};

void AddNumber(FlagSet& set, absl::string_view name, double* target, double scale, Range range,
               absl::string_view doc) {
  const std::string flag(name);
  set.Add(name,
          FlagSet::Custom{
              .value_name = "X",
              .default_text = absl::StrCat(*target / scale),
              .set = [=](absl::string_view value) -> absl::Status {
                double parsed;
                if (!absl::SimpleAtod(value, &parsed) ||
                    !(range.positive ? parsed > range.lo : parsed >= range.lo) ||
                    !(parsed <= range.hi)) {
                  return BadValue(
                      flag, value,
                      range.hi == kInfinity
                          ? absl::StrCat("a number ", range.positive ? ">" : ">=", " ", range.lo)
                          : absl::StrCat("a number in [", range.lo, ", ", range.hi, "]"));
                }
                *target = parsed * scale;
                return absl::OkStatus();
              }},
          doc);
}

void AddCount(FlagSet& set, absl::string_view name, int* target, int lo, absl::string_view doc) {
  const std::string flag(name);
  set.Add(name,
          FlagSet::Custom{.value_name = "N",
                          .default_text = absl::StrCat(*target),
                          .set = [=](absl::string_view value) -> absl::Status {
                            int parsed;
                            if (!absl::SimpleAtoi(value, &parsed) || parsed < lo) {
                              return BadValue(flag, value, absl::StrCat("an integer >= ", lo));
                            }
                            *target = parsed;
                            return absl::OkStatus();
                          }},
          doc);
}

absl::Status ParseHall(absl::string_view value, HallOptions* hall) {
  const std::vector<absl::string_view> parts = absl::StrSplit(value, 'x');
  double size[3] = {0, 0, hall->height};
  if (parts.size() < 2 || parts.size() > 3) return BadValue("hall", value, "LENGTHxWIDTH[xHEIGHT]");
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!absl::SimpleAtod(parts[i], &size[i]) || !(size[i] > 0)) {
      return BadValue("hall", value, "LENGTHxWIDTH[xHEIGHT] in metres");
    }
  }
  hall->length = size[0];
  hall->width = size[1];
  hall->height = size[2];
  return absl::OkStatus();
}

absl::Status ParseStations(absl::string_view value, StationOptions* stations) {
  stations->count = 0;
  stations->positions.clear();
  if (value == "auto") return absl::OkStatus();
  int count;
  if (absl::SimpleAtoi(value, &count)) {
    if (count <= 0) return BadValue("stations", value, "a count > 0");
    stations->count = count;
    return absl::OkStatus();
  }
  for (absl::string_view station : absl::StrSplit(value, ';', absl::SkipWhitespace())) {
    const std::vector<absl::string_view> xy = absl::StrSplit(station, ',');
    double x, y;
    if (xy.size() != 2 || !absl::SimpleAtod(xy[0], &x) || !absl::SimpleAtod(xy[1], &y)) {
      return BadValue("stations", value, "auto, a count, or \"x,y;x,y;...\"");
    }
    stations->positions.emplace_back(x, y);
  }
  if (stations->positions.empty()) return BadValue("stations", value, "at least one station");
  return absl::OkStatus();
}

// One step for every scan, or a list cycled over the stations (mixed resolutions).
absl::Status ParseSteps(absl::string_view value, SurveyOptions* survey) {
  std::vector<double> steps;
  for (absl::string_view item : absl::StrSplit(value, ',')) {
    double step;
    if (!absl::SimpleAtod(item, &step) || !(step > 0)) {
      return BadValue("step_mrad", value, "a step > 0, or a list of them: 2.5,10");
    }
    steps.push_back(step);
  }
  survey->scanner.step_mrad = steps.front();
  survey->station_steps_mrad = steps.size() > 1 ? steps : std::vector<double>();
  return absl::OkStatus();
}

}  // namespace

FlagSet SimulateFlagSet(absl::string_view program, SimulateFlags* flags) {
  SurveyOptions& survey = flags->survey;
  ScannerOptions& scanner = survey.scanner;
  FloorOptions& floor = survey.scene.floor;
  FlagSet set({.name = std::string(program),
               .summary = "simulates a terrestrial laser scanner survey of a procedural "
                          "warehouse, with ground truth.",
               .usage = "--out=DIR [flags]",
               .details = "Writes points.<format>, labels.bin, floor_height.f32 + .json, "
                          "floor_plan.json and survey.json; tools/simulate/README.md describes "
                          "them. Progress goes to stderr.",
               .example = absl::StrCat(program,
                                       " --out=/tmp/survey --hall=30x20 --step_mrad=10 "
                                       "--mixed_pixels=0.02 --tilt_deg=0.02")});
  set.Add("out",
          FlagSet::Custom{.value_name = "DIR",
                          .set = [flags](absl::string_view value) -> absl::Status {
                            if (value.empty()) return BadValue("out", value, "a directory");
                            flags->out_dir = std::string(value);
                            return absl::OkStatus();
                          }},
          "Output directory (created).");
  set.Add("format", &flags->format,
          "Points file: e57, ptx, las, ply, pcd, xyz, sfb (the simulator's own) or none.");
  set.Add("threads",
          FlagSet::Custom{.value_name = "N",
                          .default_text = absl::StrCat(survey.threads),
                          .set = [&survey](absl::string_view value) -> absl::Status {
                            if (!absl::SimpleAtoi(value, &survey.threads) || survey.threads < 1) {
                              return BadValue("threads", value, "an integer >= 1");
                            }
                            return absl::OkStatus();
                          }},
          "Ray-casting threads.");
  AddNumber(set, "grid_resolution", &flags->ground_truth.grid_resolution, 1, {.positive = true},
            "True floor height grid cell, m.");

  set.Group("Scene");
  set.Add("seed",
          FlagSet::Custom{.value_name = "N",
                          .default_text = absl::StrCat(survey.seed),
                          .set = [&survey](absl::string_view value) -> absl::Status {
                            if (!absl::SimpleAtoi(value, &survey.seed)) {
                              return BadValue("seed", value, "an integer");
                            }
                            return absl::OkStatus();
                          }},
          "Drives the scene, the stations, the noise and the artefacts.");
  set.Add("hall",
          FlagSet::Custom{
              .value_name = "LxW[xH]",
              .default_text = "60x40x10",
              .set = [&survey](
                         absl::string_view value) { return ParseHall(value, &survey.scene.hall); }},
          "Hall size in metres.");
  set.Add("layout",
          FlagSet::Custom{.value_name = "NAME",
                          .default_text = "warehouse",
                          .set = [&survey](absl::string_view value) -> absl::Status {
                            absl::StatusOr<Layout> layout = ParseLayout(value);
                            if (!layout.ok()) return BadValue("layout", value, LayoutNames());
                            ApplyLayout(*layout, &survey.scene);
                            return absl::OkStatus();
                          }},
          absl::StrCat("Floor plan: ", LayoutNames(), "."));
  AddNumber(set, "ramp_slope", &floor.ramp_slope, 1, {.positive = true},
            "Forklift ramp slope (0.15: 15 %).");
  AddNumber(set, "ramp_rise", &floor.ramp_rise, 1, {}, "Forklift ramp rise, m (0: no ramp).");
  AddNumber(set, "pit_depth", &floor.pit_depth, 1, {},
            "Dock pit depth, m (0: no pit; 0.5 is a dock leveller's).");
  AddNumber(set, "pit_side_run", &floor.pit_side_run, 1, {.positive = true},
            "Horizontal run of the dock pit's sides, m: 0.01 is vertical, 0.5 sloped.");

  set.Group("Stations");
  set.Add("stations",
          FlagSet::Custom{.value_name = "S",
                          .default_text = "auto",
                          .set =
                              [&survey](absl::string_view value) {
                                return ParseStations(value, &survey.stations);
                              }},
          "auto (a grid, see --station_spacing), a count N, or \"x,y;x,y;...\".");
  AddNumber(set, "station_spacing", &survey.stations.spacing, 1, {.positive = true},
            "Grid pitch of automatic stations, m.");
  AddCount(set, "mezzanine_stations", &survey.stations.mezzanine_count, 0,
           "Extra stations on the mezzanine deck, the tripod on the deck.");

  set.Group("Scanner");
  set.Add("step_mrad",
          FlagSet::Custom{
              .value_name = "X[,X...]",
              .default_text = absl::StrCat(scanner.step_mrad),
              .set = [&survey](absl::string_view value) { return ParseSteps(value, &survey); }},
          "Angular step, mrad (1.2 is a real survey, 10-20 quick); a list is cycled over the "
          "stations, for mixed resolutions.");
  AddNumber(set, "range_noise_mm", &scanner.range_noise, 1e-3, {},
            "Range noise sigma, mm, plus --range_noise_ppm of the range.");
  AddNumber(set, "range_noise_ppm", &scanner.range_noise_per_m, 1e-6, {},
            "Range noise sigma per range, ppm.");
  AddNumber(set, "mixed_pixels", &scanner.mixed_pixel_fraction, 1, {.hi = 1},
            "Fraction of the rays drawn for a mixed pixel; those at an edge (another surface a "
            "grid step beside) return a blend of the two, the others a plain return.");
  AddNumber(set, "outliers", &scanner.outlier_fraction, 1, {.hi = 1},
            "Fraction of rays returning at a random range.");
  AddNumber(set, "tilt_deg", &scanner.max_tilt_deg, 1, {.hi = 5},
            "Largest residual tilt of a scan, degrees; the written pose stays level.");
  AddNumber(set, "registration_mm", &survey.max_registration_shift, 1e-3, {},
            "Largest registration shift of a scan's written pose, mm.");
  AddNumber(set, "registration_deg", &survey.max_registration_turn_deg, 1, {},
            "Largest registration turn of a scan's written pose, degrees.");
  return set;
}

absl::Status CheckSimulateCommandLine(const std::vector<std::string>& args,
                                      const SimulateFlags& flags) {
  if (!args.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("takes no arguments, got '", absl::StrJoin(args, " "), "'"));
  }
  if (flags.out_dir.empty()) return absl::InvalidArgumentError("--out=DIR is required");
  return absl::OkStatus();
}

}  // namespace scanforge::simulate
