#ifndef SCANFORGE_COMMON_CLI_LOCAL_STORE_SESSION_H_
#define SCANFORGE_COMMON_CLI_LOCAL_STORE_SESSION_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/store/blob_store.h"
#include "common/store/local_store.h"
#include "common/store/rocks_database.h"

namespace scanforge::cli {

// The store of a data directory opened directly, for offline commands (ingest, export) run
// while no server holds it. Writes are unfenced: there is no queue.
struct LocalStoreSession {
  std::unique_ptr<RocksDatabase> database;
  std::unique_ptr<BlobStore> blobs;
  std::unique_ptr<LocalStore> store;

  static absl::StatusOr<LocalStoreSession> Open(const std::string& data_dir);
};

}  // namespace scanforge::cli

#endif  // SCANFORGE_COMMON_CLI_LOCAL_STORE_SESSION_H_
