#include "gateway/gateway_flags.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, listen, "0.0.0.0:50051", "Address to serve on; port 0 picks a free one.");
ABSL_FLAG(std::string, data_dir, "scanforge-data", "Directory of the RocksDB store.");
ABSL_FLAG(std::string, tokens_file, "",
          "File of bearer tokens, one '<role> <token>' per line (roles: viewer, operator, "
          "worker).");
ABSL_FLAG(bool, insecure_no_auth, false, "Accept every call without a token. Never in production.");
ABSL_FLAG(std::string, tls_cert, "", "PEM certificate chain; with --tls_key, serve TLS.");
ABSL_FLAG(std::string, tls_key, "", "PEM private key of --tls_cert.");
ABSL_FLAG(int64_t, max_upload_bytes, int64_t{64} << 30, "Largest accepted upload.");
ABSL_FLAG(int64_t, lease_ms, 10'000, "A worker's lease lasts this long past each heartbeat.");
ABSL_FLAG(int32_t, default_max_attempts, 3, "Attempts of a job that does not set its own.");
ABSL_FLAG(int64_t, backoff_ms, 1'000, "Wait before the first retry; doubles each retry.");
ABSL_FLAG(int64_t, max_backoff_ms, 60'000, "Longest wait between retries.");
ABSL_FLAG(bool, sync_writes, false,
          "fsync the write-ahead log on every change (survives power loss, not only kill -9).");

namespace scanforge {

GatewayOptions GatewayOptionsFromFlags() {
  GatewayOptions options;
  options.listen = absl::GetFlag(FLAGS_listen);
  options.data_dir = absl::GetFlag(FLAGS_data_dir);
  options.tokens_file = absl::GetFlag(FLAGS_tokens_file);
  options.insecure_no_auth = absl::GetFlag(FLAGS_insecure_no_auth);
  options.tls_cert_file = absl::GetFlag(FLAGS_tls_cert);
  options.tls_key_file = absl::GetFlag(FLAGS_tls_key);
  options.max_upload_bytes = absl::GetFlag(FLAGS_max_upload_bytes);
  options.queue.lease_ms = absl::GetFlag(FLAGS_lease_ms);
  options.queue.default_max_attempts = absl::GetFlag(FLAGS_default_max_attempts);
  options.queue.backoff_initial_ms = absl::GetFlag(FLAGS_backoff_ms);
  options.queue.backoff_max_ms = absl::GetFlag(FLAGS_max_backoff_ms);
  options.database.sync_writes = absl::GetFlag(FLAGS_sync_writes);
  return options;
}

}  // namespace scanforge
