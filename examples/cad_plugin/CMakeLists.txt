# The CAD plugin examples (README.md): a C++ and a Python CollisionService client, tested against
# `scanforge serve` on a tiny simulated survey.
add_executable(cad_plugin_client cad_plugin_client.cc)
target_link_libraries(cad_plugin_client PRIVATE scanforge_proto)

# The Python client's message classes, generated into the build tree (grpc_tools is not needed:
# the client calls through grpcio's generic channel methods).
set(CAD_PLUGIN_PYTHON_OUT ${CMAKE_CURRENT_BINARY_DIR}/python)
set(CAD_PLUGIN_PROTOS scanforge/v1/collision.proto scanforge/v1/options.proto)
add_custom_command(
  OUTPUT ${CAD_PLUGIN_PYTHON_OUT}/scanforge/v1/collision_pb2.py
         ${CAD_PLUGIN_PYTHON_OUT}/scanforge/v1/options_pb2.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CAD_PLUGIN_PYTHON_OUT}
  COMMAND ${Protobuf_PROTOC_EXECUTABLE} --python_out=${CAD_PLUGIN_PYTHON_OUT}
          -I ${CMAKE_SOURCE_DIR}/proto ${CAD_PLUGIN_PROTOS}
  DEPENDS ${CMAKE_SOURCE_DIR}/proto/scanforge/v1/collision.proto
          ${CMAKE_SOURCE_DIR}/proto/scanforge/v1/options.proto
  COMMENT "Python message classes for the CAD plugin example")
add_custom_target(cad_plugin_python ALL
  DEPENDS ${CAD_PLUGIN_PYTHON_OUT}/scanforge/v1/collision_pb2.py)

add_test(NAME collision.cad_plugin_examples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cad_plugin_test.sh $<TARGET_FILE:scanforge>
          $<TARGET_FILE:cad_plugin_client> ${CAD_PLUGIN_PYTHON_OUT})
set_tests_properties(collision.cad_plugin_examples PROPERTIES TIMEOUT 300)
