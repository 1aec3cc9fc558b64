# The worker process: lease loops over a JobBroker (gRPC to a gateway, or the embedded queue),
# hosting the services of a ServiceRegistry.
add_library(scanforge_worker STATIC
  grpc_job_broker.cc
  rpc_server.cc
  worker.cc
  worker_main.cc
)
target_link_libraries(scanforge_worker PUBLIC
  scanforge_jobs scanforge_remote_store scanforge_client_flags scanforge_health_server
  scanforge_cli spdlog::spdlog)

add_executable(scanforge-worker main.cc)
target_link_libraries(scanforge-worker PRIVATE scanforge_worker scanforge_services)
