#ifndef SCANFORGE_TESTS_SURVEY_CLEANING_FIXTURES_H_
#define SCANFORGE_TESTS_SURVEY_CLEANING_FIXTURES_H_

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/store/store.h"
#include "common/survey/survey_writer.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge {

// An axis-aligned box as a cleaning record of `version`.
inline v1::CleaningRecord Box(int64_t version, double x0, double y0, double x1, double y1,
                              v1::CleaningRecord::Action action = v1::CleaningRecord::REMOVE) {
  v1::CleaningRecord record;
  record.set_id(absl::StrCat("c", version));
  record.set_version(version);
  for (auto [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}) {
    v1::Point2* p = record.add_polygon();
    p->set_x(x);
    p->set_y(y);
  }
  record.set_action(action);
  return record;
}

// Survey `id`: a 12 x 12 m grid of points every 0.1 m (centred in its cells, 14400 points) per
// scan, scan s at z = s, in tiles of 5 m; committed.
inline absl::Status WriteGridSurvey(Store* store, const std::string& id, int scans = 2) {
  SurveyWriterOptions options;
  options.tile_size = 5;
  options.block_points = 500;
  SurveyWriter writer(store, Fence{}, id, "g", options);
  for (int scan = 0; scan < scans; ++scan) {
    ScanInfo info;
    info.name = absl::StrCat("scan", scan);
    info.origin = Eigen::Vector3d(6, 6, 1.5);
    if (absl::Status s = writer.BeginScan(info, "grid"); !s.ok()) return s;
    PointBlock block;
    for (int i = 0; i < 120; ++i) {
      for (int j = 0; j < 120; ++j) {
        block.x.push_back(0.05 + 0.1 * i);
        block.y.push_back(0.05 + 0.1 * j);
        block.z.push_back(scan);
      }
    }
    if (absl::Status s = writer.Add(block); !s.ok()) return s;
    if (absl::Status s = writer.EndScan(); !s.ok()) return s;
  }
  absl::StatusOr<v1::SurveyRecord> record = writer.Finish(id, 0);
  if (!record.ok()) return record.status();
  const StoreWrite commit = SurveyWriter::Commit(*record);
  return store->Write(Fence{}, {&commit, 1});
}

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_SURVEY_CLEANING_FIXTURES_H_
