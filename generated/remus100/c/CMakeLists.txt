# remus100: generated C libraries (GENERATED FILE, DO NOT EDIT).
#
# In a firmware project:   add_subdirectory(path/to/generated/remus100/c remus100)
#                          target_link_libraries(app PRIVATE remus100_f32)   # or remus100 (double)
# The lean libraries remus100, remus100_f32 hold the model and the tracking laws (remus100.h);
# remus100_analysis, remus100_analysis_f32 the analysis functions (remus100_analysis.h), linked
# to the lean library of the same precision.
# Stand-alone, with the test program:
#   cmake -S . -B build && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.13)
project(remus100_generated LANGUAGES C)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(REMUS100_TOP_LEVEL ON)
else()
  set(REMUS100_TOP_LEVEL OFF)
endif()
option(REMUS100_BUILD_TESTS "Build the test program of the generated remus100 libraries" ${REMUS100_TOP_LEVEL})

foreach(lib remus100 remus100_f32)
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(UNIX)
    target_link_libraries(${lib} PUBLIC m)
  endif()
endforeach()

foreach(precision "" _f32)
  set(lib remus100_analysis${precision})
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(${lib} PUBLIC remus100${precision})
endforeach()

if(REMUS100_BUILD_TESTS)
  enable_testing()
  add_executable(test_remus100 test_remus100.c test_remus100_vectors.h)
  set_target_properties(test_remus100 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(test_remus100 PRIVATE remus100_analysis remus100_analysis_f32)
  add_test(NAME test_remus100 COMMAND test_remus100)
endif()
