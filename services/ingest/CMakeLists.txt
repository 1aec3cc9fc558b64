add_library(scanforge_ingest STATIC export.cc ingest.cc ingest_service.cc origins.cc)
    target_link_libraries(
        scanforge_ingest PUBLIC scanforge_survey scanforge_formats scanforge_worker scanforge_json)
