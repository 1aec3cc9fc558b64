#include "tools/simulate/floor_model.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "tools/simulate/random.h"

namespace scanforge::simulate {
namespace {

// A step's riser is sloped over 1 mm rather than vertical so the floor stays a height field
// (one z per x, y) and FloorHeight stays a function; no scan resolves 1 mm laterally anyway.
constexpr double kStepRiser = 0.001;
// Bumps are cut off where they fall below 0.03 % of their height: invisible, and it keeps
// rasters from touching every bump in every cell.
constexpr double kBumpCutoffSigmas = 4.0;
// Mesh lines across the gutter: a cosine profile sampled this finely stays within 0.15 mm.
constexpr int kGutterSamples = 24;

double Linear(const std::vector<double>& knots, const std::vector<double>& heights, double s) {
  if (s <= knots.front()) return heights.front();
  if (s >= knots.back()) return heights.back();
  const size_t i = std::upper_bound(knots.begin(), knots.end(), s) - knots.begin();
  const double t = (s - knots[i - 1]) / (knots[i] - knots[i - 1]);
  return heights[i - 1] + t * (heights[i] - heights[i - 1]);
}

double JointHeight(const FloorModel::Joint& joint, bool crack, double width, double s) {
  if (crack) {
    const double u = std::abs(s - joint.at) / (width / 2);
    return u < 1 ? -joint.offset * (1 - u) : 0.0;
  }
  return joint.offset * std::clamp((s - joint.at) / kStepRiser, 0.0, 1.0);
}

absl::Status CheckRange(const char* name, double lo, double hi) {
  if (lo < 0 || hi < lo) {
    return absl::InvalidArgumentError(
        absl::StrCat("floor: ", name, " range [", lo, ", ", hi, "] must be 0 <= min <= max"));
  }
  return absl::OkStatus();
}

}  // namespace

FloorOptions FloorOptions::Flat() {
  FloorOptions options;
  options.min_slope = options.max_slope = options.max_cross_slope = 0;
  options.ramp_rise = 0;
  options.gutter_width = 0;
  options.bump_count = options.step_count = options.crack_count = 0;
  return options;
}

absl::Status FloorOptions::Validate() const {
  if (auto s = CheckRange("slope", min_slope, max_slope); !s.ok()) return s;
  if (auto s = CheckRange("bump height", min_bump_height, max_bump_height); !s.ok()) return s;
  if (auto s = CheckRange("bump sigma", min_bump_sigma, max_bump_sigma); !s.ok()) return s;
  if (auto s = CheckRange("step", min_step, max_step); !s.ok()) return s;
  if (section_length <= 0 || mesh_spacing <= 0) {
    return absl::InvalidArgumentError("floor: section_length and mesh_spacing must be > 0");
  }
  if (bump_count > 0 && min_bump_sigma <= 0) {
    return absl::InvalidArgumentError("floor: bump sigma must be > 0");
  }
  if (pit_depth < 0 ||
      (pit_depth > 0 && !(0 <= pit_x0 && pit_x0 < pit_x1 && pit_x1 <= 1 && 0 <= pit_y0 &&
                          pit_y0 < pit_y1 && pit_y1 <= 1 && pit_side_run > 0))) {
    return absl::InvalidArgumentError(
        "floor: pit_depth must be >= 0; a pit needs 0 <= x0 < x1 <= 1, 0 <= y0 < y1 <= 1 and a "
        "side run > 0");
  }
  if (ramp_rise < 0 || (ramp_rise > 0 && ramp_slope <= 0)) {
    return absl::InvalidArgumentError("floor: ramp_rise must be >= 0 and ramp_slope > 0");
  }
  if (bump_count < 0 || step_count < 0 || crack_count < 0 || max_cross_slope < 0 ||
      gutter_width < 0 || gutter_depth < 0 || crack_width <= 0 || crack_depth < 0) {
    return absl::InvalidArgumentError("floor: counts, widths and depths must be >= 0");
  }
  return absl::OkStatus();
}

FloorModel::FloorModel(const FloorOptions& options, double length, double width,
                       const Eigen::AlignedBox2d& extent, uint64_t seed) {
  Random rng(seed);
  Features& f = features_;

  // Sections along x, heights chained so the slab has no steps at section joints.
  const double x_lo = extent.min().x(), x_hi = extent.max().x();
  f.x_knots = {x_lo};
  f.x_heights = {0.0};
  double sign = rng.Chance(0.5) ? 1 : -1;
  while (f.x_knots.back() < x_hi) {
    const double next =
        std::min(x_hi, f.x_knots.back() + options.section_length * rng.Uniform(0.7, 1.3));
    const double slope = sign * rng.Uniform(options.min_slope, options.max_slope);
    f.x_heights.push_back(f.x_heights.back() + slope * (next - f.x_knots.back()));
    f.x_knots.push_back(next);
    sign = -sign;
  }
  // The datum: z = 0 at the hall's south-west corner.
  const double datum = Linear(f.x_knots, f.x_heights, 0.0);
  for (double& h : f.x_heights) h -= datum;

  const double cross = rng.Uniform(0, options.max_cross_slope);
  const double ridge = width / 2;
  f.y_knots = {extent.min().y(), ridge, extent.max().y()};
  f.y_heights = {cross * extent.min().y(), cross * ridge,
                 cross * (ridge - (extent.max().y() - ridge))};

  const double ramp_foot = options.ramp_start * length;
  if (options.ramp_rise > 0) {
    f.ramp_start = ramp_foot;
    f.ramp_end = ramp_foot + options.ramp_rise / options.ramp_slope;
    f.ramp_rise = options.ramp_rise;
  }
  if (options.gutter_width > 0) {
    f.gutter_center = ramp_foot - options.gutter_offset;
    f.gutter_width = options.gutter_width;
    f.gutter_depth = options.gutter_depth;
  }

  if (options.pit_depth > 0) {
    f.pit = Eigen::AlignedBox2d(Eigen::Vector2d(options.pit_x0 * length, options.pit_y0 * width),
                                Eigen::Vector2d(options.pit_x1 * length, options.pit_y1 * width));
    f.pit_depth = options.pit_depth;
    // Sides that would meet leave no bottom: they are cut to half the pit's smaller side.
    f.pit_side_run = std::min(options.pit_side_run, f.pit.sizes().minCoeff() / 2);
  }

  // Joints keep 1 m away from the ramp and the gutter so each feature can be told apart in an
  // evaluation; a few tries, then the joint is placed wherever it fell.
  const auto joint_position = [&](Axis axis) {
    const double span = axis == Axis::kX ? length : width;
    double at = 0;
    for (int attempt = 0; attempt < 8; ++attempt) {
      at = rng.Uniform(0.1 * span, 0.9 * span);
      if (axis == Axis::kY) break;
      const bool near_ramp = f.ramp_rise > 0 && at > f.ramp_start - 1 && at < f.ramp_end + 1;
      const bool near_gutter = f.gutter_width > 0 && std::abs(at - f.gutter_center) < 1;
      if (!near_ramp && !near_gutter) break;
    }
    return at;
  };
  const auto joint_axis = [&] {
    return rng.Chance(length / (length + width)) ? Axis::kX : Axis::kY;
  };
  const auto random_sign = [&] { return rng.Chance(0.5) ? 1.0 : -1.0; };
  for (int i = 0; i < options.step_count; ++i) {
    const Axis axis = joint_axis();
    const double at = joint_position(axis);
    const double sign_of_step = random_sign();
    f.steps.push_back({axis, at, sign_of_step * rng.Uniform(options.min_step, options.max_step)});
  }
  f.crack_width = options.crack_width;
  for (int i = 0; i < options.crack_count; ++i) {
    const Axis axis = joint_axis();
    f.cracks.push_back({axis, joint_position(axis), options.crack_depth});
  }
  for (int i = 0; i < options.bump_count; ++i) {
    // One draw a statement: the order of a call's arguments is unspecified, the seed's
    // meaning must not be.
    const double x = rng.Uniform(0, length);
    const double y = rng.Uniform(0, width);
    const double sign_of_bump = random_sign();
    const double height = rng.Uniform(options.min_bump_height, options.max_bump_height);
    const double sigma = rng.Uniform(options.min_bump_sigma, options.max_bump_sigma);
    f.bumps.push_back({{x, y}, sign_of_bump * height, sigma});
  }
}

double FloorModel::HeightX(double x) const {
  const Features& f = features_;
  double h = Linear(f.x_knots, f.x_heights, x);
  if (f.ramp_rise > 0) {
    h += f.ramp_rise * std::clamp((x - f.ramp_start) / (f.ramp_end - f.ramp_start), 0.0, 1.0);
  }
  if (f.gutter_width > 0) {
    const double u = (x - f.gutter_center) / f.gutter_width;
    if (std::abs(u) < 0.5) h -= f.gutter_depth * 0.5 * (1 + std::cos(2 * M_PI * u));
  }
  for (const Joint& step : f.steps) {
    if (step.axis == Axis::kX) h += JointHeight(step, false, 0, x);
  }
  for (const Joint& crack : f.cracks) {
    if (crack.axis == Axis::kX) h += JointHeight(crack, true, f.crack_width, x);
  }
  return h;
}

double FloorModel::HeightY(double y) const {
  const Features& f = features_;
  double h = Linear(f.y_knots, f.y_heights, y);
  for (const Joint& step : f.steps) {
    if (step.axis == Axis::kY) h += JointHeight(step, false, 0, y);
  }
  for (const Joint& crack : f.cracks) {
    if (crack.axis == Axis::kY) h += JointHeight(crack, true, f.crack_width, y);
  }
  return h;
}

double FloorModel::Bumps(double x, double y) const {
  double h = 0;
  for (const Bump& bump : features_.bumps) {
    const double d2 = (Eigen::Vector2d(x, y) - bump.center).squaredNorm();
    const double cutoff = kBumpCutoffSigmas * bump.sigma;
    if (d2 < cutoff * cutoff) h += bump.height * std::exp(-d2 / (2 * bump.sigma * bump.sigma));
  }
  return h;
}

double FloorModel::Pit(double x, double y) const {
  const Features& f = features_;
  if (f.pit_depth <= 0) return 0;
  // How far inside the rim, in side runs: a frustum, flat at the bottom.
  const double inside = std::min({x - f.pit.min().x(), f.pit.max().x() - x, y - f.pit.min().y(),
                                  f.pit.max().y() - y}) /
                        f.pit_side_run;
  return -f.pit_depth * std::clamp(inside, 0.0, 1.0);
}

void FloorModel::AddPitAlongRow(double y, double x0, double dx, absl::Span<double> row) const {
  const Features& f = features_;
  if (f.pit_depth <= 0 || y <= f.pit.min().y() || y >= f.pit.max().y()) return;
  const auto first = static_cast<int64_t>(std::max(0.0, std::floor((f.pit.min().x() - x0) / dx)));
  const auto last = std::min(static_cast<int64_t>(row.size()),
                             static_cast<int64_t>((f.pit.max().x() - x0) / dx) + 2);
  for (int64_t j = first; j < last; ++j) row[j] += Pit(x0 + static_cast<double>(j) * dx, y);
}

bool FloorModel::OnPitSide(double x, double y) const {
  const double depth = Pit(x, y);
  return depth < 0 && depth > -features_.pit_depth;
}

bool FloorModel::FoldsNorthWestToSouthEast(double x, double y) const {
  const Features& f = features_;
  if (!OnPitSide(x, y)) return false;
  const bool west = x < f.pit.min().x() + f.pit_side_run;
  const bool east = x > f.pit.max().x() - f.pit_side_run;
  const bool south = y < f.pit.min().y() + f.pit_side_run;
  const bool north = y > f.pit.max().y() - f.pit_side_run;
  return (south && east) || (north && west);
}

void FloorModel::AddBumpsAlongRow(double y, double x0, double dx, absl::Span<double> row) const {
  for (const Bump& bump : features_.bumps) {
    const double cutoff = kBumpCutoffSigmas * bump.sigma;
    const double dy = y - bump.center.y();
    if (std::abs(dy) >= cutoff) continue;
    const auto first =
        static_cast<int64_t>(std::max(0.0, std::floor((bump.center.x() - cutoff - x0) / dx)));
    const auto last = std::min(static_cast<int64_t>(row.size()),
                               static_cast<int64_t>((bump.center.x() + cutoff - x0) / dx) + 2);
    for (int64_t j = first; j < last; ++j) {
      const double x = x0 + static_cast<double>(j) * dx;
      const double d2 = (Eigen::Vector2d(x, y) - bump.center).squaredNorm();
      if (d2 < cutoff * cutoff) {
        row[j] += bump.height * std::exp(-d2 / (2 * bump.sigma * bump.sigma));
      }
    }
  }
}

std::vector<double> FloorModel::Breaks(Axis axis) const {
  const Features& f = features_;
  std::vector<double> out;
  const std::vector<double>& knots = axis == Axis::kX ? f.x_knots : f.y_knots;
  out.insert(out.end(), knots.begin(), knots.end());
  if (axis == Axis::kX) {
    if (f.ramp_rise > 0) out.insert(out.end(), {f.ramp_start, f.ramp_end});
    if (f.gutter_width > 0) {
      for (int i = 0; i <= kGutterSamples; ++i) {
        out.push_back(f.gutter_center +
                      f.gutter_width * (static_cast<double>(i) / kGutterSamples - 0.5));
      }
    }
  }
  if (f.pit_depth > 0) {
    const int a = axis == Axis::kX ? 0 : 1;
    out.insert(out.end(), {f.pit.min()[a], f.pit.min()[a] + f.pit_side_run,
                           f.pit.max()[a] - f.pit_side_run, f.pit.max()[a]});
  }
  for (const Joint& step : f.steps) {
    if (step.axis == axis) out.insert(out.end(), {step.at, step.at + kStepRiser});
  }
  for (const Joint& crack : f.cracks) {
    if (crack.axis == axis) {
      out.insert(out.end(), {crack.at - f.crack_width / 2, crack.at, crack.at + f.crack_width / 2});
    }
  }
  return out;
}

std::vector<std::pair<double, double>> FloorModel::Bands(Axis axis) const {
  const Features& f = features_;
  if (f.pit_depth <= 0) return {};
  const int a = axis == Axis::kX ? 0 : 1;
  return {{f.pit.min()[a], f.pit.min()[a] + f.pit_side_run},
          {f.pit.max()[a] - f.pit_side_run, f.pit.max()[a]}};
}

}  // namespace scanforge::simulate
