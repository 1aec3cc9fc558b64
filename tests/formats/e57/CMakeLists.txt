# Tests of the e57 format.
include(GoogleTest)

add_executable(e57_test
  e57_codec_test.cc
  e57_corrupt_test.cc
  e57_packets_test.cc
  e57_read_test.cc
  e57_roundtrip_test.cc
  e57_structure_test.cc
)
target_link_libraries(e57_test PRIVATE scanforge_format_e57 GTest::gtest_main GTest::gmock)
target_compile_definitions(e57_test PRIVATE
  SCANFORGE_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
gtest_discover_tests(e57_test TEST_PREFIX "e57." NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60)

# Our files read by an independent implementation: web-e57, the Rust e57 crate built to wasm,
# run with node. One process, so that the npm install it may need happens once.
add_executable(e57_web_e57_test web_e57_test.cc)
target_link_libraries(e57_web_e57_test PRIVATE scanforge_format_e57 GTest::gtest_main GTest::gmock)
target_compile_definitions(e57_web_e57_test PRIVATE
  SCANFORGE_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  WEB_E57_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web-e57"
  WEB_E57_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/validate_with_web_e57.mjs")
add_test(NAME e57.web_e57_validation COMMAND e57_web_e57_test)
set_tests_properties(e57.web_e57_validation PROPERTIES TIMEOUT 300)

scanforge_add_fuzzer(e57_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/e57_fuzz.cc
  LIBS scanforge_format_e57
  SEEDS
    ${CMAKE_SOURCE_DIR}/../shared/data/e57/empty_pc.e57
    ${CMAKE_SOURCE_DIR}/../shared/data/e57/integer_intensity.e57
    ${CMAKE_SOURCE_DIR}/../shared/data/e57/scaled_integer_intensity.e57
    ${CMAKE_SOURCE_DIR}/../shared/data/e57/tiny_pc_with_extension.e57
    ${CMAKE_SOURCE_DIR}/../shared/data/e57/tiny_pc_and_images.e57
    ${CMAKE_SOURCE_DIR}/../shared/data/e57/tinyCartesianFloatRgb.e57)

# Read throughput figure (not a test: timings on shared machines are noise).
add_executable(e57_bench e57_bench.cc)
target_link_libraries(e57_bench PRIVATE scanforge_format_e57)
target_compile_definitions(e57_bench PRIVATE
  SCANFORGE_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
