# gliders_view: the HTTP server of `gliders view` (serves web/, lists and converts logs).
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT view_sources)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(gliders_view STATIC ${view_sources})
target_include_directories(gliders_view PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gliders_view PUBLIC gliders_core gliders_agent PRIVATE gliders_log PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
  Threads::Threads gliders_warnings)
# The player is served from the source tree unless GLIDERS_WEB_DIR or <exe dir>/web says otherwise.
target_compile_definitions(gliders_view PRIVATE GLIDERS_WEB_SOURCE_DIR="${CMAKE_SOURCE_DIR}/web"
  GLIDERS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
