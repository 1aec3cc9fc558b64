# Tests of the ply format.
add_executable(ply_test ply_test.cc)
target_link_libraries(ply_test PRIVATE scanforge_format_ply GTest::gmock GTest::gtest_main)
target_compile_definitions(ply_test PRIVATE SCANFORGE_PLY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCANFORGE_PLY_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/seeds")
gtest_discover_tests(ply_test DISCOVERY_TIMEOUT 60)

scanforge_add_fuzzer(ply_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/ply_fuzz.cc
  LIBS scanforge_format_ply
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/faces_ascii.ply
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/lists_big_endian.ply
        ${CMAKE_CURRENT_SOURCE_DIR}/data/xyzrgb_binary.ply
        ${CMAKE_CURRENT_SOURCE_DIR}/data/xyzrgb_ascii.ply)
