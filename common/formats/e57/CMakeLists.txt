# ASTM E57 (E2807) reader and writer.
find_package(EXPAT REQUIRED)

add_library(scanforge_format_e57 STATIC
  bitpack.cc
  compressed_vector_reader.cc
  compressed_vector_writer.cc
  e57_model.cc
  e57_model_render.cc
  e57_reader.cc
  e57_writer.cc
  paged_file.cc
  xml_tree.cc
)
target_link_libraries(scanforge_format_e57 PUBLIC scanforge_formats_core absl::status
  absl::statusor absl::strings absl::span PRIVATE EXPAT::EXPAT absl::str_format
  absl::random_random absl::time)

