# PCD v0.7 (Point Cloud Library) reader, with its own LZF decoder for binary_compressed, and
# writer.
add_library(scanforge_format_pcd STATIC lzf.cc pcd_header.cc pcd_reader.cc pcd_writer.cc)
target_link_libraries(scanforge_format_pcd PUBLIC scanforge_formats_core)
