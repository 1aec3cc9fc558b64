# Blob verification against the sha256 recorded at upload.
add_library(scanforge_checksum STATIC checksum.cc)
target_link_libraries(scanforge_checksum PUBLIC scanforge_store scanforge_util absl::span)

add_library(scanforge_checksum_adapter STATIC adapter/checksum_service.cc)
target_link_libraries(scanforge_checksum_adapter PUBLIC scanforge_checksum scanforge_jobs
  scanforge_json)
scanforge_add_service(scanforge_checksum_adapter)
