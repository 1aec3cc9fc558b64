add_executable(ground_analysis_test
  deviation_map_test.cc
  deviation_regions_test.cc
  flatness_test.cc
  map_render_test.cc
)
target_link_libraries(ground_analysis_test PRIVATE scanforge_ground_analysis ${OpenCV_LIBS}
  GTest::gtest_main GTest::gmock)
gtest_discover_tests(ground_analysis_test DISCOVERY_TIMEOUT 60)

scanforge_add_fuzzer(flatness_input_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/flatness_input_fuzz.cc
  LIBS scanforge_ground_analysis
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/lanes.json ${CMAKE_CURRENT_SOURCE_DIR}/seeds/lanes.csv
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/limits.csv)
