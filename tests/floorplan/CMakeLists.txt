add_executable(floorplan_quality_test floorplan_quality_test.cc)
target_link_libraries(floorplan_quality_test PRIVATE scanforge_floorplan_quality GTest::gtest_main)
gtest_discover_tests(floorplan_quality_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(floorplan_test fast_atan2_test.cc polyline_test.cc subgrid_voxels_test.cc)
target_link_libraries(floorplan_test PRIVATE scanforge_floorplan GTest::gtest_main)
gtest_discover_tests(floorplan_test DISCOVERY_TIMEOUT 60)

add_executable(floorplan_box_test floorplan_box_test.cc box_scene.cc)
target_link_libraries(floorplan_box_test PRIVATE scanforge_floorplan scanforge_store
  GTest::gmock GTest::gtest_main)
gtest_discover_tests(floorplan_box_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The command end to end, its DXF read back by ezdxf (Debian's python3-ezdxf).
add_test(NAME floorplan.cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/floorplan_cli_test.sh $<TARGET_FILE:scanforge>)
set_tests_properties(floorplan.cli PROPERTIES TIMEOUT 300)
