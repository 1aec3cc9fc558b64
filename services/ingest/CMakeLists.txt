# The ingest library: point-cloud files read and tiled into a survey of a Store.
add_library(scanforge_ingest STATIC export.cc ingest.cc origins.cc)
target_link_libraries(scanforge_ingest PUBLIC scanforge_survey scanforge_formats scanforge_json)

add_subdirectory(adapter)
