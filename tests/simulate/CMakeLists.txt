add_executable(simulate_test
  floor_model_test.cc
  ground_truth_test.cc
  point_formats_test.cc
  scanner_test.cc
  simulate_command_test.cc
  survey_test.cc
  warehouse_test.cc
)
target_link_libraries(simulate_test PRIVATE scanforge_simulate scanforge_formats GTest::gtest_main)
gtest_discover_tests(simulate_test DISCOVERY_TIMEOUT 60)
