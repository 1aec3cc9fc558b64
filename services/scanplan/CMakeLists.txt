# Scan planning (thesis ch. 6) as a plain library: a floor plan in, scan stations, their coverage
# and their deliverables out. No transport of its own.
add_library(scanforge_scanplan STATIC
  coverage_map.cc
  coverage_model.cc
  coverage_state.cc
  floor_cells.cc
  floor_plan.cc
  greedy_planner.cc
  placement_evaluation.cc
  plan_reader.cc
  plan_reader_dxf.cc
  plan_reader_json.cc
  scan_planner.cc
  scanplan_options.cc
  sequence_replay.cc
  station_reduction.cc
  stations_writer.cc
  visibility.cc
  walking_route.cc
)
target_link_libraries(scanforge_scanplan PUBLIC scanforge_raster scanforge_util Eigen3::Eigen
  protobuf::libprotobuf absl::status absl::statusor absl::strings absl::str_format absl::span
  Threads::Threads scanforge_format_dxf)
# Visibility sweeps and the gain evaluations are the run time; -O3 vectorises the evaluations'
# min-and-add loops, whose float sums coverage_state.cc may reorder (into a fixed order).
target_compile_options(scanforge_scanplan PRIVATE -O3)
set_source_files_properties(coverage_state.cc PROPERTIES COMPILE_OPTIONS
  "-fassociative-math;-fno-signed-zeros;-fno-trapping-math")

add_subdirectory(adapter)
