#include "tools/simulate/stations.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "tools/simulate/random.h"

namespace scanforge::simulate {
namespace {

// An explicit station only has to leave room for the tripod's legs.
constexpr double kExplicitClearance = 0.1;
constexpr double kCandidatePitch = 1.0;  // candidate grid for farthest-point sampling, m
constexpr double kNudgeStep = 0.5;       // rings searched around a grid spot, m
constexpr int kLloydIterations = 10;
constexpr double kMinObjectDistance = 1.0;
constexpr double kMaxObjectDistance = 20.0;
// On the mezzanine a surveyor keeps the tripod this far from the railings and the goods, so the
// steepest rays still land on the deck.
constexpr double kDeckClearance = 1.2;

// Open floor for a tripod: on the slab, `clearance` from the walls and from anything whose
// height range reaches the scanner's.
bool IsTripodSpot(const Warehouse& warehouse, const Eigen::Vector2d& xy, double clearance,
                  double tripod_height) {
  if (!warehouse.IsFloorAt(xy.x(), xy.y()) || InsetDepth(warehouse.hall, xy) < clearance) {
    return false;
  }
  const double z = warehouse.FloorHeight(xy.x(), xy.y());
  for (const Footprint& f : warehouse.footprints) {
    if (f.z_min > z + tripod_height + 0.2 || f.z_max < z) continue;
    if (ConvexDistance(f.polygon, xy) < clearance || ConvexContains(f.polygon, xy)) return false;
  }
  return true;
}

// Farthest-point sampling over `candidates` from the one nearest `start`.
std::vector<Eigen::Vector2d> FarthestPoints(const std::vector<Eigen::Vector2d>& candidates,
                                            const Eigen::Vector2d& start, int count) {
  std::vector<double> nearest(candidates.size(), std::numeric_limits<double>::infinity());
  size_t pick = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if ((candidates[i] - start).norm() < (candidates[pick] - start).norm()) pick = i;
  }
  std::vector<Eigen::Vector2d> out;
  while (static_cast<int>(out.size()) < count) {
    out.push_back(candidates[pick]);
    for (size_t i = 0; i < candidates.size(); ++i) {
      nearest[i] = std::min(nearest[i], (candidates[i] - candidates[pick]).norm());
    }
    pick = std::max_element(nearest.begin(), nearest.end()) - nearest.begin();
  }
  return out;
}

std::vector<Eigen::Vector2d> GridStations(const Warehouse& warehouse, const StationOptions& options,
                                          double tripod_height) {
  const Eigen::AlignedBox2d box = Bounds(warehouse.hall);
  std::vector<Eigen::Vector2d> out;
  const double s = options.spacing;
  for (double y = box.min().y() + s / 2; y < box.max().y(); y += s) {
    for (double x = box.min().x() + s / 2; x < box.max().x(); x += s) {
      const Eigen::Vector2d spot(x, y);
      bool placed = false;
      for (double radius = 0; !placed && radius <= s / 3; radius += kNudgeStep) {
        const int directions = radius == 0 ? 1 : 8;
        for (int k = 0; k < directions && !placed; ++k) {
          const double angle = 2 * M_PI * k / directions;
          const Eigen::Vector2d p =
              spot + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
          if (IsTripodSpot(warehouse, p, options.clearance, tripod_height)) {
            out.push_back(p);
            placed = true;
          }
        }
      }
    }
  }
  return out;
}

absl::StatusOr<std::vector<Eigen::Vector2d>> SpreadStations(const Warehouse& warehouse,
                                                            const StationOptions& options,
                                                            double tripod_height) {
  const Eigen::AlignedBox2d box = Bounds(warehouse.hall);
  std::vector<Eigen::Vector2d> candidates;
  for (double y = box.min().y() + kCandidatePitch / 2; y < box.max().y(); y += kCandidatePitch) {
    for (double x = box.min().x() + kCandidatePitch / 2; x < box.max().x(); x += kCandidatePitch) {
      if (IsTripodSpot(warehouse, {x, y}, options.clearance, tripod_height)) {
        candidates.emplace_back(x, y);
      }
    }
  }
  if (static_cast<int>(candidates.size()) < options.count) {
    return absl::InvalidArgumentError(absl::StrCat("stations: only ", candidates.size(),
                                                   " open spots for ", options.count, " stations"));
  }
  // Farthest-point sampling from the middle of the hall spreads them, but into the corners;
  // Lloyd iterations over the candidates then move each to the middle of its share of the floor,
  // where a surveyor would put it. Candidates are the only positions, so each stays open floor.
  std::vector<Eigen::Vector2d> out = FarthestPoints(candidates, box.center(), options.count);
  for (int iteration = 0; iteration < kLloydIterations; ++iteration) {
    std::vector<Eigen::Vector2d> sum(out.size(), Eigen::Vector2d::Zero());
    std::vector<int> members(out.size(), 0);
    for (const Eigen::Vector2d& c : candidates) {
      size_t owner = 0;
      for (size_t k = 1; k < out.size(); ++k) {
        if ((c - out[k]).squaredNorm() < (c - out[owner]).squaredNorm()) owner = k;
      }
      sum[owner] += c;
      ++members[owner];
    }
    for (size_t k = 0; k < out.size(); ++k) {
      if (members[k] == 0) continue;
      const Eigen::Vector2d centroid = sum[k] / members[k];
      out[k] =
          *std::min_element(candidates.begin(), candidates.end(),
                            [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                              return (a - centroid).squaredNorm() < (b - centroid).squaredNorm();
                            });
    }
  }
  return out;
}

}  // namespace

absl::StatusOr<std::vector<Eigen::Vector2d>> PlaceDeckStations(const Warehouse& warehouse,
                                                               const StationOptions& options) {
  if (options.mezzanine_count <= 0) return std::vector<Eigen::Vector2d>();
  if (!warehouse.mezzanine.has_value()) {
    return absl::InvalidArgumentError(
        "stations: mezzanine stations asked for, but the scene has no mezzanine");
  }
  const Deck& deck = *warehouse.mezzanine;
  const Eigen::AlignedBox2d box = Bounds(deck.outline);
  std::vector<Eigen::Vector2d> candidates;
  for (double y = box.min().y() + kNudgeStep / 2; y < box.max().y(); y += kNudgeStep) {
    for (double x = box.min().x() + kNudgeStep / 2; x < box.max().x(); x += kNudgeStep) {
      const Eigen::Vector2d p(x, y);
      if (InsetDepth(deck.outline, p) < kDeckClearance) continue;
      const bool clear = std::all_of(deck.goods.begin(), deck.goods.end(), [&](const Polygon& g) {
        return ConvexDistance(g, p) >= kDeckClearance;
      });
      if (clear) candidates.push_back(p);
    }
  }
  if (static_cast<int>(candidates.size()) < options.mezzanine_count) {
    return absl::InvalidArgumentError(absl::StrCat("stations: only ", candidates.size(),
                                                   " open spots on the mezzanine for ",
                                                   options.mezzanine_count, " stations"));
  }
  return FarthestPoints(candidates, box.center(), options.mezzanine_count);
}

absl::StatusOr<std::vector<Eigen::Vector2d>> PlaceStations(const Warehouse& warehouse,
                                                           const StationOptions& options,
                                                           double tripod_height) {
  if (!options.positions.empty()) {
    for (size_t i = 0; i < options.positions.size(); ++i) {
      const Eigen::Vector2d& p = options.positions[i];
      if (!IsTripodSpot(warehouse, p, kExplicitClearance, tripod_height)) {
        return absl::InvalidArgumentError(absl::StrCat("station ", i, " at (", p.x(), ", ", p.y(),
                                                       ") is not on open floor in the hall"));
      }
    }
    return options.positions;
  }
  if (options.count > 0) return SpreadStations(warehouse, options, tripod_height);
  if (!(options.spacing > 0)) {
    return absl::InvalidArgumentError("stations: spacing must be > 0");
  }
  std::vector<Eigen::Vector2d> out = GridStations(warehouse, options, tripod_height);
  if (out.empty()) return absl::InvalidArgumentError("stations: no open floor for a tripod");
  return out;
}

std::vector<int> AssignMovingObjects(const Warehouse& warehouse,
                                     absl::Span<const Eigen::Vector2d> stations, uint64_t seed) {
  Random rng(seed);
  std::vector<int> scan_of;
  for (const MovingObject& object : warehouse.moving_objects) {
    std::vector<int> candidates;
    for (size_t i = 0; i < stations.size(); ++i) {
      const double d = ConvexDistance(object.footprint.polygon, stations[i]);
      if (d >= kMinObjectDistance && d <= kMaxObjectDistance) {
        candidates.push_back(static_cast<int>(i));
      }
    }
    scan_of.push_back(candidates.empty() ? -1 : candidates[rng.Index(candidates.size())]);
  }
  return scan_of;
}

}  // namespace scanforge::simulate
