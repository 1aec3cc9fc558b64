# Customer deliverables derived from the filled floor height grid (thesis §2.5.1): the local
# deviation map, out-of-tolerance regions, flatness checks against limit tables, and the PNGs.
add_library(scanforge_ground_analysis STATIC
  deviation_map.cc
  deviation_regions.cc
  flatness.cc
  map_render.cc
)
target_link_libraries(scanforge_ground_analysis PUBLIC scanforge_ground scanforge_raster
  Eigen3::Eigen protobuf::libprotobuf absl::status absl::statusor absl::strings
  absl::str_format)
