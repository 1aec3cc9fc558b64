#ifndef SCANFORGE_COMMON_UTIL_STAGING_DIRECTORY_H_
#define SCANFORGE_COMMON_UTIL_STAGING_DIRECTORY_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/util/scoped_directory.h"

namespace scanforge {

// A directory inside an output directory that holds a job's deliverables until all of them are
// written, so that the output directory gets all of them or none: Publish() moves them in; the
// staging directory is removed, with whatever it still holds, when this object goes.
class StagingDirectory {
 public:
  // Creates `out_dir` (and its parents) and a hidden `.<tag>-<sortable id>` directory inside it;
  // UNAVAILABLE naming the path if that fails.
  static absl::StatusOr<StagingDirectory> Create(const std::string& out_dir, absl::string_view tag);

  // `name` inside the staging directory.
  std::string Path(absl::string_view name) const { return dir_.Path(name); }
  // Writes a deliverable (atomically) and records it for Publish().
  absl::Status Write(absl::string_view name, absl::string_view bytes);
  // Records a deliverable that a writer fills in itself; returns its path.
  std::string Add(absl::string_view name);
  // Moves every recorded deliverable into the output directory, in the order recorded.
  absl::Status Publish();

  const std::vector<std::string>& files() const { return files_; }

 private:
  std::string out_;
  ScopedDirectory dir_;
  std::vector<std::string> files_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_STAGING_DIRECTORY_H_
