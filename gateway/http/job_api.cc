// JobService over HTTP: GET /api/jobs (List), GET /api/jobs/ID (Get), POST /api/jobs (Submit),
// POST /api/jobs/ID/cancel (Cancel), POST /api/jobs/ID/retry (a Submit of a finished job's
// copy), GET /api/kinds (each kind's params, for the submit form).
#include <google/protobuf/struct.pb.h>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "gateway/http/api_context.h"
#include "gateway/http/http_reply.h"
#include "gateway/http/params_schema.h"
#include "gateway/http/rpc_reply.h"
#include "gateway/http/submit_json.h"
#include "services/all_services.h"

namespace scanforge::http {
namespace {

// The unary RPC `call` on an in-process service; its reply or its error as JSON.
absl::StatusOr<v1::ListJobsRequest> ListRequestOf(const httplib::Request& request) {
  v1::ListJobsRequest list;
  for (size_t i = 0; i < request.get_param_value_count("state"); ++i) {
    v1::JobState state;
    if (!v1::JobState_Parse(request.get_param_value("state", i), &state)) {
      return absl::InvalidArgumentError(
          absl::StrCat("state: unknown state '", request.get_param_value("state", i), "'"));
    }
    list.add_states(state);
  }
  list.set_kind(request.get_param_value("kind"));
  list.set_survey_id(request.get_param_value("survey_id"));
  list.set_page_token(request.get_param_value("page_token"));
  if (request.has_param("page_size")) {
    int page_size = 0;
    if (!absl::SimpleAtoi(request.get_param_value("page_size"), &page_size)) {
      return absl::InvalidArgumentError("page_size: not a number");
    }
    list.set_page_size(page_size);
  }
  return list;
}

void Submit(ApiContext& api, const v1::SubmitJobRequest& submit, httplib::Response& response) {
  ReplyRpc<v1::SubmitJobResponse>(response, [&](grpc::ServerContext* context, auto* reply) {
    return api.jobs->Submit(context, &submit, reply);
  });
}

}  // namespace

void RegisterJobApi(httplib::Server& server, ApiContext& api) {
  server.Get(
      "/api/jobs", Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
        absl::StatusOr<v1::ListJobsRequest> list = ListRequestOf(request);
        if (!list.ok()) return ReplyError(response, list.status());
        ReplyRpc<v1::ListJobsResponse>(response, [&](grpc::ServerContext* context, auto* reply) {
          return api.jobs->List(context, &*list, reply);
        });
      }));
  server.Get(R"(/api/jobs/([A-Za-z0-9_.-]+))",
             Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
               v1::GetJobRequest get;
               get.set_id(request.matches[1]);
               ReplyRpc<v1::Job>(response, [&](grpc::ServerContext* context, auto* reply) {
                 return api.jobs->Get(context, &get, reply);
               });
             }));
  server.Post("/api/jobs",
              Authorized(api, Role::kOperator, [&api](const auto& request, auto& response) {
                absl::StatusOr<v1::SubmitJobRequest> submit = SubmitRequestFromJson(request.body);
                if (!submit.ok()) return ReplyError(response, submit.status());
                Submit(api, *submit, response);
              }));
  server.Post(R"(/api/jobs/([A-Za-z0-9_.-]+)/cancel)",
              Authorized(api, Role::kOperator, [&api](const auto& request, auto& response) {
                v1::CancelJobRequest cancel;
                cancel.set_id(request.matches[1]);
                ReplyRpc<v1::Job>(response, [&](grpc::ServerContext* context, auto* reply) {
                  return api.jobs->Cancel(context, &cancel, reply);
                });
              }));
  // A failed or cancelled job run again: a new job with the same kind, params, survey and
  // dependencies (the queue's own retries happen before a job fails; this is a person's).
  server.Post(R"(/api/jobs/([A-Za-z0-9_.-]+)/retry)",
              Authorized(api, Role::kOperator, [&api](const auto& request, auto& response) {
                absl::StatusOr<v1::Job> job = api.queue->Get(std::string(request.matches[1]));
                if (!job.ok()) return ReplyError(response, job.status());
                if (job->state() != v1::FAILED && job->state() != v1::CANCELLED) {
                  return ReplyError(response,
                                    absl::FailedPreconditionError(absl::StrCat(
                                        "job ", job->id(), " is ", v1::JobState_Name(job->state()),
                                        "; only FAILED or CANCELLED jobs are retried")));
                }
                v1::SubmitJobRequest submit;
                submit.set_kind(job->kind());
                *submit.mutable_params() = job->params();
                submit.set_survey_id(job->survey_id());
                *submit.mutable_depends_on() = job->depends_on();
                submit.set_priority(job->priority());
                submit.set_max_attempts(job->max_attempts());
                // As on Submit: {"queue_unserved": true} queues it with no worker serving it.
                google::protobuf::Struct body;
                if (absl::Status s = ParseBody(request, &body); !s.ok()) {
                  return ReplyError(response, s);
                }
                if (auto it = body.fields().find("queue_unserved"); it != body.fields().end()) {
                  submit.set_queue_unserved(it->second.bool_value());
                }
                Submit(api, submit, response);
              }));
  server.Get("/api/kinds", Authorized(api, Role::kViewer, [](const auto&, auto& response) {
               ReplyJson(response, KindsSchemaJson(AllServices()));
             }));
}

}  // namespace scanforge::http
