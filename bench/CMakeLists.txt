# The job-queue benchmark (bench/README.md): a plain executable that prints figures. Run it with
# `make bench` or bench/run.sh BUILD_DIR.
add_executable(jobs_bench jobs_bench.cc)
target_link_libraries(jobs_bench PRIVATE
  scanforge_gateway scanforge_worker scanforge_remote_store scanforge_util
  spdlog::spdlog absl::flags absl::strings absl::str_format absl::synchronization)
add_subdirectory(gap_fill)
add_subdirectory(ground)
add_subdirectory(scanplan)
add_subdirectory(collision)
