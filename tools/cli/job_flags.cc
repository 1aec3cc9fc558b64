#include "tools/cli/job_flags.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, kind, "", "Job kind (e.g. checksum): what to submit, or which to list.");
ABSL_FLAG(std::string, survey, "",
          "Survey id: of the job to submit, whose jobs to list, or to export.");
ABSL_FLAG(std::string, out, "",
          "Where to write: fetch: a directory (created if missing) for a job's results, a file "
          "for --blob; export: the file.");
ABSL_FLAG(std::string, name, "",
          "upload: name of the stored blob (default: the file's base name), only with one file; "
          "ingest: the survey's name (default: the first file's stem).");
