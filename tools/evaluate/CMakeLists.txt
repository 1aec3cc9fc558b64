#Ground segmentation quality against the simulator's labels and true floor, shared by the
#quality tests and the benches.
add_library(scanforge_ground_quality STATIC ground_quality.cc)
    target_link_libraries(scanforge_ground_quality PUBLIC scanforge_ground scanforge_simulate
                              scanforge_store scanforge_survey)
