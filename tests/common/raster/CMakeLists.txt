add_executable(raster_test grid_file_test.cc grid_map_test.cc map_layout_test.cc
  png_encoder_test.cc)
target_link_libraries(raster_test PRIVATE scanforge_raster ${OpenCV_LIBS} GTest::gtest_main)
gtest_discover_tests(raster_test DISCOVERY_TIMEOUT 60)
