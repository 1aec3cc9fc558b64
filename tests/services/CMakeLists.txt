add_executable(services_test services_test.cc)
target_link_libraries(services_test PRIVATE scanforge_services scanforge_cli GTest::gmock
  GTest::gtest_main)
target_compile_definitions(services_test PRIVATE SCANFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(services_test TEST_PREFIX services. DISCOVERY_TIMEOUT 60)

# Every service command's --help lists its own flags and no gateway flag; a flag of another
# command is a usage error (exit 2).
add_test(NAME cli.service_command_flags
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/service_command_flags_test.sh $<TARGET_FILE:scanforge>)

# `scanforge process`: upload and the pipeline in one step, embedded.
add_test(NAME cli.process
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/process_cli_test.sh $<TARGET_FILE:scanforge>)
set_tests_properties(cli.process PROPERTIES TIMEOUT 180)
