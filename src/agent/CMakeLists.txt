# gliders_agent: percept parsing, world model, the player/coach runtime, skills and decision.
file(GLOB agent_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT agent_sources)
  return()
endif()
find_package(Threads REQUIRED)
add_library(gliders_agent STATIC ${agent_sources})
target_include_directories(gliders_agent PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gliders_agent PUBLIC gliders_core gliders_log PRIVATE gliders_warnings fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
# asio's own headers trip -Wnull-dereference under -O3 (inlined scheduler code, not ours).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/udp_runner.cpp PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")
