add_executable(scanplan_test scanplan_test.cc)
target_link_libraries(scanplan_test PRIVATE scanforge_scanplan_job GTest::gmock GTest::gtest_main)
gtest_discover_tests(scanplan_test TEST_PREFIX scanplan. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The command end to end, and its DXF read back by ezdxf (Debian's python3-ezdxf).
add_test(NAME scanplan.cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scanplan_cli_test.sh $<TARGET_FILE:scanforge>
          ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
add_test(NAME scanplan.stations_dxf_ezdxf
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stations_dxf_check.py
          $<TARGET_FILE:scanforge> ${CMAKE_CURRENT_SOURCE_DIR}/seeds/plan.json)

scanforge_add_fuzzer(scanplan_input_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/plan_input_fuzz.cc
  LIBS scanforge_scanplan
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/plan.json ${CMAKE_CURRENT_SOURCE_DIR}/seeds/plan.dxf
        ${CMAKE_CURRENT_SOURCE_DIR}/seeds/stations.csv)
