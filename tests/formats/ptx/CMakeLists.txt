# Tests of the ptx format.
add_executable(ptx_test ptx_reader_test.cc ptx_writer_test.cc)
target_link_libraries(ptx_test PRIVATE scanforge_format_ptx GTest::gtest_main GTest::gmock)
gtest_discover_tests(ptx_test DISCOVERY_TIMEOUT 60)

scanforge_add_fuzzer(ptx_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/ptx_fuzz.cc LIBS scanforge_format_ptx
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/two_scans.ptx
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/color_crlf.ptx)

# Read speed, by hand: `ptx_bench [points]` writes a PTX file and prints points/s reading it.
add_executable(ptx_bench ptx_bench.cc)
target_link_libraries(ptx_bench PRIVATE scanforge_format_ptx)
