cmake_minimum_required(VERSION 3.25)
project(gliders VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLIDERS_WERROR "Treat warnings as errors" OFF)
option(GLIDERS_SANITIZE "Build with ASan + UBSan" OFF)
option(GLIDERS_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(GLIDERS_TESTS "Build tests" ON)
option(GLIDERS_BENCH "Build benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings apply to our own targets only, through this interface library.
add_library(gliders_warnings INTERFACE)
target_compile_options(gliders_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(GLIDERS_WERROR)
  target_compile_options(gliders_warnings INTERFACE -Werror)
endif()

if(GLIDERS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

if(GLIDERS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  include(GoogleTest)
endif()

# Fixture directory (../shared/fixtures relative to the checkout), overridable.
get_filename_component(GLIDERS_DEFAULT_FIXTURES "${CMAKE_SOURCE_DIR}/../shared/fixtures" ABSOLUTE)
set(GLIDERS_FIXTURES "${GLIDERS_DEFAULT_FIXTURES}" CACHE PATH "Recorded rcssserver fixtures")

# Each module owns a directory under src/ with its own CMakeLists.txt; tests live in tests/<module>.
foreach(module core sim log sim/conformance view server agent tournament app)
  if(EXISTS "${CMAKE_SOURCE_DIR}/src/${module}/CMakeLists.txt")
    add_subdirectory(src/${module})
  endif()
endforeach()
# The fault-injecting UDP proxy (gliders netem); the app links it by name.
add_subdirectory(src/net)

if(GLIDERS_TESTS)
  foreach(module core sim log view server agent tournament app e2e)
    if(EXISTS "${CMAKE_SOURCE_DIR}/tests/${module}/CMakeLists.txt")
      add_subdirectory(tests/${module})
    endif()
  endforeach()
  add_subdirectory(tests/net)
endif()

if(GLIDERS_BENCH AND EXISTS "${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
if(GLIDERS_FUZZ AND EXISTS "${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt")
  add_subdirectory(fuzz)
endif()
