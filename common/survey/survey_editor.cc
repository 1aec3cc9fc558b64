#include "common/survey/survey_editor.h"

#include "absl/strings/str_cat.h"
#include "common/survey/cleaning_count.h"
#include "common/survey/cleaning_records.h"

namespace scanforge {
namespace {

absl::Status RequireSurveyId(absl::string_view survey_id) {
  return survey_id.empty() ? absl::InvalidArgumentError("survey_id: required") : absl::OkStatus();
}

// Records as clients see them: the floor patch says which ground result it came from, not its
// heights (up to 256 KiB each, of use only to the reader).
v1::CleaningRecord ForClient(v1::CleaningRecord record) {
  record.mutable_floor()->clear_heights();
  return record;
}

int64_t NextVersion(const std::vector<v1::CleaningRecord>& history) {
  return history.empty() ? 1 : history.back().version() + 1;
}

}  // namespace

absl::StatusOr<std::vector<v1::CleaningRecord>> SurveyEditor::History(absl::string_view survey_id) {
  if (absl::Status s = RequireSurveyId(survey_id); !s.ok()) return s;
  absl::StatusOr<std::optional<std::string>> survey = store_->Get(Family::kSurveys, survey_id);
  if (!survey.ok()) return survey.status();
  if (!survey->has_value()) return absl::NotFoundError(absl::StrCat("no survey ", survey_id));
  return ReadCleaningHistory(*store_, survey_id);
}

absl::StatusOr<v1::CleaningRecord> SurveyEditor::RecordOf(const v1::CleanRegionRequest& request,
                                                          int64_t version) {
  v1::CleaningRecord record;
  record.set_id(absl::StrCat("c", version));
  record.set_version(version);
  *record.mutable_polygon() = request.polygon();
  if (request.has_z_min()) record.set_z_min(request.z_min());
  if (request.has_z_max()) record.set_z_max(request.z_max());
  record.set_relative_to_floor(request.relative_to_floor());
  if (!v1::CleaningRecord::Action_IsValid(request.action())) {
    return absl::InvalidArgumentError(
        absl::StrCat("action: ", request.action(), " is neither REMOVE nor KEEP"));
  }
  record.set_action(request.action());
  record.set_note(request.note());
  record.set_created_ms(clock_->NowMs());
  record.set_created_by(request.author());
  if (absl::Status s = ValidateCleaningRegion(record); !s.ok()) return s;
  if (!record.relative_to_floor()) return record;
  if (!floor_) {
    return absl::FailedPreconditionError("relative_to_floor: this server reads no ground results");
  }
  absl::StatusOr<std::optional<FloorReference>> floor = floor_(*store_, request.survey_id());
  if (!floor.ok()) return floor.status();
  if (!floor->has_value()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "relative_to_floor: survey ", request.survey_id(),
        " has no ground result to take the floor from; run a ground job first, or give absolute "
        "heights"));
  }
  absl::StatusOr<v1::FloorPatch> patch = SampleFloorPatch(
      record, (*floor)->height, options_.floor_resolution, options_.floor_max_nodes);
  if (!patch.ok()) return patch.status();
  patch->set_ground_job_id((*floor)->ground_job_id);
  *record.mutable_floor() = *std::move(patch);
  return record;
}

absl::StatusOr<v1::CleaningCount> SurveyEditor::Add(absl::string_view survey_id,
                                                    const std::vector<v1::CleaningRecord>& history,
                                                    const v1::CleaningRecord& record, bool commit) {
  absl::StatusOr<v1::CleaningCount> count =
      CountCleaningChange(*store_, survey_id, history, record);
  if (!count.ok() || !commit) return count;
  const StoreWrite write = CleaningWrite(survey_id, record);
  if (absl::Status s = store_->Write(Fence{}, {&write, 1}); !s.ok()) return s;
  return count;
}

absl::StatusOr<v1::CleanRegionResponse> SurveyEditor::AddRegion(
    const v1::CleanRegionRequest& request, bool commit) {
  absl::StatusOr<std::vector<v1::CleaningRecord>> history = History(request.survey_id());
  if (!history.ok()) return history.status();
  absl::StatusOr<v1::CleaningRecord> record = RecordOf(request, NextVersion(*history));
  if (!record.ok()) return record.status();
  absl::StatusOr<v1::CleaningCount> count = Add(request.survey_id(), *history, *record, commit);
  if (!count.ok()) return count.status();
  v1::CleanRegionResponse response;
  *response.mutable_record() = ForClient(*std::move(record));
  *response.mutable_count() = *std::move(count);
  return response;
}

absl::StatusOr<v1::CleanRegionResponse> SurveyEditor::Clean(const v1::CleanRegionRequest& request) {
  absl::MutexLock lock(&mu_);
  return AddRegion(request, /*commit=*/true);
}

absl::StatusOr<v1::PreviewCleaningResponse> SurveyEditor::Preview(
    const v1::CleanRegionRequest& request) {
  absl::StatusOr<v1::CleanRegionResponse> added = AddRegion(request, /*commit=*/false);
  if (!added.ok()) return added.status();
  v1::PreviewCleaningResponse response;
  *response.mutable_count() = std::move(*added->mutable_count());
  return response;
}

absl::StatusOr<v1::UndoCleaningResponse> SurveyEditor::Undo(
    const v1::UndoCleaningRequest& request) {
  absl::MutexLock lock(&mu_);
  absl::StatusOr<std::vector<v1::CleaningRecord>> history = History(request.survey_id());
  if (!history.ok()) return history.status();
  std::string id;
  for (const v1::CleaningRecord& record : *history) {
    if (record.version() == request.version()) id = record.id();
  }
  if (id.empty()) {
    return absl::NotFoundError(absl::StrCat("version: survey ", request.survey_id(),
                                            " has no cleaning version ", request.version()));
  }
  v1::CleaningRecord undone;
  for (const v1::CleaningRecord& record : CurrentCleanings(*history)) {
    if (record.id() == id) undone = record;
  }
  if (undone.undone()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "version: cleaning ", id, " is already undone (version ", undone.version(), ")"));
  }
  undone.set_version(NextVersion(*history));
  undone.set_undone(true);
  undone.set_created_ms(clock_->NowMs());
  undone.set_created_by(request.author());
  absl::StatusOr<v1::CleaningCount> count =
      Add(request.survey_id(), *history, undone, /*commit=*/true);
  if (!count.ok()) return count.status();
  v1::UndoCleaningResponse response;
  *response.mutable_record() = ForClient(std::move(undone));
  *response.mutable_count() = *std::move(count);
  return response;
}

absl::StatusOr<v1::ListCleaningsResponse> SurveyEditor::List(
    const v1::ListCleaningsRequest& request) {
  absl::StatusOr<std::vector<v1::CleaningRecord>> history = History(request.survey_id());
  if (!history.ok()) return history.status();
  v1::ListCleaningsResponse response;
  for (v1::CleaningRecord& record :
       request.history() ? *std::move(history) : CurrentCleanings(*history)) {
    *response.add_records() = ForClient(std::move(record));
  }
  return response;
}

}  // namespace scanforge
