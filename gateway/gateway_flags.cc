#include "gateway/gateway_flags.h"

namespace scanforge {

void AddGatewayFlags(cli::FlagSet& flags, GatewayOptions* options) {
  flags.Group("Gateway");
  flags.Add("listen", &options->listen, "Address to serve on; port 0 picks a free one.");
  flags.Add("data_dir", &options->data_dir, "Directory of the RocksDB store.");
  flags.Add("tokens_file", &options->tokens_file,
            "File of bearer tokens, one '<role> <token>' per line (roles: viewer, operator, "
            "worker).");
  flags.Add("insecure_no_auth", &options->insecure_no_auth,
            "Accept every call without a token. Never in production.");
  flags.Add("tls_cert", &options->tls_cert_file,
            "PEM certificate chain; with --tls_key, serve TLS.");
  flags.Add("tls_key", &options->tls_key_file, "PEM private key of --tls_cert.");
  flags.Add("max_upload_bytes", &options->max_upload_bytes, "Largest accepted upload.");
  flags.Add("lease_ms", &options->queue.lease_ms,
            "A worker's lease lasts this long past each heartbeat.");
  flags.Add("default_max_attempts", &options->queue.default_max_attempts,
            "Attempts of a job that does not set its own.");
  flags.Add("backoff_ms", &options->queue.backoff_initial_ms,
            "Wait before the first retry; doubles each retry.");
  flags.Add("max_backoff_ms", &options->queue.backoff_max_ms, "Longest wait between retries.");
  flags.Add("sync_writes", &options->database.sync_writes,
            "fsync the write-ahead log on every change (survives power loss, not only kill -9).");
}

}  // namespace scanforge
