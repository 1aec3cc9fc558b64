#include "services/ground/candidate_cache.h"

#include <filesystem>
#include <fstream>
#include <vector>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

// Scratch lives as long as the process: no fsync, no rename.
// Writes the tile straight from its columns; returns the bytes written.
absl::StatusOr<int64_t> WriteScratch(const std::string& path, const CandidateTile& tile) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  int64_t bytes = 0;
  tile.Serialize([&](absl::string_view piece) {
    out.write(piece.data(), static_cast<std::streamsize>(piece.size()));
    bytes += static_cast<int64_t>(piece.size());
  });
  out.close();
  if (!out) return absl::UnavailableError(absl::StrCat("writing scratch file ", path));
  return bytes;
}

// Reads a tile straight into its columns; `bytes` counts what was read.
absl::StatusOr<CandidateTile> ReadScratch(const std::string& path, int64_t& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::UnavailableError(absl::StrCat("reading scratch file ", path));
  absl::StatusOr<CandidateTile> tile = CandidateTile::Parse([&](char* out, size_t size) {
    in.read(out, static_cast<std::streamsize>(size));
    bytes += in.gcount();
    return static_cast<size_t>(in.gcount());
  });
  if (in.bad()) return absl::UnavailableError(absl::StrCat("reading scratch file ", path));
  if (!tile.ok()) return absl::DataLossError(absl::StrCat(path, ": ", tile.status().message()));
  return tile;
}

}  // namespace

absl::StatusOr<std::unique_ptr<CandidateCache>> CandidateCache::Create(
    const std::string& scratch_dir, int64_t capacity_bytes, int halo_cells) {
  absl::StatusOr<ScopedDirectory> dir = ScopedDirectory::Create(scratch_dir);
  if (!dir.ok()) return dir.status();
  return std::unique_ptr<CandidateCache>(
      new CandidateCache(*std::move(dir), capacity_bytes, std::max(1, halo_cells)));
}

CandidateCache::~CandidateCache() = default;

std::string CandidateCache::PathOf(const Key& key) const {
  return absl::StrCat(dir_.path(), "/", key.tile.tx, "_", key.tile.ty, "_", key.part, ".cand");
}

std::list<CandidateCache::Key>& CandidateCache::LruOf(const Key& key) {
  return key.part == kWhole ? lru_whole_ : lru_halos_;
}

void CandidateCache::Touch(const Key& key, Entry& entry) {
  std::list<Key>& lru = LruOf(key);
  lru.erase(entry.lru);
  lru.push_front(key);
  entry.lru = lru.begin();
}

absl::Status CandidateCache::Evict() {
  for (std::list<Key>* lru : {&lru_whole_, &lru_halos_}) {
    while (resident_bytes_ > capacity_ && lru->size() > 1) {
      const Key key = lru->back();
      Entry& entry = entries_.at(key);
      lru->pop_back();
      entry.lru = lru->end();
      resident_bytes_ -= static_cast<int64_t>(entry.tile->bytes());
      const std::shared_ptr<const CandidateTile> tile = std::move(entry.tile);
      entry.held = tile;
      if (entry.on_disk || entry.storing) continue;
      // Written without the lock, so that one thread's disk traffic does not stall the others;
      // a reader meanwhile gets the tile back from `held`, which `tile` keeps alive.
      entry.storing = true;
      mu_.Unlock();
      absl::StatusOr<int64_t> written = WriteScratch(PathOf(key), *tile);
      mu_.Lock();
      entry.storing = false;
      if (!written.ok()) {
        if (entry.tile == nullptr) Insert(key, tile);
        return written.status();
      }
      entry.on_disk = true;
      ++traffic_.stores;
      traffic_.bytes_stored += *written;
    }
  }
  return absl::OkStatus();
}

void CandidateCache::Insert(const Key& key, std::shared_ptr<const CandidateTile> tile) {
  Entry& entry = entries_[key];
  entry.tile = std::move(tile);
  entry.held.reset();
  std::list<Key>& lru = LruOf(key);
  lru.push_front(key);
  entry.lru = lru.begin();
  resident_bytes_ += static_cast<int64_t>(entry.tile->bytes());
}

absl::Status CandidateCache::Put(CandidateTile tile) {
  const TileCoord coord = tile.layout.tile;
  std::vector<std::pair<int, std::shared_ptr<const CandidateTile>>> halos;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      halos.emplace_back((dx + 1) + 3 * (dy + 1),
                         std::make_shared<const CandidateTile>(tile.Halo(dx, dy, halo_cells_)));
    }
  }
  auto whole = std::make_shared<const CandidateTile>(std::move(tile));
  absl::MutexLock lock(&mu_);
  if (entries_.contains(Key{coord, kWhole})) {
    return absl::AlreadyExistsError(
        absl::StrCat("candidate tile ", coord.tx, ",", coord.ty, " is already in the cache"));
  }
  for (auto& [part, halo] : halos) Insert(Key{coord, part}, std::move(halo));
  Insert(Key{coord, kWhole}, std::move(whole));
  return Evict();
}

absl::StatusOr<std::shared_ptr<const CandidateTile>> CandidateCache::Get(TileCoord coord) {
  return Fetch(Key{coord, kWhole});
}

absl::StatusOr<std::shared_ptr<const CandidateTile>> CandidateCache::GetHalo(TileCoord coord,
                                                                             int dx, int dy) {
  return Fetch(Key{coord, (dx + 1) + 3 * (dy + 1)});
}

absl::StatusOr<std::shared_ptr<const CandidateTile>> CandidateCache::Fetch(const Key& key) {
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(key);
  if (it == entries_.end()) return std::shared_ptr<const CandidateTile>();
  Entry& entry = it->second;
  // Another thread reading this entry back: its copy, rather than a second read.
  mu_.Await(absl::Condition(
      +[](Entry* e) { return !e->loading; }, &entry));
  if (entry.tile != nullptr) {
    Touch(key, entry);
    return entry.tile;
  }
  std::shared_ptr<const CandidateTile> tile = entry.held.lock();
  if (tile == nullptr) {
    // Read without the lock, as Evict writes.
    entry.loading = true;
    mu_.Unlock();
    int64_t bytes = 0;
    absl::StatusOr<CandidateTile> parsed = ReadScratch(PathOf(key), bytes);
    if (parsed.ok()) tile = std::make_shared<const CandidateTile>(*std::move(parsed));
    mu_.Lock();
    entry.loading = false;
    if (!parsed.ok()) return parsed.status();
    ++traffic_.loads;
    traffic_.bytes_loaded += bytes;
  }
  Insert(key, tile);
  if (absl::Status s = Evict(); !s.ok()) return s;
  return tile;
}

bool CandidateCache::Resident(TileCoord tile) const {
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(Key{tile, kWhole});
  return it != entries_.end() && it->second.tile != nullptr;
}

CandidateCache::Traffic CandidateCache::traffic() const {
  absl::MutexLock lock(&mu_);
  return traffic_;
}

}  // namespace scanforge
