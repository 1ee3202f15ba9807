# Tests of gliders_log (rcg/rcl readers and writers, replay format) against the fixtures.
file(GLOB log_tests_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT log_tests_sources OR NOT TARGET gliders_log)
  return()
endif()
add_executable(log_tests ${log_tests_sources})
target_link_libraries(log_tests PRIVATE gliders_log ZLIB::ZLIB nlohmann_json::nlohmann_json GTest::gtest_main gliders_warnings)
target_compile_definitions(log_tests PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
gtest_discover_tests(log_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
