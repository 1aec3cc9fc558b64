#include "common/cli/local_store_session.h"

#include <filesystem>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace scanforge::cli {

absl::StatusOr<LocalStoreSession> LocalStoreSession::Open(const std::string& data_dir) {
  std::error_code error;
  std::filesystem::create_directories(data_dir, error);
  if (error) return absl::FailedPreconditionError(absl::StrCat(data_dir, ": ", error.message()));
  LocalStoreSession session;
  absl::StatusOr<std::unique_ptr<RocksDatabase>> database =
      RocksDatabase::Open(data_dir + "/db", RocksDatabaseOptions());
  if (!database.ok()) {
    if (absl::StrContains(database.status().message(), "lock")) {
      return absl::FailedPreconditionError(
          absl::StrCat(data_dir,
                       " is in use (is `scanforge serve` running on it?); submit an "
                       "ingest job to that server instead"));
    }
    return database.status();
  }
  session.database = *std::move(database);
  session.blobs = std::make_unique<BlobStore>(session.database.get(), Clock::Real());
  if (absl::Status s = session.blobs->RemoveIncomplete(); !s.ok()) return s;
  session.store =
      std::make_unique<LocalStore>(session.database.get(), session.blobs.get(), nullptr);
  return session;
}

}  // namespace scanforge::cli
