# Tests of the pcd format.
add_executable(pcd_test pcd_test.cc)
target_link_libraries(pcd_test PRIVATE scanforge_format_pcd GTest::gmock GTest::gtest_main)
target_compile_definitions(pcd_test PRIVATE SCANFORGE_PCD_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(pcd_test DISCOVERY_TIMEOUT 60)

scanforge_add_fuzzer(pcd_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/pcd_fuzz.cc
  LIBS scanforge_format_pcd
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/data/xyzrgb_ascii.pcd
        ${CMAKE_CURRENT_SOURCE_DIR}/data/xyzrgb_binary.pcd
        ${CMAKE_CURRENT_SOURCE_DIR}/data/xyzrgb_compressed.pcd
        ${CMAKE_CURRENT_SOURCE_DIR}/data/organized_compressed.pcd
        ${CMAKE_CURRENT_SOURCE_DIR}/data/normals_compressed.pcd)
