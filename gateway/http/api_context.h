#ifndef SCANFORGE_GATEWAY_HTTP_API_CONTEXT_H_
#define SCANFORGE_GATEWAY_HTTP_API_CONTEXT_H_

#include <httplib.h>

#include <atomic>
#include <functional>

#include "common/rpc/auth.h"
#include "common/store/local_store.h"
#include "gateway/data_service.h"
#include "gateway/http/http_auth.h"
#include "gateway/http/map_tiles.h"
#include "gateway/http/upload_sessions.h"
#include "gateway/job_queue.h"
#include "gateway/job_service.h"

namespace scanforge::http {

// What the dashboard's API handlers call. The unary RPCs go to in-process instances of the very
// gRPC service implementations the gateway serves (so validation, limits and logs are theirs),
// built on an Authorizer that allows every call, because HttpAuth has checked the caller with
// the gateway's tokens and the RPC's role first.
struct ApiContext {
  JobQueue* queue;
  BlobStore* blobs;
  LocalStore* store;
  JobServiceImpl* jobs;
  DataServiceImpl* data;
  HttpAuth* auth;
  UploadSessions* uploads;
  MapTiles* tiles;
  // Set when the server stops, so that event streams end.
  const std::atomic<bool>* stopping;
};

using ApiHandler = std::function<void(const httplib::Request&, httplib::Response&)>;

// `handler` run only for callers HttpAuth lets make a call needing `needed`; the others get
// 401 or 403 with the reason.
httplib::Server::Handler Authorized(ApiContext& api, Role needed, ApiHandler handler);

// The API's handlers by what they mirror (one per RPC, plus the dashboard's own):
// JobService (jobs, events, kinds), DataService (blobs, results, surveys, map tiles), uploads,
// sign-in, and the one-step pipeline.
void RegisterSessionApi(httplib::Server& server, ApiContext& api);
void RegisterJobApi(httplib::Server& server, ApiContext& api);
void RegisterEventsApi(httplib::Server& server, ApiContext& api);
void RegisterDataApi(httplib::Server& server, ApiContext& api);
void RegisterUploadApi(httplib::Server& server, ApiContext& api);
void RegisterPipelineApi(httplib::Server& server, ApiContext& api);

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_API_CONTEXT_H_
