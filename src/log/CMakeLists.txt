# gliders_log: rcg/rcl read and write, the compact replay format.
file(GLOB log_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT log_sources)
  return()
endif()
add_library(gliders_log STATIC ${log_sources})
target_include_directories(gliders_log PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gliders_log PUBLIC gliders_core PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json fmt::fmt gliders_warnings)
