// PMF comparison (bench/ground/README.md, thesis Table 3.2): simulates a warehouse survey,
// writes it as a PCD (world frame, float32 x y z) with each point's label kept aside, runs PCL's
// progressive morphological filter (the Debian tool pcl_progressive_morphological_filter) on it,
// approximate on every point and exact on voxel-subsampled copies, reads the ground cloud it
// writes back, matches its points to the input by their float32 bit patterns and scores them
// against the labels; then runs our segmentation (EvaluateGround) on the same scene and seed and
// prints both side by side. Prints figures; asserts nothing about them.
//
//   pmf_compare [--hall=16x12] [--spacing=7] [--step_mrad=2.5] [--exact_voxels_mm=200,100,50]
//               [--timeout_s=300] [--work_dir=DIR] [--keep_files]

#include <signal.h>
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
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "absl/strings/strip.h"
#include "common/formats/registry.h"
#include "common/points/point_block.h"
#include "common/util/flags.h"
#include "services/ground/ground_options.h"
#include "services/ground/ground_segmentation.h"
#include "tools/evaluate/ground_quality.h"
#include "tools/simulate/labels.h"
#include "tools/simulate/layouts.h"
#include "tools/simulate/scan_sink.h"
#include "tools/simulate/survey.h"

ABSL_FLAG(std::string, hall, "16x12", "Hall LENGTHxWIDTH in metres (QualityScene).");
ABSL_FLAG(double, spacing, 7, "Station grid spacing, m.");
ABSL_FLAG(double, step_mrad, 2.5, "Scanner angular step, mrad (1.2 is the survey resolution).");
ABSL_FLAG(uint64_t, seed, 1, "Simulator seed; ours and PMF see the same survey.");
ABSL_FLAG(int32_t, threads, 2, "Simulator and GroundOptions threads.");
ABSL_FLAG(std::string, pmf_binary, "pcl_progressive_morphological_filter", "The PCL tool.");
ABSL_FLAG(double, cell_size, 0.1,
          "PMF -cell_size, m: the grid cell of the approximate filter; it also scales the "
          "window series (cell_size * (2 base^k + 1)) and, in PCL, the slope term of the "
          "height thresholds (slope * dw * cell_size).");
ABSL_FLAG(int32_t, max_window_size, 3,
          "PMF -max_window_size, m (the tool takes an integer): windows grow until one reaches "
          "this (with cell 0.1 and base 2: 0.3, 0.5, 0.9, 1.7, 3.3 m).");
ABSL_FLAG(double, slope, 0.5,
          "PMF -slope: with PCL's extra cell_size factor, 0.5 x 0.1 = 5 % of height per metre "
          "of window growth.");
ABSL_FLAG(double, initial_distance, 0.02, "PMF -initial_distance, m.");
ABSL_FLAG(double, max_distance, 0.1, "PMF -max_distance, m (caps the height thresholds).");
ABSL_FLAG(double, base, 2, "PMF -base of the exponential window series.");
ABSL_FLAG(bool, approximate, true, "Run the approximate PMF on every point.");
ABSL_FLAG(std::string, exact_voxels_mm, "200,100,50,25,10",
          "Voxel sizes (mm), coarse to fine, of the exact PMF runs; each voxel keeps its first "
          "point (an original point, so that the output can be matched) and passes that point's "
          "verdict to the others. A run that does not finish in --timeout_s ends the series. "
          "0 means every point. Empty: no exact runs.");
ABSL_FLAG(int32_t, timeout_s, 300, "Wall-clock limit of one PMF run, seconds.");
ABSL_FLAG(bool, ours, true, "Also run our segmentation (EvaluateGround) on the same scene.");
ABSL_FLAG(std::string, layout, "warehouse", "Simulator layout (tools/simulate/layouts.h).");
ABSL_FLAG(bool, steep_floor, false,
          "The simulator's own floor instead of QualityScene's gentle one: a 6 % ramp (or "
          "--ramp_slope), the drain channel, 2 % sections.");
ABSL_FLAG(double, ramp_slope, 0, "With --steep_floor: the ramp's slope (0: the simulator's 6 %).");
ABSL_FLAG(double, pit_depth, 0, "A dock pit this deep (m); 0: none.");
ABSL_FLAG(double, mixed_pixels, 0, "Fraction of rays returning a mixed pixel.");
ABSL_FLAG(double, outliers, 0, "Fraction of rays returning an outlier.");
ABSL_FLAG(double, tilt_deg, 0, "Scanners' residual tilt, at most (degrees).");
ABSL_FLAG(double, registration_mm, 0, "Registration error of each scan's pose, at most (mm).");
ABSL_FLAG(double, registration_deg, 0, "Registration error of each scan's pose, at most (deg).");
ABSL_FLAG(double, range_noise_mm, 1, "Scanner range noise, constant part (mm, 1 sigma).");
ABSL_FLAG(double, range_noise_ppm, 10, "Scanner range noise per range (ppm).");
ABSL_FLAG(std::vector<std::string>, station_steps_mrad, {},
          "Mixed resolutions: the stations' steps, cycled (empty: --step_mrad for all).");
ABSL_FLAG(int32_t, mezzanine_stations, 0, "Stations on the mezzanine deck.");
ABSL_FLAG(bool, derive_lengths, true,
          "Our voxel, radii and grid from the survey's spacing, as the job's defaults.");
ABSL_FLAG(double, max_floor_slope, 0.15,
          "Our GroundOptions::max_floor_slope (0.02: I_max, the thesis).");
ABSL_FLAG(double, max_floor_step, 0.03, "Our GroundOptions::max_floor_step, m.");
ABSL_FLAG(int64_t, tile_cache_mib, 768, "GroundOptions::tile_cache_bytes for our run, MiB.");
ABSL_FLAG(std::string, work_dir, "",
          "Where the PCD files, the tool's logs and our store go (replaced if present). Empty: a "
          "fresh directory under the system temp dir, removed afterwards.");
ABSL_FLAG(bool, keep_files, false, "Keep --work_dir's files afterwards.");
ABSL_FLAG(std::string, lost_csv, "",
          "Write our mistakes here, one line each: x,y,z,verdict (floor lost: its verdict; "
          "taken for floor wrongly: 3).");
ABSL_FLAG(bool, breakdown, false,
          "Print the virtual points, the floor lost per phase and where our strict mistakes "
          "lie (by height above the floor and distance to a surface, per label).");

namespace scanforge {
namespace {

using SteadyClock = std::chrono::steady_clock;
using Key = std::array<uint32_t, 3>;  // bit patterns of float x, y, z

double Seconds(SteadyClock::time_point begin) {
  return std::chrono::duration<double>(SteadyClock::now() - begin).count();
}

uint32_t Bits(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

// The whole survey in memory: world-frame float32 coordinates and labels, in simulation order.
struct Cloud {
  std::vector<float> xyz;  // 3 per point
  std::vector<uint8_t> labels;
  size_t size() const { return labels.size(); }
  Key KeyOf(size_t i) const {
    return {Bits(xyz[3 * i]), Bits(xyz[3 * i + 1]), Bits(xyz[3 * i + 2])};
  }
};

class CollectSink : public simulate::ScanSink {
 public:
  explicit CollectSink(Cloud* cloud) : cloud_(cloud) {}
  absl::Status BeginScan(const ScanInfo& scan) override {
    pose_ = scan.pose;
    return absl::OkStatus();
  }
  absl::Status Write(const PointBlock& block, absl::Span<const uint8_t> labels) override {
    for (size_t i = 0; i < block.size(); ++i) {
      const Eigen::Vector3d world =
          pose_.Apply(Eigen::Vector3d(block.x[i], block.y[i], block.z[i]));
      cloud_->xyz.push_back(static_cast<float>(world.x()));
      cloud_->xyz.push_back(static_cast<float>(world.y()));
      cloud_->xyz.push_back(static_cast<float>(world.z()));
    }
    cloud_->labels.insert(cloud_->labels.end(), labels.begin(), labels.end());
    return absl::OkStatus();
  }
  absl::Status EndScan() override { return absl::OkStatus(); }
  absl::Status Finish() override { return absl::OkStatus(); }

 private:
  Cloud* cloud_;
  Pose pose_;
};

// A binary PCD v0.7 of x y z float32: every point of `cloud`, or those in `subset`.
absl::Status WritePcd(const std::string& path, const Cloud& cloud,
                      const std::vector<uint32_t>* subset) {
  const size_t n = subset != nullptr ? subset->size() : cloud.size();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
         "TYPE F F F\nCOUNT 1 1 1\nWIDTH "
      << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA binary\n";
  if (subset == nullptr) {
    out.write(reinterpret_cast<const char*>(cloud.xyz.data()),
              static_cast<std::streamsize>(cloud.xyz.size() * sizeof(float)));
  } else {
    std::vector<float> buffer;
    buffer.reserve(3 * 65536);
    for (size_t k = 0; k < n; ++k) {
      const uint32_t i = (*subset)[k];
      buffer.insert(buffer.end(), cloud.xyz.begin() + 3 * i, cloud.xyz.begin() + 3 * i + 3);
      if (buffer.size() >= 3 * 65536 || k + 1 == n) {
        out.write(reinterpret_cast<const char*>(buffer.data()),
                  static_cast<std::streamsize>(buffer.size() * sizeof(float)));
        buffer.clear();
      }
    }
  }
  out.close();
  if (!out) return absl::InternalError(absl::StrCat("cannot write ", path));
  return absl::OkStatus();
}

struct ToolRun {
  bool finished = false;
  int exit_code = -1;
  double seconds = 0;     // wall, the whole tool: load, filter, save
  double compute_s = -1;  // the filter alone, from the tool's own "[done, X ms" line
  int64_t peak_rss_kib = 0;
};

// The number in the second "[done, X ms" of the tool's log (the first is the load).
double ParseComputeSeconds(const std::string& log_path) {
  std::ifstream in(log_path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string log = text.str();
  size_t at = 0;
  for (int k = 0; k < 2; ++k) {
    at = log.find("[done, ", at);
    if (at == std::string::npos) return -1;
    at += 7;
  }
  const size_t end = log.find(" ms", at);
  double ms = 0;
  if (end == std::string::npos || !absl::SimpleAtod(log.substr(at, end - at), &ms)) return -1;
  return ms / 1e3;
}

// The tool's own peak RSS, which /usr/bin/time wrote last into the log (a forked child's
// ru_maxrss would count this process's pages from before the exec); -1 when missing.
int64_t ParsePeakRss(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line;
  int64_t kib = -1;
  while (std::getline(in, line)) {
    absl::string_view rest = line;
    if (absl::ConsumePrefix(&rest, "PEAK_RSS_KIB ") && !absl::SimpleAtoi(rest, &kib)) kib = -1;
  }
  return kib;
}

// Runs `args` (args[0] looked up on PATH) with its output in `log_path`, killed after
// `timeout_s`.
ToolRun RunTool(const std::vector<std::string>& args, const std::string& log_path, int timeout_s) {
  ToolRun run;
  std::fflush(stdout);
  std::fflush(stderr);
  const auto start = SteadyClock::now();
  const pid_t pid = fork();
  if (pid < 0) return run;
  if (pid == 0) {
    setpgid(0, 0);  // the tool and /usr/bin/time die together on a timeout
    FILE* log = std::freopen(log_path.c_str(), "w", stdout);
    if (log != nullptr) dup2(fileno(stdout), STDERR_FILENO);
    std::vector<char*> argv;
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  bool killed = false;
  while (true) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    if (!killed && Seconds(start) > timeout_s) {
      kill(-pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  run.seconds = Seconds(start);
  run.finished = !killed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (run.finished) run.compute_s = ParseComputeSeconds(log_path);
  run.peak_rss_kib = ParsePeakRss(log_path);
  return run;
}

// The ground cloud the tool wrote, as a map from key to "matched an input point".
absl::StatusOr<absl::flat_hash_map<Key, bool>> ReadGround(const std::string& path) {
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenPointReader(path);
  if (!reader.ok()) return reader.status();
  absl::flat_hash_map<Key, bool> ground;
  PointBlock block;
  while (true) {
    absl::StatusOr<std::optional<ScanInfo>> scan = (*reader)->NextScan();
    if (!scan.ok()) return scan.status();
    if (!scan->has_value()) break;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(1 << 16, &block);
      if (!n.ok()) return n.status();
      if (*n == 0) break;
      for (size_t i = 0; i < block.size(); ++i) {
        ground.emplace(
            Key{Bits(static_cast<float>(block.x[i])), Bits(static_cast<float>(block.y[i])),
                Bits(static_cast<float>(block.z[i]))},
            false);
      }
    }
  }
  return ground;
}

bool IsGroundLabel(uint8_t label) {
  return label == static_cast<uint8_t>(simulate::Label::kFloor) ||
         label == static_cast<uint8_t>(simulate::Label::kRamp);
}

// Strict: ground is what the labels say; tolerant: also any point within kSurfaceTolerance of
// the true floor (as GroundQuality::tolerant).
struct Scored {
  Confusion strict, tolerant;
  void Add(const Cloud& cloud, const simulate::Warehouse& floor, size_t i, bool ground) {
    const uint8_t label = cloud.labels[i];
    const PointVerdict verdict = ground ? PointVerdict::kGround : PointVerdict::kNotReached;
    strict.Add(IsGroundLabel(label), label, verdict);
    const bool near_floor =
        std::abs(cloud.xyz[3 * i + 2] -
                 floor.FloorHeight(cloud.xyz[3 * i], cloud.xyz[3 * i + 1])) <= kSurfaceTolerance;
    tolerant.Add(IsGroundLabel(label) || near_floor, label, verdict);
  }
};

struct Row {
  std::string method;
  std::string resolution;
  uint64_t points_in = 0;  // given to the method
  uint64_t ground_out = 0;
  std::string seconds;  // wall; "did not finish in N s" otherwise
  double compute_s = -1;
  int64_t peak_rss_kib = -1;
  std::optional<Scored> all;      // every survey point (voxel verdicts passed on)
  std::optional<Scored> sampled;  // the points given to the method
  std::string note;
};

std::vector<std::string> PmfArgs(const std::string& in, const std::string& out, bool approximate) {
  std::vector<std::string> args = {"/usr/bin/time",
                                   "-f",
                                   "PEAK_RSS_KIB %M",
                                   absl::GetFlag(FLAGS_pmf_binary),
                                   in,
                                   out,
                                   "-max_window_size",
                                   absl::StrCat(absl::GetFlag(FLAGS_max_window_size)),
                                   "-slope",
                                   absl::StrCat(absl::GetFlag(FLAGS_slope)),
                                   "-initial_distance",
                                   absl::StrCat(absl::GetFlag(FLAGS_initial_distance)),
                                   "-max_distance",
                                   absl::StrCat(absl::GetFlag(FLAGS_max_distance)),
                                   "-cell_size",
                                   absl::StrCat(absl::GetFlag(FLAGS_cell_size)),
                                   "-base",
                                   absl::StrCat(absl::GetFlag(FLAGS_base)),
                                   "-exponential",
                                   "1"};
  // The tool takes -approximate as a switch: any value after it is ignored, its presence alone
  // selects the approximate filter.
  if (approximate) args.push_back("-approximate");
  return args;
}

// Runs the tool on `pcd` (the points `subset` of `cloud`, or all) and scores its output.
// `voxel_of[i]` is the position in `subset` of the point that speaks for point i.
Row RunPmf(const Cloud& cloud, const simulate::Warehouse& floor, const std::string& dir,
           const std::string& tag, bool approximate, const std::vector<uint32_t>* subset,
           const std::vector<uint32_t>* voxel_of) {
  Row row;
  row.method = approximate ? "PMF approximate" : "PMF exact";
  row.points_in = subset != nullptr ? subset->size() : cloud.size();
  const std::string in = dir + "/" + tag + ".pcd";
  const std::string out = dir + "/" + tag + "_ground.pcd";
  const std::string log = dir + "/" + tag + ".log";
  if (absl::Status s = WritePcd(in, cloud, subset); !s.ok()) {
    row.seconds = "failed";
    row.note = s.ToString();
    return row;
  }
  std::error_code ec;
  std::filesystem::remove(out, ec);
  const int timeout = absl::GetFlag(FLAGS_timeout_s);
  std::fprintf(stderr, "  %s %s: %llu points ...\n", row.method.c_str(), tag.c_str(),
               static_cast<unsigned long long>(row.points_in));
  const ToolRun run = RunTool(PmfArgs(in, out, approximate), log, timeout);
  row.peak_rss_kib = run.peak_rss_kib;  // -1 after a timeout
  if (!run.finished) {
    row.seconds = run.seconds >= timeout ? absl::StrFormat("did not finish in %d s", timeout)
                                         : absl::StrFormat("failed (exit %d)", run.exit_code);
    if (!absl::GetFlag(FLAGS_keep_files)) std::filesystem::remove(in, ec);
    return row;
  }
  row.seconds = absl::StrFormat("%.1f", run.seconds);
  row.compute_s = run.compute_s;
  absl::StatusOr<absl::flat_hash_map<Key, bool>> ground = ReadGround(out);
  if (!absl::GetFlag(FLAGS_keep_files)) {
    std::filesystem::remove(in, ec);
    std::filesystem::remove(out, ec);
  }
  if (!ground.ok()) {
    row.note = ground.status().ToString();
    return row;
  }
  row.ground_out = ground->size();
  // Verdict of each point given to the tool, then of every survey point.
  const size_t given = row.points_in;
  std::vector<bool> is_ground(given);
  Scored sampled;
  for (size_t k = 0; k < given; ++k) {
    const size_t i = subset != nullptr ? (*subset)[k] : k;
    auto it = ground->find(cloud.KeyOf(i));
    if (it != ground->end()) {
      is_ground[k] = true;
      it->second = true;
    }
    sampled.Add(cloud, floor, i, is_ground[k]);
  }
  Scored all;
  for (size_t i = 0; i < cloud.size(); ++i) {
    all.Add(cloud, floor, i, voxel_of != nullptr ? is_ground[(*voxel_of)[i]] : is_ground[i]);
  }
  row.all = all;
  row.sampled = sampled;
  std::string by_label;
  for (int label = 0; label < simulate::kLabelCount; ++label) {
    if (all.strict.false_positive_by_label[label] == 0) continue;
    absl::StrAppend(&by_label, by_label.empty() ? "" : ", ",
                    simulate::LabelName(static_cast<simulate::Label>(label)), " ",
                    all.strict.false_positive_by_label[label]);
  }
  std::printf("  %s %s false positives by label: %s\n", row.method.c_str(), tag.c_str(),
              by_label.c_str());
  uint64_t unmatched = 0;
  for (const auto& [key, matched] : *ground) unmatched += matched ? 0 : 1;
  if (unmatched > 0) {
    row.note = absl::StrFormat("%llu output points match no input point",
                               static_cast<unsigned long long>(unmatched));
  }
  return row;
}

// One point per voxel of `size` m (the first in survey order) and, for every point, the
// position of its voxel's point in the subset.
void Voxelize(const Cloud& cloud, double size, std::vector<uint32_t>& subset,
              std::vector<uint32_t>& voxel_of) {
  subset.clear();
  voxel_of.assign(cloud.size(), 0);
  absl::flat_hash_map<uint64_t, uint32_t> voxels;
  constexpr int64_t kOffset = int64_t{1} << 20;
  for (size_t i = 0; i < cloud.size(); ++i) {
    uint64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const int64_t cell = static_cast<int64_t>(std::floor(cloud.xyz[3 * i + axis] / size));
      key = (key << 21) | (static_cast<uint64_t>(cell + kOffset) & ((uint64_t{1} << 21) - 1));
    }
    auto [it, inserted] = voxels.try_emplace(key, static_cast<uint32_t>(subset.size()));
    if (inserted) subset.push_back(static_cast<uint32_t>(i));
    voxel_of[i] = it->second;
  }
}

std::string Figure(const std::optional<Scored>& c, bool tolerant,
                   double (Confusion::*figure)() const) {
  if (!c.has_value()) return "-";
  return absl::StrFormat("%.4f", ((tolerant ? c->tolerant : c->strict).*figure)());
}

void PrintTable(const std::vector<Row>& rows) {
  std::printf("\n%-16s %-12s %11s %11s %22s %9s %8s %7s %7s %7s %9s %7s %7s %7s\n", "method",
              "resolution", "points in", "ground out", "seconds (wall)", "filter s", "RSS MiB",
              "prec", "recall", "F1", "F1 given", "prec_t", "rec_t", "F1_t");
  for (const Row& r : rows) {
    const std::string filter = r.compute_s >= 0 ? absl::StrFormat("%.1f", r.compute_s) : "-";
    const std::string rss =
        r.peak_rss_kib >= 0 ? absl::StrFormat("%.0f", r.peak_rss_kib / 1024.0) : "-";
    std::printf(
        "%-16s %-12s %11llu %11llu %22s %9s %8s %7s %7s %7s %9s %7s %7s %7s%s%s\n",
        r.method.c_str(), r.resolution.c_str(), static_cast<unsigned long long>(r.points_in),
        static_cast<unsigned long long>(r.ground_out), r.seconds.c_str(), filter.c_str(),
        rss.c_str(), Figure(r.all, false, &Confusion::precision).c_str(),
        Figure(r.all, false, &Confusion::recall).c_str(),
        Figure(r.all, false, &Confusion::f1).c_str(),
        Figure(r.sampled, false, &Confusion::f1).c_str(),
        Figure(r.all, true, &Confusion::precision).c_str(),
        Figure(r.all, true, &Confusion::recall).c_str(),
        Figure(r.all, true, &Confusion::f1).c_str(), r.note.empty() ? "" : "  ", r.note.c_str());
  }
  // One line a method for scripts (bench/ground/matrix.sh): method, P, R, F1, seconds.
  for (const Row& r : rows) {
    std::printf("summary: %s|%s|%s|%s|%s|%s\n", r.method.c_str(), r.resolution.c_str(),
                Figure(r.all, false, &Confusion::precision).c_str(),
                Figure(r.all, false, &Confusion::recall).c_str(),
                Figure(r.all, false, &Confusion::f1).c_str(), r.seconds.c_str());
  }
  std::fflush(stdout);
}

// The robustness matrix's knobs (tools/simulate/README.md) on top of QualityScene.
absl::Status ApplyRobustnessFlags(simulate::SurveyOptions& scene) {
  absl::StatusOr<simulate::Layout> layout = simulate::ParseLayout(absl::GetFlag(FLAGS_layout));
  if (!layout.ok()) return layout.status();
  if (*layout != simulate::Layout::kWarehouse) {
    // A layout sets the fixtures only; QualityScene's floor and hall stay.
    simulate::ApplyLayout(*layout, &scene.scene);
  }
  if (absl::GetFlag(FLAGS_steep_floor)) {
    scene.scene.floor = simulate::FloorOptions();
    if (absl::GetFlag(FLAGS_ramp_slope) > 0) {
      scene.scene.floor.ramp_slope = absl::GetFlag(FLAGS_ramp_slope);
    }
  }
  scene.scene.floor.pit_depth = absl::GetFlag(FLAGS_pit_depth);
  scene.scanner.mixed_pixel_fraction = absl::GetFlag(FLAGS_mixed_pixels);
  scene.scanner.outlier_fraction = absl::GetFlag(FLAGS_outliers);
  scene.scanner.max_tilt_deg = absl::GetFlag(FLAGS_tilt_deg);
  scene.scanner.range_noise = absl::GetFlag(FLAGS_range_noise_mm) * 1e-3;
  scene.scanner.range_noise_per_m = absl::GetFlag(FLAGS_range_noise_ppm) * 1e-6;
  scene.max_registration_shift = absl::GetFlag(FLAGS_registration_mm) * 1e-3;
  scene.max_registration_turn_deg = absl::GetFlag(FLAGS_registration_deg);
  scene.stations.mezzanine_count = absl::GetFlag(FLAGS_mezzanine_stations);
  for (const std::string& step : absl::GetFlag(FLAGS_station_steps_mrad)) {
    double value = 0;
    if (!absl::SimpleAtod(step, &value) || value <= 0) {
      return absl::InvalidArgumentError(absl::StrCat("--station_steps_mrad: bad step ", step));
    }
    scene.station_steps_mrad.push_back(value);
  }
  return absl::OkStatus();
}

int Main(int argc, char** argv) {
  ParseFlags(argc, argv,
             "Compares the ground segmentation with PCL's progressive morphological filter on a "
             "simulated warehouse survey.\nUsage: pmf_compare [--hall=16x12] [--step_mrad=2.5] "
             "[--exact_voxels_mm=200,100,50] [--timeout_s=300]",
             {"bench/ground/"});
  double length = 0, width = 0;
  std::vector<absl::string_view> hall = absl::StrSplit(absl::GetFlag(FLAGS_hall), 'x');
  if (hall.size() != 2 || !absl::SimpleAtod(hall[0], &length) ||
      !absl::SimpleAtod(hall[1], &width) || length <= 0 || width <= 0) {
    std::fprintf(stderr, "--hall: want LENGTHxWIDTH in metres\n");
    return 2;
  }
  std::vector<double> voxels_mm;
  for (absl::string_view v :
       absl::StrSplit(absl::GetFlag(FLAGS_exact_voxels_mm), ',', absl::SkipWhitespace())) {
    double mm = 0;
    if (!absl::SimpleAtod(v, &mm) || mm < 0) {
      std::fprintf(stderr, "--exact_voxels_mm: bad size '%s'\n", std::string(v).c_str());
      return 2;
    }
    voxels_mm.push_back(mm);
  }
  std::string dir = absl::GetFlag(FLAGS_work_dir);
  const bool temporary = dir.empty();
  if (temporary) {
    dir = (std::filesystem::temp_directory_path() /
           absl::StrCat("pmf_compare.", static_cast<long long>(getpid())))
              .string();
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }

  simulate::SurveyOptions scene = QualityScene(length, width, absl::GetFlag(FLAGS_step_mrad));
  scene.stations.spacing = absl::GetFlag(FLAGS_spacing);
  if (absl::Status s = ApplyRobustnessFlags(scene); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.ToString().c_str());
    return 2;
  }
  scene.seed = absl::GetFlag(FLAGS_seed);
  scene.threads = absl::GetFlag(FLAGS_threads);
  std::printf("pmf_compare: hall %g x %g m, %g m station grid, %g mrad, seed %llu\n", length, width,
              scene.stations.spacing, scene.scanner.step_mrad,
              static_cast<unsigned long long>(scene.seed));
  std::printf(
      "PMF: -cell_size %g -max_window_size %d -slope %g -initial_distance %g "
      "-max_distance %g -base %g -exponential 1\n",
      absl::GetFlag(FLAGS_cell_size), absl::GetFlag(FLAGS_max_window_size),
      absl::GetFlag(FLAGS_slope), absl::GetFlag(FLAGS_initial_distance),
      absl::GetFlag(FLAGS_max_distance), absl::GetFlag(FLAGS_base));

  std::vector<Row> rows;
  {
    Cloud cloud;
    CollectSink sink(&cloud);
    const auto start = SteadyClock::now();
    absl::StatusOr<simulate::SurveyResult> survey = simulate::SimulateSurvey(scene, sink);
    if (!survey.ok()) {
      std::fprintf(stderr, "simulation: %s\n", survey.status().ToString().c_str());
      return 1;
    }
    std::printf("survey: %zu scans, %zu points, simulated in %.1f s\n", survey->stations.size(),
                cloud.size(), Seconds(start));
    std::fflush(stdout);

    if (absl::GetFlag(FLAGS_approximate)) {
      Row row = RunPmf(cloud, survey->warehouse, dir, "approximate", true, nullptr, nullptr);
      row.resolution = "all points";
      rows.push_back(row);
      PrintTable({row});
    }
    std::vector<uint32_t> subset, voxel_of;
    for (double mm : voxels_mm) {
      Row row;
      if (mm == 0) {
        row = RunPmf(cloud, survey->warehouse, dir, "exact_all", false, nullptr, nullptr);
        row.resolution = "all points";
      } else {
        Voxelize(cloud, mm / 1e3, subset, voxel_of);
        const std::string tag = absl::StrFormat("exact_%gmm", mm);
        row = RunPmf(cloud, survey->warehouse, dir, tag, false, &subset, &voxel_of);
        row.resolution = absl::StrFormat("%g mm voxel", mm);
      }
      rows.push_back(row);
      PrintTable({row});
      if (!row.all.has_value()) break;  // finer voxels take longer still
    }
  }

  if (absl::GetFlag(FLAGS_ours)) {
    GroundOptions options;
    options.threads = absl::GetFlag(FLAGS_threads);
    options.tile_cache_bytes = absl::GetFlag(FLAGS_tile_cache_mib) << 20;
    std::fprintf(stderr, "  ours: simulate, tile, segment ...\n");
    options.max_floor_slope = absl::GetFlag(FLAGS_max_floor_slope);
    options.max_floor_step = absl::GetFlag(FLAGS_max_floor_step);
    absl::StatusOr<GroundQuality> quality =
        EvaluateGround(scene, options, dir + "/ours", !absl::GetFlag(FLAGS_lost_csv).empty(),
                       absl::GetFlag(FLAGS_derive_lengths));
    Row row;
    row.method = "ours";
    if (!quality.ok()) {
      row.seconds = "failed";
      row.note = quality.status().ToString();
    } else {
      row.resolution = absl::StrFormat("%g mm voxel, tau %g m", quality->options.voxel_size * 1e3,
                                       quality->options.grow_radius);
      std::string by_label;
      for (int label = 0; label < simulate::kLabelCount; ++label) {
        const uint64_t n = quality->confusion.false_positive_by_label[label];
        if (n == 0) continue;
        absl::StrAppend(&by_label, by_label.empty() ? "" : ", ",
                        simulate::LabelName(static_cast<simulate::Label>(label)), " ", n);
      }
      std::printf("  ours false positives by label: %s\n", by_label.c_str());
      if (const std::string path = absl::GetFlag(FLAGS_lost_csv); !path.empty()) {
        std::ofstream csv(path);
        for (const GroundQuality::LostPoint& p : quality->lost) {
          csv << p.x << ',' << p.y << ',' << p.z << ',' << static_cast<int>(p.verdict) << '\n';
        }
        if (!csv) std::fprintf(stderr, "pmf_compare: cannot write %s\n", path.c_str());
      }
      if (absl::GetFlag(FLAGS_breakdown)) {
        for (const VirtualPoint& g : quality->result.selection.inliers) {
          std::printf("virtual point of scan %u: (%.3f, %.3f, %.4f), eta %.4f m\n", g.scan,
                      g.point.x(), g.point.y(), g.point.z(), g.peak_span);
        }
        for (const RemovedVirtualPoint& r : quality->result.selection.removed) {
          std::printf("virtual point of scan %u removed: %s\n", r.point.scan, r.reason.c_str());
        }
        const auto& lost = quality->confusion.false_negative_by_phase;
        std::printf(
            "floor lost: outside the cones %llu, steep normal %llu, not reached %llu, wall foot "
            "%llu\n%s\n",
            static_cast<unsigned long long>(lost[0]), static_cast<unsigned long long>(lost[1]),
            static_cast<unsigned long long>(lost[2]), static_cast<unsigned long long>(lost[4]),
            quality->breakdown.Format().c_str());
      }
      row.points_in = quality->confusion.total();
      row.ground_out = quality->confusion.true_positive + quality->confusion.false_positive;
      row.seconds = absl::StrFormat("%.1f", quality->segment_seconds + quality->classify_seconds);
      row.compute_s = quality->segment_seconds;
      row.all = Scored{quality->confusion, quality->tolerant};
      row.sampled = row.all;
      row.note = absl::StrFormat("ingest %.1f s not counted; grid rms %.2f mm",
                                 quality->ingest_seconds, quality->grid.rms * 1e3);
    }
    // This process's peak holds the in-memory cloud of the PMF runs: see ground_bench for ours.
    row.peak_rss_kib = -1;
    rows.push_back(row);
    std::filesystem::remove_all(dir + "/ours", ec);
  }

  std::printf(
      "\nall runs (prec/recall/F1 over every survey point against the labels; 'F1 given' over "
      "the points given to the method; _t: tolerant, points within %.0f mm of the true floor "
      "count as floor)",
      kSurfaceTolerance * 1e3);
  PrintTable(rows);
  if (temporary && !absl::GetFlag(FLAGS_keep_files)) std::filesystem::remove_all(dir, ec);
  return 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) { return scanforge::Main(argc, argv); }
