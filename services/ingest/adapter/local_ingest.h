#ifndef SCANFORGE_SERVICES_INGEST_ADAPTER_LOCAL_INGEST_H_
#define SCANFORGE_SERVICES_INGEST_ADAPTER_LOCAL_INGEST_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/cli/flag_set.h"
#include "common/cli/local_store_session.h"
#include "common/store/store.h"
#include "scanforge/v1/ingest.pb.h"
#include "services/ingest/ingest.h"

namespace scanforge {

// The scanner positions `params` names (an uploaded blob or a local file), read from `store`.
absl::StatusOr<OriginTable> LoadOrigins(Store& store, const v1::IngestParams& params);

// Binds the flags of IngestParams (--name, --tile_size, --origins) under an "Ingest" group, for
// `scanforge ingest` and for every command that ingests its input files first.
absl::Status AddIngestFlags(cli::FlagSet& flags, v1::IngestParams& params);

// Ingests the local files `params.paths` into the session's store and commits the survey, with
// a progress bar on a terminal.
absl::StatusOr<IngestOutcome> IngestLocalFiles(cli::LocalStoreSession& session,
                                               const v1::IngestParams& params);

// The survey an offline command works on: `survey_id`, or, when `files` are given, the survey
// ingesting them with `params` commits (its size printed to stderr).
absl::StatusOr<std::string> CommandSurvey(cli::LocalStoreSession& session,
                                          const std::vector<std::string>& files,
                                          v1::IngestParams params, const std::string& survey_id);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_ADAPTER_LOCAL_INGEST_H_
