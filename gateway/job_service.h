#ifndef SCANFORGE_GATEWAY_JOB_SERVICE_H_
#define SCANFORGE_GATEWAY_JOB_SERVICE_H_

#include "common/rpc/auth.h"
#include "gateway/job_queue.h"
#include "scanforge/v1/jobs.grpc.pb.h"

namespace scanforge {

// The public job API: operators submit and cancel, viewers read and watch.
class JobServiceImpl final : public v1::JobService::Service {
 public:
  JobServiceImpl(JobQueue* queue, const Authorizer* auth) : queue_(queue), auth_(auth) {}

  grpc::Status Submit(grpc::ServerContext* context, const v1::SubmitJobRequest* request,
                      v1::SubmitJobResponse* response) override;
  grpc::Status Get(grpc::ServerContext* context, const v1::GetJobRequest* request,
                   v1::Job* response) override;
  grpc::Status List(grpc::ServerContext* context, const v1::ListJobsRequest* request,
                    v1::ListJobsResponse* response) override;
  grpc::Status Watch(grpc::ServerContext* context, const v1::WatchJobsRequest* request,
                     grpc::ServerWriter<v1::JobEvent>* writer) override;
  grpc::Status Cancel(grpc::ServerContext* context, const v1::CancelJobRequest* request,
                      v1::Job* response) override;

 private:
  JobQueue* queue_;
  const Authorizer* auth_;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_JOB_SERVICE_H_
