add_library(scanforge_util STATIC
  util/atomic_file.cc
  util/clock.cc
  util/csv_lines.cc
  util/file.cc
  util/ids.cc
  util/media_type.cc
  util/memory.cc
  util/flags.cc
  util/numbers.cc
  util/output_staging.cc
  util/scoped_directory.cc
  util/sha256.cc
  util/signals.cc
)
target_link_libraries(scanforge_util PUBLIC
  absl::status absl::statusor absl::strings absl::str_format absl::time absl::random_random
  absl::synchronization absl::flags absl::flags_parse absl::flags_usage OpenSSL::Crypto)

add_library(scanforge_rpc STATIC
  rpc/auth.cc
  rpc/channel.cc
  rpc/params_survey.cc
  rpc/status.cc
)
target_link_libraries(scanforge_rpc PUBLIC scanforge_util gRPC::grpc++ OpenSSL::Crypto)

add_library(scanforge_store STATIC
  store/blob_store.cc
  store/local_store.cc
  store/proto_convert.cc
  store/rocks_database.cc
  store/store.cc
)
target_link_libraries(scanforge_store PUBLIC scanforge_util scanforge_proto RocksDB::rocksdb
  absl::span absl::function_ref)

add_library(scanforge_remote_store STATIC store/remote_store.cc)
target_link_libraries(scanforge_remote_store PUBLIC scanforge_store scanforge_rpc)

add_library(scanforge_client_flags STATIC rpc/client_flags.cc)
target_link_libraries(scanforge_client_flags PUBLIC scanforge_rpc scanforge_cli)

add_library(scanforge_health_server STATIC rpc/health_server.cc)
target_link_libraries(scanforge_health_server PUBLIC gRPC::grpc++ gRPC::grpc++_reflection
  absl::status absl::statusor)
add_subdirectory(formats)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(scanforge_survey STATIC
  survey/cleaning_count.cc
  survey/cleaning_records.cc
  survey/cleaning_region.cc
  survey/moving_voxels.cc
  survey/point_mask.cc
  survey/survey_editor.cc
  survey/survey_results.cc
  survey/survey_reader.cc
  survey/survey_writer.cc
  survey/tile_block.cc
  survey/tile_key.cc
)
target_link_libraries(scanforge_survey PUBLIC scanforge_store scanforge_proto Eigen3::Eigen
  absl::flat_hash_map absl::flat_hash_set absl::synchronization PkgConfig::ZSTD)

add_library(scanforge_json STATIC util/json.cc util/json_value.cc)
target_link_libraries(scanforge_json PUBLIC protobuf::libprotobuf absl::status absl::statusor
  absl::strings)

# The service interface: a service's definition, its jobs' context, the registry.
add_library(scanforge_jobs STATIC jobs/job_context.cc jobs/service_registry.cc)
target_link_libraries(scanforge_jobs PUBLIC scanforge_store scanforge_proto absl::synchronization)

# What every command line shares: per-command flag sets (params flags from the .proto), the
# offline data directory, terminal progress.
add_library(scanforge_cli STATIC
  cli/command_errors.cc
  cli/flag_set.cc
  cli/local_store_session.cc
  cli/params_flags.cc
  cli/standard_flags.cc
  cli/terminal.cc
)
target_link_libraries(scanforge_cli PUBLIC scanforge_store scanforge_proto scanforge_util)

add_subdirectory(raster)
