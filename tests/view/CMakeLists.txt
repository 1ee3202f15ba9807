# Tests of gliders_view: path safety, listing, caching and the HTTP routes (in-process server
# on 127.0.0.1, free port); with gliders_log also the real converter on the fixtures, and the
# `gliders view` process itself (e2e).
if(NOT TARGET gliders_view)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(view_tests paths_test.cpp server_test.cpp formation_routes_test.cpp decision_tail_test.cpp)
target_link_libraries(view_tests PRIVATE gliders_view PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
  GTest::gtest_main Threads::Threads gliders_warnings)
target_compile_definitions(view_tests PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
gtest_discover_tests(view_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(TARGET gliders_log AND EXISTS "${CMAKE_SOURCE_DIR}/include/gliders/log/replay.h")
  add_executable(view_fixture_tests fixtures_test.cpp)
  target_link_libraries(view_fixture_tests PRIVATE gliders_view gliders_log PkgConfig::HTTPLIB
    nlohmann_json::nlohmann_json GTest::gtest_main Threads::Threads gliders_warnings)
  target_compile_definitions(view_fixture_tests PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}"
    GLIDERS_WEB_SOURCE_DIR="${CMAKE_SOURCE_DIR}/web")
  gtest_discover_tests(view_fixture_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

if(TARGET gliders)
  add_executable(view_cli_tests cli_test.cpp)
  target_link_libraries(view_cli_tests PRIVATE PkgConfig::HTTPLIB GTest::gtest_main Threads::Threads gliders_warnings)
  target_compile_definitions(view_cli_tests PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}"
    GLIDERS_BIN="$<TARGET_FILE:gliders>")
  add_dependencies(view_cli_tests gliders)
  gtest_discover_tests(view_cli_tests PROPERTIES LABELS e2e DISCOVERY_TIMEOUT 60)
endif()

# Tournament reports served by the view (the real report from gliders_tournament).
if(TARGET gliders_tournament)
  add_executable(view_report_tests reports_test.cpp)
  target_link_libraries(view_report_tests PRIVATE gliders_view gliders_tournament PkgConfig::HTTPLIB
    GTest::gtest_main Threads::Threads gliders_warnings)
  gtest_discover_tests(view_report_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

# The live relay of `gliders view --live` against our UDP server in-process (e2e: sockets, a
# short synch-mode game without players).
if(TARGET gliders_server)
  add_executable(view_live_tests live_relay_e2e_test.cpp)
  target_link_libraries(view_live_tests PRIVATE gliders_view gliders_server gliders_log PkgConfig::HTTPLIB
    nlohmann_json::nlohmann_json GTest::gtest_main Threads::Threads gliders_warnings)
  gtest_discover_tests(view_live_tests PROPERTIES LABELS e2e TIMEOUT 120 DISCOVERY_TIMEOUT 60)
endif()
