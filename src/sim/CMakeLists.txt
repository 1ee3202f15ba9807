# gliders_sim: the pure simulation (world state, step, referee, sensor messages, command parser).
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT sim_sources)
  return()
endif()
add_library(gliders_sim STATIC ${sim_sources})
target_include_directories(gliders_sim PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gliders_sim PUBLIC gliders_core PRIVATE gliders_warnings)
