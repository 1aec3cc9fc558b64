# Floor plans (thesis ch. 4) as a plain library: a survey's tiles and its floor f_g in, the plan
# images and their refined polylines out. No transport of its own.
add_library(scanforge_floorplan STATIC
  column_rasters.cc
  contour_refinement.cc
  floor_columns.cc
  floorplan.cc
  floorplan_options.cc
  moving_voxels.cc
  plan_image.cc
  polyline.cc
  range_images.cc
  ray_buckets.cc
  subgrid_voxels.cc
  voxel_size.cc
)
target_link_libraries(scanforge_floorplan PUBLIC scanforge_ground scanforge_survey scanforge_util
  Eigen3::Eigen opencv_core opencv_imgproc absl::status absl::statusor absl::strings
  absl::flat_hash_map absl::flat_hash_set absl::inlined_vector absl::synchronization
  Threads::Threads)
# The ray tracing's inner loop is most of the run time.
target_compile_options(scanforge_floorplan PRIVATE -O3)
add_subdirectory(adapter)
