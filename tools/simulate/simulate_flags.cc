#include "tools/simulate/simulate_flags.h"

#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace scanforge::simulate {
namespace {

absl::Status BadValue(absl::string_view flag, absl::string_view value, absl::string_view want) {
  return absl::InvalidArgumentError(absl::StrCat("--", flag, "=", value, ": expected ", want));
}

absl::StatusOr<double> ParsePositive(absl::string_view flag, absl::string_view value) {
  double out;
  if (!absl::SimpleAtod(value, &out) || !(out > 0)) {
    return BadValue(flag, value, "a number > 0");
  }
  return out;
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

absl::Status Apply(absl::string_view name, absl::string_view value, SimulateFlags* flags) {
  SurveyOptions& survey = flags->survey;
  if (name == "out") {
    if (value.empty()) return BadValue(name, value, "a directory");
    flags->out_dir = std::string(value);
  } else if (name == "format") {
    flags->format = std::string(value);
  } else if (name == "seed") {
    if (!absl::SimpleAtoi(value, &survey.seed)) return BadValue(name, value, "an integer");
  } else if (name == "hall") {
    return ParseHall(value, &survey.scene.hall);
  } else if (name == "stations") {
    return ParseStations(value, &survey.stations);
  } else if (name == "station_spacing") {
    absl::StatusOr<double> v = ParsePositive(name, value);
    if (!v.ok()) return v.status();
    survey.stations.spacing = *v;
  } else if (name == "step_mrad") {
    absl::StatusOr<double> v = ParsePositive(name, value);
    if (!v.ok()) return v.status();
    survey.scanner.step_mrad = *v;
  } else if (name == "threads") {
    if (!absl::SimpleAtoi(value, &survey.threads) || survey.threads < 1) {
      return BadValue(name, value, "an integer >= 1");
    }
  } else if (name == "grid_resolution") {
    absl::StatusOr<double> v = ParsePositive(name, value);
    if (!v.ok()) return v.status();
    flags->ground_truth.grid_resolution = *v;
  } else {
    return absl::InvalidArgumentError(absl::StrCat("unknown flag --", name));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<SimulateFlags> ParseSimulateFlags(int argc, char** argv) {
  SimulateFlags flags;
  for (int i = 1; i < argc; ++i) {
    absl::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h" || arg == "--helpfull") {
      flags.help = true;
      return flags;
    }
    if (!absl::ConsumePrefix(&arg, "--")) {
      return absl::InvalidArgumentError(absl::StrCat("unexpected argument '", arg, "'"));
    }
    std::string name;
    absl::string_view value;
    if (const size_t eq = arg.find('='); eq != absl::string_view::npos) {
      name = std::string(arg.substr(0, eq));
      value = arg.substr(eq + 1);
    } else if (i + 1 < argc) {
      name = std::string(arg);
      value = argv[++i];
    } else {
      return absl::InvalidArgumentError(absl::StrCat("--", arg, " needs a value"));
    }
    for (char& c : name) {
      if (c == '-') c = '_';
    }
    if (absl::Status status = Apply(name, value, &flags); !status.ok()) return status;
  }
  if (flags.out_dir.empty()) return absl::InvalidArgumentError("--out DIR is required");
  return flags;
}

std::string SimulateUsage(absl::string_view program) {
  return absl::StrCat(
      program,
      ": simulates a terrestrial laser scanner survey of a procedural warehouse, with ground "
      "truth.\n\nUsage: ",
      program,
      " --out DIR [flags]\n\n"
      "  --out DIR              output directory (created)\n"
      "  --seed N               scene, stations and noise (default 1)\n"
      "  --hall LxW[xH]         hall size in metres (default 60x40x10)\n"
      "  --stations S           auto (a grid, see --station_spacing), a count N, or "
      "\"x,y;x,y;...\"\n"
      "  --station_spacing M    grid pitch of automatic stations (default 10)\n"
      "  --step_mrad F          angular step (default 1.2, a real survey; 10-20 is quick)\n"
      "  --format F             points file: e57 (default), ptx, las, ply, pcd, xyz, sfb, none\n"
      "  --threads N            ray-casting threads (default 2)\n"
      "  --grid_resolution M    true floor height grid cell (default 0.01)\n\n"
      "Writes points.<format>, labels.bin, floor_height.f32 + .json, floor_plan.json, "
      "survey.json;\n"
      "tools/simulate/README.md describes them. Progress goes to stderr.\n");
}

}  // namespace scanforge::simulate
