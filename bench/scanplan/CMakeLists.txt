# The scan planning benchmark (bench/scanplan/README.md): synthetic warehouse plans and a plain
# executable that prints figures.
add_library(scanforge_scanplan_warehouse STATIC warehouse_plan.cc)
target_link_libraries(scanforge_scanplan_warehouse PUBLIC scanforge_scanplan absl::strings
  absl::str_format)

add_executable(scanplan_bench scanplan_bench.cc)
target_link_libraries(scanplan_bench PRIVATE scanforge_scanplan_warehouse scanforge_util
  absl::flags absl::flags_parse absl::strings)
