# Floor rasters read and written a window at a time (in memory or in a file).
add_library(scanforge_ground_raster STATIC grid_file.cc grid_source.cc)
target_link_libraries(scanforge_ground_raster PUBLIC absl::status absl::statusor absl::strings)
