# End-to-end tests of `gliders` subcommands run as processes (127.0.0.1, bounded, cleaned up by
# PID), with the process helpers of the tournament's network tests.
if(NOT TARGET gliders OR NOT TARGET gliders_log)
  return()
endif()
find_package(SQLite3 REQUIRED)
add_executable(app_player_debug_e2e_test player_debug_e2e_test.cpp ${CMAKE_SOURCE_DIR}/tests/tournament/e2e_support.cpp)
target_include_directories(app_player_debug_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tournament)
target_link_libraries(app_player_debug_e2e_test PRIVATE gliders_log SQLite::SQLite3 GTest::gtest_main gliders_warnings)
target_compile_definitions(app_player_debug_e2e_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>")
add_dependencies(app_player_debug_e2e_test gliders)
gtest_discover_tests(app_player_debug_e2e_test PROPERTIES LABELS e2e TIMEOUT 120 DISCOVERY_TIMEOUT 60)
# Real-time games through `gliders netem` (issue 17): about 80 s and 25 s.
add_executable(app_netem_e2e_test netem_e2e_test.cpp ${CMAKE_SOURCE_DIR}/tests/tournament/e2e_support.cpp)
target_include_directories(app_netem_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tournament)
target_link_libraries(app_netem_e2e_test PRIVATE gliders_log SQLite::SQLite3 GTest::gtest_main gliders_warnings)
target_compile_definitions(app_netem_e2e_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>" GLIDERS_REFERENCE="${GLIDERS_FIXTURES}/../reference")
add_dependencies(app_netem_e2e_test gliders)
# Real time: alone on the machine, so that other tests' load does not slow its games.
gtest_discover_tests(app_netem_e2e_test PROPERTIES LABELS e2e TIMEOUT 240 RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
