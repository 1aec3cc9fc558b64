# DXF drawings for CAD (floor plans, scan stations), written with Debian's dxflib; readers of DXF
# (the scan planner's plans) link dxflib through this target too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
add_library(scanforge_format_dxf STATIC dxf_drawing.cc)
target_link_libraries(scanforge_format_dxf PUBLIC Eigen3::Eigen absl::status absl::strings
  PkgConfig::DXFLIB)
