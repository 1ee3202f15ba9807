# gliders_net: the fault-injecting UDP proxy of `gliders netem` and the fault tests.
add_library(gliders_net STATIC ${CMAKE_CURRENT_SOURCE_DIR}/netem.cpp)
target_include_directories(gliders_net PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(gliders_net PUBLIC gliders_core Threads::Threads PRIVATE fmt::fmt gliders_warnings)
# asio's own headers trip -Wnull-dereference under -O3 (inlined scheduler code, not ours).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/netem.cpp PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")
