add_library(scanforge_gateway STATIC
  data_service.cc
  forwarded_call.cc
  gateway.cc
  gateway_flags.cc
  job_queue.cc
  job_service.cc
  rpc_forwarder.cc
  store_service.cc
  survey_edit_service.cc
  watch_hub.cc
  worker_roster.cc
  worker_service.cc
)
target_link_libraries(scanforge_gateway PUBLIC
  scanforge_store scanforge_survey scanforge_rpc scanforge_cli spdlog::spdlog gRPC::grpc++_reflection
  absl::cleanup absl::flat_hash_map)
add_executable(scanforge-gateway main.cc)
# Links the services' list only for the job kinds they define (the gateway runs none of them).
target_link_libraries(scanforge-gateway PRIVATE scanforge_gateway scanforge_dashboard scanforge_services)

# The web dashboard: the pages of web/ and the JSON API (gateway/http/README.md) on an HTTP port
# beside the gRPC one, served by cpp-httplib (Debian's libcpp-httplib-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(scanforge_dashboard STATIC
  http/dashboard.cc
  http/dashboard_flags.cc
  http/data_api.cc
  http/events_api.cc
  http/http_auth.cc
  http/http_reply.cc
  http/job_api.cc
  http/map_tiles.cc
  http/params_schema.cc
  http/pipeline_api.cc
  http/png_rows.cc
  http/session_api.cc
  http/submit_json.cc
  http/tile_pyramid.cc
  http/upload_api.cc
  http/upload_sessions.cc
)
target_link_libraries(scanforge_dashboard PUBLIC
  scanforge_gateway scanforge_services scanforge_cli scanforge_raster PkgConfig::HTTPLIB
  OpenSSL::SSL PNG::PNG
  spdlog::spdlog)
target_compile_definitions(scanforge_dashboard PRIVATE
  SCANFORGE_SOURCE_WEB_ROOT="${CMAKE_SOURCE_DIR}/web")
