# The ground service: the job over a stored survey (every deliverable into a directory), its
# job handler and its CLI command.
add_library(scanforge_ground_job STATIC ground_job.cc ground_deliverables.cc ground_floor_source.cc)
target_link_libraries(scanforge_ground_job PUBLIC scanforge_ground scanforge_ground_fill
  scanforge_ground_analysis scanforge_formats scanforge_json scanforge_util absl::time)

add_library(scanforge_ground_adapter STATIC ground_command.cc ground_service.cc)
target_link_libraries(scanforge_ground_adapter PUBLIC scanforge_ground_job scanforge_jobs
  scanforge_cli scanforge_ingest_adapter)
scanforge_add_service(scanforge_ground_adapter)
