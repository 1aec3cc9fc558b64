# Gap filling of floor height grids (thesis ch. 3): harmonic fill of enclosed and narrow no-data
# gaps, on a whole grid or block by block over a grid read from a GridSource, with the provenance
# of every cell.
add_library(scanforge_ground_fill STATIC byte_grid_file.cc gap_closing.cc gap_fill.cc
  tiled_gap_fill.cc)
target_link_libraries(scanforge_ground_fill PUBLIC scanforge_raster Eigen3::Eigen
  absl::status absl::statusor absl::strings absl::synchronization Threads::Threads)
