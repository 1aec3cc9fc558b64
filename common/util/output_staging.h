#ifndef SCANFORGE_COMMON_UTIL_OUTPUT_STAGING_H_
#define SCANFORGE_COMMON_UTIL_OUTPUT_STAGING_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/util/scoped_directory.h"

namespace scanforge {

// A directory inside a job's output directory that holds its deliverables until all of them are
// written, so an output directory gets every file of a job or none: Publish() moves them in, and
// the staging directory goes, with whatever it still holds, when this object does.
class OutputStaging {
 public:
  // `tag` names the staging directory (".<tag>-<id>") so a crashed job's leftovers say whose.
  static absl::StatusOr<OutputStaging> Create(const std::string& out_dir, absl::string_view tag);

  std::string Path(absl::string_view name) const { return dir_.Path(name); }
  // A directory for scratch files that are never published.
  std::string ScratchDir() const { return Path("scratch"); }

  // A deliverable written at once (atomically, mode 0644).
  absl::Status Write(absl::string_view name, absl::string_view bytes);
  // A deliverable its writer fills in itself, at the returned path.
  std::string Add(absl::string_view name);
  // Moves every deliverable into the output directory, in the order they were added.
  absl::Status Publish();

  const std::vector<std::string>& files() const { return files_; }

 private:
  std::string out_;
  ScopedDirectory dir_;
  std::vector<std::string> files_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_OUTPUT_STAGING_H_
