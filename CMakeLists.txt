cmake_minimum_required(VERSION 3.20)
project(fastrt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FASTRT_NATIVE "Tune for the building machine (-march=native) when the compiler supports it" ON)
option(FASTRT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FASTRT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)
set(FASTRT_SANITIZE "" CACHE STRING
    "Sanitizers for every target: address,undefined or thread (scripts/sanitizers.sh)")

if(FASTRT_SANITIZE)
  # All code we compile, tests included; Embree, TBB and the other system libraries stay
  # uninstrumented (docs/robustness.md).
  add_compile_options(-fsanitize=${FASTRT_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FASTRT_SANITIZE})
endif()

# ---- dependencies: each one says which Debian package provides it when missing ----
function(fastrt_require found_var what package)
  if(NOT ${found_var})
    message(FATAL_ERROR "fastrt: ${what} not found. On Debian: apt-get install ${package} "
                        "(or run scripts/setup.sh, which installs every dependency).")
  endif()
endfunction()

find_package(embree 3 QUIET)
fastrt_require(embree_FOUND "Embree 3" libembree-dev)
find_package(TBB QUIET)
fastrt_require(TBB_FOUND "oneTBB" libtbb-dev)
find_package(glm QUIET)
fastrt_require(glm_FOUND "GLM" libglm-dev)
find_package(nlohmann_json 3 QUIET)
fastrt_require(nlohmann_json_FOUND "nlohmann-json" nlohmann-json3-dev)
find_package(PNG QUIET)
fastrt_require(PNG_FOUND "libpng" libpng-dev)
find_package(CLI11 QUIET)
fastrt_require(CLI11_FOUND "CLI11" libcli11-dev)
find_package(tinyobjloader QUIET)
fastrt_require(tinyobjloader_FOUND "tinyobjloader" libtinyobjloader-dev)
find_package(OpenEXR 3 QUIET)
fastrt_require(OpenEXR_FOUND "OpenEXR" libopenexr-dev)
if(FASTRT_BUILD_TESTS)
  find_package(GTest QUIET)
  fastrt_require(GTest_FOUND "GoogleTest" libgtest-dev)
endif()

# ---- flags on interface targets ----
add_library(fastrt_warnings INTERFACE)
target_compile_options(fastrt_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

add_library(fastrt_opt INTERFACE)
include(CheckCXXCompilerFlag)
if(FASTRT_NATIVE)
  check_cxx_compiler_flag(-march=native FASTRT_HAS_MARCH_NATIVE)
  if(FASTRT_HAS_MARCH_NATIVE)
    target_compile_options(fastrt_opt INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
  endif()
endif()

# ---- the bundled default scene, compiled into the program ----
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/scenes/default.json FASTRT_DEFAULT_SCENE_JSON)
configure_file(src/common/default_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scene.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS scenes/default.json)

# ---- the build id: version, hash of all sources, compiler, flags ----
file(GLOB_RECURSE FASTRT_ALL_SOURCES CONFIGURE_DEPENDS src/*.h src/*.cpp src/*.in apps/*.h apps/*.cpp)
list(SORT FASTRT_ALL_SOURCES)
set(FASTRT_FLAGS_FOR_ID "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE}}")
if(FASTRT_HAS_MARCH_NATIVE AND FASTRT_NATIVE)
  string(APPEND FASTRT_FLAGS_FOR_ID " -march=native")
endif()
string(STRIP "${FASTRT_FLAGS_FOR_ID}" FASTRT_FLAGS_FOR_ID)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${FASTRT_ALL_SOURCES}" -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DFLAGS=${FASTRT_FLAGS_FOR_ID}"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cmake
  DEPENDS ${FASTRT_ALL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cmake
  COMMENT "Computing the build id"
  VERBATIM)

# ---- libraries ----
file(GLOB FASTRT_COMMON_SOURCES CONFIGURE_DEPENDS src/common/*.cpp)
add_library(fastrt_common STATIC ${FASTRT_COMMON_SOURCES}
            ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scene.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
target_include_directories(fastrt_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fastrt_common
  PUBLIC glm::glm embree
  PRIVATE fastrt_warnings fastrt_opt nlohmann_json::nlohmann_json PNG::PNG
          tinyobjloader::tinyobjloader OpenEXR::OpenEXR)

# Files named mpi_* hold the MPI loops; they go into the fastrt_mpi_* targets below, so the
# threads-only build and its tests exist without MPI.
file(GLOB FASTRT_WORKER_SOURCES CONFIGURE_DEPENDS src/worker/*.cpp)
list(FILTER FASTRT_WORKER_SOURCES EXCLUDE REGEX "/mpi_[^/]*$")
add_library(fastrt_worker STATIC ${FASTRT_WORKER_SOURCES})
target_link_libraries(fastrt_worker PUBLIC fastrt_common TBB::tbb PRIVATE fastrt_warnings fastrt_opt)

file(GLOB FASTRT_MASTER_SOURCES CONFIGURE_DEPENDS src/master/*.cpp)
list(FILTER FASTRT_MASTER_SOURCES EXCLUDE REGEX "/mpi_[^/]*$")
add_library(fastrt_master STATIC ${FASTRT_MASTER_SOURCES})
target_link_libraries(fastrt_master PUBLIC fastrt_common PRIVATE fastrt_warnings fastrt_opt)

# ---- programs ----
add_library(fastrt_app STATIC apps/cli_options.cpp apps/run_report.cpp apps/render_job.cpp
                              apps/local_render.cpp apps/stop_signals.cpp)
target_include_directories(fastrt_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(fastrt_app PUBLIC fastrt_master fastrt_worker CLI11::CLI11
                                        nlohmann_json::nlohmann_json PRIVATE fastrt_warnings)
add_executable(fastrt apps/fastrt_main.cpp)
target_link_libraries(fastrt PRIVATE fastrt_app fastrt_warnings fastrt_opt)

# ---- MPI (optional): fastrt-mpi ----
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(fastrt_mpi STATIC src/mpi/mpi_util.cpp src/worker/mpi_worker.cpp
                                src/master/mpi_master.cpp)
  target_link_libraries(fastrt_mpi PUBLIC fastrt_master fastrt_worker MPI::MPI_CXX
                                   PRIVATE fastrt_warnings fastrt_opt)
  add_executable(fastrt-mpi apps/fastrt_mpi_main.cpp)
  target_link_libraries(fastrt-mpi PRIVATE fastrt_mpi fastrt_app fastrt_warnings fastrt_opt)
else()
  message(STATUS "fastrt: MPI not found (apt-get install libopenmpi-dev openmpi-bin): "
                 "building without fastrt-mpi")
endif()

# ---- tools: the scheduling simulator (docs/scheduling.md), image montage and comparison, PNG
# encoding settings (docs/results.md) ----
add_executable(fastrt_schedule_sim tools/schedule_sim.cpp)
target_link_libraries(fastrt_schedule_sim PRIVATE fastrt_master CLI11::CLI11 fastrt_warnings fastrt_opt)
add_executable(fastrt_montage tools/image_montage.cpp)
target_link_libraries(fastrt_montage PRIVATE fastrt_common CLI11::CLI11 fastrt_warnings fastrt_opt)
add_executable(fastrt_compare tools/image_compare.cpp)
target_link_libraries(fastrt_compare PRIVATE fastrt_common CLI11::CLI11 fastrt_warnings fastrt_opt)
add_executable(fastrt_png_bench tools/png_encode_bench.cpp)
target_link_libraries(fastrt_png_bench PRIVATE fastrt_common CLI11::CLI11 fastrt_warnings fastrt_opt)

# ---- tests ----
if(FASTRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FASTRT_BUILD_TESTS OR FASTRT_FUZZ)
  add_subdirectory(fuzz)
endif()
