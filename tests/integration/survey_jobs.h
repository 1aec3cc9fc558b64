#ifndef SCANFORGE_TESTS_INTEGRATION_SURVEY_JOBS_H_
#define SCANFORGE_TESTS_INTEGRATION_SURVEY_JOBS_H_

#include <string>
#include <vector>

#include "scanforge/v1/ingest.pb.h"
#include "scanforge/v1/jobs.pb.h"
#include "tests/integration/cluster.h"

namespace scanforge {

// What the integration tests of surveys do through a cluster's gateway: ingest uploaded files
// (waiting for the job).
v1::Job Ingest(Cluster& cluster, const std::vector<std::string>& blob_ids);
// A 16 x 12 m warehouse simulated at 6 mrad (stations 6 m apart), uploaded and ingested.
v1::Job IngestSimulatedHall(Cluster& cluster);
// The report of a finished ingest job.
v1::IngestReport Report(Cluster& cluster, const v1::Job& job);

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_INTEGRATION_SURVEY_JOBS_H_
