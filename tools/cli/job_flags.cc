#include "tools/cli/job_flags.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, kind, "", "Job kind (e.g. checksum): what to submit, or which to list.");
ABSL_FLAG(std::string, survey, "", "Survey id: of the job to submit, or whose jobs to list.");
