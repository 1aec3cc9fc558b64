#ifndef SCANFORGE_SERVICES_COLLISION_CORRIDOR_SOURCES_H_
#define SCANFORGE_SERVICES_COLLISION_CORRIDOR_SOURCES_H_

#include <list>
#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/synchronization/mutex.h"
#include "common/points/point_block.h"
#include "common/survey/survey_reader.h"
#include "services/collision/environment.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

struct CorridorOptions {
  double floor_margin = 0.01;  // EnvironmentFilter's
  double index_cell = 0.05;    // CorridorIndex's cell (m)
  int threads = 1;             // tiles read at once
};

// Indexed corridors kept across calls, least recently used dropped beyond `max_bytes`.
// Thread-safe; two callers building the same corridor at once may both build it.
class CorridorCache {
 public:
  explicit CorridorCache(size_t max_bytes) : max_bytes_(max_bytes) {}

  std::shared_ptr<const CorridorIndex> Find(const std::string& key);
  void Insert(const std::string& key, std::shared_ptr<const CorridorIndex> index);
  size_t bytes() const;

 private:
  struct Entry {
    std::shared_ptr<const CorridorIndex> index;
    std::list<std::string>::iterator recency;
  };
  const size_t max_bytes_;
  mutable absl::Mutex mu_;
  absl::flat_hash_map<std::string, Entry> entries_ ABSL_GUARDED_BY(mu_);
  std::list<std::string> recency_ ABSL_GUARDED_BY(mu_);  // most recent first
  size_t bytes_ ABSL_GUARDED_BY(mu_) = 0;
};

// Corridors from a survey's 10 m tiles (thesis 5.2.2: only the tiles a corridor touches are
// read), filtered on f_g, indexed, and cached per (survey generation, corridor) in `cache`.
class SurveyCorridors : public CorridorSource {
 public:
  SurveyCorridors(const SurveyReader* survey, const FloorSurface* floor, CorridorOptions options,
                  CorridorCache* cache)
      : survey_(survey), floor_(floor), options_(options), cache_(cache) {}

  absl::StatusOr<std::shared_ptr<const CorridorIndex>> Corridor(
      const CorridorBounds& bounds) override;

 private:
  const SurveyReader* survey_;
  const FloorSurface* floor_;
  const CorridorOptions options_;
  CorridorCache* cache_;
};

// Corridors cut from points held in memory (tests, benches, a point file).
class PointCloudCorridors : public CorridorSource {
 public:
  PointCloudCorridors(const PointBlock* points, const FloorSurface* floor, CorridorOptions options)
      : points_(points), floor_(floor), options_(options) {}

  absl::StatusOr<std::shared_ptr<const CorridorIndex>> Corridor(
      const CorridorBounds& bounds) override;

 private:
  const PointBlock* points_;
  const FloorSurface* floor_;
  const CorridorOptions options_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_CORRIDOR_SOURCES_H_
