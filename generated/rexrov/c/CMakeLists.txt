# rexrov: generated C libraries (GENERATED FILE, DO NOT EDIT).
#
# In a firmware project:   add_subdirectory(path/to/generated/rexrov/c rexrov)
#                          target_link_libraries(app PRIVATE rexrov_f32)   # or rexrov (double)
# The lean libraries rexrov, rexrov_f32 hold the model and the tracking laws (rexrov.h);
# rexrov_analysis, rexrov_analysis_f32 the analysis functions (rexrov_analysis.h), linked
# to the lean library of the same precision.
# Stand-alone, with the test program:
#   cmake -S . -B build && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.13)
project(rexrov_generated LANGUAGES C)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(REXROV_TOP_LEVEL ON)
else()
  set(REXROV_TOP_LEVEL OFF)
endif()
option(REXROV_BUILD_TESTS "Build the test program of the generated rexrov libraries" ${REXROV_TOP_LEVEL})

foreach(lib rexrov rexrov_f32)
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(UNIX)
    target_link_libraries(${lib} PUBLIC m)
  endif()
endforeach()

foreach(precision "" _f32)
  set(lib rexrov_analysis${precision})
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(${lib} PUBLIC rexrov${precision})
endforeach()

if(REXROV_BUILD_TESTS)
  enable_testing()
  add_executable(test_rexrov test_rexrov.c test_rexrov_vectors.h)
  set_target_properties(test_rexrov PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(test_rexrov PRIVATE rexrov_analysis rexrov_analysis_f32)
  add_test(NAME test_rexrov COMMAND test_rexrov)
endif()
