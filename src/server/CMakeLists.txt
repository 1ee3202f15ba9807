# gliders_server: match orchestration (Stadium), fast mode, UDP runners.
file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT server_sources OR NOT TARGET gliders_sim OR NOT TARGET gliders_log)
  return()
endif()
add_library(gliders_server STATIC ${server_sources})
target_include_directories(gliders_server PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Boost REQUIRED)
target_link_libraries(gliders_server PUBLIC gliders_sim gliders_log gliders_core Threads::Threads
  PRIVATE ZLIB::ZLIB fmt::fmt Boost::headers gliders_warnings)
# asio's own headers trip -Wnull-dereference under -O3 (inlined scheduler code, not ours).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/udp.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ws_gateway.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")
