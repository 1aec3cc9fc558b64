# Every service folder (services/<name>/CMakeLists.txt) builds its algorithm library and its
# adapter, and registers the adapter with scanforge_add_service; all_services.cc lists them.
function(scanforge_add_service target)
  set_property(GLOBAL APPEND PROPERTY SCANFORGE_SERVICE_ADAPTERS ${target})
endfunction()

file(GLOB service_cmake_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(file ${service_cmake_files})
  get_filename_component(dir ${file} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

get_property(adapters GLOBAL PROPERTY SCANFORGE_SERVICE_ADAPTERS)
add_library(scanforge_services STATIC all_services.cc job_params.cc pipeline_plan.cc)
target_link_libraries(scanforge_services PUBLIC scanforge_jobs scanforge_rpc ${adapters})
