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
option(FASTRT_WERROR "Warnings are errors (CI sets it: scripts/build.sh with FASTRT_CI=1)" OFF)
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
# fastrt_find(<package> <version or ""> <what> <debian package>): find_package, or stop with the
# package to install. A macro, so the package's variables reach this scope.
macro(fastrt_find name version what debian)
  find_package(${name} ${version} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "fastrt: ${what} not found. On Debian: apt-get install ${debian} "
                        "(or run scripts/setup.sh, which installs every dependency).")
  endif()
endmacro()

fastrt_find(embree 3 "Embree 3" libembree-dev)
fastrt_find(TBB "" "oneTBB" libtbb-dev)
fastrt_find(glm "" "GLM" libglm-dev)
# Every conversion between vector types is written out: a double position (the scene model)
# must never become a float one unseen (docs/architecture.md, "Precision").
add_compile_definitions(GLM_FORCE_EXPLICIT_CTOR)
fastrt_find(nlohmann_json 3 "nlohmann-json" nlohmann-json3-dev)
fastrt_find(PNG "" "libpng" libpng-dev)
# zlib comes with libpng; fastrt deflates its PNG rows itself (common/image/png_pieces.h).
fastrt_find(ZLIB "" "zlib" zlib1g-dev)
fastrt_find(CLI11 "" "CLI11" libcli11-dev)
fastrt_find(tinyobjloader "" "tinyobjloader" libtinyobjloader-dev)
fastrt_find(OpenEXR 3 "OpenEXR" libopenexr-dev)
if(FASTRT_BUILD_TESTS)
  fastrt_find(GTest "" "GoogleTest" libgtest-dev)
endif()

# ---- flags on interface targets ----
add_library(fastrt_warnings INTERFACE)
target_compile_options(fastrt_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(FASTRT_WERROR)
  target_compile_options(fastrt_warnings INTERFACE -Werror)
endif()

add_library(fastrt_opt INTERFACE)
include(CheckCXXCompilerFlag)
if(FASTRT_NATIVE)
  check_cxx_compiler_flag(-march=native FASTRT_HAS_MARCH_NATIVE)
  if(FASTRT_HAS_MARCH_NATIVE)
    target_compile_options(fastrt_opt INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
  endif()
endif()

# ---- libraries and programs: each folder lists its own sources ----
add_subdirectory(src)
add_subdirectory(apps)
add_subdirectory(tools)

# ---- tests ----
if(FASTRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FASTRT_BUILD_TESTS OR FASTRT_FUZZ)
  add_subdirectory(fuzz)
endif()
