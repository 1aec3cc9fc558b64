add_library(scanforge_worker STATIC
  grpc_job_broker.cc
  job_context.cc
  service_registry.cc
  worker.cc
  worker_main.cc
)
target_link_libraries(scanforge_worker PUBLIC
  scanforge_remote_store scanforge_client_flags scanforge_health_server spdlog::spdlog
  absl::flags)

add_executable(scanforge-worker main.cc)
target_link_libraries(scanforge-worker PRIVATE scanforge_worker scanforge_services)
