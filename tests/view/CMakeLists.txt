# Tests of gliders_view: path safety, listing, caching and the HTTP routes (in-process server
# on 127.0.0.1, free port).
if(NOT TARGET gliders_view)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(view_tests paths_test.cpp server_test.cpp)
target_link_libraries(view_tests PRIVATE gliders_view PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
  GTest::gtest_main Threads::Threads gliders_warnings)
target_compile_definitions(view_tests PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
gtest_discover_tests(view_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
