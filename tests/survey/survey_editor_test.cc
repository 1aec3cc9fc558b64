// The job-free edits behind SurveyEditService and `scanforge clean`: a cleaning is a versioned
// record counted from the tiles under it, undo writes a new version and gives the points back,
// relative regions take the floor from the floor source (and are refused without one), and bad
// requests are refused naming the field.
#include "common/survey/survey_editor.h"

#include "common/survey/survey_reader.h"
#include "gtest/gtest.h"
#include "tests/survey/cleaning_fixtures.h"
#include "tests/testing/test_store.h"

namespace scanforge {
namespace {

v1::CleanRegionRequest Request(const v1::CleaningRecord& region) {
  v1::CleanRegionRequest request;
  request.set_survey_id("s");
  *request.mutable_polygon() = region.polygon();
  request.set_action(region.action());
  request.set_author("tester");
  return request;
}

class SurveyEditorTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(WriteGridSurvey(store_, "s").ok()); }

  uint64_t Yielded() {
    absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_, "s");
    EXPECT_TRUE(reader.ok()) << reader.status();
    uint64_t points = 0;
    for (const TileCoord& tile : reader->Tiles()) {
      EXPECT_TRUE(reader
                      ->ReadTile(tile,
                                 [&](uint32_t, const PointBlock& block) {
                                   points += block.size();
                                   return absl::OkStatus();
                                 })
                      .ok());
    }
    return points;
  }

  TestStore test_;
  LocalStore* store_ = test_.store.get();
  // The floor at z = -0.5 everywhere, from ground job "g1".
  int floor_calls_ = 0;
  SurveyEditor editor_{
      store_,
      [this](Store&, absl::string_view) -> absl::StatusOr<std::optional<FloorReference>> {
        ++floor_calls_;
        return FloorReference{.height = [](double, double) { return std::optional<double>(-0.5); },
                              .ground_job_id = "g1"};
      },
      &test_.clock};
};

TEST_F(SurveyEditorTest, CleanCountsUndoRestoresListKeepsTheHistory) {
  // 1 x 1 m, both layers: 100 points a layer.
  absl::StatusOr<v1::CleanRegionResponse> cleaned = editor_.Clean(Request(Box(0, 1, 1, 2, 2)));
  ASSERT_TRUE(cleaned.ok()) << cleaned.status();
  EXPECT_EQ(cleaned->record().id(), "c1");
  EXPECT_EQ(cleaned->record().version(), 1);
  EXPECT_EQ(cleaned->record().created_ms(), test_.clock.NowMs());
  EXPECT_EQ(cleaned->record().created_by(), "tester");
  EXPECT_EQ(cleaned->count().points_inside(), 200u);
  EXPECT_EQ(cleaned->count().points_changed(), 200u);
  EXPECT_EQ(Yielded(), 2 * 14400u - 200);
  EXPECT_EQ(floor_calls_, 0) << "absolute heights need no floor";

  // A KEEP over half of it, the upper layer only: 50 points given back.
  v1::CleanRegionRequest keep = Request(Box(0, 1, 1, 1.5, 2, v1::CleaningRecord::KEEP));
  keep.set_z_min(0.5);
  absl::StatusOr<v1::CleanRegionResponse> kept = editor_.Clean(keep);
  ASSERT_TRUE(kept.ok()) << kept.status();
  EXPECT_EQ(kept->record().version(), 2);
  EXPECT_EQ(kept->count().points_inside(), 50u);
  EXPECT_EQ(kept->count().points_changed(), 50u);
  EXPECT_EQ(Yielded(), 2 * 14400u - 150);

  // A preview writes nothing.
  absl::StatusOr<v1::PreviewCleaningResponse> preview =
      editor_.Preview(Request(Box(0, 5, 5, 6, 6)));
  ASSERT_TRUE(preview.ok());
  EXPECT_EQ(preview->count().points_changed(), 200u);
  EXPECT_EQ(Yielded(), 2 * 14400u - 150);

  // Undo the first cleaning: its 150 excluded points come back.
  v1::UndoCleaningRequest undo;
  undo.set_survey_id("s");
  undo.set_version(1);
  absl::StatusOr<v1::UndoCleaningResponse> undone = editor_.Undo(undo);
  ASSERT_TRUE(undone.ok()) << undone.status();
  EXPECT_EQ(undone->record().id(), "c1");
  EXPECT_EQ(undone->record().version(), 3);
  EXPECT_TRUE(undone->record().undone());
  EXPECT_EQ(undone->count().points_changed(), 150u);
  EXPECT_EQ(Yielded(), 2 * 14400u);
  EXPECT_EQ(editor_.Undo(undo).status().code(), absl::StatusCode::kFailedPrecondition)
      << "already undone";
  undo.set_version(3);
  EXPECT_EQ(editor_.Undo(undo).status().code(), absl::StatusCode::kFailedPrecondition)
      << "version 3 is c1 too";
  undo.set_version(9);
  EXPECT_EQ(editor_.Undo(undo).status().code(), absl::StatusCode::kNotFound);

  v1::ListCleaningsRequest list;
  list.set_survey_id("s");
  absl::StatusOr<v1::ListCleaningsResponse> current = editor_.List(list);
  ASSERT_TRUE(current.ok());
  ASSERT_EQ(current->records_size(), 2);
  EXPECT_EQ(current->records(0).id(), "c1");
  EXPECT_TRUE(current->records(0).undone());
  EXPECT_EQ(current->records(1).id(), "c2");
  EXPECT_FALSE(current->records(1).undone());
  list.set_history(true);
  absl::StatusOr<v1::ListCleaningsResponse> history = editor_.List(list);
  ASSERT_TRUE(history.ok());
  ASSERT_EQ(history->records_size(), 3);
  EXPECT_FALSE(history->records(0).undone()) << "the first version is kept as it was";
}

TEST_F(SurveyEditorTest, RelativeRegionsTakeTheFloorOfTheNewestGroundResult) {
  // 0.4..0.6 above a floor at -0.5 is z 0 .. 0.1: the lower layer.
  v1::CleanRegionRequest request = Request(Box(0, 0, 0, 1, 1));
  request.set_relative_to_floor(true);
  request.set_z_min(0.4);
  request.set_z_max(0.6);
  absl::StatusOr<v1::CleanRegionResponse> cleaned = editor_.Clean(request);
  ASSERT_TRUE(cleaned.ok()) << cleaned.status();
  EXPECT_EQ(floor_calls_, 1);
  EXPECT_EQ(cleaned->record().floor().ground_job_id(), "g1");
  EXPECT_EQ(cleaned->record().floor().heights_size(), 0) << "clients get no heights";
  EXPECT_EQ(cleaned->count().points_changed(), 100u);
  EXPECT_EQ(Yielded(), 2 * 14400u - 100);

  // No ground result: refused, naming what is missing.
  SurveyEditor without_ground(
      store_,
      [](Store&, absl::string_view) -> absl::StatusOr<std::optional<FloorReference>> {
        return std::nullopt;
      },
      &test_.clock);
  const absl::Status refused = without_ground.Clean(request).status();
  EXPECT_EQ(refused.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(refused.message().find("no ground result"), std::string::npos) << refused;
}

TEST_F(SurveyEditorTest, BadRequestsAreRefusedNamingTheField) {
  v1::CleanRegionRequest request = Request(Box(0, 0, 0, 1, 1));
  request.mutable_polygon()->DeleteSubrange(0, 2);
  absl::Status status = editor_.Clean(request).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message().rfind("polygon", 0), 0u) << status;

  request = Request(Box(0, 0, 0, 1, 1));
  request.set_z_min(1);
  request.set_z_max(0);
  status = editor_.Preview(request).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message().rfind("z_min", 0), 0u) << status;

  request = Request(Box(0, 0, 0, 1, 1));
  request.set_survey_id("");
  EXPECT_EQ(editor_.Clean(request).status().code(), absl::StatusCode::kInvalidArgument);
  request.set_survey_id("nope");
  EXPECT_EQ(editor_.Clean(request).status().code(), absl::StatusCode::kNotFound);
  v1::ListCleaningsRequest list;
  list.set_survey_id("nope");
  EXPECT_EQ(editor_.List(list).status().code(), absl::StatusCode::kNotFound);
  // Nothing of it was written.
  EXPECT_EQ(Yielded(), 2 * 14400u);
}

}  // namespace
}  // namespace scanforge
