// JobService.Watch over HTTP: GET /api/events[?job_id=ID] is a server-sent event stream of the
// same job events (the queue's watch hub), one `data:` line of JobEvent JSON per change.
#include <memory>

#include "absl/strings/str_cat.h"
#include "gateway/http/api_context.h"
#include "gateway/http/http_reply.h"
#include "gateway/job_queue.h"

namespace scanforge::http {
namespace {

// How often a stream with nothing to send checks whether the server stops.
constexpr absl::Duration kPoll = absl::Milliseconds(250);
// A comment line this often keeps proxies from closing a quiet stream and finds dead clients.
constexpr int kPollsPerKeepAlive = 40;

bool WriteEvent(httplib::DataSink& sink, absl::string_view name, const std::string& data) {
  const std::string text = absl::StrCat("event: ", name, "\ndata: ", data, "\n\n");
  return sink.write(text.data(), text.size());
}

}  // namespace

void RegisterEventsApi(httplib::Server& server, ApiContext& api) {
  server.Get(
      "/api/events",
      Authorized(
          api, Role::kViewer, [&api](const httplib::Request& request, httplib::Response& response) {
            const std::string job_id = request.get_param_value("job_id");
            // Subscribed before the reply's headers go out, so a page that loads the job list once
            // the stream is open misses no change in between (as JobService.Watch subscribes before
            // it reads the job).
            std::shared_ptr<JobWatch> watch = api.queue->Watch(job_id);
            std::optional<v1::Job> first;
            if (!job_id.empty()) {
              absl::StatusOr<v1::Job> job = api.queue->Get(job_id);
              if (!job.ok()) return ReplyError(response, job.status());
              first = *std::move(job);
            }
            response.set_header("Cache-Control", "no-store");
            response.set_header("X-Accel-Buffering", "no");
            int quiet_polls = 0;
            response.set_chunked_content_provider(
                "text/event-stream",
                [&api, watch, first, job_id, quiet_polls](size_t, httplib::DataSink& sink) mutable {
                  if (first.has_value()) {
                    v1::JobEvent event;
                    *event.mutable_job() = *first;
                    event.set_time_ms(absl::ToUnixMillis(absl::Now()));
                    const bool terminal = IsTerminal(first->state());
                    first.reset();
                    if (!WriteEvent(sink, "job", MessageJson(event))) return false;
                    if (terminal) {
                      sink.done();
                      return true;
                    }
                  }
                  if (api.stopping->load()) {
                    WriteEvent(sink, "end", "{\"reason\": \"the gateway is shutting down\"}");
                    sink.done();
                    return true;
                  }
                  absl::StatusOr<std::optional<v1::JobEvent>> event = watch->Next(kPoll);
                  if (!event.ok()) {
                    WriteEvent(sink, "end",
                               absl::StrCat("{\"reason\": ",
                                            JsonQuote(std::string(event.status().message())), "}"));
                    sink.done();
                    return true;
                  }
                  if (!event->has_value()) {
                    if (++quiet_polls < kPollsPerKeepAlive) return true;
                    quiet_polls = 0;
                    constexpr absl::string_view kKeepAlive = ": keep-alive\n\n";
                    return sink.write(kKeepAlive.data(), kKeepAlive.size());
                  }
                  quiet_polls = 0;
                  if (!WriteEvent(sink, "job", MessageJson(**event))) return false;
                  // A watch of one job ends with its outcome, as JobService.Watch does.
                  if (!job_id.empty() && IsTerminal((*event)->job().state())) sink.done();
                  return true;
                });
          }));
}

}  // namespace scanforge::http
