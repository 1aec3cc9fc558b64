# Tests of the las format.
add_executable(las_test las_test.cc)
target_link_libraries(las_test PRIVATE scanforge_format_las GTest::gmock GTest::gtest_main)
target_compile_definitions(las_test PRIVATE
  SCANFORGE_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  SCANFORGE_LAS_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/seeds")
gtest_discover_tests(las_test DISCOVERY_TIMEOUT 60)

scanforge_add_fuzzer(las_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/las_fuzz.cc
  LIBS scanforge_format_las
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/format0.las
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/format3_extra_bytes.las
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/format8_las14.las
        ${CMAKE_SOURCE_DIR}/../shared/data/las/r.las)

# Read throughput on a 5 M-point file: `las_bench [file.las]`.
add_executable(las_bench las_bench.cc)
target_link_libraries(las_bench PRIVATE scanforge_format_las)
