# The single `gliders` executable: one file per subcommand (cmd_*.cpp), registered in main.cpp.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gliders ${app_sources})
target_include_directories(gliders PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gliders PRIVATE CLI11::CLI11 fmt::fmt gliders_warnings)
foreach(lib gliders_core gliders_sim gliders_log gliders_conformance gliders_view gliders_server gliders_agent gliders_tournament)
  if(TARGET ${lib})
    target_link_libraries(gliders PRIVATE ${lib})
  endif()
endforeach()
# Put the binary at a fixed, documented place: build/<config>/gliders.
set_target_properties(gliders PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Default inputs of `gliders bench` (the recorded full match).
target_compile_definitions(gliders PRIVATE GLIDERS_FIXTURES_DIR="${GLIDERS_FIXTURES}")
target_link_libraries(gliders PRIVATE gliders_net)  # gliders netem
