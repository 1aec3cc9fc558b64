#ifndef SCANFORGE_COMMON_JOBS_JOB_CONTEXT_H_
#define SCANFORGE_COMMON_JOBS_JOB_CONTEXT_H_

#include <atomic>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "common/store/store.h"
#include "common/util/scoped_directory.h"
#include "scanforge/v1/common.pb.h"
#include "scanforge/v1/jobs.pb.h"
#include "scanforge/v1/store.pb.h"

namespace scanforge {

// Why a running job was asked to stop.
enum class StopReason { kNone, kCancelled, kLeaseLost, kShutdown };

// What a job handler gets: its job and params, the store, a progress reporter, a cancellation
// token, and the results it publishes. Results and commit writes become visible only with the
// SUCCEEDED transition.
class JobContext {
 public:
  JobContext(v1::Job job, Store* store) : job_(std::move(job)), store_(store) {}

  const v1::Job& job() const { return job_; }
  Fence fence() const { return Fence{job_.id(), job_.lease_epoch()}; }
  Store& store() { return *store_; }

  // The job's params as `P`; a default `P` when none were given.
  template <typename P>
  absl::StatusOr<P> Params() const {
    P params;
    if (job_.params().type_url().empty()) return params;
    if (!job_.params().UnpackTo(&params)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "params: expected ", P::descriptor()->full_name(), ", got ", job_.params().type_url()));
    }
    return params;
  }

  // Thread-safe; the worker sends the latest with each heartbeat.
  void SetProgress(absl::string_view stage, double fraction, absl::string_view message = "");
  v1::Progress progress() const;

  bool stop_requested() const { return stop_.load() != StopReason::kNone; }
  StopReason stop_reason() const { return stop_.load(); }
  // CANCELLED once the job should stop; handlers call it between units of work.
  absl::Status CheckStop() const;
  void RequestStop(StopReason reason);

  // Stores `data` as a blob under this job's lease and publishes it as result `name`.
  absl::StatusOr<BlobInfo> AddResult(absl::string_view name, absl::string_view media_type,
                                     absl::string_view data);
  // Streams the file at `path` into a blob under this job's lease (checking for a stop between
  // chunks) and publishes it as result `name`, its media type from the name.
  absl::Status AddResultFile(absl::string_view name, const std::string& path);
  // AddResultFile for each file `name` of `dir`, in order, reporting each as the "publish" stage.
  template <typename Names>
  absl::Status AddResultFiles(const Names& names, const ScopedDirectory& dir) {
    for (const std::string& name : names) {
      SetProgress("publish", 0, name);
      if (absl::Status s = AddResultFile(name, dir.Path(name)); !s.ok()) return s;
    }
    return absl::OkStatus();
  }
  // Publishes an already written blob as result `name`.
  void AddResultBlob(absl::string_view name, const BlobInfo& blob);
  // A record written in the same atomic batch as the SUCCEEDED state.
  void AddCommitWrite(const StoreWrite& write);
  // Where a failure lies, for the job's error_detail.
  void SetErrorDetail(v1::ErrorDetail detail);

  const std::vector<v1::ResultRef>& results() const { return results_; }
  const std::vector<v1::StoreWrite>& commit_writes() const { return commit_writes_; }
  const v1::ErrorDetail& error_detail() const { return error_detail_; }

 private:
  const v1::Job job_;
  Store* store_;
  mutable absl::Mutex mu_;
  v1::Progress progress_ ABSL_GUARDED_BY(mu_);
  std::atomic<StopReason> stop_{StopReason::kNone};
  std::vector<v1::ResultRef> results_;
  std::vector<v1::StoreWrite> commit_writes_;
  v1::ErrorDetail error_detail_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_JOBS_JOB_CONTEXT_H_
