# The collision service: the job over a stored survey (deliverables into a directory), its job
# handler, its CLI command and the interactive CollisionService.
add_library(scanforge_collision_adapter STATIC
  collision_command.cc
  collision_job.cc
  collision_rpc.cc
  collision_service.cc
  pose_messages.cc
)
target_link_libraries(scanforge_collision_adapter PUBLIC scanforge_collision scanforge_ground_job
  scanforge_jobs scanforge_cli scanforge_rpc scanforge_ingest_adapter)
scanforge_add_service(scanforge_collision_adapter)
