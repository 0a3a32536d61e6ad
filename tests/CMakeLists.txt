include(GoogleTest)

file(GLOB FASTRT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(fastrt_tests ${FASTRT_TEST_SOURCES})
target_link_libraries(fastrt_tests PRIVATE fastrt_master fastrt_worker GTest::gtest_main nlohmann_json::nlohmann_json
                                           fastrt_warnings fastrt_opt)
target_compile_definitions(fastrt_tests PRIVATE
  FASTRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FASTRT_BINARY="$<TARGET_FILE:fastrt>")
add_dependencies(fastrt_tests fastrt)
gtest_discover_tests(fastrt_tests DISCOVERY_TIMEOUT 60)
