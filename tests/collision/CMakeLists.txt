add_executable(collision_test
  brute_force_test.cc
  collision_testing.cc
  convex_cells_test.cc
  corridor_filter_test.cc
  corridor_index_test.cc
  geometry_test.cc
  mesh_decomposition_test.cc
  path_test.cc
)
target_link_libraries(collision_test PRIVATE scanforge_collision GTest::gmock GTest::gtest_main)
gtest_discover_tests(collision_test TEST_PREFIX collision. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The offline command end to end on a simulated survey: collisions.json's keys, a collision
# found, bad input named with nothing written.
add_test(NAME collision.cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/collision_cli_test.sh $<TARGET_FILE:scanforge>)
set_tests_properties(collision.cli PROPERTIES TIMEOUT 300)
