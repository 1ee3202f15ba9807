# One Google Benchmark executable, build/<config>/bench/gliders_bench, made of every
# bench/*_bench.cpp. Convention for new benchmarks: add bench/<topic>_bench.cpp with BENCHMARK()
# registrations (no main(); benchmark_main provides it); it is globbed in and linked against
# every gliders_* library that exists. Fixture data is reached through GLIDERS_FIXTURES.
# Run one group with --benchmark_filter=<regex>; results go to docs/benchmarks.md.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(NOT bench_sources)
  return()
endif()
add_executable(gliders_bench ${bench_sources})
target_link_libraries(gliders_bench PRIVATE benchmark::benchmark_main ZLIB::ZLIB Threads::Threads
  gliders_warnings)
# Every library target named gliders_* defined under src/ (walks the directory tree).
include(${CMAKE_SOURCE_DIR}/cmake/GlidersLibraries.cmake)
set(gliders_bench_libs)
gliders_collect_libraries(${CMAKE_SOURCE_DIR} gliders_bench_libs)
target_link_libraries(gliders_bench PRIVATE ${gliders_bench_libs})
target_compile_definitions(gliders_bench PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
