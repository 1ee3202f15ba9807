# Tests of gliders_net (the fault-injecting proxy); real sockets on 127.0.0.1, a few seconds.
add_executable(net_netem_test ${CMAKE_CURRENT_SOURCE_DIR}/netem_test.cpp)
target_link_libraries(net_netem_test PRIVATE gliders_net GTest::gtest_main gliders_warnings)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/netem_test.cpp PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")
gtest_discover_tests(net_netem_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
