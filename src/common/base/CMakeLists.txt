# Math types, hashing, counter-based random numbers, atomic file writes, the build id.
# The build id: version, hash of all sources, compiler, flags (checkpoints and the MPI hello
# carry it).
# (A glob is right here: every source decides the id; which library a file joins is listed in
# its folder's CMakeLists.txt.)
file(GLOB_RECURSE FASTRT_ALL_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/*.h ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.in
     ${PROJECT_SOURCE_DIR}/apps/*.h ${PROJECT_SOURCE_DIR}/apps/*.cpp)
list(SORT FASTRT_ALL_SOURCES)
set(FASTRT_FLAGS_FOR_ID "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE}}")
if(FASTRT_HAS_MARCH_NATIVE AND FASTRT_NATIVE)
  string(APPEND FASTRT_FLAGS_FOR_ID " -march=native")
endif()
string(STRIP "${FASTRT_FLAGS_FOR_ID}" FASTRT_FLAGS_FOR_ID)
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated/build_info.cpp
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${FASTRT_ALL_SOURCES}" -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DFLAGS=${FASTRT_FLAGS_FOR_ID}"
          -DOUT=${PROJECT_BINARY_DIR}/generated/build_info.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  DEPENDS ${FASTRT_ALL_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  COMMENT "Computing the build id"
  VERBATIM)

set(FASTRT_BASE_SOURCES file_io.cpp input_limits.cpp message_text.cpp staged_outputs.cpp
    stop_request.cpp)
list(TRANSFORM FASTRT_BASE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# The fuzz build compiles these itself, instrumented, with the loaders (fuzz/CMakeLists.txt).
set_property(GLOBAL PROPERTY FASTRT_BASE_SOURCES ${FASTRT_BASE_SOURCES})
add_library(fastrt_base STATIC ${FASTRT_BASE_SOURCES}
                               ${PROJECT_BINARY_DIR}/generated/build_info.cpp)
target_include_directories(fastrt_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fastrt_base PUBLIC glm::glm PRIVATE fastrt_warnings fastrt_opt)
