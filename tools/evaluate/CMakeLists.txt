#Ground segmentation quality against the simulator's labels and true floor, shared by the
#quality tests and the benches.
add_library(scanforge_ground_quality STATIC ground_quality.cc)
    target_link_libraries(scanforge_ground_quality PUBLIC scanforge_ground scanforge_simulate
                              scanforge_store scanforge_survey)

# Floor plan quality against the simulator's layout and labels (tests and bench).
add_library(scanforge_floorplan_quality STATIC floorplan_quality.cc)
target_link_libraries(scanforge_floorplan_quality PUBLIC scanforge_floorplan scanforge_ground_job
  scanforge_ground_quality ${OpenCV_LIBS})
