# The E57 and LAS tests read files written by other software from ../shared/data. Without that
# folder their binaries are not registered and one test says so, instead of every test failing
# with its own dump.
set(SCANFORGE_SHARED_DATA_DIR ${CMAKE_SOURCE_DIR}/../shared/data)
if(EXISTS ${SCANFORGE_SHARED_DATA_DIR}/e57 AND EXISTS ${SCANFORGE_SHARED_DATA_DIR}/las)
  add_subdirectory(e57)
  add_subdirectory(las)
else()
  message(WARNING "no ${SCANFORGE_SHARED_DATA_DIR}: the E57 and LAS reader tests are not run")
  add_test(NAME formats.shared_data_present
    COMMAND bash -c "echo 'FAIL: ${SCANFORGE_SHARED_DATA_DIR} not found: the E57 and LAS tests (which read files written by other software) did not run'; exit 1")
endif()
add_subdirectory(ply)
add_subdirectory(pcd)
add_subdirectory(xyz)
add_subdirectory(ptx)
