add_executable(ground_test ground_phases_test.cc virtual_points_test.cc)
target_link_libraries(ground_test PRIVATE scanforge_ground GTest::gtest_main)
gtest_discover_tests(ground_test DISCOVERY_TIMEOUT 60)

add_executable(ground_simulated_test virtual_points_simulated_test.cc)
target_link_libraries(ground_simulated_test PRIVATE scanforge_ground_quality GTest::gtest_main)
gtest_discover_tests(ground_simulated_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_subdirectory(fill)
add_subdirectory(analysis)

add_executable(ground_quality_test ground_quality_test.cc)
target_link_libraries(ground_quality_test PRIVATE scanforge_ground_quality ${OpenCV_LIBS} GTest::gtest_main)
gtest_discover_tests(ground_quality_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(ground_job_test ground_job_test.cc)
target_link_libraries(ground_job_test PRIVATE scanforge_ground_job scanforge_ground_quality
  ${OpenCV_LIBS} GTest::gtest_main)
gtest_discover_tests(ground_job_test TEST_PREFIX ground_job. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(ground_memory_test ground_memory_test.cc)
target_link_libraries(ground_memory_test PRIVATE GTest::gtest_main)
target_compile_definitions(ground_memory_test PRIVATE SCANFORGE_CLI_BIN="$<TARGET_FILE:scanforge>")
add_dependencies(ground_memory_test scanforge)
gtest_discover_tests(ground_memory_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(ground_matrix_test ground_matrix_test.cc)
target_link_libraries(ground_matrix_test PRIVATE scanforge_ground_quality GTest::gtest_main)
gtest_discover_tests(ground_matrix_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
