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

# `gliders stats` (docs/stats.md) and scripts/vs-helios without the reference software.
add_executable(app_stats_cli_test stats_cli_test.cpp)
target_link_libraries(app_stats_cli_test PRIVATE gliders_log nlohmann_json::nlohmann_json GTest::gtest_main
                      gliders_warnings)
target_compile_definitions(app_stats_cli_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>"
                           GLIDERS_FIXTURES="${GLIDERS_FIXTURES}" GLIDERS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(app_stats_cli_test gliders)
gtest_discover_tests(app_stats_cli_test PROPERTIES LABELS e2e TIMEOUT 120 DISCOVERY_TIMEOUT 60)
# --formations of `gliders match` and `gliders tournament` (short fast-mode games).
add_executable(app_match_formations_e2e_test match_formations_e2e_test.cpp ${CMAKE_SOURCE_DIR}/tests/tournament/e2e_support.cpp)
target_include_directories(app_match_formations_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tournament)
target_link_libraries(app_match_formations_e2e_test PRIVATE gliders_log SQLite::SQLite3 nlohmann_json::nlohmann_json
  GTest::gtest_main gliders_warnings)
target_compile_definitions(app_match_formations_e2e_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>"
  GLIDERS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(app_match_formations_e2e_test gliders)
gtest_discover_tests(app_match_formations_e2e_test PROPERTIES LABELS e2e TIMEOUT 600 DISCOVERY_TIMEOUT 60)
# The competition package (team/start.sh, team/kill.sh) as a competition runs it.
add_executable(app_team_package_e2e_test team_package_e2e_test.cpp ${CMAKE_SOURCE_DIR}/tests/tournament/e2e_support.cpp)
target_include_directories(app_team_package_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tournament)
target_link_libraries(app_team_package_e2e_test PRIVATE SQLite::SQLite3 GTest::gtest_main gliders_warnings)
target_compile_definitions(app_team_package_e2e_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>"
                           GLIDERS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(app_team_package_e2e_test gliders)
gtest_discover_tests(app_team_package_e2e_test PROPERTIES LABELS e2e TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# Games against the reference software (../shared/reference; the tests skip where it is absent).
# One reference game at a time: each takes both cores for its ~15 s.
get_filename_component(GLIDERS_DEFAULT_REFERENCE "${CMAKE_SOURCE_DIR}/../shared/reference" ABSOLUTE)
set(GLIDERS_REFERENCE "${GLIDERS_DEFAULT_REFERENCE}" CACHE PATH "The real rcssserver, helios-base and librcsc tools")
add_executable(app_real_server_e2e_test real_server_e2e_test.cpp rcg_tools_e2e_test.cpp reference_support.cpp
               udp_proxy.cpp ${CMAKE_SOURCE_DIR}/tests/tournament/e2e_support.cpp)
target_include_directories(app_real_server_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tournament ${CMAKE_SOURCE_DIR}/tests/server)
target_link_libraries(app_real_server_e2e_test PRIVATE gliders_log SQLite::SQLite3 GTest::gtest_main Threads::Threads
                      gliders_warnings)
target_compile_definitions(app_real_server_e2e_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>"
                           GLIDERS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GLIDERS_REFERENCE="${GLIDERS_REFERENCE}"
                           GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
add_dependencies(app_real_server_e2e_test gliders)
gtest_discover_tests(app_real_server_e2e_test PROPERTIES LABELS e2e TIMEOUT 240 DISCOVERY_TIMEOUT 60
                     RESOURCE_LOCK reference_game)
# `gliders match` log names: the start time unless --date, the same bytes either way.
add_executable(app_match_date_e2e_test match_date_e2e_test.cpp ${CMAKE_SOURCE_DIR}/tests/tournament/e2e_support.cpp)
target_include_directories(app_match_date_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tournament)
target_link_libraries(app_match_date_e2e_test PRIVATE gliders_log SQLite::SQLite3 GTest::gtest_main gliders_warnings)
target_compile_definitions(app_match_date_e2e_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>")
add_dependencies(app_match_date_e2e_test gliders)
gtest_discover_tests(app_match_date_e2e_test PROPERTIES LABELS e2e TIMEOUT 120 DISCOVERY_TIMEOUT 60)
# Real-time games through `gliders netem` (issue 17): about 80 s and 25 s.
add_executable(app_netem_e2e_test netem_e2e_test.cpp reference_support.cpp ${CMAKE_SOURCE_DIR}/tests/tournament/e2e_support.cpp)
target_include_directories(app_netem_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tournament)
target_link_libraries(app_netem_e2e_test PRIVATE gliders_log SQLite::SQLite3 GTest::gtest_main gliders_warnings)
target_compile_definitions(app_netem_e2e_test PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>" GLIDERS_REFERENCE="${GLIDERS_REFERENCE}"
                           GLIDERS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(app_netem_e2e_test gliders)
# Real time: alone on the machine, so that other tests' load does not slow its games.
gtest_discover_tests(app_netem_e2e_test PROPERTIES LABELS e2e TIMEOUT 240 RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
# The statistics of its several-game kick measurement (paired_ratio.h).
add_executable(app_paired_ratio_test paired_ratio_test.cpp)
target_link_libraries(app_paired_ratio_test PRIVATE gliders_core GTest::gtest_main gliders_warnings)
gtest_discover_tests(app_paired_ratio_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
