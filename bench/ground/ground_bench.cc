// Ground segmentation benchmark (bench/ground/README.md): simulates warehouse surveys of growing
// size, tiles them into a local store and runs the ground segmentation on them, printing per scene
// the input points, the throughput of each phase, the peak memory and the quality against the
// simulator's labels. Prints figures; asserts nothing about them.
//
//   ground_bench [--scenes=10M;100M;series] [--tile_cache_mib=768] [--series_tile_cache_mib=128]
//                [--threads=2] [--seed=1] [--bench_dir=DIR] [--in_process]
//
// Each scene runs in a forked child process, so that its peak RSS (the child's ru_maxrss) is its
// own and not the largest of the scenes before it.

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "absl/strings/strip.h"
#include "common/util/flags.h"
#include "services/ground/candidate_cache.h"
#include "services/ground/ground_options.h"
#include "services/ground/ground_segmentation.h"
#include "tools/evaluate/ground_quality.h"
#include "tools/simulate/labels.h"
#include "tools/simulate/survey.h"

ABSL_FLAG(std::string, scenes, "10M;100M;series",
          "Semicolon-separated scenes: 10M (16 x 12 m hall, 7 m station grid, 2.5 mrad: about "
          "10.6 M points), 100M (21 x 21 m, 7 m grid, 1.2 mrad: about 103 M points), scans4, "
          "scans8, scans15, scans24, scans48 (14 x 14, 28 x 14, 28 x 28, 42 x 28, 56 x 42 m at 2.5 "
          "mrad: a hall "
          "that grows with the stations at a constant 49 m2 per station), series (= scans4; "
          "scans8; scans15), or a custom LENGTHxWIDTH@STEP_MRAD[/SPACING_M], e.g. 20x14@1.2/7.");
ABSL_FLAG(int64_t, tile_cache_mib, 768,
          "GroundOptions::tile_cache_bytes (MiB) for the 10M, 100M and custom scenes.");
ABSL_FLAG(int64_t, series_tile_cache_mib, 128,
          "GroundOptions::tile_cache_bytes (MiB) for the scansN scenes (the memory series).");
ABSL_FLAG(int32_t, threads, 2, "Ray-casting threads of the simulator and GroundOptions::threads.");
ABSL_FLAG(bool, derive_lengths, true,
          "Voxel, radii and grid from the survey's spacing, as the ground job's defaults do "
          "(false: the thesis's 5 mm / 5 cm / 1 cm).");
ABSL_FLAG(uint64_t, seed, 1, "Simulator seed (the same seed gives the same survey).");
ABSL_FLAG(std::string, bench_dir, "",
          "Where each scene's store and scratch go, one subdirectory per scene (replaced if "
          "present, removed afterwards). Empty: a fresh directory under the system temp dir.");
ABSL_FLAG(bool, in_process, false,
          "Run the scenes in this process instead of one forked child each (peak RSS then only "
          "grows from scene to scene).");

namespace scanforge {
namespace {

using SteadyClock = std::chrono::steady_clock;

double Seconds(SteadyClock::time_point begin, SteadyClock::time_point end) {
  return std::chrono::duration<double>(end - begin).count();
}

struct Scene {
  std::string name;
  double length = 0, width = 0;  // hall, m
  double step_mrad = 0;
  double spacing = 7;  // station grid, m
  int64_t cache_mib = 0;
};

absl::StatusOr<Scene> ParseCustomScene(absl::string_view spec, int64_t cache_mib) {
  Scene scene;
  scene.name = std::string(spec);
  scene.cache_mib = cache_mib;
  std::vector<absl::string_view> at = absl::StrSplit(spec, '@');
  if (at.size() != 2) return absl::InvalidArgumentError(absl::StrCat("bad scene '", spec, "'"));
  std::vector<absl::string_view> hall = absl::StrSplit(at[0], 'x');
  std::vector<absl::string_view> step = absl::StrSplit(at[1], '/');
  if (hall.size() != 2 || step.size() > 2 || !absl::SimpleAtod(hall[0], &scene.length) ||
      !absl::SimpleAtod(hall[1], &scene.width) || !absl::SimpleAtod(step[0], &scene.step_mrad) ||
      (step.size() == 2 && !absl::SimpleAtod(step[1], &scene.spacing)) || scene.length <= 0 ||
      scene.width <= 0 || scene.step_mrad <= 0 || scene.spacing <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("bad scene '", spec, "': want LENGTHxWIDTH@STEP_MRAD[/SPACING_M]"));
  }
  return scene;
}

absl::StatusOr<std::vector<Scene>> ParseScenes(absl::string_view list) {
  const int64_t cache = absl::GetFlag(FLAGS_tile_cache_mib);
  const int64_t series_cache = absl::GetFlag(FLAGS_series_tile_cache_mib);
  std::vector<Scene> scenes;
  for (absl::string_view name : absl::StrSplit(list, ';', absl::SkipWhitespace())) {
    name = absl::StripAsciiWhitespace(name);
    if (name == "10M") {
      scenes.push_back({"10M", 16, 12, 2.5, 7, cache});
    } else if (name == "100M") {
      scenes.push_back({"100M", 21, 21, 1.2, 7, cache});
    } else if (name == "series") {
      scenes.push_back({"scans4", 14, 14, 2.5, 7, series_cache});
      scenes.push_back({"scans8", 28, 14, 2.5, 7, series_cache});
      scenes.push_back({"scans15", 28, 28, 2.5, 7, series_cache});
    } else if (name == "scans4") {
      scenes.push_back({"scans4", 14, 14, 2.5, 7, series_cache});
    } else if (name == "scans8") {
      scenes.push_back({"scans8", 28, 14, 2.5, 7, series_cache});
    } else if (name == "scans15") {
      scenes.push_back({"scans15", 28, 28, 2.5, 7, series_cache});
    } else if (name == "scans24") {
      scenes.push_back({"scans24", 42, 28, 2.5, 7, series_cache});
    } else if (name == "scans48") {
      scenes.push_back({"scans48", 56, 42, 2.5, 7, series_cache});
    } else {
      absl::StatusOr<Scene> custom = ParseCustomScene(name, cache);
      if (!custom.ok()) return custom.status();
      scenes.push_back(*std::move(custom));
    }
  }
  if (scenes.empty()) return absl::InvalidArgumentError("--scenes is empty");
  return scenes;
}

// What a scene run hands back to the parent through a pipe: plain data only.
struct Scores {
  double precision = 0, recall = 0, f1 = 0, accuracy = 0;
  uint64_t true_positive = 0, false_positive = 0, false_negative = 0;
  char lost[160] = {};  // Confusion::LostSummary

  void Set(const Confusion& c) {
    precision = c.precision();
    recall = c.recall();
    f1 = c.f1();
    accuracy = c.accuracy();
    true_positive = c.true_positive;
    false_positive = c.false_positive;
    false_negative = c.false_negative;
    const std::string summary = c.LostSummary();
    std::snprintf(lost, sizeof(lost), "%s", summary.c_str());
  }
};

struct PhaseFigures {
  char name[40] = {};
  uint64_t points_in = 0, points_out = 0;
  double seconds = 0;
  CandidateCache::Traffic cache{};
};

struct SceneFigures {
  bool ok = false;
  char error[200] = {};
  int scans = 0;
  uint64_t points = 0;
  double ingest_seconds = 0, segment_seconds = 0, classify_seconds = 0;
  int phase_count = 0;
  std::array<PhaseFigures, 12> phases{};
  int64_t store_bytes = 0;
  int64_t ingest_peak_kib = -1;    // VmHWM when the last scan was simulated
  int64_t segment_peak_kib = -1;   // VmHWM after clear_refs, at the end: segment + classify
  int64_t total_peak_kib = -1;     // ru_maxrss of the child (or of this process)
  double segment_cpu_seconds = 0;  // this process, from the last scan to the end
  double other_cores = 0;          // other processes' average cores over the whole scene
  // Against the labels as they are (strict) and with points within kSurfaceTolerance of the
  // true floor taken for floor (tolerant; GroundQuality::tolerant).
  Scores strict, tolerant;
  int64_t grid_cells = 0;
  double grid_rms = 0, grid_p99 = 0, grid_max = 0;
};

double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

// CPU seconds every process on the machine has used (user + nice + system + irq), /proc/stat.
double MachineBusySeconds() {
  std::ifstream in("/proc/stat");
  std::string name;
  double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0;
  if (!(in >> name >> user >> nice >> system >> idle >> iowait >> irq >> softirq) ||
      name != "cpu") {
    return 0;
  }
  return (user + nice + system + irq + softirq) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// A "Key:   N kB" line of /proc/self/status, or -1.
int64_t ProcStatusKib(absl::string_view key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    absl::string_view rest = line;
    if (!absl::ConsumePrefix(&rest, key) || !absl::ConsumePrefix(&rest, ":")) continue;
    rest = absl::StripAsciiWhitespace(rest);
    absl::ConsumeSuffix(&rest, "kB");
    int64_t kib = -1;
    if (!absl::SimpleAtoi(absl::StripAsciiWhitespace(rest), &kib)) return -1;
    return kib;
  }
  return -1;
}

// Resets VmHWM to the current RSS (Linux >= 4.0); false where that is not allowed.
bool ResetPeakRss() {
  const int fd = open("/proc/self/clear_refs", O_WRONLY);
  if (fd < 0) return false;
  const bool ok = write(fd, "5", 1) == 1;
  close(fd);
  return ok;
}

int64_t DirectoryBytes(const std::string& dir) {
  int64_t bytes = 0;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code size_ec;
    if (it->is_regular_file(size_ec)) {
      const auto size = it->file_size(size_ec);
      if (!size_ec) bytes += static_cast<int64_t>(size);
    }
  }
  return bytes;
}

void SetError(SceneFigures& figures, absl::string_view message) {
  const size_t n = std::min(message.size(), sizeof(figures.error) - 1);
  std::memcpy(figures.error, message.data(), n);
  figures.error[n] = '\0';
}

double Mib(int64_t kib) { return static_cast<double>(kib) / 1024.0; }

std::string MibOrNa(int64_t kib) {
  return kib < 0 ? std::string("n/a") : absl::StrFormat("%.0f", Mib(kib));
}

// Simulates, ingests, segments and scores one scene in this process; prints its report.
SceneFigures RunScene(const Scene& scene, const std::string& dir) {
  SceneFigures figures;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  const double busy_start = MachineBusySeconds();
  const double cpu_start = ProcessCpuSeconds();
  const auto wall_start = SteadyClock::now();

  simulate::SurveyOptions options = QualityScene(scene.length, scene.width, scene.step_mrad);
  options.stations.spacing = scene.spacing;
  options.seed = absl::GetFlag(FLAGS_seed);
  options.threads = absl::GetFlag(FLAGS_threads);
  bool peak_reset = false;
  double cpu_at_switch = 0;
  options.on_scan = [&](const simulate::ScanReport& report) {
    std::fprintf(stderr, "  [%s] scan %d/%d: %lld points, %.1f s\n", scene.name.c_str(),
                 report.index + 1, report.count, static_cast<long long>(report.stats.points),
                 report.seconds);
    if (report.index + 1 == report.count) {
      // The simulation is over (the store's last flush and commit follow): what comes after is
      // the segmentation's.
      figures.ingest_peak_kib = ProcStatusKib("VmHWM");
      peak_reset = ResetPeakRss();
      cpu_at_switch = ProcessCpuSeconds();
    }
  };

  GroundOptions ground;
  ground.threads = absl::GetFlag(FLAGS_threads);
  ground.tile_cache_bytes = scene.cache_mib << 20;

  absl::StatusOr<GroundQuality> quality =
      EvaluateGround(options, ground, dir, false, absl::GetFlag(FLAGS_derive_lengths));
  if (!quality.ok()) {
    SetError(figures, quality.status().ToString());
    std::filesystem::remove_all(dir, ec);
    return figures;
  }
  if (peak_reset) figures.segment_peak_kib = ProcStatusKib("VmHWM");
  figures.segment_cpu_seconds = ProcessCpuSeconds() - cpu_at_switch;
  figures.store_bytes = DirectoryBytes(dir + "/db");
  std::filesystem::remove_all(dir, ec);
  const double wall = Seconds(wall_start, SteadyClock::now());
  figures.other_cores =
      std::max(0.0, MachineBusySeconds() - busy_start - (ProcessCpuSeconds() - cpu_start)) /
      std::max(wall, 1e-9);

  const Confusion& c = quality->confusion;
  figures.ok = true;
  figures.scans = static_cast<int>(quality->survey->stations.size());
  figures.points = c.total();
  figures.ingest_seconds = quality->ingest_seconds;
  figures.segment_seconds = quality->segment_seconds;
  figures.classify_seconds = quality->classify_seconds;
  for (const GroundPhase& phase : quality->result.phases) {
    if (figures.phase_count == static_cast<int>(figures.phases.size())) break;
    PhaseFigures& out = figures.phases[figures.phase_count++];
    const size_t n = std::min(phase.name.size(), sizeof(out.name) - 1);
    std::memcpy(out.name, phase.name.data(), n);
    out.points_in = phase.points_in;
    out.points_out = phase.points_out;
    out.seconds = phase.seconds;
    out.cache = phase.cache;
  }
  figures.strict.Set(c);
  figures.tolerant.Set(quality->tolerant);
  figures.grid_cells = quality->grid.cells;
  figures.grid_rms = quality->grid.rms;
  figures.grid_p99 = quality->grid.p99;
  figures.grid_max = quality->grid.max;
  for (const std::string& warning : quality->result.warnings) {
    std::printf("  warning: %s\n", warning.c_str());
  }
  return figures;
}

void PrintScores(const char* name, const Scores& s) {
  std::printf(
      "quality, %s: precision %.5f recall %.5f F1 %.5f accuracy %.5f (TP %llu FP %llu FN "
      "%llu)\n",
      name, s.precision, s.recall, s.f1, s.accuracy,
      static_cast<unsigned long long>(s.true_positive),
      static_cast<unsigned long long>(s.false_positive),
      static_cast<unsigned long long>(s.false_negative));
  std::printf("  %s\n", s.lost);
}

void PrintScene(const Scene& scene, const SceneFigures& f) {
  std::printf("\n== %s: hall %g x %g m, %g m station grid, %g mrad, tile cache %lld MiB\n",
              scene.name.c_str(), scene.length, scene.width, scene.spacing, scene.step_mrad,
              static_cast<long long>(scene.cache_mib));
  if (!f.ok) {
    std::printf("  FAILED: %s\n", f.error);
    return;
  }
  const double points = static_cast<double>(f.points);
  std::printf(
      "input: %d scans, %llu points; simulate + tile into RocksDB %.1f s (%.2f M points/s)"
      ", store %.0f MiB (%.1f B/point)\n",
      f.scans, static_cast<unsigned long long>(f.points), f.ingest_seconds,
      points / std::max(f.ingest_seconds, 1e-9) / 1e6,
      static_cast<double>(f.store_bytes) / (1 << 20),
      static_cast<double>(f.store_bytes) / std::max(points, 1.0));
  // loads / MiB read / MiB written: the candidate cache's scratch traffic (GroundPhase::cache).
  std::printf("  %-26s %14s %14s %9s %12s %7s %9s %9s\n", "phase", "points in", "points out",
              "seconds", "M in/s", "loads", "MiB read", "MiB wrtn");
  for (int i = 0; i < f.phase_count; ++i) {
    const PhaseFigures& p = f.phases[i];
    std::printf("  %-26s %14llu %14llu %9.2f %12.2f %7lld %9.1f %9.1f\n", p.name,
                static_cast<unsigned long long>(p.points_in),
                static_cast<unsigned long long>(p.points_out), p.seconds,
                static_cast<double>(p.points_in) / std::max(p.seconds, 1e-9) / 1e6,
                static_cast<long long>(p.cache.loads),
                static_cast<double>(p.cache.bytes_loaded) / (1 << 20),
                static_cast<double>(p.cache.bytes_stored) / (1 << 20));
  }
  const double end_to_end = f.segment_seconds + f.classify_seconds;
  std::printf("  %-26s %14llu %14s %9.2f %12.2f\n", "segment (Run, phases 1-6)",
              static_cast<unsigned long long>(f.points), "", f.segment_seconds,
              points / std::max(f.segment_seconds, 1e-9) / 1e6);
  std::printf("  %-26s %14llu %14s %9.2f %12.2f\n", "classify (every point)",
              static_cast<unsigned long long>(f.points), "", f.classify_seconds,
              points / std::max(f.classify_seconds, 1e-9) / 1e6);
  std::printf("  %-26s %14llu %14s %9.2f %12.2f\n", "end to end (from the tiles)",
              static_cast<unsigned long long>(f.points), "", end_to_end,
              points / std::max(end_to_end, 1e-9) / 1e6);
  std::printf(
      "peak RSS: %s MiB over the scene; %s MiB to the end of the simulation; %s MiB from "
      "there to the end (store flush, segment, classify)\n",
      MibOrNa(f.total_peak_kib).c_str(), MibOrNa(f.ingest_peak_kib).c_str(),
      MibOrNa(f.segment_peak_kib).c_str());
  std::printf(
      "cpu: %.2f cores on average while segmenting and classifying; other processes "
      "%.2f cores over the scene\n",
      f.segment_cpu_seconds / std::max(end_to_end, 1e-9), f.other_cores);
  PrintScores("strict labels", f.strict);
  PrintScores("tolerant (2 mm)", f.tolerant);
  std::printf(
      "grid error (|grid - true floor|, %lld cells): rms %.2f mm, p99 %.2f mm, max %.2f "
      "mm\n",
      static_cast<long long>(f.grid_cells), f.grid_rms * 1e3, f.grid_p99 * 1e3, f.grid_max * 1e3);
  std::fflush(stdout);
}

// Runs the scene in a forked child and takes its figures back through a pipe; the child's
// ru_maxrss is the scene's peak RSS.
SceneFigures RunSceneInChild(const Scene& scene, const std::string& dir) {
  SceneFigures figures;
  int fds[2];
  if (pipe(fds) != 0) {
    SetError(figures, absl::StrCat("pipe: ", std::strerror(errno)));
    return figures;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) {
    SetError(figures, absl::StrCat("fork: ", std::strerror(errno)));
    close(fds[0]);
    close(fds[1]);
    return figures;
  }
  if (pid == 0) {
    close(fds[0]);
    SceneFigures child = RunScene(scene, dir);
    const char* data = reinterpret_cast<const char*>(&child);
    size_t left = sizeof(child);
    while (left > 0) {
      const ssize_t n = write(fds[1], data, left);
      if (n <= 0) break;
      data += n;
      left -= static_cast<size_t>(n);
    }
    close(fds[1]);
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(0);
  }
  close(fds[1]);
  char* data = reinterpret_cast<char*>(&figures);
  size_t got = 0;
  while (got < sizeof(figures)) {
    const ssize_t n = read(fds[0], data + got, sizeof(figures) - got);
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  close(fds[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (got != sizeof(figures)) {
    figures = SceneFigures();
    SetError(figures, absl::StrFormat("the scene's process ended without figures (wait status "
                                      "%d)",
                                      status));
  }
  figures.total_peak_kib = usage.ru_maxrss;
  return figures;
}

int Main(int argc, char** argv) {
  ParseFlags(argc, argv,
             "Benchmarks the ground segmentation on simulated warehouse surveys: throughput per "
             "phase, peak memory and quality per scene.\nUsage: ground_bench "
             "[--scenes=10M;100M;series] [--tile_cache_mib=768] [--bench_dir=DIR]",
             {"bench/ground/"});
  absl::StatusOr<std::vector<Scene>> scenes = ParseScenes(absl::GetFlag(FLAGS_scenes));
  if (!scenes.ok()) {
    std::fprintf(stderr, "%s\n", scenes.status().ToString().c_str());
    return 2;
  }
  if (absl::GetFlag(FLAGS_threads) < 1 || absl::GetFlag(FLAGS_tile_cache_mib) < 1 ||
      absl::GetFlag(FLAGS_series_tile_cache_mib) < 1) {
    std::fprintf(stderr, "--threads and the tile cache sizes must be at least 1\n");
    return 2;
  }
  std::string root = absl::GetFlag(FLAGS_bench_dir);
  const bool temporary = root.empty();
  if (temporary) {
    root = (std::filesystem::temp_directory_path() /
            absl::StrCat("ground_bench.", static_cast<long long>(getpid())))
               .string();
  }
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  if (ec) {
    std::fprintf(stderr, "cannot create %s: %s\n", root.c_str(), ec.message().c_str());
    return 1;
  }
  std::printf("ground_bench: %zu scene(s), seed %llu, %d threads, %s; work in %s\n", scenes->size(),
              static_cast<unsigned long long>(absl::GetFlag(FLAGS_seed)),
              absl::GetFlag(FLAGS_threads),
              absl::GetFlag(FLAGS_in_process) ? "in this process" : "one child process a scene",
              root.c_str());

  std::vector<SceneFigures> all;
  bool failed = false;
  for (const Scene& scene : *scenes) {
    const std::string dir = root + "/" + scene.name;
    SceneFigures figures;
    if (absl::GetFlag(FLAGS_in_process)) {
      figures = RunScene(scene, dir);
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      figures.total_peak_kib = usage.ru_maxrss;
    } else {
      figures = RunSceneInChild(scene, dir);
    }
    failed |= !figures.ok;
    PrintScene(scene, figures);
    all.push_back(figures);
  }
  if (temporary) std::filesystem::remove_all(root, ec);

  std::printf(
      "\nsummary (seconds; M points/s end to end = points / (segment + classify); peak "
      "RSS in MiB)\n");
  std::printf("%-10s %6s %12s %8s %8s %8s %8s %8s %7s %7s %7s %8s %8s %8s %8s %8s\n", "scene",
              "scans", "points", "cache", "ingest", "segment", "classify", "Mpts/s", "s/scan",
              "RSS", "RSSseg", "prec", "recall", "F1", "F1 tol", "rms mm");
  for (size_t i = 0; i < all.size(); ++i) {
    const SceneFigures& f = all[i];
    const Scene& scene = (*scenes)[i];
    if (!f.ok) {
      std::printf("%-10s FAILED\n", scene.name.c_str());
      continue;
    }
    const double end_to_end = f.segment_seconds + f.classify_seconds;
    std::printf(
        "%-10s %6d %12llu %8lld %8.1f %8.1f %8.1f %8.2f %7.1f %7s %7s %8.5f %8.5f %8.5f %8.5f "
        "%8.2f\n",
        scene.name.c_str(), f.scans, static_cast<unsigned long long>(f.points),
        static_cast<long long>(scene.cache_mib), f.ingest_seconds, f.segment_seconds,
        f.classify_seconds, static_cast<double>(f.points) / std::max(end_to_end, 1e-9) / 1e6,
        end_to_end / std::max(f.scans, 1), MibOrNa(f.total_peak_kib).c_str(),
        MibOrNa(f.segment_peak_kib).c_str(), f.strict.precision, f.strict.recall, f.strict.f1,
        f.tolerant.f1, f.grid_rms * 1e3);
  }
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) { return scanforge::Main(argc, argv); }
