# libFuzzer targets. Included only with -DGLIDERS_FUZZ=ON and clang (scripts/build fuzz uses
# clang++-14 and the Debian package libclang-rt-14-dev); run them with scripts/fuzz SECONDS.
#
# Convention (glob-based, nothing to register here):
#   fuzz/<name>_fuzz.cpp  defines extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t)
#                         and becomes the executable build/fuzz/fuzz/<name>_fuzz, linked against
#                         the parser libraries in GLIDERS_FUZZ_LIBS that exist. It must abort (e.g. __builtin_trap)
#                         when an invariant of the code under test is broken, and return 0 else.
#   fuzz/<name>.seeds     optional seed-corpus recipe that scripts/fuzz turns into a corpus taken
#                         from ../shared/fixtures (format documented in scripts/fuzz).
#   fuzz/<name>.dict      optional libFuzzer dictionary (-dict=).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GLIDERS_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()

set(gliders_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer)

# Every library target named gliders_* defined under src/ (found by walking the directory tree,
# so new modules and sub-libraries are picked up without editing this file).
include(${CMAKE_SOURCE_DIR}/cmake/GlidersLibraries.cmake)
set(gliders_fuzz_all_libs)
gliders_collect_libraries(${CMAKE_SOURCE_DIR} gliders_fuzz_all_libs)
# Only the libraries that hold parsers are instrumented and linked, so that the fuzz build
# compiles a fraction of the project.
set(GLIDERS_FUZZ_LIBS gliders_core gliders_sim gliders_log gliders_agent CACHE STRING
  "Libraries linked into (and instrumented for) the fuzz targets")
set(gliders_fuzz_libs)
foreach(lib ${gliders_fuzz_all_libs})
  if(lib IN_LIST GLIDERS_FUZZ_LIBS)
    list(APPEND gliders_fuzz_libs ${lib})
  endif()
endforeach()

# Instrument the libraries too (coverage feedback and ASan/UBSan checks inside the code under
# test), and give everything that links them the sanitizer runtimes.
foreach(lib ${gliders_fuzz_libs})
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${gliders_fuzz_sanitizers})
  target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
endforeach()

file(GLOB gliders_fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
set(gliders_fuzz_targets)
foreach(src ${gliders_fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${gliders_fuzz_sanitizers})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${gliders_fuzz_sanitizers})
  target_link_libraries(${name} PRIVATE ${gliders_fuzz_libs} gliders_warnings)
  target_compile_definitions(${name} PRIVATE GLIDERS_FIXTURES="${GLIDERS_FIXTURES}")
  list(APPEND gliders_fuzz_targets ${name})
endforeach()
# `cmake --build build/fuzz --target fuzz_all` builds just the fuzzers.
add_custom_target(fuzz_all DEPENDS ${gliders_fuzz_targets})
