# Ground segmentation (thesis ch. 3) as a plain library: survey records and tiles in, ground
# points, height grid and analysis out. No transport of its own.
add_library(scanforge_ground STATIC
  candidate_cache.cc
  candidate_tile.cc
  cone_volume.cc
  floor_surface.cc
  ground_options.cc
  ground_segmentation.cc
  grow_step_map.cc
  normal_filter.cc
  point_spacing.cc
  region_grow.cc
  virtual_point_filter.cc
  virtual_points.cc
  voxel_columns.cc
  voxel_downsampler.cc
)
target_link_libraries(scanforge_ground PUBLIC scanforge_raster scanforge_proto scanforge_survey scanforge_util
  Eigen3::Eigen absl::status absl::statusor absl::strings absl::str_format absl::flat_hash_map
  absl::flat_hash_set absl::synchronization Threads::Threads)
# The neighbourhood loops of phases 4 and 5 are most of the run time; -O3 vectorises them, and
# the normal filter's moment sums may be reordered to be (they are sums of a few hundred terms).
target_compile_options(scanforge_ground PRIVATE -O3)
set_source_files_properties(normal_filter.cc PROPERTIES COMPILE_OPTIONS
  "-fassociative-math;-fno-signed-zeros;-fno-trapping-math")

add_subdirectory(fill)
add_subdirectory(analysis)
add_subdirectory(adapter)
