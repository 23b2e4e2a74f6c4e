# bluerov2_heavy: generated C libraries (GENERATED FILE, DO NOT EDIT).
#
# In a firmware project:   add_subdirectory(path/to/generated/bluerov2_heavy/c bluerov2_heavy)
#                          target_link_libraries(app PRIVATE bluerov2_heavy_f32)   # or bluerov2_heavy (double)
# The lean libraries bluerov2_heavy, bluerov2_heavy_f32 hold the model and the tracking laws (bluerov2_heavy.h);
# bluerov2_heavy_analysis, bluerov2_heavy_analysis_f32 the analysis functions (bluerov2_heavy_analysis.h), linked
# to the lean library of the same precision.
# Stand-alone, with the test program:
#   cmake -S . -B build && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.13)
project(bluerov2_heavy_generated LANGUAGES C)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(BLUEROV2_HEAVY_TOP_LEVEL ON)
else()
  set(BLUEROV2_HEAVY_TOP_LEVEL OFF)
endif()
option(BLUEROV2_HEAVY_BUILD_TESTS "Build the test program of the generated bluerov2_heavy libraries" ${BLUEROV2_HEAVY_TOP_LEVEL})

foreach(lib bluerov2_heavy bluerov2_heavy_f32)
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(UNIX)
    target_link_libraries(${lib} PUBLIC m)
  endif()
endforeach()

foreach(precision "" _f32)
  set(lib bluerov2_heavy_analysis${precision})
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(${lib} PUBLIC bluerov2_heavy${precision})
endforeach()

if(BLUEROV2_HEAVY_BUILD_TESTS)
  enable_testing()
  add_executable(test_bluerov2_heavy test_bluerov2_heavy.c test_bluerov2_heavy_vectors.h)
  set_target_properties(test_bluerov2_heavy PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(test_bluerov2_heavy PRIVATE bluerov2_heavy_analysis bluerov2_heavy_analysis_f32)
  add_test(NAME test_bluerov2_heavy COMMAND test_bluerov2_heavy)
endif()
