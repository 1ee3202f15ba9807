# gliders_conformance: our physics and sensors against recorded rcssserver games (needs gliders_log, which is
# configured after gliders_sim, hence its own directory listed after `log` in the module list).
if(NOT TARGET gliders_sim OR NOT TARGET gliders_log)
  return()
endif()
add_library(gliders_conformance STATIC ${CMAKE_CURRENT_SOURCE_DIR}/conformance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sensor_conformance.cpp)
target_include_directories(gliders_conformance PUBLIC ${CMAKE_SOURCE_DIR}/include
  PRIVATE ${CMAKE_SOURCE_DIR}/src/sim)  # sensor conformance reuses the sensors' private helpers
target_link_libraries(gliders_conformance PUBLIC gliders_sim gliders_log gliders_core
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json ZLIB::ZLIB gliders_warnings)

# Its test lives in tests/sim/conformance/ (not globbed by tests/sim/CMakeLists.txt): it needs
# this library. It replays the whole noise-free fixture match (a few seconds).
if(GLIDERS_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/tests/sim/conformance/physics_conformance_test.cpp)
  add_executable(sim_physics_conformance_test ${CMAKE_SOURCE_DIR}/tests/sim/conformance/physics_conformance_test.cpp)
  target_link_libraries(sim_physics_conformance_test PRIVATE gliders_conformance GTest::gtest_main gliders_warnings)
  target_compile_definitions(sim_physics_conformance_test PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
  gtest_discover_tests(sim_physics_conformance_test PROPERTIES LABELS unit TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()
