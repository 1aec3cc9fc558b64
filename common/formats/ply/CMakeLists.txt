# PLY (ascii and binary) vertex reader and writer.
add_library(scanforge_format_ply STATIC ply_header.cc ply_reader.cc ply_writer.cc)
target_link_libraries(scanforge_format_ply PUBLIC scanforge_formats_core)
