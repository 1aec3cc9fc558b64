# One library with every scanforge .proto, messages and gRPC stubs: a service's new .proto in
# scanforge/v1/ is picked up without an edit here.
file(GLOB SCANFORGE_PROTOS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/scanforge/v1/*.proto)
set(PROTO_FILES ${SCANFORGE_PROTOS} grpc/health/v1/health.proto)
set(PROTO_OUT ${CMAKE_BINARY_DIR}/proto_gen)
file(MAKE_DIRECTORY ${PROTO_OUT})

set(PROTO_SRCS)
foreach(proto ${PROTO_FILES})
  get_filename_component(dir ${proto} DIRECTORY)
  get_filename_component(stem ${proto} NAME_WE)
  set(out_base ${PROTO_OUT}/${dir}/${stem})
  list(APPEND PROTO_SRCS ${out_base}.pb.cc ${out_base}.grpc.pb.cc)
  add_custom_command(
    OUTPUT ${out_base}.pb.cc ${out_base}.pb.h ${out_base}.grpc.pb.cc ${out_base}.grpc.pb.h
    COMMAND protobuf::protoc
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
      --cpp_out=${PROTO_OUT}
      --grpc_out=${PROTO_OUT}
      --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
      ${proto}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    COMMENT "protoc ${proto}")
endforeach()

add_library(scanforge_proto STATIC ${PROTO_SRCS})
target_include_directories(scanforge_proto SYSTEM PUBLIC ${PROTO_OUT})
target_compile_options(scanforge_proto PRIVATE -w)
target_link_libraries(scanforge_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
