// DataService over HTTP: GET /api/blobs (ListBlobs), GET /api/blobs/ID (GetBlobInfo),
// GET /api/blobs/ID/content (Download), GET /api/surveys/ID/results (ListResults); and the
// dashboard's own reads: GET /api/surveys (the surveys' records), GET /api/blobs/ID/tiles and
// GET /api/blobs/ID/tiles/LEVEL/X/Y.png (a PNG map cut into tiles for pan and zoom).
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/store/proto_convert.h"
#include "gateway/http/api_context.h"
#include "gateway/http/http_reply.h"
#include "gateway/http/rpc_reply.h"
#include "scanforge/v1/survey.pb.h"

namespace scanforge::http {
namespace {

constexpr char kIdPattern[] = "([A-Za-z0-9_.-]+)";

// A survey's record for the list: its tile summaries (thousands on a large hall) left out.
std::string SurveyJson(v1::SurveyRecord record) {
  const int tiles = record.tiles_size();
  record.clear_tiles();
  std::string json = MessageJson(record);
  json.pop_back();  // the closing brace
  return absl::StrCat(json, ", \"tile_count\": ", tiles, "}");
}

// Streams blob `id` as the response: the bytes as stored, with their length and digest.
void ReplyBlob(ApiContext& api, const std::string& id, bool inline_view,
               httplib::Response& response) {
  absl::StatusOr<BlobInfo> info = api.blobs->Info(id);
  if (!info.ok()) return ReplyError(response, info.status());
  // Quotes and control characters would end the header's value early.
  std::string filename;
  for (char c : info->name) filename += (c == '"' || c == '\\' || c < 0x20) ? '_' : c;
  response.set_header("Content-Disposition", absl::StrCat(inline_view ? "inline" : "attachment",
                                                          "; filename=\"", filename, "\""));
  response.set_header("X-Content-SHA256", info->sha256_hex);
  response.set_header("Cache-Control", "private, max-age=3600");
  BlobStore* blobs = api.blobs;
  response.set_content_provider(
      static_cast<size_t>(info->size_bytes),
      info->media_type.empty() ? "application/octet-stream" : info->media_type,
      [blobs, id](size_t offset, size_t, httplib::DataSink& sink) {
        // The store reads a blob front to back: the whole of it goes out in the first call.
        if (offset != 0) return false;
        return blobs
            ->Read(id,
                   [&sink](absl::string_view chunk) {
                     if (!sink.write(chunk.data(), chunk.size())) {
                       return absl::CancelledError("the client went away");
                     }
                     return absl::OkStatus();
                   })
            .ok();
      });
}

}  // namespace

void RegisterDataApi(httplib::Server& server, ApiContext& api) {
  server.Get(
      "/api/blobs", Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
        v1::ListBlobsRequest list;
        list.set_page_token(request.get_param_value("page_token"));
        int page_size = 0;
        if (request.has_param("page_size") &&
            !absl::SimpleAtoi(request.get_param_value("page_size"), &page_size)) {
          return ReplyError(response, absl::InvalidArgumentError("page_size: not a number"));
        }
        list.set_page_size(page_size);
        ReplyRpc<v1::ListBlobsResponse>(response, [&](grpc::ServerContext* context, auto* reply) {
          return api.data->ListBlobs(context, &list, reply);
        });
      }));
  server.Get(absl::StrCat("/api/blobs/", kIdPattern),
             Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
               v1::DownloadRequest get;
               get.set_blob_id(request.matches[1]);
               ReplyRpc<v1::BlobInfo>(response, [&](grpc::ServerContext* context, auto* reply) {
                 return api.data->GetBlobInfo(context, &get, reply);
               });
             }));
  server.Get(absl::StrCat("/api/blobs/", kIdPattern, "/content"),
             Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
               ReplyBlob(api, request.matches[1], request.has_param("inline"), response);
             }));
  server.Get(absl::StrCat("/api/surveys/", kIdPattern, "/results"),
             Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
               v1::ListResultsRequest list;
               list.set_survey_id(request.matches[1]);
               ReplyRpc<v1::ListResultsResponse>(
                   response, [&](grpc::ServerContext* context, auto* reply) {
                     return api.data->ListResults(context, &list, reply);
                   });
             }));
  // No RPC lists surveys (the CLI names them by the ingest's report); the dashboard reads the
  // records from the store, as the services' SurveyReader does.
  server.Get(
      "/api/surveys", Authorized(api, Role::kViewer, [&api](const auto&, auto& response) {
        std::vector<std::string> surveys;
        absl::Status parse_status;
        absl::Status status = api.store->Scan(
            Family::kSurveys, "", "", [&](absl::string_view key, absl::string_view value) {
              // Keys with a '/' are a survey's other records (cleanings, moving voxels).
              if (key.find('/') != absl::string_view::npos) return true;
              v1::SurveyRecord record;
              if (!record.ParseFromArray(value.data(), static_cast<int>(value.size()))) {
                parse_status = absl::DataLossError(absl::StrCat("corrupt survey record ", key));
                return false;
              }
              surveys.push_back(SurveyJson(std::move(record)));
              return true;
            });
        if (status.ok()) status = parse_status;
        if (!status.ok()) return ReplyError(response, status);
        ReplyJson(response, absl::StrCat("{\"surveys\": [", absl::StrJoin(surveys, ",\n"), "]}"));
      }));
  server.Get(absl::StrCat("/api/blobs/", kIdPattern, "/tiles"),
             Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
               absl::StatusOr<PyramidInfo> info = api.tiles->Info(request.matches[1]);
               if (!info.ok()) return ReplyError(response, info.status());
               ReplyJson(response, absl::StrCat("{\"width\": ", info->width, ", \"height\": ",
                                                info->height, ", \"tile_size\": ", info->tile_size,
                                                ", \"levels\": ", info->levels, "}"));
             }));
  server.Get(absl::StrCat("/api/blobs/", kIdPattern, R"(/tiles/(\d+)/(\d+)/(\d+)\.png)"),
             Authorized(api, Role::kViewer, [&api](const auto& request, auto& response) {
               int level = 0, x = 0, y = 0;
               if (!absl::SimpleAtoi(request.matches[2].str(), &level) ||
                   !absl::SimpleAtoi(request.matches[3].str(), &x) ||
                   !absl::SimpleAtoi(request.matches[4].str(), &y)) {
                 return ReplyError(response, absl::InvalidArgumentError("tile: bad numbers"));
               }
               absl::StatusOr<std::string> tile = api.tiles->Tile(request.matches[1], level, x, y);
               if (!tile.ok()) return ReplyError(response, tile.status());
               // A blob never changes, nor do its tiles.
               response.set_header("Cache-Control", "private, max-age=86400");
               response.set_content(*std::move(tile), "image/png");
             }));
}

}  // namespace scanforge::http
