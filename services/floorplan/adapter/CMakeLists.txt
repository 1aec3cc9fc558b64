# The floor plan service: the job over a stored survey (every deliverable into a directory), its
# job handler and its CLI command.
add_library(scanforge_floorplan_job STATIC floorplan_job.cc)
target_link_libraries(scanforge_floorplan_job PUBLIC scanforge_floorplan scanforge_ground_job
  scanforge_format_dxf scanforge_formats scanforge_raster scanforge_json scanforge_util)

add_library(scanforge_floorplan_adapter STATIC floorplan_command.cc floorplan_service.cc)
target_link_libraries(scanforge_floorplan_adapter PUBLIC scanforge_floorplan_job scanforge_jobs
  scanforge_cli scanforge_ingest_adapter)
scanforge_add_service(scanforge_floorplan_adapter)
