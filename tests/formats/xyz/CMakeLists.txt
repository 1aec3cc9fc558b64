# Tests of the xyz format.
add_executable(xyz_test xyz_reader_test.cc xyz_writer_test.cc)
target_link_libraries(xyz_test PRIVATE scanforge_format_xyz GTest::gtest_main GTest::gmock)
gtest_discover_tests(xyz_test DISCOVERY_TIMEOUT 60)

scanforge_add_fuzzer(xyz_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/xyz_fuzz.cc LIBS scanforge_format_xyz
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/xyzirgb.xyz
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/intensity_crlf.pts
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/semicolon.txt
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/comma.csv)
