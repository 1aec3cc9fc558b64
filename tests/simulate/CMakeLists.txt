add_executable(simulate_test
  artefacts_test.cc
  floor_features_test.cc
  floor_model_test.cc
  ground_truth_test.cc
  layouts_test.cc
  point_formats_test.cc
  pose_errors_test.cc
  scanner_test.cc
  simulate_command_test.cc
  survey_test.cc
  warehouse_test.cc
)
target_link_libraries(simulate_test PRIVATE scanforge_simulate scanforge_formats GTest::gtest_main)
gtest_discover_tests(simulate_test DISCOVERY_TIMEOUT 60)
