include(GoogleTest)

# One binary of unit tests; integration tests start real processes.
add_executable(unit_tests
  common/auth_test.cc
  common/blob_store_test.cc
  gateway/job_queue_test.cc
)
target_link_libraries(unit_tests PRIVATE scanforge_gateway GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
