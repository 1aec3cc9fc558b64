// Phases 3-5 of the ground segmentation on hand-built geometry: the cone volume (3.6, 3.7), the
// voxel down-sampling, the normal filter (3.8) and the region grow (3.9, 3.10) across tiles; and
// the classification of the survey points at a wall's foot.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include "absl/strings/str_cat.h"
#include "common/survey/survey_reader.h"
#include "common/survey/survey_writer.h"
#include "gtest/gtest.h"
#include "services/ground/candidate_cache.h"
#include "services/ground/cone_volume.h"
#include "services/ground/ground_segmentation.h"
#include "services/ground/grow_step_map.h"
#include "services/ground/normal_filter.h"
#include "services/ground/point_spacing.h"
#include "services/ground/region_grow.h"
#include "services/ground/tile_window.h"
#include "services/ground/voxel_downsampler.h"
#include "tests/testing/temp_dir.h"
#include "tests/testing/test_store.h"

namespace scanforge {
namespace {

VirtualPoint At(double x, double y, double z, double span = 0.01) {
  VirtualPoint g;
  g.point = Eigen::Vector3d(x, y, z);
  g.peak_span = span;
  g.station_z = z + 1.7;
  g.band_low_deg = -55;
  return g;
}

std::string Bytes(const CandidateTile& tile) {
  std::string out;
  tile.Serialize([&](absl::string_view piece) { out.append(piece.data(), piece.size()); });
  return out;
}

absl::StatusOr<CandidateTile> Parse(absl::string_view bytes) {
  return CandidateTile::Parse([&](char* out, size_t size) {
    const size_t n = std::min(size, bytes.size());
    std::memcpy(out, bytes.data(), n);
    bytes.remove_prefix(n);
    return n;
  });
}

// The seeds of `inliers` over every tile of `tiles`, read from `cache`.
absl::StatusOr<SeedSearch> FindSeeds(const std::vector<VirtualPoint>& inliers,
                                     const GroundTiles& tiles, CandidateCache& cache,
                                     double tile_size, double reach_margin = 0) {
  SeedFinder finder(inliers, tile_size, reach_margin);
  for (const auto& state : tiles.all()) {
    absl::StatusOr<std::shared_ptr<const CandidateTile>> tile = cache.Get(state->coord);
    if (!tile.ok()) return tile.status();
    finder.Add(*state, **tile);
  }
  return std::move(finder).Result();
}

TEST(PointSpacingTest, AngularStepFromTheGridOrThePointCount) {
  v1::ScanRecord gridded;
  gridded.set_columns(5236);  // 2π / 1.2 mrad
  gridded.set_point_count(1);
  EXPECT_NEAR(ScanAngularStep(gridded), 1.2e-3, 1e-6);
  // Without a grid: 360° × 150° at 10 mrad holds 2π × 2.618 / 1e-4 points.
  v1::ScanRecord loose;
  loose.set_point_count(static_cast<uint64_t>(2 * M_PI * 150 * M_PI / 180 / 1e-4));
  EXPECT_NEAR(ScanAngularStep(loose), 0.01, 1e-6);
  EXPECT_EQ(ScanAngularStep(v1::ScanRecord()), 0);
}

// Rings (ρ² + h²) ω / h apart: at h = 1.5 m, ω = 15 mrad, 0.1125 m at 3 m, 0.225 m at 4.5 m.
TEST(GrowStepMapTest, StepGrowsWithTheFinestStationsRingSpacing) {
  GrowStepMap::Options options;
  options.ring_factor = 2.5;
  options.min_step = 0.35;
  options.max_step = 0.7;
  options.cell = 0.25;
  const GrowStepMap one({{0.125, 0.125, 1.5, 0.015}}, -20, -20, 20, 20, options);
  EXPECT_FLOAT_EQ(one.At(0.125, 0.125), 0.35f);          // under the station: τ
  EXPECT_FLOAT_EQ(one.At(3.125, 0.125), 0.35f);          // 2.5 × 0.1125 < τ
  EXPECT_NEAR(one.At(4.625, 0.125), 2.5 * 0.225, 1e-6);  // ρ = 4.5
  EXPECT_FLOAT_EQ(one.At(10.125, 0.125), 0.7f);          // capped
  EXPECT_FLOAT_EQ(one.At(30, 0), 0.7f);                  // outside the footprint
  // A second, denser station (5 mrad) 6 m away decides the places it rings more finely.
  const GrowStepMap two({{0.125, 0.125, 1.5, 0.015}, {6.125, 0.125, 1.5, 0.005}}, -20, -20, 20, 20,
                        options);
  EXPECT_FLOAT_EQ(two.At(4.625, 0.125), 0.35f);           // 1.5 m from the second
  EXPECT_NEAR(two.At(-4.375, 0.125), 2.5 * 0.225, 1e-6);  // the first's side
}

TEST(ConeVolumeTest, IntersectionOfDoubleCones) {
  // Two virtual points 10 m apart at heights 0 and 0.1 (a 1 % slope), η = 1 cm.
  ConeVolume volume({At(0, 0, 0), At(10, 0, 0.1)}, ConeVolume::Slopes{});
  ConeVolume::Region region = volume.RegionFor(-5, -5, 15, 5);
  // Below the first: |z| <= 0.005 from it, and |z - 0.1| <= 0.005 + 0.2 from the other.
  EXPECT_TRUE(region.Contains(0, 0, 0.004));
  EXPECT_FALSE(region.Contains(0, 0, 0.006));
  EXPECT_FALSE(region.Contains(0, 0, -0.006));
  // Halfway: 0.005 + 0.02 * 5 = 0.105 from each, so z in [-0.005, 0.105].
  EXPECT_TRUE(region.Contains(5, 0, 0.104));
  EXPECT_FALSE(region.Contains(5, 0, 0.106));
  EXPECT_TRUE(region.Contains(5, 0, -0.004));
  EXPECT_FALSE(region.Contains(5, 0, -0.006));
  // Off the axis the bound uses the horizontal distance: at (0, 3), |z| <= 0.005 + 0.06.
  EXPECT_TRUE(region.Contains(0, 3, 0.064));
  EXPECT_FALSE(region.Contains(0, 3, 0.066));
}

// Stations at (2, 5) and (8, 5) in a 10 × 10 m hall, and a second scan of the first from
// (2.1, 5): the cells meet at x = 5.05, so each reaches its half's far corners, (5.05, 0) and
// (5.05, 10), not 3/4 of the 6 m between them. A scan of the first station that saw only x < 4
// reaches (4, 0); a scan without an origin gets the lone reach.
TEST(StationReachTest, FarthestPointOfEachStationsCell) {
  auto scan = [](double x, double y, double max_x) {
    v1::ScanRecord s;
    s.mutable_origin()->set_x(x);
    s.mutable_origin()->set_y(y);
    s.mutable_bounds()->mutable_max()->set_x(max_x);
    s.mutable_bounds()->mutable_max()->set_y(10);
    return s;
  };
  v1::BoundingBox hall;
  hall.mutable_max()->set_x(10);
  hall.mutable_max()->set_y(10);
  SpacingRule rule;
  std::vector<v1::ScanRecord> scans = {scan(2, 5, 10), scan(8, 5, 10), scan(2.1, 5, 10),
                                       scan(2, 5, 4), v1::ScanRecord()};
  scans[4].set_point_count(10);
  const std::vector<double> reach = StationReach(scans, hall, rule);
  ASSERT_EQ(reach.size(), 5u);
  const double step = std::sqrt(2) * 10.0 / 200;  // the sampling grid's diagonal
  EXPECT_NEAR(reach[0], std::hypot(3.05, 5.0), step);
  EXPECT_NEAR(reach[1], std::hypot(2.95, 5.0), step);
  EXPECT_NEAR(reach[2], std::hypot(2.95, 5.0), step);
  EXPECT_NEAR(reach[3], std::hypot(2.0, 5.0), step);
  EXPECT_EQ(reach[4], rule.lone_reach_m);
  // No footprint: every scan gets the lone reach.
  EXPECT_EQ(StationReach(scans, v1::BoundingBox(), rule)[0], rule.lone_reach_m);
}

TEST(ConeVolumeTest, RampsRaiseTheBoundUpToTheirRise) {
  // One station; the floor may rise 15 % near it, but never more than I_max d + 0.3 m.
  ConeVolume volume({At(0, 0, 0)}, {.max_slope = 0.02, .floor_slope = 0.15, .ramp_rise = 0.3});
  ConeVolume::Region region = volume.RegionFor(-20, -20, 20, 20);
  EXPECT_TRUE(region.Contains(1, 0, 0.005 + 0.149));  // 15 % over 1 m
  EXPECT_FALSE(region.Contains(1, 0, 0.005 + 0.151));
  EXPECT_TRUE(region.Contains(10, 0, 0.005 + 0.499));  // 0.02 * 10 + 0.3
  EXPECT_FALSE(region.Contains(10, 0, 0.005 + 0.501));
  EXPECT_TRUE(region.Contains(10, 0, -0.504));  // the same below
}

TEST(ConeVolumeTest, ARampStartsAtTheVirtualPointsRing) {
  // The virtual point's height was measured on a ring 1.2 m out: a station at a ramp's foot may
  // stand 15 % × 1.2 m above it, and the ramp climbs on from there.
  VirtualPoint g = At(0, 0, 0);
  g.ring_radius = 1.2;
  ConeVolume volume({g}, {.max_slope = 0.02, .floor_slope = 0.15, .ramp_rise = 0.5});
  ConeVolume::Region region = volume.RegionFor(-20, -20, 20, 20);
  EXPECT_TRUE(region.Contains(1, 0, 0.005 + 0.329));  // 15 % over 1 + 1.2 m
  EXPECT_FALSE(region.Contains(1, 0, 0.005 + 0.331));
  EXPECT_TRUE(region.Contains(10, 0, 0.005 + 0.699));  // I_max d + R still caps it
  EXPECT_FALSE(region.Contains(10, 0, 0.005 + 0.701));
  // The thesis's cone (s = I_max) is unchanged by the ring.
  ConeVolume thesis({g}, {.max_slope = 0.02, .floor_slope = 0.02, .ramp_rise = 0});
  EXPECT_TRUE(thesis.RegionFor(-20, -20, 20, 20).Contains(5, 0, 0.005 + 0.099));
  EXPECT_FALSE(thesis.RegionFor(-20, -20, 20, 20).Contains(5, 0, 0.005 + 0.101));
}

TEST(ConeVolumeTest, RegionKeepsOnlyDecidingCones) {
  // A row of stations along x; a small square near one of them is bounded by it alone.
  std::vector<VirtualPoint> row;
  for (int i = 0; i < 20; ++i) row.push_back(At(10.0 * i, 0, 0));
  // With ramps too (slope 0.15 up to 0.3 m above I_max): the pruning still answers exactly.
  ConeVolume volume(row, {.max_slope = 0.02, .floor_slope = 0.15, .ramp_rise = 0.3});
  ConeVolume::Region near = volume.RegionFor(49.5, -0.5, 50.5, 0.5);
  EXPECT_LE(near.cone_count(), 3u);
  // The pruned region answers like the full one everywhere in its square.
  ConeVolume::Region full = volume.RegionFor(-1000, -1000, 1000, 1000);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5), h(-0.4, 0.4);
  for (int i = 0; i < 2000; ++i) {
    const double x = 50 + u(rng), y = u(rng), z = h(rng);
    ASSERT_EQ(near.Contains(x, y, z), full.Contains(x, y, z)) << x << " " << y << " " << z;
  }
}

TEST(VoxelDownsamplerTest, MergesIntoCentroidsSortedByCell) {
  CandidateLayout layout{TileCoord{1, -1}, 10, 0.005, 0.025};
  VoxelDownsampler downsampler(layout);
  // Two points in one voxel near the tile's origin (10, -10), one far away.
  downsampler.Add(10.001, -9.999, 0.001);
  downsampler.Add(10.003, -9.997, 0.003);
  downsampler.Add(19.9, -0.1, 0.5);
  EXPECT_EQ(downsampler.points(), 3u);
  CandidateTile tile = std::move(downsampler).Build();
  ASSERT_EQ(tile.size(), 2u);
  EXPECT_NEAR(tile.WorldX(0), 10.002, 1e-5);
  EXPECT_NEAR(tile.WorldY(0), -9.998, 1e-5);
  EXPECT_NEAR(tile.z[0], 0.002, 1e-6);
  EXPECT_EQ(tile.count[0], 2u);
  EXPECT_EQ(tile.voxel[0], layout.VoxelOf(10.001, -9.999, 0.001));
  EXPECT_NEAR(tile.WorldX(1), 19.9, 1e-5);
  EXPECT_EQ(tile.cell_start.front(), 0u);
  EXPECT_EQ(tile.cell_start.back(), 2u);
  // Round trip through the scratch format.
  absl::StatusOr<CandidateTile> parsed = Parse(Bytes(tile));
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(parsed->voxel, tile.voxel);
  EXPECT_EQ(parsed->z, tile.z);
  EXPECT_FALSE(Parse(Bytes(tile).substr(0, 40)).ok());
  EXPECT_FALSE(Parse(Bytes(tile).substr(0, Bytes(tile).size() - 1)).ok());
  EXPECT_FALSE(Parse(Bytes(tile) + "x").ok());
}

// Every voxel's centroid and count against a double-precision reference, at the default voxel
// (a head per voxel column) and at 1 mm (five columns a head and axis), with points on and just
// outside the tile's edges, which take the edge voxels.
TEST(VoxelDownsamplerTest, MatchesAReferenceAtEveryHeadSpan) {
  for (double voxel : {0.005, 0.001}) {
    SCOPED_TRACE(voxel);
    CandidateLayout layout{TileCoord{-2, 3}, 10, voxel, 0.025};
    VoxelDownsampler downsampler(layout);
    struct Sum {
      double x = 0, y = 0, z = 0;
      uint32_t n = 0;
    };
    std::map<uint64_t, Sum> reference;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1e-9, 10 + 1e-9), h(-0.04, 0.04);
    auto add = [&](double x, double y, double z) {
      downsampler.Add(x, y, z);
      const VoxelIndex k = layout.IndexOf(x, y, z);
      ASSERT_GE(k.x, 0);
      ASSERT_LT(k.x, layout.voxels_per_side());
      Sum& s = reference[layout.VoxelOf(x, y, z)];
      s.x += x - layout.origin_x(), s.y += y - layout.origin_y(), s.z += z, ++s.n;
    };
    // Clusters, so that voxels hold several points.
    for (int c = 0; c < 20000; ++c) {
      const double x = layout.origin_x() + u(rng), y = layout.origin_y() + u(rng), z = h(rng);
      for (int k = 0; k < 4; ++k) add(x + k * 1e-4, y - k * 1e-4, z + k * 2e-4);
    }
    add(layout.origin_x() + 10, layout.origin_y() + 10, 0.001);  // the far corner
    add(layout.origin_x() - 1e-7, layout.origin_y() + 5, 0.001);
    EXPECT_EQ(downsampler.voxels(), reference.size());
    CandidateTile tile = std::move(downsampler).Build();
    ASSERT_EQ(tile.size(), reference.size());
    for (uint32_t i = 0; i < tile.size(); ++i) {
      const Sum& s = reference.at(tile.voxel[i]);
      ASSERT_EQ(tile.count[i], s.n);
      ASSERT_NEAR(tile.x[i], s.x / s.n, 2e-6);
      ASSERT_NEAR(tile.y[i], s.y / s.n, 2e-6);
      ASSERT_NEAR(tile.z[i], s.z / s.n, 1e-7);
    }
    // Sorted by index cell.
    for (int c = 0; c + 1 < static_cast<int>(tile.cell_start.size()); ++c) {
      for (uint32_t i = tile.cell_start[c]; i < tile.cell_start[c + 1]; ++i) {
        const int cells = layout.cells();
        ASSERT_EQ(std::clamp(static_cast<int>(tile.x[i] / 0.025), 0, cells - 1) +
                      cells * std::clamp(static_cast<int>(tile.y[i] / 0.025), 0, cells - 1),
                  c);
      }
    }
  }
}

TEST(CandidateTileTest, HalosHoldTheCellsAlongEachEdgeWithTheirSourceIndex) {
  CandidateLayout layout{TileCoord{0, 0}, 10, 0.005, 0.025};
  VoxelDownsampler downsampler(layout);
  // One point in the middle of every 2.5 cm index cell: 400 x 400 cells.
  for (int cy = 0; cy < 400; ++cy) {
    for (int cx = 0; cx < 400; ++cx) downsampler.Add(cx * 0.025 + 0.0125, cy * 0.025 + 0.0125, 0);
  }
  CandidateTile tile = std::move(downsampler).Build();
  ASSERT_EQ(tile.size(), 160000u);
  CandidateTile east = tile.Halo(1, 0, 2);  // what the tile's eastern neighbour needs
  EXPECT_EQ(east.cell_x0, 398);
  EXPECT_EQ(east.cells_x, 2);
  EXPECT_EQ(east.cells_y, 400);
  ASSERT_EQ(east.size(), 800u);
  for (uint32_t i = 0; i < east.size(); ++i) {
    ASSERT_EQ(east.x[i], tile.x[east.Source(i)]);
    ASSERT_GT(east.WorldX(i), 9.95);
  }
  CandidateTile south_west = tile.Halo(-1, -1, 2);
  EXPECT_EQ(south_west.size(), 4u);
  EXPECT_LT(south_west.WorldX(3), 0.05);
  EXPECT_LT(south_west.WorldY(3), 0.05);
  absl::StatusOr<CandidateTile> parsed = Parse(Bytes(east));
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed->source, east.source);
  EXPECT_EQ(parsed->cell_x0, 398);
}

// A 10 m tile of 5 mm-spaced floor at z = f(x, y), optionally with a 20 cm box on it.
CandidateTile Floor(TileCoord coord, double (*f)(double, double), bool box) {
  CandidateLayout layout{coord, 10, 0.005, 0.025};
  VoxelDownsampler downsampler(layout);
  for (double u = 0.0025; u < 2; u += 0.005) {
    for (double v = 0.0025; v < 2; v += 0.005) {
      const double x = layout.origin_x() + 4 + u, y = layout.origin_y() + 4 + v;
      const bool on_box = box && u > 0.8 && u < 1.2 && v > 0.8 && v < 1.2;
      downsampler.Add(x, y, on_box ? 0.2 : f(x, y));
    }
  }
  return std::move(downsampler).Build();
}

double Level(double, double) { return 0; }
double Corrugated(double x, double) { return 0.03 * std::sin(x * 2 * M_PI / 0.2); }

TEST(NormalFilterTest, KeepsLevelDropsSteep) {
  TempDir dir;
  auto cache = *CandidateCache::Create(dir.path() + "/scratch", 64 << 20, 2);
  ASSERT_TRUE(cache->Put(Floor({0, 0}, Level, false)).ok());
  ASSERT_TRUE(cache->Put(Floor({1, 0}, Corrugated, false)).ok());
  NormalFilterOptions options;
  options.radius = 0.05;
  options.max_angle_rad = std::atan(5 * 0.02);
  for (int tx : {0, 1}) {
    absl::StatusOr<TileWindow> window = TileWindow::Load(*cache, {tx, 0});
    ASSERT_TRUE(window.ok());
    TileBits keep(window->center().size()), sloped(window->center().size());
    NormalFilterCounts counts = FilterNormals(*window, options, keep, sloped);
    EXPECT_EQ(counts.sloped, 0u);  // no level_angle_rad: nothing is a ramp
    EXPECT_EQ(counts.kept + counts.dropped + counts.without_normal, window->center().size());
    if (tx == 0) {
      EXPECT_EQ(counts.dropped, 0u);
      EXPECT_EQ(counts.without_normal, 0u);
    } else {
      // A ±3 cm corrugation of 20 cm pitch: slopes up to ~94 %, level only at its crests.
      EXPECT_GT(counts.dropped, counts.kept);
    }
  }
}

// The normal filter (θ_max = atan(5 × 0.02)) over one tile of candidates, alone in its cache.
struct FilteredTile {
  std::unique_ptr<CandidateCache> cache;
  std::optional<TileWindow> window;
  TileBits keep, sloped;
  NormalFilterCounts counts;
  const CandidateTile& tile() const { return window->center(); }
};
FilteredTile FilterOneTile(const TempDir& dir, CandidateTile tile, double radius) {
  FilteredTile out;
  out.cache = *CandidateCache::Create(dir.path() + "/scratch", 64 << 20, 2);
  const TileCoord coord = tile.layout.tile;
  EXPECT_TRUE(out.cache->Put(std::move(tile)).ok());
  absl::StatusOr<TileWindow> window = TileWindow::Load(*out.cache, coord);
  EXPECT_TRUE(window.ok()) << window.status();
  out.window = *std::move(window);
  out.keep = TileBits(out.tile().size());
  out.sloped = TileBits(out.tile().size());
  NormalFilterOptions options;
  options.radius = radius;
  options.max_angle_rad = std::atan(5 * 0.02);
  out.counts = FilterNormals(*out.window, options, out.keep, out.sloped);
  return out;
}

// A sparse scan's floor beside a wall: rows of points 30 cm apart (one in a 10 cm sphere), a wall
// at x = 4.95 whose lowest points are 2 cm up; and a 20 cm high face whose top row ends at 0.5 m.
TEST(NormalFilterTest, SparseFloorBesideAWallIsLeftToTheGrowATopsEdgeIsNot) {
  TempDir dir;
  CandidateLayout layout{{0, 0}, 10, 0.005, 0.025};
  VoxelDownsampler downsampler(layout);
  for (double y = 4.0025; y < 6; y += 0.03) {
    for (double x : {4.0025, 4.3025, 4.6025, 4.9025}) downsampler.Add(x, y, 0.0025);
  }
  for (double y = 4.0025; y < 6; y += 0.01) {
    for (double z = 0.0225; z < 1; z += 0.01) downsampler.Add(4.9525, y, z);
    for (double z = 0.3025; z < 0.5; z += 0.01) downsampler.Add(2.0025, y, z);
  }
  const FilteredTile filtered = FilterOneTile(dir, std::move(downsampler).Build(), 0.1);
  const CandidateTile& tile = filtered.tile();
  const TileBits& keep = filtered.keep;
  int floor_beside_wall = 0, tops_edge = 0;
  for (uint32_t i = 0; i < tile.size(); ++i) {
    const double x = tile.WorldX(i), y = tile.WorldY(i), z = tile.z[i];
    if (y < 4.2 || y > 5.8) continue;  // the walls' ends
    if (z < 0.01) {
      EXPECT_TRUE(keep.Test(i)) << "floor at x " << x << " y " << y;
      floor_beside_wall += x > 4.9;
    } else if (x > 4.9) {
      EXPECT_FALSE(keep.Test(i)) << "wall at y " << y << " z " << z;
    } else {
      EXPECT_FALSE(keep.Test(i)) << "face at y " << y << " z " << z;
      tops_edge += z > 0.49;
    }
  }
  EXPECT_GT(floor_beside_wall, 40);
  EXPECT_GT(tops_edge, 100);
}

// One scan ring of a sparse survey's far floor: points 4 cm apart along it, scattered 2 mm
// across by the range noise and 0.8 mm in height with them (a grazing ray's noise is mostly
// along it). A plane through that jitter leans 22°; the ring spans no plane, and is left to the
// grow rather than dropped as steep.
TEST(NormalFilterTest, AJitteredScanRingHasNoNormal) {
  TempDir dir;
  CandidateLayout layout{{0, 0}, 10, 0.025, 0.05};
  VoxelDownsampler downsampler(layout);
  int k = 0;
  for (double y = 4.0125; y < 6; y += 0.04, ++k) {
    const double across = (k % 3 == 0 ? 1 : k % 3 == 1 ? -1 : 0) * 0.002;
    downsampler.Add(4.0125 + across, y, 0.0125 + 0.4 * across);
  }
  const FilteredTile filtered = FilterOneTile(dir, std::move(downsampler).Build(), 0.1);
  const CandidateTile& tile = filtered.tile();
  const TileBits& keep = filtered.keep;
  const NormalFilterCounts& counts = filtered.counts;
  EXPECT_EQ(counts.dropped, 0u);
  EXPECT_EQ(counts.without_normal, tile.size());
  for (uint32_t i = 0; i < tile.size(); ++i) EXPECT_TRUE(keep.Test(i)) << tile.WorldY(i);
}

// A 6 cm square rack upright, 1 m tall, on 5 mm-spaced floor. At any height the faces' points
// around a corner lie level with each other (an L in plan), which fits a level plane once the
// points above and below are left out; but those rise and fall about the point, where a wall's
// rise above the floor at its foot. No face point is kept; the floor at the foot is.
TEST(NormalFilterTest, AnUprightsCornerIsNotACrease) {
  TempDir dir;
  CandidateLayout layout{{0, 0}, 10, 0.005, 0.025};
  VoxelDownsampler downsampler(layout);
  const double lo = 5, hi = 5.06;
  auto inside = [&](double x, double y) { return x > lo && x < hi && y > lo && y < hi; };
  for (double x = 4.7025; x < 5.36; x += 0.005) {
    for (double y = 4.7025; y < 5.36; y += 0.005) {
      if (!inside(x, y)) downsampler.Add(x, y, 0.0005);
    }
  }
  for (double z = 0.0025; z < 1; z += 0.005) {
    for (double t = lo + 0.0025; t < hi; t += 0.005) {
      downsampler.Add(lo, t, z);
      downsampler.Add(hi, t, z);
      downsampler.Add(t, lo, z);
      downsampler.Add(t, hi, z);
    }
  }
  const FilteredTile filtered = FilterOneTile(dir, std::move(downsampler).Build(), 0.05);
  const CandidateTile& tile = filtered.tile();
  const TileBits& keep = filtered.keep;
  const NormalFilterCounts& counts = filtered.counts;
  int face_kept = 0, foot = 0, foot_kept = 0;
  for (uint32_t i = 0; i < tile.size(); ++i) {
    const double x = tile.WorldX(i), y = tile.WorldY(i), z = tile.z[i];
    if (z > 0.05 && z < 0.95) {
      face_kept += keep.Test(i);
    } else if (z < 0.001 && std::max({lo - x, x - hi, lo - y, y - hi}) < 0.02) {
      ++foot;
      foot_kept += keep.Test(i);
    }
  }
  EXPECT_EQ(face_kept, 0);
  EXPECT_GT(foot, 100);
  EXPECT_EQ(foot_kept, foot);
  EXPECT_GT(counts.creases, 0u);
}

TEST(RegionGrowTest, GrowsAcrossTileBordersAndStopsAtSteps) {
  TempDir dir;
  auto cache = *CandidateCache::Create(dir.path() + "/scratch", 64 << 20, 2);
  // A level floor strip running across two tiles, 5 mm grid, and a plateau 1 cm higher that
  // touches it: reachable only by a step of 1 cm within 5 mm, far steeper than I_max.
  GroundTiles tiles;
  for (int tx : {0, 1}) {
    CandidateLayout layout{TileCoord{tx, 0}, 10, 0.005, 0.025};
    VoxelDownsampler downsampler(layout);
    for (double x = tx * 10 + 0.0025; x < tx * 10 + 10; x += 0.005) {
      for (double y = 5.0025; y < 5.2; y += 0.005) downsampler.Add(x, y, 0);
      if (tx == 1) {
        for (double y = 5.2025; y < 5.4; y += 0.005) downsampler.Add(x, y, 0.01);
      }
    }
    CandidateTile tile = std::move(downsampler).Build();
    GroundTileState& state = tiles.Add(layout.tile, tile.size());
    for (size_t i = 0; i < tile.size(); ++i) state.keep.Set(i);
    ASSERT_TRUE(cache->Put(std::move(tile)).ok());
  }
  absl::StatusOr<SeedSearch> seeds = FindSeeds({At(1, 5.1, 0)}, tiles, *cache, 10);
  ASSERT_TRUE(seeds.ok());
  ASSERT_EQ(seeds->seeds.size(), 1u);
  EXPECT_NEAR(seeds->seeds[0].point.z(), 0, 1e-6);
  // Δ_xy = 1.7 m * tan(35°).
  EXPECT_NEAR(seeds->seeds[0].search_radius, 1.7 * std::tan(35 * M_PI / 180), 1e-9);
  for (int threads : {1, 2}) {
    for (const auto& state : tiles.all()) state->member = TileBits(state->keep.size());
    RegionGrowOptions options;
    options.threads = threads;
    absl::StatusOr<uint64_t> members = GrowRegion(seeds->seeds, tiles, *cache, options);
    ASSERT_TRUE(members.ok()) << members.status();
    // Both tiles' strips (2000 x 40 points), none of the plateau (2000 x 40 more in tile 1).
    EXPECT_EQ(*members, 2u * 2000 * 40) << threads << " threads";
  }
  // A virtual point whose blind spot nobody saw gets no seed, and says why.
  absl::StatusOr<SeedSearch> none = FindSeeds({At(50, 50, 0)}, tiles, *cache, 10);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->seeds.empty());
  ASSERT_EQ(none->unseeded.size(), 1u);
  EXPECT_NE(none->unseeded[0].reason.find("no floor candidate"), std::string::npos);

  // 1.29 m from the strip, past Δ_xy = 1.7 tan(35°) = 1.19 m: no seed, unless the search reaches
  // one grow step (15 cm) past the blind cone's edge, as the segmentation's does.
  const VirtualPoint beside = At(1, 5.0025 - 1.29, 0);
  absl::StatusOr<SeedSearch> edge = FindSeeds({beside}, tiles, *cache, 10);
  ASSERT_TRUE(edge.ok());
  EXPECT_TRUE(edge->seeds.empty());
  edge = FindSeeds({beside}, tiles, *cache, 10, /*reach_margin=*/0.15);
  ASSERT_TRUE(edge.ok());
  ASSERT_EQ(edge->seeds.size(), 1u);
  EXPECT_NEAR(edge->seeds[0].point.y(), 5.0025, 1e-3);
}

TEST(CandidateCacheTest, EvictsToDiskAndReadsBack) {
  TempDir dir;
  // Room for about one tile: the others go to disk and come back intact.
  auto cache = *CandidateCache::Create(dir.path() + "/scratch", 16 << 20, 2);
  for (int tx = 0; tx < 4; ++tx) ASSERT_TRUE(cache->Put(Floor({tx, 0}, Level, tx == 2)).ok());
  for (int tx = 0; tx < 4; ++tx) {
    absl::StatusOr<std::shared_ptr<const CandidateTile>> tile = cache->Get({tx, 0});
    ASSERT_TRUE(tile.ok());
    ASSERT_NE(*tile, nullptr);
    EXPECT_EQ((*tile)->layout.tile.tx, tx);
    EXPECT_EQ((*tile)->size(), 400u * 400u);
  }
  EXPECT_GT(cache->traffic().loads, 0);
  EXPECT_EQ(*cache->Get({9, 9}), nullptr);
}

TEST(CandidateCacheTest, ThreadsReadingAndEvictingAtOnceGetTheTilesIntact) {
  TempDir dir;
  // Room for about one tile of four: the threads read back and write out at the same time.
  auto cache = *CandidateCache::Create(dir.path() + "/scratch", 6 << 20, 2);
  std::vector<float> first_z;
  for (int tx = 0; tx < 4; ++tx) {
    CandidateTile tile = Floor({tx, 0}, Level, tx % 2 == 1);
    first_z.push_back(tile.z[tile.size() / 2]);
    ASSERT_TRUE(cache->Put(std::move(tile)).ok());
  }
  EXPECT_FALSE(cache->Put(Floor({0, 0}, Level, false)).ok());
  std::atomic<int> bad{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 12; ++round) {
        const int tx = (t + round) % 4;
        absl::StatusOr<TileWindow> window = TileWindow::Load(*cache, {tx, 0});
        if (!window.ok() || window->center().size() != 400u * 400u ||
            window->center().z[window->center().size() / 2] != first_z[tx] ||
            (tx > 0) != (window->tile(3) != nullptr)) {
          ++bad;
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(bad, 0);
  EXPECT_GT(cache->traffic().loads, 0);
  EXPECT_GT(cache->traffic().stores, 0);
}

// Level floor in strips 10 cm wide along y = 10 m and along x = 10 and 20 m over tiles (0..2,
// 0..1), so that the region crosses every tile border; corrugated for x < 3 on the first strip
// (dropped by the normals) and 1 cm higher for x > 27 (a step the grow cannot climb).
std::vector<CandidateTile> Strips() {
  std::map<TileCoord, VoxelDownsampler> tiles;
  auto add = [&](double x, double y) {
    const TileCoord coord = TileOf(x, y, 10);
    auto it = tiles.try_emplace(coord, CandidateLayout{coord, 10, 0.005, 0.025}).first;
    const double z = x < 3 ? Corrugated(x, y) : x > 27 ? 0.01 : 0;
    it->second.Add(x, y, z);
  };
  for (double u = 0.0025; u < 30; u += 0.005) {
    for (double v = 9.9525; v < 10.05; v += 0.005) add(u, v);
  }
  for (double x0 : {10.0, 20.0}) {
    for (double v = 0.0025; v < 20; v += 0.005) {
      if (v < 9.95 || v > 10.05) {
        for (double u = x0 - 0.0475; u < x0 + 0.05; u += 0.005) add(u, v);
      }
    }
  }
  std::vector<CandidateTile> out;
  for (auto& [coord, downsampler] : tiles) out.push_back(std::move(downsampler).Build());
  return out;
}

struct StripsOutcome {
  std::map<TileCoord, std::vector<bool>> keep, member;
  CandidateCache::Traffic normals, grow;  // the cache's traffic in each pass
};

// Phases 4 and 5 over Strips() through a cache of `capacity` bytes.
StripsOutcome SegmentStrips(int64_t capacity) {
  TempDir dir;
  auto cache = *CandidateCache::Create(dir.path() + "/scratch", capacity, 2);
  GroundTiles tiles;
  for (CandidateTile& tile : Strips()) {
    tiles.Add(tile.layout.tile, tile.size());
    EXPECT_TRUE(cache->Put(std::move(tile)).ok());
  }
  StripsOutcome outcome;
  const CandidateCache::Traffic start = cache->traffic();
  NormalFilterOptions normals;
  normals.max_angle_rad = std::atan(5 * 0.02);
  // As GroundSegmentation does: the seeds are searched tile by tile in the normal pass.
  SeedFinder finder({At(15, 10, 0)}, 10, /*reach_margin=*/0);
  for (const auto& state : tiles.all()) {
    absl::StatusOr<TileWindow> window = TileWindow::Load(*cache, state->coord);
    EXPECT_TRUE(window.ok()) << window.status();
    if (!window.ok()) continue;
    FilterNormals(*window, normals, state->keep, state->sloped);
    finder.Add(*state, window->center());
  }
  const CandidateCache::Traffic filtered = cache->traffic();
  outcome.normals = filtered - start;
  const SeedSearch seeds = std::move(finder).Result();
  EXPECT_EQ(seeds.seeds.size(), 1u);
  RegionGrowOptions grow;
  grow.threads = 2;
  absl::StatusOr<uint64_t> members = GrowRegion(seeds.seeds, tiles, *cache, grow);
  EXPECT_TRUE(members.ok()) << members.status();
  outcome.grow = cache->traffic() - filtered;
  for (const auto& state : tiles.all()) {
    for (size_t i = 0; i < state->keep.size(); ++i) {
      outcome.keep[state->coord].push_back(state->keep.Test(i));
      outcome.member[state->coord].push_back(state->member.Test(i));
    }
  }
  return outcome;
}

TEST(CandidateCacheTest, ACacheSmallerThanTheTilesGivesTheSameNormalsAndRegion) {
  int64_t whole = 0, halos = 0;
  size_t tile_count = 0;
  for (const CandidateTile& tile : Strips()) {
    whole = std::max<int64_t>(whole, tile.bytes());
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx != 0 || dy != 0) halos += tile.Halo(dx, dy, 2).bytes();
      }
    }
    ++tile_count;
  }
  ASSERT_EQ(tile_count, 6u);
  const StripsOutcome all = SegmentStrips(int64_t{1} << 30);
  EXPECT_EQ(all.normals.loads + all.grow.loads, 0);
  // Room for the halos and two whole tiles of the six.
  const StripsOutcome some = SegmentStrips(halos + 2 * whole);
  EXPECT_EQ(some.keep, all.keep);
  EXPECT_EQ(some.member, all.member);
  // A pass over the tiles reads each whole tile back at most once, and no halo.
  EXPECT_GT(some.normals.loads, 0);
  EXPECT_LE(some.normals.loads, 6);
  EXPECT_GT(some.grow.loads, 0);
  // Less than a tile: everything goes through the scratch files, halos included.
  const StripsOutcome none = SegmentStrips(whole / 2);
  EXPECT_EQ(none.keep, all.keep);
  EXPECT_EQ(none.member, all.member);
  EXPECT_GT(none.normals.loads, 6);
  // The region: not the corrugation, nor the floor beyond it or beyond the step.
  size_t kept = 0, members = 0;
  for (const auto& [coord, bits] : all.member) {
    members += std::count(bits.begin(), bits.end(), true);
    kept += std::count(all.keep.at(coord).begin(), all.keep.at(coord).end(), true);
  }
  EXPECT_GT(members, 0u);
  EXPECT_LT(members, kept);
}

// Classification at a wall's foot: level floor seen from one station 1.5 m away from a wall.
// The wall stands inside a voxel column and the floor 0.5 mm into a voxel layer, so the wall's
// lowest millimetres share their voxels with the floor in front of it. With the thesis's 5 mm
// voxels, and with the 2 cm ones a 5 mrad survey derives (a foot strip 6 cm wide, where the
// floor must be fitted beyond wall_foot_floor_radius).
// A committed survey `id` of one scan from `origin` holding `block`.
absl::StatusOr<SurveyReader> OneScanSurvey(TestStore& store, const std::string& id,
                                           const Eigen::Vector3d& origin, const PointBlock& block) {
  SurveyWriter writer(store.store.get(), Fence{}, id, "g", SurveyWriterOptions());
  ScanInfo info;
  info.name = "station";
  info.origin = origin;
  if (absl::Status s = writer.BeginScan(info, "built"); !s.ok()) return s;
  if (absl::Status s = writer.Add(block); !s.ok()) return s;
  if (absl::Status s = writer.EndScan(); !s.ok()) return s;
  absl::StatusOr<v1::SurveyRecord> record = writer.Finish(id, 0);
  if (!record.ok()) return record.status();
  const StoreWrite commit = SurveyWriter::Commit(*record);
  if (absl::Status s = store.store->Write(Fence{}, {&commit, 1}); !s.ok()) return s;
  return SurveyReader::Open(store.store.get(), id);
}

// A level floor from one station at (3, 5), 1.5 m up, on a 2 cm grid over [1, 12] × [1, 9] m,
// with `raised` rectangles 10 cm higher (a step the grow cannot climb). The warnings of the run.
std::vector<std::string> UnreachedWarnings(
    const std::vector<std::array<double, 4>>& raised) {  // min_x, min_y, max_x, max_y
  TestStore store;
  PointBlock block;
  for (int i = 0; i < 550; ++i) {
    for (int j = 0; j < 400; ++j) {
      const double x = 1.01 + 0.02 * i, y = 1.01 + 0.02 * j;
      bool up = false;
      for (const auto& r : raised) up |= x >= r[0] && x < r[2] && y >= r[1] && y < r[3];
      block.x.push_back(x);
      block.y.push_back(y);
      block.z.push_back(up ? 0.1 : 0.0);
    }
  }
  absl::StatusOr<SurveyReader> survey =
      OneScanSurvey(store, "steps", Eigen::Vector3d(3, 5, 1.5), block);
  EXPECT_TRUE(survey.ok()) << survey.status();
  GroundOptions options;
  options.virtual_points.auto_band = false;
  options.voxel_size = 0.02;
  options.normal_radius = options.grow_radius = 0.1;
  absl::StatusOr<std::unique_ptr<GroundSegmentation>> segmentation =
      GroundSegmentation::Create(&*survey, options, store.dir.path() + "/scratch");
  EXPECT_TRUE(segmentation.ok()) << segmentation.status();
  absl::StatusOr<GroundResult> result =
      (*segmentation)->Run(GroundMonitor(), store.dir.path() + "/grid");
  EXPECT_TRUE(result.ok()) << result.status();
  return result.ok() ? result->warnings : std::vector<std::string>{"run failed"};
}

bool WarnsUnreached(const std::vector<std::string>& warnings) {
  return std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("not reached from any seed") != std::string::npos;
  });
}

// A floor section behind a step with no station on it is named; the tops of boxes amid the
// reached floor, as many level points, are not floor that went missing.
TEST(UnreachedWarningTest, NamesACutOffFloorSectionNotTheTopsOfBoxes) {
  const std::vector<std::string> section = UnreachedWarnings({{7, 1, 12, 9}});
  ASSERT_TRUE(WarnsUnreached(section));
  std::string all;
  for (const std::string& w : section) all += w + "\n";
  EXPECT_NE(all.find("x 7.0..12.0, y 1.0..9.0 m"), std::string::npos) << all;
  // Eight 1.2 × 0.9 m boxes, 10 % of the floor.
  std::vector<std::array<double, 4>> boxes;
  for (int k = 0; k < 8; ++k) {
    const double x = 5 + 0.8 * (k % 4) * 2, y = k < 4 ? 2 : 7;
    boxes.push_back({x, y, x + 1.2, y + 0.9});
  }
  const std::vector<std::string> tops = UnreachedWarnings(boxes);
  EXPECT_FALSE(WarnsUnreached(tops)) << (tops.empty() ? "" : tops.back());
}

struct WallFootCase {
  double voxel;
  double wall_step;  // m between the wall's scan columns
  bool face_test = true;
};

void PrintTo(const WallFootCase& c, std::ostream* out) {
  *out << c.voxel * 1e3 << " mm voxels" << (c.face_test ? "" : ", height test alone");
}

class ClassifyTest : public ::testing::TestWithParam<WallFootCase> {};

TEST_P(ClassifyTest, WallFootAboveTheFloorIsNotGroundFloorBesideItIs) {
  const double voxel = GetParam().voxel;
  // A coarse voxel holds the floor and one wall column, as a sparse scan samples them.
  const int wall_columns = static_cast<int>(std::lround(1.0 / GetParam().wall_step));
  TestStore store;
  constexpr double kFloorZ = 0.0005, kWallX = 5.0025;
  PointBlock block;
  auto add = [&](double x, double y, double z) {
    block.x.push_back(x);
    block.y.push_back(y);
    block.z.push_back(z);
  };
  // Floor on the 5 mm grid of voxel centres, and every 1 mm within 2 cm of the wall: ten points
  // in each voxel the wall stands in.
  for (int i = 0; i < 596; ++i) {
    for (int j = 0; j < 600; ++j) add(2.0025 + 0.005 * i, 3.5025 + 0.005 * j, kFloorZ);
  }
  for (int i = 0; i < 19; ++i) {
    for (int j = 0; j < 1000; ++j) add(4.9835 + 0.001 * i, 4.5005 + 0.001 * j, kFloorZ);
  }
  const size_t floor_points = block.size();
  // The wall from 1 mm above the floor up, every 2 mm.
  for (int j = 0; j < wall_columns; ++j) {
    for (int k = 0; k < 100; ++k) {
      add(kWallX, 4.5015 + GetParam().wall_step * j, kFloorZ + 0.001 + 0.002 * k);
    }
  }
  absl::StatusOr<SurveyReader> survey =
      OneScanSurvey(store, "wall", Eigen::Vector3d(3.5, 5, 1.5), block);
  ASSERT_TRUE(survey.ok()) << survey.status();
  GroundOptions options;
  // The floor runs under the station: a fixed band, as there is no blind cone to find.
  options.virtual_points.auto_band = false;
  if (voxel != options.voxel_size) {
    options.voxel_size = voxel;
    options.normal_radius = options.grow_radius = 10 * voxel;  // as DeriveLengths pairs them
  }
  if (!GetParam().face_test) options.wall_face_sigmas = 0;
  absl::StatusOr<std::unique_ptr<GroundSegmentation>> segmentation =
      GroundSegmentation::Create(&*survey, options, store.dir.path() + "/scratch");
  ASSERT_TRUE(segmentation.ok()) << segmentation.status();
  absl::StatusOr<GroundResult> result =
      (*segmentation)->Run(GroundMonitor(), store.dir.path() + "/grid");
  ASSERT_TRUE(result.ok()) << result.status();
  // Wall points by their height above the floor (mm) and what became of them.
  std::map<long, std::map<PointVerdict, int>> wall;
  size_t floor_ground = 0;
  absl::Status classified = (*segmentation)
                                ->Classify(GroundMonitor(), [&](uint32_t, const PointBlock& b,
                                                                absl::Span<const PointVerdict> v) {
                                  for (size_t i = 0; i < b.size(); ++i) {
                                    if (b.x[i] < kWallX - 1e-6) {
                                      floor_ground += v[i] == PointVerdict::kGround;
                                    } else {
                                      ++wall[std::lround((b.z[i] - kFloorZ) * 1e3)][v[i]];
                                    }
                                  }
                                  return absl::OkStatus();
                                });
  ASSERT_TRUE(classified.ok()) << classified;
  // All the floor is ground, in the wall's voxels too, up to 1 mm from the wall's face (its
  // range noise across the face, 0.7 mm at 1σ, × 0.7 with the plane's own error: 0.6 mm).
  EXPECT_EQ(floor_ground, floor_points);
  // 3 mm up the wall is beyond the floor's noise along a 45° ray (σ_z 0.7 mm, 2.5σ with the
  // plane's own error 2.2 mm): in a ground voxel, but not ground. 1 mm up is within it: taken
  // for floor by the height alone, for the wall's by its place on the face.
  EXPECT_EQ(wall[3][PointVerdict::kWallFoot], wall_columns);
  if (GetParam().face_test) {
    EXPECT_EQ(wall[1][PointVerdict::kWallFoot], wall_columns);
  } else {
    EXPECT_EQ(wall[1][PointVerdict::kGround], wall_columns);
  }
  for (const auto& [mm, verdicts] : wall) {
    if (mm >= 3 || GetParam().face_test) {
      EXPECT_EQ(verdicts.count(PointVerdict::kGround), 0u) << mm << " mm";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Voxels, ClassifyTest,
                         ::testing::Values(WallFootCase{0.005, 0.002}, WallFootCase{0.02, 0.02},
                                           WallFootCase{0.005, 0.002, false}),
                         [](const ::testing::TestParamInfo<WallFootCase>& info) {
                           return absl::StrCat(std::lround(info.param.voxel * 1e3), "mm",
                                               info.param.face_test ? "" : "_height_only");
                         });

}  // namespace
}  // namespace scanforge
