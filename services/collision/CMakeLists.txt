# Collision checking (thesis ch. 5) as a plain library: vehicle, path and environment in,
# per-pose events and clearances out. No transport of its own.
find_package(assimp CONFIG REQUIRED)
add_library(scanforge_collision STATIC
  collision_options.cc
  collisions_json.cc
  convex_cells.cc
  convex_hull.cc
  corridor_filter.cc
  corridor_index.cc
  corridor_sources.cc
  environment.cc
  exchange_json.cc
  layout_map.cc
  mesh_decomposition.cc
  obb_tree.cc
  oriented_box.cc
  path_check.cc
  path_poses.cc
  pose_checker.cc
  safety_zone.cc
  vehicle.cc
  vehicle_loader.cc
)

target_link_libraries(scanforge_collision PUBLIC scanforge_ground scanforge_json scanforge_proto
  scanforge_survey scanforge_util Eigen3::Eigen absl::status absl::statusor absl::strings
  absl::str_format absl::flat_hash_map absl::flat_hash_set absl::synchronization qhull_r
  assimp::assimp Threads::Threads)
# The per-pose loops are the service's latency.
target_compile_options(scanforge_collision PRIVATE -O3)

add_subdirectory(adapter)
