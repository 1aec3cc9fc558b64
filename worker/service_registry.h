#ifndef SCANFORGE_WORKER_SERVICE_REGISTRY_H_
#define SCANFORGE_WORKER_SERVICE_REGISTRY_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "worker/job_context.h"

namespace scanforge {

// Runs one job. OK completes it with the context's results. An error fails the attempt:
// INVALID_ARGUMENT, NOT_FOUND, FAILED_PRECONDITION, OUT_OF_RANGE, DATA_LOSS, UNIMPLEMENTED and
// PERMISSION_DENIED say the input is at fault and end the job; any other code is retried.
using JobHandler = std::function<absl::Status(JobContext&)>;

// Which services a worker binary can host, and the job kinds each one runs.
class ServiceRegistry {
 public:
  // INVALID_ARGUMENT if the kind is already registered.
  absl::Status Register(const std::string& service, const std::string& kind, JobHandler handler);

  // The kinds of `services` (every service when empty); INVALID_ARGUMENT naming an unknown one.
  absl::StatusOr<std::vector<std::string>> KindsOf(const std::vector<std::string>& services) const;
  const JobHandler* Find(const std::string& kind) const;
  std::vector<std::string> services() const;

 private:
  struct Entry {
    std::string service;
    JobHandler handler;
  };
  std::map<std::string, Entry> kinds_;
};

// Whether a handler's error may go away on retry.
bool IsRetryable(const absl::Status& status);

}  // namespace scanforge

#endif  // SCANFORGE_WORKER_SERVICE_REGISTRY_H_
