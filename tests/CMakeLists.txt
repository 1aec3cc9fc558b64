include(GoogleTest)

# The helpers of tests/testing (TempDir, ...) are built on scanforge_util: every test links it.
link_libraries(scanforge_util)

# One binary of unit tests; integration tests start real processes.
add_executable(unit_tests
  common/auth_test.cc
  common/blob_store_test.cc
  common/numbers_test.cc
  common/params_survey_test.cc
  gateway/job_queue_kinds_test.cc
  gateway/job_queue_test.cc
  gateway/rpc_forwarder_test.cc
  gateway/worker_roster_test.cc
)
target_link_libraries(unit_tests PRIVATE scanforge_gateway GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

add_executable(test_worker integration/test_worker_main.cc)
target_link_libraries(test_worker PRIVATE scanforge_worker)

add_executable(integration_tests
  integration/access_integration_test.cc
  integration/cleaning_integration_test.cc
  integration/cluster.cc
  integration/collision_integration_test.cc
  integration/ingest_integration_test.cc
  integration/jobs_integration_test.cc
  integration/survey_jobs.cc
)
target_link_libraries(integration_tests PRIVATE scanforge_rpc scanforge_proto scanforge_util
  scanforge_formats GTest::gtest_main)
target_compile_definitions(integration_tests PRIVATE
  SCANFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SCANFORGE_CLI_BIN="$<TARGET_FILE:scanforge>"
  SCANFORGE_GATEWAY_BIN="$<TARGET_FILE:scanforge-gateway>"
  SCANFORGE_WORKER_BIN="$<TARGET_FILE:scanforge-worker>"
  TEST_WORKER_BIN="$<TARGET_FILE:test_worker>")
add_dependencies(integration_tests scanforge scanforge-gateway scanforge-worker test_worker)
gtest_discover_tests(integration_tests TEST_PREFIX integration. DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)

add_test(NAME deploy.compose_config
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/deploy/compose_config_test.sh ${CMAKE_SOURCE_DIR})

add_test(NAME integration.python_grpcio_client
  # Debian's interpreter: python3-grpcio is installed for it, whatever python3 PATH finds.
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/python_client_test.py
          $<TARGET_FILE:scanforge-gateway>)

# `make demo` end to end, in a directory of its own.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/demo-test)
add_test(NAME demo COMMAND bash ${CMAKE_SOURCE_DIR}/tools/demo.sh ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/demo-test)
set_tests_properties(demo PROPERTIES TIMEOUT 300)
add_subdirectory(formats)
add_subdirectory(common/cli)
add_subdirectory(common/raster)
add_subdirectory(services)

add_executable(survey_test survey/survey_test.cc)
target_link_libraries(survey_test PRIVATE scanforge_survey GTest::gtest_main)
gtest_discover_tests(survey_test TEST_PREFIX survey. DISCOVERY_TIMEOUT 60)

# The per-point exclusions (cleaning and moving objects) and the edits that write them.
add_executable(cleaning_test survey/point_mask_test.cc survey/survey_editor_test.cc)
target_link_libraries(cleaning_test PRIVATE scanforge_survey GTest::gtest_main)
gtest_discover_tests(cleaning_test TEST_PREFIX clean. DISCOVERY_TIMEOUT 60)

add_executable(ingest_test ingest/ingest_test.cc)
target_link_libraries(ingest_test PRIVATE scanforge_ingest GTest::gtest_main)
gtest_discover_tests(ingest_test DISCOVERY_TIMEOUT 60)
add_subdirectory(simulate)

add_executable(ingest_memory_test ingest/ingest_memory_test.cc)
target_link_libraries(ingest_memory_test PRIVATE scanforge_format_e57 GTest::gtest_main)
target_compile_definitions(ingest_memory_test PRIVATE SCANFORGE_CLI_BIN="$<TARGET_FILE:scanforge>")
add_dependencies(ingest_memory_test scanforge)
gtest_discover_tests(ingest_memory_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
add_subdirectory(ground)
add_subdirectory(floorplan)
add_subdirectory(collision)
add_subdirectory(scanplan)
add_subdirectory(web)

# `scanforge clean` and `scanforge export` of a cleaned survey, offline; the E57 read back by
# web-e57 (see tests/formats/e57).
add_test(NAME clean.cli_and_export
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/survey/clean_cli_test.sh $<TARGET_FILE:scanforge>
          ${CMAKE_CURRENT_SOURCE_DIR}/formats/e57/web-e57
          ${CMAKE_CURRENT_SOURCE_DIR}/formats/e57/validate_with_web_e57.mjs)
set_tests_properties(clean.cli_and_export PROPERTIES TIMEOUT 300)

# The dashboard's JSON API on a real gateway and HTTP port (gateway/http).
add_executable(dashboard_api_test gateway/dashboard_api_test.cc gateway/tile_pyramid_test.cc)
target_link_libraries(dashboard_api_test PRIVATE scanforge_dashboard GTest::gtest_main)
gtest_discover_tests(dashboard_api_test TEST_PREFIX dashboard. DISCOVERY_TIMEOUT 60)
