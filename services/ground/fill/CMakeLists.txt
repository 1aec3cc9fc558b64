# Gap filling of floor height grids (thesis ch. 3): harmonic fill of no-data holes, on a whole grid
# or block by block over a grid read from a GridSource.
add_library(scanforge_ground_fill STATIC gap_fill.cc tiled_gap_fill.cc)
target_link_libraries(scanforge_ground_fill PUBLIC scanforge_raster Eigen3::Eigen
  absl::status absl::statusor absl::strings absl::synchronization Threads::Threads)
