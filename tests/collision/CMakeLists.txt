add_executable(collision_test
  brute_force_test.cc
  collision_testing.cc
  geometry_test.cc
  path_test.cc
)
target_link_libraries(collision_test PRIVATE scanforge_collision GTest::gmock GTest::gtest_main)
gtest_discover_tests(collision_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
