# The ground benchmark and the PMF comparison (bench/ground/README.md): plain executables that
# print figures.
add_executable(ground_bench ground_bench.cc)
target_link_libraries(ground_bench PRIVATE scanforge_ground_quality scanforge_util absl::flags
  absl::status absl::statusor absl::strings absl::str_format)
add_executable(pmf_compare pmf_compare.cc)
target_link_libraries(pmf_compare PRIVATE scanforge_ground_quality scanforge_formats
  scanforge_util absl::flags absl::flat_hash_map absl::status absl::statusor absl::strings
  absl::str_format)
