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
target_link_libraries(scanforge-gateway PRIVATE scanforge_gateway scanforge_services)
