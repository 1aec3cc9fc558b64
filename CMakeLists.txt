cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's PCL config pulls in VTK, whose MPI dependency needs MPI::MPI_C.
project(scanforge C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Werror -Wno-unused-parameter)

find_package(Threads REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(RocksDB CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
# The libraries link OpenCV's core and imgproc; imgcodecs (with GDAL and the like behind it) only
# the tests that read our PNGs back with an independent decoder.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)

enable_testing()
include(cmake/fuzz.cmake)

# Generated code is compiled as system headers so its warnings do not fail our build.
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(gateway)
add_subdirectory(worker)
add_subdirectory(services)
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(examples)
