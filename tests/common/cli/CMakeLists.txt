add_executable(cli_test flag_set_test.cc params_flags_test.cc)
target_link_libraries(cli_test PRIVATE scanforge_cli GTest::gmock GTest::gtest_main)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)
