# gliders_core: geometry, S-expressions, parameters, player types, random streams. No I/O.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gliders_core STATIC ${core_sources})
target_include_directories(gliders_core PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gliders_core PUBLIC fmt::fmt PRIVATE gliders_warnings)
