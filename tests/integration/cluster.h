#ifndef SCANFORGE_TESTS_INTEGRATION_CLUSTER_H_
#define SCANFORGE_TESTS_INTEGRATION_CLUSTER_H_

#include <sys/types.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/time/time.h"
#include "common/rpc/channel.h"
#include "scanforge/v1/data.grpc.pb.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "scanforge/v1/store.grpc.pb.h"
#include "scanforge/v1/worker.grpc.pb.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {

// A child process with its output in a log file.
class Process {
 public:
  Process(const std::string& binary, const std::vector<std::string>& args,
          const std::string& log_path);
  ~Process();
  void Signal(int signal);
  // Waits for exit and returns the status from waitpid.
  int Wait();
  bool Running();
  const std::string& log_path() const { return log_path_; }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  std::string log_path_;
};

// A real gateway and real workers on loopback, in a temp dir, with tokens for every role.
class Cluster {
 public:
  static constexpr const char* kOperator = "operator-token-0123456789";
  static constexpr const char* kViewer = "viewer-token-0123456789";
  static constexpr const char* kWorker = "worker-token-0123456789";

  Cluster();

  // Starts (or restarts, on the same data) the gateway and waits until it serves.
  void StartGateway(std::vector<std::string> extra_args = {});
  Process& gateway() { return *gateway_; }
  // Starts a worker named `name`: the test worker, or another worker binary.
  Process& StartWorker(const std::string& name, std::vector<std::string> extra_args = {},
                       const std::string& binary = TEST_WORKER_BIN);
  Process& worker(const std::string& name) { return *workers_.at(name); }

  GatewayChannel Channel(const std::string& token) const;
  const std::string& target() const { return target_; }
  const std::string& dir() const { return dir_.path(); }
  std::unique_ptr<v1::JobService::Stub> Jobs(const std::string& token = kOperator) const;
  std::unique_ptr<v1::DataService::Stub> Data(const std::string& token = kOperator) const;
  std::unique_ptr<v1::WorkerService::Stub> Workers(const std::string& token = kWorker) const;
  std::unique_ptr<v1::StoreService::Stub> Stores(const std::string& token = kWorker) const;
  // A context carrying `token` (none when empty) and a deadline.
  std::unique_ptr<grpc::ClientContext> Context(const std::string& token = kOperator,
                                               absl::Duration timeout = absl::Seconds(10)) const;

  // Submits with queue_unserved: the tests of queue semantics often submit before a worker's
  // first lease has announced the kind.
  v1::Job Submit(const std::string& kind, const std::string& params_json = "{}",
                 std::vector<std::string> depends_on = {});
  // Uploads `data` as blob `name` (in 1 MiB chunks); returns the blob id.
  std::string Upload(const std::string& name, const std::string& data);
  // The bytes of blob `blob_id`, read with `token`.
  std::string Download(const std::string& blob_id, const std::string& token = kOperator);
  // Polls the gateway's health of `kind` (grpc.health.v1 service "scanforge.kind.<kind>") until
  // it is SERVING; false after `timeout`.
  bool WaitForKind(const std::string& kind, absl::Duration timeout = absl::Seconds(30));
  v1::Job Get(const std::string& job_id);
  // Polls until `done` holds for the job; fails the test after `timeout`.
  v1::Job WaitFor(const std::string& job_id, const std::function<bool(const v1::Job&)>& done,
                  absl::Duration timeout = absl::Seconds(30));
  std::string ReadLog(const Process& process) const;

 private:
  TempDir dir_;
  std::string tokens_file_;
  std::string target_;
  std::vector<std::string> gateway_args_;
  std::unique_ptr<Process> gateway_;
  std::map<std::string, std::unique_ptr<Process>> workers_;
  int gateway_starts_ = 0;
};

bool IsDone(const v1::Job& job);

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_INTEGRATION_CLUSTER_H_
