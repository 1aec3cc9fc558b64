# The dashboard in a real browser: headless Chromium driven by playwright-core from npm, which
# the dashboard.npm_ci fixture installs into the build tree. Screenshots go to web-test/run.
set(dashboard_deps ${CMAKE_BINARY_DIR}/web-test)
add_test(NAME dashboard.npm_ci
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.sh ${dashboard_deps})
set_tests_properties(dashboard.npm_ci PROPERTIES FIXTURES_SETUP dashboard_node TIMEOUT 300)
add_test(NAME dashboard.browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_dashboard_test.sh $<TARGET_FILE:scanforge>
    ${dashboard_deps} ${dashboard_deps}/run)
set_tests_properties(dashboard.browser PROPERTIES FIXTURES_REQUIRED dashboard_node TIMEOUT 300)
