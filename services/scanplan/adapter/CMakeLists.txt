# The scanplan service: the job over a plan file (every deliverable into a directory), its job
# handler and its CLI command.
add_library(scanforge_scanplan_job STATIC scanplan_job.cc)
target_link_libraries(scanforge_scanplan_job PUBLIC scanforge_scanplan scanforge_proto
  scanforge_json scanforge_util)

add_library(scanforge_scanplan_adapter STATIC scanplan_command.cc scanplan_service.cc)
target_link_libraries(scanforge_scanplan_adapter PUBLIC scanforge_scanplan_job scanforge_jobs
  scanforge_cli scanforge_survey)
scanforge_add_service(scanforge_scanplan_adapter)
