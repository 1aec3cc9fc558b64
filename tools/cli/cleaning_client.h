#ifndef SCANFORGE_TOOLS_CLI_CLEANING_CLIENT_H_
#define SCANFORGE_TOOLS_CLI_CLEANING_CLIENT_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/rpc/client_flags.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge::cli {

// The survey edits `scanforge clean` makes: through a gateway's SurveyEditService, or offline on
// a data directory with the same code the gateway runs.
class CleaningClient {
 public:
  virtual ~CleaningClient() = default;
  virtual absl::StatusOr<v1::CleanRegionResponse> Clean(const v1::CleanRegionRequest& request) = 0;
  virtual absl::StatusOr<v1::PreviewCleaningResponse> Preview(
      const v1::CleanRegionRequest& request) = 0;
  virtual absl::StatusOr<v1::UndoCleaningResponse> Undo(const v1::UndoCleaningRequest& request) = 0;
  virtual absl::StatusOr<v1::ListCleaningsResponse> List(
      const v1::ListCleaningsRequest& request) = 0;
};

absl::StatusOr<std::unique_ptr<CleaningClient>> RemoteCleaningClient(
    const ConnectionFlags& connection);
// On the store of `data_dir`, which no server may hold.
absl::StatusOr<std::unique_ptr<CleaningClient>> LocalCleaningClient(const std::string& data_dir);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_CLEANING_CLIENT_H_
