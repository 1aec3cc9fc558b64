# Point-cloud formats: the shared reader/writer interface, then one folder per format.
add_library(scanforge_formats_core STATIC byte_source.cc partial_file.cc single_cloud_scan.cc)
target_link_libraries(scanforge_formats_core PUBLIC absl::status absl::statusor absl::strings
  absl::span Eigen3::Eigen scanforge_util)

add_subdirectory(e57)
add_subdirectory(las)
add_subdirectory(ply)
add_subdirectory(pcd)
add_subdirectory(xyz)
add_subdirectory(ptx)
add_subdirectory(dxf)

# Every format behind one reader/writer factory, chosen by file name or format name.
add_library(scanforge_formats STATIC registry.cc)
target_link_libraries(scanforge_formats PUBLIC scanforge_format_e57 scanforge_format_las
  scanforge_format_ply scanforge_format_pcd scanforge_format_xyz scanforge_format_ptx)
