#ifndef SCANFORGE_COMMON_SURVEY_SURVEY_EDITOR_H_
#define SCANFORGE_COMMON_SURVEY_SURVEY_EDITOR_H_

#include <functional>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "common/store/store.h"
#include "common/survey/cleaning_region.h"
#include "common/util/clock.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge {

// The floor relative cleaning records are drawn against.
struct FloorReference {
  FloorLookup height;
  std::string ground_job_id;
};
// The newest ground result of a survey in a store as a floor; none when the survey has none.
// Supplied by the service layer (services/ground/adapter/ground_floor_source.h).
using FloorSource = std::function<absl::StatusOr<std::optional<FloorReference>>(
    Store& store, absl::string_view survey_id)>;

struct SurveyEditorOptions {
  double floor_resolution = 0.05;     // metres between a floor patch's nodes (the thesis's r_v)
  int64_t floor_max_nodes = 1 << 16;  // larger regions get coarser patches (256 KiB at most)
};

// The job-free edits of surveys behind SurveyEditService and `scanforge clean`: cleaning records
// written, undone and listed (their semantics: scanforge/v1/survey_edit.proto). Edits of one
// editor are serialised, since a version is read and then written; one editor per store.
class SurveyEditor {
 public:
  // Writes go to `store` unfenced: it must be one without a job gate (the gateway's edits are its
  // own, not a job's).
  SurveyEditor(Store* store, FloorSource floor, Clock* clock,
               const SurveyEditorOptions& options = {})
      : store_(store), floor_(std::move(floor)), clock_(clock), options_(options) {}

  absl::StatusOr<v1::CleanRegionResponse> Clean(const v1::CleanRegionRequest& request);
  absl::StatusOr<v1::PreviewCleaningResponse> Preview(const v1::CleanRegionRequest& request);
  absl::StatusOr<v1::UndoCleaningResponse> Undo(const v1::UndoCleaningRequest& request);
  absl::StatusOr<v1::ListCleaningsResponse> List(const v1::ListCleaningsRequest& request);

 private:
  // The record `request` would add at `version`, validated, with its floor patch.
  absl::StatusOr<v1::CleaningRecord> RecordOf(const v1::CleanRegionRequest& request,
                                              int64_t version);
  absl::StatusOr<std::vector<v1::CleaningRecord>> History(absl::string_view survey_id);
  // What `record` changes on top of `history`; written too when `commit`.
  absl::StatusOr<v1::CleaningCount> Add(absl::string_view survey_id,
                                        const std::vector<v1::CleaningRecord>& history,
                                        const v1::CleaningRecord& record, bool commit);
  // The cleaning `request` asks for, counted, and written when `commit`.
  absl::StatusOr<v1::CleanRegionResponse> AddRegion(const v1::CleanRegionRequest& request,
                                                    bool commit);

  Store* store_;
  FloorSource floor_;
  Clock* clock_;
  SurveyEditorOptions options_;
  absl::Mutex mu_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_SURVEY_EDITOR_H_
