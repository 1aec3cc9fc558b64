#PTX, Leica's ASCII format: gridded scans, each with its registration.
add_library(scanforge_format_ptx STATIC ptx_reader.cc ptx_writer.cc)
    target_link_libraries(scanforge_format_ptx PUBLIC scanforge_formats_core)
