if(NOT TARGET gliders_tournament)
  return()
endif()
find_package(SQLite3 REQUIRED)
add_executable(gliders_tournament_tests test_stats.cpp test_store.cpp report_test.cpp test_netgame.cpp figures_test.cpp)
target_link_libraries(gliders_tournament_tests PRIVATE gliders_tournament SQLite::SQLite3 GTest::gtest_main gliders_warnings)
target_compile_definitions(gliders_tournament_tests PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
gtest_discover_tests(gliders_tournament_tests PROPERTIES LABELS unit)

if(TARGET gliders)
  add_executable(gliders_tournament_e2e_tests test_e2e.cpp)
  target_link_libraries(gliders_tournament_e2e_tests PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json
                        GTest::gtest_main gliders_warnings)
  target_compile_definitions(gliders_tournament_e2e_tests PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>")
  add_dependencies(gliders_tournament_e2e_tests gliders)
  gtest_discover_tests(gliders_tournament_e2e_tests PROPERTIES LABELS e2e TIMEOUT 300)
  # Network games (team directory, --server) and the single-host Slurm cluster.
  foreach(name net slurm)
    add_executable(gliders_tournament_${name}_e2e_tests ${name}_e2e_test.cpp e2e_support.cpp)
    target_link_libraries(gliders_tournament_${name}_e2e_tests PRIVATE SQLite::SQLite3 GTest::gtest_main
                          gliders_warnings)
    target_compile_definitions(gliders_tournament_${name}_e2e_tests PRIVATE GLIDERS_BIN="$<TARGET_FILE:gliders>"
                               GLIDERS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_dependencies(gliders_tournament_${name}_e2e_tests gliders)
    gtest_discover_tests(gliders_tournament_${name}_e2e_tests PROPERTIES LABELS e2e TIMEOUT 120)
  endforeach()
endif()
