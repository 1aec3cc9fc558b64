# DXF drawings for CAD (floor plans, scan stations), written with Debian's dxflib.
find_library(DXFLIB_LIBRARY NAMES dxflib REQUIRED)
add_library(scanforge_format_dxf STATIC dxf_drawing.cc)
target_link_libraries(scanforge_format_dxf PUBLIC Eigen3::Eigen absl::status absl::strings
  PRIVATE ${DXFLIB_LIBRARY})
