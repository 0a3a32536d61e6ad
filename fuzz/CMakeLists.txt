# Fuzzing the scene loaders (docs/robustness.md).
#
# Always (with the tests): fastrt_fuzz_replay, an ordinary program that feeds every saved
# regression case and corpus file to the fuzzed entry points, as ctests fuzz_replay.<target>.
# With -DFASTRT_FUZZ=ON and clang++: the libFuzzer targets fuzz_scene_json, fuzz_scene_tachyon, fuzz_scene_ac3d and fuzz_obj, built
# with -fsanitize=fuzzer,address,undefined (scripts/fuzz.sh configures and runs them).

set(FASTRT_FUZZ_MESH_DIR "${PROJECT_SOURCE_DIR}/tests/scenes/good")

if(FASTRT_BUILD_TESTS)
  add_executable(fastrt_fuzz_replay replay.cpp fuzz_entry.cpp)
  target_link_libraries(fastrt_fuzz_replay PRIVATE fastrt_scene fastrt_warnings fastrt_opt)
  target_compile_definitions(fastrt_fuzz_replay PRIVATE
    FASTRT_FUZZ_MESH_DIR="${FASTRT_FUZZ_MESH_DIR}")
  foreach(target scene_json scene_tachyon scene_ac3d obj)
    add_test(NAME fuzz_replay.${target}
             COMMAND fastrt_fuzz_replay ${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endforeach()

  find_program(FASTRT_FUZZ_CLANG_FORMAT NAMES clang-format clang-format-14)
  if(FASTRT_FUZZ_CLANG_FORMAT)
    file(GLOB FASTRT_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h
         ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    add_test(NAME clang_format_fuzz
             COMMAND ${FASTRT_FUZZ_CLANG_FORMAT} --dry-run --Werror ${FASTRT_FUZZ_SOURCES})
  endif()
endif()

if(FASTRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "fastrt: FASTRT_FUZZ needs clang++ (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()
  set(FASTRT_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer -g)
  # Only the loaders and what they need, instrumented, tinyobjloader included.
  get_property(FASTRT_SCENE_SOURCES GLOBAL PROPERTY FASTRT_SCENE_SOURCES)
  get_property(FASTRT_BASE_SOURCES GLOBAL PROPERTY FASTRT_BASE_SOURCES)
  add_library(fastrt_fuzz_loaders STATIC ${FASTRT_SCENE_SOURCES} ${FASTRT_BASE_SOURCES}
    tinyobj_impl.cpp
    fuzz_entry.cpp)
  target_include_directories(fastrt_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(fastrt_fuzz_loaders PRIVATE
    FASTRT_FUZZ_MESH_DIR="${FASTRT_FUZZ_MESH_DIR}")
  target_compile_options(fastrt_fuzz_loaders PRIVATE ${FASTRT_FUZZ_FLAGS}
                         -fsanitize=fuzzer-no-link)
  target_link_libraries(fastrt_fuzz_loaders PUBLIC glm::glm nlohmann_json::nlohmann_json
                                            PRIVATE fastrt_warnings)
  # The header-only glm and nlohmann_json, and tiny_obj_loader.h, come without the .so.
  target_include_directories(fastrt_fuzz_loaders PRIVATE
    $<TARGET_PROPERTY:tinyobjloader::tinyobjloader,INTERFACE_INCLUDE_DIRECTORIES>)
  # Findings 1 and 2 (docs/robustness.md): tinyobjloader overflows an int reading the
  # exponent of "2e-2147483649" and converting the "vw" joint id 5e10 to int (benign on x86: a
  # wrapped exponent, an ignored skin weight). That is upstream code, so these two checks are off
  # for it to let the fuzzer go on past them; our own code keeps every check.
  set_source_files_properties(tinyobj_impl.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-sanitize=signed-integer-overflow,float-cast-overflow")
  foreach(target scene_json scene_tachyon scene_ac3d obj)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE ${FASTRT_FUZZ_FLAGS} -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE ${FASTRT_FUZZ_FLAGS} -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE fastrt_fuzz_loaders fastrt_warnings)
  endforeach()
endif()
