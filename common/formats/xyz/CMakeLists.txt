# XYZ and PTS: ASCII points, one a line, in a single cloud.
add_library(scanforge_format_xyz STATIC xyz_reader.cc xyz_writer.cc)
target_link_libraries(scanforge_format_xyz PUBLIC scanforge_formats_core)
