add_library(scanforge_util STATIC
  util/atomic_file.cc
  util/clock.cc
  util/file.cc
  util/ids.cc
  util/memory.cc
  util/flags.cc
  util/sha256.cc
  util/signals.cc
)
target_link_libraries(scanforge_util PUBLIC
  absl::status absl::statusor absl::strings absl::str_format absl::time absl::random_random
  absl::synchronization absl::flags absl::flags_parse absl::flags_usage OpenSSL::Crypto)

add_library(scanforge_rpc STATIC
  rpc/auth.cc
  rpc/channel.cc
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
target_link_libraries(scanforge_client_flags PUBLIC scanforge_rpc absl::flags)

add_library(scanforge_health_server STATIC rpc/health_server.cc)
target_link_libraries(scanforge_health_server PUBLIC gRPC::grpc++ gRPC::grpc++_reflection
  absl::status absl::statusor)
add_subdirectory(formats)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(scanforge_survey STATIC
  survey/survey_reader.cc
  survey/survey_writer.cc
  survey/tile_block.cc
  survey/tile_key.cc
)
target_link_libraries(scanforge_survey PUBLIC scanforge_store scanforge_proto Eigen3::Eigen
  absl::flat_hash_map PkgConfig::ZSTD)

add_library(scanforge_json STATIC util/json.cc)
target_link_libraries(scanforge_json PUBLIC protobuf::libprotobuf)
add_subdirectory(raster)
