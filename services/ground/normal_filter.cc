#include "services/ground/normal_filter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace scanforge {

namespace {

// Second moments of a neighbourhood about the query point. Offsets are within a few
// centimetres, so float sums of a few thousand terms keep ample precision.
struct Moments {
  float n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
};

// Adds the candidates [begin, end) within sqrt(r2) of q, and with kLevelOnly only those within
// the slope max_rise (plus margin) of level from q: |dz| - margin <= max_rise ρ, squared so no
// root is taken. Branch-free, so the compiler vectorises it (this file allows it to reorder the
// float sums); the wrappers below add an AVX2 clone picked at run time where the CPU has it:
// these loops are most of phase 4.
template <bool kLevelOnly>
inline __attribute__((always_inline)) void Accumulate(const float* px, const float* py,
                                                      const float* pz, uint32_t begin, uint32_t end,
                                                      float qx, float qy, float qz, float r2,
                                                      float max_rise2, float margin, Moments& m) {
  float n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  for (uint32_t i = begin; i < end; ++i) {
    const float dx = px[i] - qx, dy = py[i] - qy, dz = pz[i] - qz;
    const float rho2 = dx * dx + dy * dy;
    bool inside = rho2 + dz * dz < r2;
    if constexpr (kLevelOnly) {
      const float rise = std::max(std::abs(dz) - margin, 0.0f);
      inside = inside && rise * rise <= max_rise2 * rho2;
    }
    const float in = inside ? 1.0f : 0.0f;
    const float wx = in * dx, wy = in * dy, wz = in * dz;
    n += in;
    sx += wx, sy += wy, sz += wz;
    sxx += wx * dx, sxy += wx * dy, sxz += wx * dz;
    syy += wy * dy, syz += wy * dz, szz += wz * dz;
  }
  m.n += n;
  m.sx += sx, m.sy += sy, m.sz += sz;
  m.sxx += sxx, m.sxy += sxy, m.sxz += sxz;
  m.syy += syy, m.syz += syz, m.szz += szz;
}

__attribute__((target_clones("avx2", "default"))) void AccumulateRun(
    const float* px, const float* py, const float* pz, uint32_t begin, uint32_t end, float qx,
    float qy, float qz, float r2, Moments& m) {
  Accumulate<false>(px, py, pz, begin, end, qx, qy, qz, r2, 0, 0, m);
}

__attribute__((target_clones("avx2", "default"))) void AccumulateLevelRun(
    const float* px, const float* py, const float* pz, uint32_t begin, uint32_t end, float qx,
    float qy, float qz, float r2, float max_rise2, float margin, Moments& m) {
  Accumulate<true>(px, py, pz, begin, end, qx, qy, qz, r2, max_rise2, margin, m);
}

// The moments of the candidates within `radius` (3D) of (x, y, z); with max_rise >= 0 only those
// within that slope (plus margin) of level from it.
Moments SphereMoments(const TileWindow& window, double x, double y, float z, double radius,
                      float max_rise = -1, float margin = 0) {
  Moments total;
  const float r2 = static_cast<float>(radius * radius);
  window.ForEachCellRun(
      x, y, radius,
      [&](int, const CandidateTile& t, uint32_t begin, uint32_t end, float qx, float qy) {
        if (max_rise < 0) {
          AccumulateRun(t.x.data(), t.y.data(), t.z.data(), begin, end, qx, qy, z, r2, total);
        } else {
          AccumulateLevelRun(t.x.data(), t.y.data(), t.z.data(), begin, end, qx, qy, z, r2,
                             max_rise * max_rise, margin, total);
        }
      });
  return total;
}

enum class Fit { kNone, kLevel, kSteep };

// The least spread across (1σ) of a neighbourhood that spans a plane, as a fraction of the voxel
// (which follows the point spacing): the candidates are voxel centroids, and a row of them that
// spreads across by less than a quarter of a voxel is one scan ring through the voxels, spread
// only by its points' noise.
constexpr double kMinSpreadOfVoxel = 0.25;

// The plane through the neighbourhood by PCA; kNone when the points span no plane (too few, or
// along one scan line far from the station). A scan line is a plane's worth of points only in
// its jitter: its range noise spreads it a few millimetres across, which the ratio of the axes
// alone lets pass beside a line of a few centimetres, and a plane through that jitter tilts
// with the height noise over millimetres. So the points must also spread across by at least
// `min_spread` (m, 1σ).
Fit FitPlane(const Moments& m, int min_neighbours, double min_cos, double min_spread) {
  if (m.n < min_neighbours) return Fit::kNone;
  const double n = m.n, mx = m.sx / n, my = m.sy / n, mz = m.sz / n;
  // In double from here: the covariance subtracts nearly equal terms.
  Eigen::Matrix3d covariance;
  covariance << m.sxx / n - mx * mx, m.sxy / n - mx * my, m.sxz / n - mx * mz,  //
      m.sxy / n - mx * my, m.syy / n - my * my, m.syz / n - my * mz,            //
      m.sxz / n - mx * mz, m.syz / n - my * mz, m.szz / n - mz * mz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  const Eigen::Vector3d& lambda = solver.eigenvalues();  // ascending
  if (!(lambda(1) > 1e-3 * lambda(2) && lambda(1) >= min_spread * min_spread && lambda(2) > 0)) {
    return Fit::kNone;
  }
  return std::abs(solver.eigenvectors().col(0).z()) >= min_cos ? Fit::kLevel : Fit::kSteep;
}

// Whether the neighbours the level refit left out rise above the point, as a wall's or an
// object's do above the floor at its foot, rather than lie about it: on a face, the points at the
// query's height around a corner (a rack upright's, a pallet block's) fit level too, but the face
// goes on below them as well as above. Their mean height over the point must be at least
// kRiseOfSpread times their rms height: a face rising from the point gives about 0.85, one
// through it about 0, an edge of a top (the face falls away) less.
constexpr float kRiseOfSpread = 0.5f;
bool RiseAbove(const Moments& all, const Moments& level) {
  const float n = all.n - level.n, sz = all.sz - level.sz, szz = all.szz - level.szz;
  return sz > 0 && sz * sz >= kRiseOfSpread * kRiseOfSpread * szz * n;
}

}  // namespace

NormalFilterCounts FilterNormals(const TileWindow& window, const NormalFilterOptions& options,
                                 TileBits& keep, TileBits& sloped) {
  const CandidateTile& tile = window.center();
  const double min_cos = std::cos(options.max_angle_rad);
  const bool slopes =
      options.level_angle_rad > 0 && options.level_angle_rad < options.max_angle_rad;
  const double level_cos = slopes ? std::cos(options.level_angle_rad) : min_cos;
  const float max_rise = static_cast<float>(std::tan(options.max_angle_rad));
  const float margin = static_cast<float>(options.crease_margin);
  const double min_spread = kMinSpreadOfVoxel * tile.layout.voxel_size;
  NormalFilterCounts counts;
  for (uint32_t i = 0; i < tile.size(); ++i) {
    const double x = tile.WorldX(i), y = tile.WorldY(i);
    const Moments all = SphereMoments(window, x, y, tile.z[i], options.radius);
    Fit fit = FitPlane(all, options.min_neighbours, level_cos, min_spread);
    bool is_sloped = false;
    if (fit == Fit::kSteep && slopes) {
      fit = FitPlane(all, options.min_neighbours, min_cos, min_spread);
      is_sloped = fit == Fit::kLevel;
    }
    if (fit == Fit::kSteep) {
      // Where the floor meets a wall or an object, the sphere holds points of both and the fit
      // leans although the point lies on level floor. Refit over the neighbours that are within
      // θ_max (plus noise) of level from the point: a surface steeper than θ_max still fits
      // steep, since all its points lie on it; a floor point loses only the wall's points.
      // Where those span no plane (a sparse scan's floor beside a wall: a point or two, or one
      // ring of it, in the sphere) and the rest rise above the point (their mean by more than
      // the noise), it has no normal, as in the first fit, and is left to the grow, whose steps
      // do not climb a wall. Where the rest fall away below it (the edge of a top: a pallet's, a
      // low wall's) or lie about it (a wall's row of points), it is steep.
      const Moments level =
          SphereMoments(window, x, y, tile.z[i], options.radius, max_rise, margin);
      const Fit refit = FitPlane(level, options.min_neighbours, min_cos, min_spread);
      if (refit == Fit::kLevel && RiseAbove(all, level)) {
        fit = Fit::kLevel;
        ++counts.creases;
      } else if (refit == Fit::kNone && all.sz > all.n * margin) {  // relative to the point
        fit = Fit::kNone;
      }
    }
    if (fit == Fit::kNone) {
      ++counts.without_normal;
      keep.Set(i);
    } else if (fit == Fit::kLevel) {
      ++counts.kept;
      keep.Set(i);
      if (is_sloped) {
        ++counts.sloped;
        sloped.Set(i);
      }
    } else {
      ++counts.dropped;
    }
  }
  return counts;
}

}  // namespace scanforge
