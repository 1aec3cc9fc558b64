# ASPRS LAS 1.0-1.4 reader and writer.
add_library(scanforge_format_las STATIC las_header.cc las_reader.cc las_writer.cc)
target_link_libraries(scanforge_format_las PUBLIC scanforge_formats_core)
