# scanforge: the command-line tool, one file per client/server command plus small shared helpers;
# the services' commands come with their definitions (services/all_services.h).
add_executable(scanforge
  main.cc
  blob_download.cc
  cancel_command.cc
  clean_command.cc
  cleaning_client.cc
  connection.cc
  embedded_server.cc
  export_command.cc
  fetch_command.cc
  health_command.cc
  job_format.cc
  job_results.cc
  job_watcher.cc
  jobs_command.cc
  process_command.cc
  serve_command.cc
  serve_tokens.cc
  submit_command.cc
  table.cc
  upload_client.cc
  upload_command.cc
  watch_command.cc
)
target_link_libraries(scanforge PRIVATE
  scanforge_gateway scanforge_dashboard scanforge_worker scanforge_services scanforge_ingest scanforge_simulate
  scanforge_client_flags scanforge_cli scanforge_proto absl::status absl::statusor absl::strings
  absl::str_format absl::synchronization absl::time spdlog::spdlog)
