# The collision benchmark (bench/collision/README.md): a plain executable that prints figures,
# ours side by side with FCL 0.7 on an OctoMap octree. Those two are bench-only peers
# (deploy/install-deps.sh --bench): without them the benchmark is left out of the build.
find_package(fcl 0.7 CONFIG QUIET)
find_package(octomap CONFIG QUIET)
if(NOT fcl_FOUND OR NOT octomap_FOUND)
  message(STATUS "bench/collision skipped: needs libfcl-dev and liboctomap-dev")
  return()
endif()
add_executable(collision_bench collision_bench.cc bench_path.cc bench_survey.cc fcl_peer.cc gateway_latency.cc)
target_compile_definitions(collision_bench PRIVATE SCANFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(collision_bench PRIVATE
  scanforge_gateway scanforge_worker scanforge_services scanforge_collision_adapter
  scanforge_ground_quality fcl octomap octomath
  absl::flags absl::flags_parse absl::status absl::statusor absl::strings absl::str_format)
