#ifndef SCANFORGE_SERVICES_GROUND_CANDIDATE_CACHE_H_
#define SCANFORGE_SERVICES_GROUND_CANDIDATE_CACHE_H_

#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "common/util/scoped_directory.h"
#include "services/ground/candidate_tile.h"

namespace scanforge {

// The down-sampled tiles between phases, and each tile's eight halos: the most recently used
// ones in memory up to a byte budget, the others in a scratch directory on local disk (removed
// with the cache). This is the thesis's "full point cloud on disk, chunks loaded and unloaded as
// requested" (§3.3.4). Whole tiles are evicted before halos: the halos are a few per cent of
// the bytes, and every window of a pass over the tiles needs its neighbours' halos, so keeping
// them saves eight small reads for each tile read back. Thread-safe.
class CandidateCache {
 public:
  // Halos are `halo_cells` index cells deep: as far as the neighbourhood queries reach.
  static absl::StatusOr<std::unique_ptr<CandidateCache>> Create(const std::string& scratch_dir,
                                                                int64_t capacity_bytes,
                                                                int halo_cells);
  ~CandidateCache();

  // Adds a tile and its halos; each tile once.
  absl::Status Put(CandidateTile tile);
  // The tile, or nullptr when the survey has no candidates there.
  absl::StatusOr<std::shared_ptr<const CandidateTile>> Get(TileCoord tile);
  // The halo tile `tile` shows its neighbour in direction (dx, dy); nullptr as Get.
  absl::StatusOr<std::shared_ptr<const CandidateTile>> GetHalo(TileCoord tile, int dx, int dy);

  // Whether the whole tile is in memory now: passes over many tiles take these first, so that
  // an LRU cache smaller than the survey is not swept empty before it is used.
  bool Resident(TileCoord tile) const;

  // What went to the scratch files and came back from them so far (tiles and halos).
  struct Traffic {
    int64_t loads = 0;
    int64_t bytes_loaded = 0;
    int64_t stores = 0;
    int64_t bytes_stored = 0;
    Traffic operator-(const Traffic& before) const {
      return {loads - before.loads, bytes_loaded - before.bytes_loaded, stores - before.stores,
              bytes_stored - before.bytes_stored};
    }
  };
  Traffic traffic() const;

 private:
  // A whole tile (part 4) or one of its halos (part (dx + 1) + 3 (dy + 1)).
  struct Key {
    TileCoord tile;
    int part;
    auto operator<=>(const Key&) const = default;
  };
  static constexpr int kWhole = 4;
  struct Entry {
    std::shared_ptr<const CandidateTile> tile;  // null while only on disk
    // An evicted tile that a reader still holds: handed out again rather than read twice.
    std::weak_ptr<const CandidateTile> held;
    bool on_disk = false;
    bool loading = false;  // being read back, without the lock
    bool storing = false;  // being written out, without the lock
    std::list<Key>::iterator lru;
  };

  CandidateCache(ScopedDirectory dir, int64_t capacity, int halo_cells)
      : dir_(std::move(dir)), capacity_(capacity), halo_cells_(halo_cells) {}
  std::string PathOf(const Key& key) const;
  void Insert(const Key& key, std::shared_ptr<const CandidateTile> tile)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  absl::StatusOr<std::shared_ptr<const CandidateTile>> Fetch(const Key& key);
  std::list<Key>& LruOf(const Key& key) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  void Touch(const Key& key, Entry& entry) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  absl::Status Evict() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  const ScopedDirectory dir_;
  const int64_t capacity_;
  const int halo_cells_;
  mutable absl::Mutex mu_;
  std::map<Key, Entry> entries_ ABSL_GUARDED_BY(mu_);
  // Front = most recent; resident entries only.
  std::list<Key> lru_whole_ ABSL_GUARDED_BY(mu_);
  std::list<Key> lru_halos_ ABSL_GUARDED_BY(mu_);
  int64_t resident_bytes_ ABSL_GUARDED_BY(mu_) = 0;
  Traffic traffic_ ABSL_GUARDED_BY(mu_);
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_CANDIDATE_CACHE_H_
