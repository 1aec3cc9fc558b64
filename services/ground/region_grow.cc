#include "services/ground/region_grow.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <thread>
#include <tuple>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "services/ground/tile_bits.h"
#include "services/ground/tile_window.h"

namespace scanforge {
namespace {

constexpr double kDegToRad = M_PI / 180;

// The work list of the parallel grow: per tile, the members claimed but not yet expanded.
class GrowQueue {
 public:
  explicit GrowQueue(const CandidateCache& cache) : cache_(cache) {}

  void Push(TileCoord tile, std::vector<uint32_t> points) {
    if (points.empty()) return;
    absl::MutexLock lock(&mu_);
    std::vector<uint32_t>& pending = frontier_[tile];
    pending.insert(pending.end(), points.begin(), points.end());
    if (!running_.contains(tile)) ready_.insert(tile);
  }

  // Blocks until a tile has work (returns it with its points) or all work is done (false).
  bool Next(TileCoord& tile, std::vector<uint32_t>& points) {
    absl::MutexLock lock(&mu_);
    mu_.Await(absl::Condition(
        +[](GrowQueue* q) { return !q->ready_.empty() || q->running_.empty() || q->failed_; },
        this));
    if (ready_.empty() || failed_) return false;
    // A tile in memory first, and of those (or, when none is, of all) the one with the most
    // work: the region is membership by connection, the same in any order, so with a cache
    // smaller than the survey the grow runs through the cached tiles until nothing is left to
    // claim there and reads a tile back for as much work as there is, rather than sweeping the
    // tiles in coordinate order and evicting each before its next turn.
    auto best = ready_.end();
    bool best_resident = false;
    size_t best_work = 0;
    for (auto it = ready_.begin(); it != ready_.end(); ++it) {
      const bool resident = cache_.Resident(*it);
      const size_t work = frontier_.find(*it)->second.size();
      if (best == ready_.end() || resident > best_resident ||
          (resident == best_resident && work > best_work)) {
        best = it;
        best_resident = resident;
        best_work = work;
      }
    }
    tile = *best;
    ready_.erase(best);
    running_.insert(tile);
    points = std::move(frontier_[tile]);
    frontier_.erase(tile);
    return true;
  }

  // Work pushed to a running tile since it was taken: false when there is none.
  bool More(TileCoord tile, std::vector<uint32_t>& points) {
    absl::MutexLock lock(&mu_);
    auto it = frontier_.find(tile);
    if (it == frontier_.end() || failed_) return false;
    points = std::move(it->second);
    frontier_.erase(it);
    return true;
  }

  void Done(TileCoord tile) {
    absl::MutexLock lock(&mu_);
    running_.erase(tile);
    if (frontier_.contains(tile)) ready_.insert(tile);
  }

  void Fail() {
    absl::MutexLock lock(&mu_);
    failed_ = true;
  }

 private:
  const CandidateCache& cache_;
  absl::Mutex mu_;
  std::map<TileCoord, std::vector<uint32_t>> frontier_ ABSL_GUARDED_BY(mu_);
  std::set<TileCoord> ready_ ABSL_GUARDED_BY(mu_);
  std::set<TileCoord> running_ ABSL_GUARDED_BY(mu_);
  bool failed_ ABSL_GUARDED_BY(mu_) = false;
};

TileCoord Neighbour(TileCoord center, int slot) {
  return TileCoord{center.tx + slot % 3 - 1, center.ty + slot / 3 - 1};
}

// Per tile, the index cells known to hold no kept candidate left to claim: for good, since
// claims only ever close cells.
class ClosedCells {
 public:
  // The tile's flags, one per index cell, made on first use.
  TileBits* Of(TileCoord tile, size_t cells) {
    absl::MutexLock lock(&mu_);
    auto [it, inserted] = bits_.try_emplace(tile);
    if (inserted) it->second = TileBits(cells);
    return &it->second;
  }

 private:
  absl::Mutex mu_;
  std::map<TileCoord, TileBits> bits_ ABSL_GUARDED_BY(mu_);
};

// The index of cell c of `t` (a whole tile or a halo) in its whole tile's grid.
size_t WholeCell(const CandidateTile& t, size_t c) {
  const size_t row = t.cell_y0 + c / t.cells_x, column = t.cell_x0 + c % t.cells_x;
  return row * t.layout.cells() + column;
}

// Per index cell of a window's tile, the kept candidates this thread has not seen claimed yet,
// with their coordinates. A member's step tests only these and drops each one it finds claimed
// (by itself or by another thread), so on floor already grown a step costs the cells it looks
// at, not their points: on sparse surveys a step reaches hundreds of points, nearly all claimed.
// A cell left empty holds nothing to claim, for good (claims only ever close cells).
class OpenCandidates {
 public:
  struct Entry {
    float x, y, z;
    uint32_t i;  // index in the tile (or halo)
  };

  void Fill(const CandidateTile& t, const GroundTileState& state, const TileBits& closed) {
    const size_t cells = t.cell_start.size() - 1;
    begin_.resize(cells);
    end_.resize(cells);
    entries_.clear();
    for (size_t c = 0; c < cells; ++c) {
      begin_[c] = static_cast<uint32_t>(entries_.size());
      if (!closed.Test(WholeCell(t, c))) {
        for (uint32_t i = t.cell_start[c]; i < t.cell_start[c + 1]; ++i) {
          const uint32_t source = t.Source(i);
          if (state.keep.Test(source) && !state.member.Test(source)) {
            entries_.push_back(Entry{t.x[i], t.y[i], t.z[i], i});
          }
        }
      }
      end_[c] = static_cast<uint32_t>(entries_.size());
    }
  }

  size_t cells() const { return begin_.size(); }
  bool Empty(size_t c) const { return begin_[c] == end_[c]; }

  // Calls drop(entry) for each open candidate of cell c; those it returns true for leave.
  template <typename Drop>
  void Visit(size_t c, Drop&& drop) {
    uint32_t j = begin_[c];
    while (j < end_[c]) {
      if (drop(entries_[j])) {
        entries_[j] = entries_[--end_[c]];
      } else {
        ++j;
      }
    }
  }

 private:
  std::vector<Entry> entries_;
  std::vector<uint32_t> begin_, end_;
};

}  // namespace

SeedFinder::SeedFinder(const std::vector<VirtualPoint>& inliers, double tile_size,
                       double reach_margin)
    : inliers_(inliers),
      radius_(inliers.size()),
      found_(inliers.size()),
      best_dz_(inliers.size(), std::numeric_limits<double>::infinity()) {
  for (size_t s = 0; s < inliers.size(); ++s) {
    const VirtualPoint& g = inliers[s];
    const double half_angle = (90.0 + g.band_low_deg) * kDegToRad;
    const double radius = std::abs(g.point.z() - g.station_z) * std::tan(half_angle) + reach_margin;
    radius_[s] = radius;
    found_[s].virtual_point = g;
    found_[s].search_radius = radius;
    const TileCoord low = TileOf(g.point.x() - radius, g.point.y() - radius, tile_size);
    const TileCoord high = TileOf(g.point.x() + radius, g.point.y() + radius, tile_size);
    for (int32_t ty = low.ty; ty <= high.ty; ++ty) {
      for (int32_t tx = low.tx; tx <= high.tx; ++tx) reaching_[TileCoord{tx, ty}].push_back(s);
    }
  }
}

void SeedFinder::Add(const GroundTileState& state, const CandidateTile& tile) {
  auto it = reaching_.find(state.coord);
  if (it == reaching_.end()) return;
  for (size_t s : it->second) {
    const VirtualPoint& g = inliers_[s];
    const double radius = radius_[s];
    double best_dz = std::numeric_limits<double>::infinity();
    uint32_t best = 0;
    std::vector<std::pair<TileCoord, uint32_t>> band;
    for (uint32_t i = 0; i < tile.size(); ++i) {
      if (!state.keep.Test(i)) continue;
      const double dx = tile.WorldX(i) - g.point.x(), dy = tile.WorldY(i) - g.point.y();
      if (dx * dx + dy * dy >= radius * radius) continue;
      const double dz = std::abs(tile.z[i] - g.point.z());
      if (dz <= 0.5 * g.peak_span) band.emplace_back(state.coord, i);
      if (dz < best_dz) {
        best_dz = dz;
        best = i;
      }
    }
    if (std::isinf(best_dz)) continue;
    absl::MutexLock lock(&mu_);
    GroundSeed& seed = found_[s];
    seed.band.insert(seed.band.end(), band.begin(), band.end());
    // Ties go to the first tile in row order, whichever tile came first.
    if (best_dz < best_dz_[s] ||
        (best_dz == best_dz_[s] &&
         std::pair(state.coord.ty, state.coord.tx) < std::pair(seed.tile.ty, seed.tile.tx))) {
      best_dz_[s] = best_dz;
      seed.tile = state.coord;
      seed.index = best;
      seed.point = Eigen::Vector3d(tile.WorldX(best), tile.WorldY(best), tile.z[best]);
    }
  }
}

SeedSearch SeedFinder::Result() && {
  absl::MutexLock lock(&mu_);
  SeedSearch search;
  for (size_t s = 0; s < inliers_.size(); ++s) {
    if (std::isinf(best_dz_[s])) {
      search.unseeded.push_back(
          {inliers_[s],
           absl::StrCat("no floor candidate within ", absl::SixDigits(radius_[s]),
                        " m of the station (its blind spot and one grow step past it)")});
      continue;
    }
    std::vector<std::pair<TileCoord, uint32_t>>& band = found_[s].band;
    std::sort(band.begin(), band.end(), [](const auto& a, const auto& b) {
      return std::tuple(a.first.ty, a.first.tx, a.second) <
             std::tuple(b.first.ty, b.first.tx, b.second);
    });
    search.seeds.push_back(std::move(found_[s]));
  }
  return search;
}

absl::StatusOr<uint64_t> GrowRegion(const std::vector<GroundSeed>& seeds, GroundTiles& tiles,
                                    CandidateCache& cache, const RegionGrowOptions& options) {
  GrowQueue queue(cache);
  std::atomic<uint64_t> members{0};
  auto plant = [&](TileCoord tile, uint32_t index) {
    GroundTileState* state = tiles.Find(tile);
    if (state != nullptr && state->member.TestAndSet(index)) {
      queue.Push(tile, {index});
      ++members;
    }
  };
  for (const GroundSeed& seed : seeds) {
    plant(seed.tile, seed.index);
    for (const auto& [tile, index] : seed.band) plant(tile, index);
  }
  const float max_slope = static_cast<float>(options.max_slope);
  const float floor_slope = static_cast<float>(std::max(options.floor_slope, options.max_slope));
  const float max_step = static_cast<float>(options.max_step);
  absl::Mutex error_mu;
  absl::Status error;
  ClosedCells closed;
  // Whether a member at world (x, y) may still claim a point: some index cell its disc meets
  // is not known to be closed.
  auto step_at = [&](double x, double y) {
    return options.steps != nullptr ? static_cast<double>(options.steps->At(x, y)) : options.radius;
  };
  auto may_claim = [&](double x, double y, const CandidateLayout& layout) {
    const double r = step_at(x, y);
    const TileCoord low = TileOf(x - r, y - r, layout.tile_size);
    const TileCoord high = TileOf(x + r, y + r, layout.tile_size);
    const int cells = layout.cells();
    for (int32_t ty = low.ty; ty <= high.ty; ++ty) {
      for (int32_t tx = low.tx; tx <= high.tx; ++tx) {
        if (tiles.Find(TileCoord{tx, ty}) == nullptr) continue;
        const TileBits* bits = closed.Of(TileCoord{tx, ty}, static_cast<size_t>(cells) * cells);
        auto cell = [&](double v, int32_t t) {
          return std::clamp(
              static_cast<int>(std::floor((v - t * layout.tile_size) / layout.cell_size)), 0,
              cells - 1);
        };
        for (int cy = cell(y - r, ty); cy <= cell(y + r, ty); ++cy) {
          for (int cx = cell(x - r, tx); cx <= cell(x + r, tx); ++cx) {
            if (!bits->Test(static_cast<size_t>(cy) * cells + cx)) return true;
          }
        }
      }
    }
    return false;
  };

  auto work = [&] {
    TileCoord coord;
    std::vector<uint32_t> stack;
    while (queue.Next(coord, stack)) {
      absl::Status status = options.check_stop ? options.check_stop() : absl::OkStatus();
      absl::StatusOr<TileWindow> window =
          status.ok() ? TileWindow::Load(cache, coord) : absl::StatusOr<TileWindow>(status);
      if (!window.ok()) {
        absl::MutexLock lock(&error_mu);
        if (error.ok()) error = window.status();
        queue.Fail();
        queue.Done(coord);
        return;
      }
      std::array<GroundTileState*, 9> states;
      for (int slot = 0; slot < 9; ++slot) states[slot] = tiles.Find(Neighbour(coord, slot));
      const CandidateTile& tile = window->center();
      const size_t whole_cells = static_cast<size_t>(tile.layout.cells()) * tile.layout.cells();
      std::array<TileBits*, 9> closed_cells{};
      for (int slot = 0; slot < 9; ++slot) {
        if (window->tile(slot) != nullptr) {
          closed_cells[slot] = closed.Of(Neighbour(coord, slot), whole_cells);
        }
      }
      // Claimed points of the neighbours' halos, by their index in the halo.
      std::array<std::vector<uint32_t>, 9> outgoing;
      uint64_t added = 0;
      std::array<OpenCandidates, 9> open;
      for (int slot = 0; slot < 9; ++slot) {
        const CandidateTile* t = window->tile(slot);
        if (t != nullptr) open[slot].Fill(*t, *states[slot], *closed_cells[slot]);
      }
      // Hands the claimed border points to their tiles and takes the work handed to this tile
      // meanwhile, which is done on the window already loaded: false when there is none. A
      // point whose disc meets only closed cells would claim nothing where it is sent: it is
      // not sent, and its tile is not read back for it (the last visits of a grow with a cache
      // smaller than the survey were mostly such points).
      auto more = [&] {
        for (int slot = 0; slot < 9; ++slot) {
          for (size_t c = 0; c < open[slot].cells(); ++c) {
            if (open[slot].Empty(c)) closed_cells[slot]->Set(WholeCell(*window->tile(slot), c));
          }
        }
        for (int slot = 0; slot < 9; ++slot) {
          if (outgoing[slot].empty()) continue;
          const CandidateTile& t = *window->tile(slot);
          std::vector<uint32_t> sent;
          for (uint32_t i : outgoing[slot]) {
            if (may_claim(t.WorldX(i), t.WorldY(i), t.layout)) sent.push_back(t.Source(i));
          }
          queue.Push(Neighbour(coord, slot), std::move(sent));
          outgoing[slot].clear();
        }
        return queue.More(coord, stack);
      };
      while (!stack.empty() || more()) {
        const uint32_t k = stack.back();
        stack.pop_back();
        const float kz = tile.z[k];
        const double r = step_at(tile.WorldX(k), tile.WorldY(k));
        const float r2 = static_cast<float>(r * r);
        window->ForEachCellRow(
            tile.WorldX(k), tile.WorldY(k), r,
            [&](int slot, const CandidateTile& t, int first, int last, float qx, float qy) {
              GroundTileState* state = states[slot];
              for (int c = first; c <= last; ++c) {
                open[slot].Visit(c, [&](const OpenCandidates::Entry& e) {
                  const float dx = e.x - qx, dy = e.y - qy, dz = e.z - kz;
                  const float d2 = dx * dx + dy * dy;
                  if (d2 + dz * dz >= r2) return false;
                  // (3.10): the step to the member must be less steep than I_max, or (ours)
                  // than the floor's slope onto a point of a sloped surface (a ramp), and no
                  // higher than a step a floor has. A wall's or a box's foot fits level (the
                  // crease refit), so only I_max lets the grow onto it.
                  if (std::abs(dz) >= max_step || dz * dz >= floor_slope * floor_slope * d2) {
                    return false;
                  }
                  const uint32_t index = t.Source(e.i);
                  if (dz * dz >= max_slope * max_slope * d2 && !state->sloped.Test(index)) {
                    return false;
                  }
                  // Claimed here or by another thread: open no more either way.
                  if (!state->member.TestAndSet(index)) return true;
                  ++added;
                  if (slot == TileWindow::kCenter) {
                    stack.push_back(index);
                  } else {
                    outgoing[slot].push_back(e.i);
                  }
                  return true;
                });
              }
            });
      }
      const uint64_t total = members.fetch_add(added) + added;
      if (options.progress) options.progress(total);
      queue.Done(coord);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < options.threads; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (!error.ok()) return error;
  uint64_t total = 0;
  for (const auto& state : tiles.all()) total += state->member.Count();
  return total;
}

}  // namespace scanforge
