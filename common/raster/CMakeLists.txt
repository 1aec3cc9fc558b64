# Rasters on a GridFrame, read and written a window at a time (in memory or in a file), and maps
# of them as PNGs: colour scale, layout, legends, scale bar, region boxes.
add_library(scanforge_raster STATIC
  canvas.cc
  cell_io.cc
  color_scale.cc
  grid_file.cc
  grid_source.cc
  histogram.cc
  legend.cc
  map_layout.cc
  png_encoder.cc
  region_boxes.cc
  scale_bar.cc
)
target_include_directories(scanforge_raster SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scanforge_raster PUBLIC absl::status absl::statusor absl::strings
  absl::str_format PRIVATE opencv_core opencv_imgproc PNG::PNG ZLIB::ZLIB)
