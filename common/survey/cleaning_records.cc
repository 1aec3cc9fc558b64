#include "common/survey/cleaning_records.h"

#include <cmath>
#include <map>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

using v1::Point2;

double Cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

int Sign(double value) { return (value > 0) - (value < 0); }

// Whether p, known collinear with segment ab, lies on it.
bool WithinBox(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Whether closed segments ab and cd share a point.
bool SegmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int d1 = Sign(Cross(c, d, a)), d2 = Sign(Cross(c, d, b));
  const int d3 = Sign(Cross(a, b, c)), d4 = Sign(Cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && WithinBox(c, d, a)) || (d2 == 0 && WithinBox(c, d, b)) ||
         (d3 == 0 && WithinBox(a, b, c)) || (d4 == 0 && WithinBox(a, b, d));
}

// Edges i (v[i] -> v[i+1]) and j, adjacent at v[j] == v[i+1]: they overlap when the edge j folds
// back along edge i.
bool AdjacentEdgesOverlap(const Point2& a, const Point2& shared, const Point2& c) {
  if (Sign(Cross(a, shared, c)) != 0) return false;
  const double dot =
      (a.x() - shared.x()) * (c.x() - shared.x()) + (a.y() - shared.y()) * (c.y() - shared.y());
  return dot > 0;
}

std::string BigEndian64(uint64_t value) {
  std::string bytes(8, '\0');
  for (int i = 7; i >= 0; --i, value >>= 8) bytes[i] = static_cast<char>(value & 0xff);
  return bytes;
}

}  // namespace

std::string CleaningKeyPrefix(absl::string_view survey_id) {
  return absl::StrCat(survey_id, "/cleaning/");
}

std::string CleaningKey(absl::string_view survey_id, int64_t version) {
  return absl::StrCat(CleaningKeyPrefix(survey_id), BigEndian64(static_cast<uint64_t>(version)));
}

absl::Status ValidateCleaningRegion(const v1::CleaningRecord& record) {
  const auto& v = record.polygon();
  const int n = v.size();
  if (n < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("polygon: ", n, " vertices; a region needs at least 3"));
  }
  if (n > kMaxCleaningVertices) {
    return absl::InvalidArgumentError(
        absl::StrCat("polygon: ", n, " vertices; at most ", kMaxCleaningVertices));
  }
  double twice_area = 0;
  for (int i = 0; i < n; ++i) {
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % n];
    if (!std::isfinite(a.x()) || !std::isfinite(a.y())) {
      return absl::InvalidArgumentError(absl::StrCat("polygon[", i, "]: not a finite point"));
    }
    if (a.x() == b.x() && a.y() == b.y()) {
      return absl::InvalidArgumentError(
          absl::StrCat("polygon[", (i + 1) % n, "]: repeats vertex ", i));
    }
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Point2 &a = v[i], &b = v[(i + 1) % n], &c = v[j], &d = v[(j + 1) % n];
      const bool meet = j == i + 1         ? AdjacentEdgesOverlap(a, b, d)
                        : (j + 1) % n == i ? AdjacentEdgesOverlap(c, a, b)
                                           : SegmentsMeet(a, b, c, d);
      if (meet) {
        return absl::InvalidArgumentError(
            absl::StrCat("polygon: edges ", i, "-", (i + 1) % n, " and ", j, "-", (j + 1) % n,
                         " intersect; the polygon must not cross itself"));
      }
    }
  }
  if (std::abs(twice_area) < 1e-12) return absl::InvalidArgumentError("polygon: no area");
  if (record.has_z_min() && !std::isfinite(record.z_min())) {
    return absl::InvalidArgumentError("z_min: not finite");
  }
  if (record.has_z_max() && !std::isfinite(record.z_max())) {
    return absl::InvalidArgumentError("z_max: not finite");
  }
  if (record.has_z_min() && record.has_z_max() && record.z_min() > record.z_max()) {
    return absl::InvalidArgumentError(
        absl::StrCat("z_min: ", record.z_min(), " is above z_max ", record.z_max()));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<v1::CleaningRecord>> ReadCleaningHistory(Store& store,
                                                                    absl::string_view survey_id) {
  const std::string prefix = CleaningKeyPrefix(survey_id);
  std::vector<v1::CleaningRecord> history;
  bool corrupt = false;
  absl::Status scan = store.Scan(
      Family::kSurveys, prefix, PrefixEnd(prefix), [&](absl::string_view, absl::string_view value) {
        v1::CleaningRecord& record = history.emplace_back();
        corrupt = !record.ParseFromArray(value.data(), static_cast<int>(value.size()));
        return !corrupt;
      });
  if (!scan.ok()) return scan;
  if (corrupt) {
    return absl::DataLossError(
        absl::StrCat("survey ", survey_id, ": corrupt cleaning record ", history.size()));
  }
  return history;
}

std::vector<v1::CleaningRecord> CurrentCleanings(const std::vector<v1::CleaningRecord>& history) {
  // Ids are "c<creating version>", but the order is taken from the history itself: the version
  // at which each id first appears.
  std::map<std::string, size_t> first_seen;  // id -> index in `current`
  std::vector<v1::CleaningRecord> current;
  for (const v1::CleaningRecord& record : history) {
    auto [at, inserted] = first_seen.try_emplace(record.id(), current.size());
    if (inserted) {
      current.push_back(record);
    } else {
      current[at->second] = record;
    }
  }
  return current;
}

StoreWrite CleaningWrite(absl::string_view survey_id, const v1::CleaningRecord& record) {
  return StoreWrite{Family::kSurveys, CleaningKey(survey_id, record.version()),
                    record.SerializeAsString(), false};
}

}  // namespace scanforge
