# The ingest service: its jobs (ingest, export), its CLI command, and the local ingest other
# commands share.
add_library(scanforge_ingest_adapter STATIC export_job.cc ingest_command.cc ingest_service.cc
  local_ingest.cc)
target_link_libraries(scanforge_ingest_adapter PUBLIC scanforge_ingest scanforge_jobs
  scanforge_cli)
scanforge_add_service(scanforge_ingest_adapter)
