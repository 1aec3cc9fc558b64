# The TLS survey simulator: procedural warehouses with ground truth, scanned with Embree.
find_package(embree 3 REQUIRED)

add_library(scanforge_simulate STATIC
  binary_file.cc
  binary_point_writer.cc
  clutter.cc
  floor_grid.cc
  floor_mesh.cc
  floor_model.cc
  floor_plan.cc
  footprint.cc
  ground_truth.cc
  hall.cc
  json_writer.cc
  label_file.cc
  labels.cc
  layouts.cc
  machines.cc
  moving_objects.cc
  ordered_blocks.cc
  platforms.cc
  racks.cc
  random.cc
  ray_scene.cc
  return_model.cc
  scan_grid.cc
  scan_simulator.cc
  scanner_options.cc
  scene_builder.cc
  simulate_command.cc
  simulate_flags.cc
  sinks.cc
  stations.cc
  survey.cc
  survey_manifest.cc
  triangle_mesh.cc
  warehouse.cc
  warehouse_options.cc
)
target_link_libraries(scanforge_simulate PUBLIC
  scanforge_util scanforge_cli embree Eigen3::Eigen Threads::Threads
  absl::status absl::statusor absl::strings absl::str_format absl::span absl::synchronization
  absl::time absl::function_ref
  PRIVATE scanforge_formats)

add_executable(scanforge-simulate simulate_main.cc)
target_link_libraries(scanforge-simulate PRIVATE scanforge_simulate)
