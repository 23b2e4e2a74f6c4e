# cybership2: generated C libraries (GENERATED FILE, DO NOT EDIT).
#
# In a firmware project:   add_subdirectory(path/to/generated/cybership2/c cybership2)
#                          target_link_libraries(app PRIVATE cybership2_f32)   # or cybership2 (double)
# The lean libraries cybership2, cybership2_f32 hold the model and the tracking laws (cybership2.h);
# cybership2_analysis, cybership2_analysis_f32 the analysis functions (cybership2_analysis.h), linked
# to the lean library of the same precision.
# Stand-alone, with the test program:
#   cmake -S . -B build && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.13)
project(cybership2_generated LANGUAGES C)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(CYBERSHIP2_TOP_LEVEL ON)
else()
  set(CYBERSHIP2_TOP_LEVEL OFF)
endif()
option(CYBERSHIP2_BUILD_TESTS "Build the test program of the generated cybership2 libraries" ${CYBERSHIP2_TOP_LEVEL})

foreach(lib cybership2 cybership2_f32)
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(UNIX)
    target_link_libraries(${lib} PUBLIC m)
  endif()
endforeach()

foreach(precision "" _f32)
  set(lib cybership2_analysis${precision})
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(${lib} PUBLIC cybership2${precision})
endforeach()

if(CYBERSHIP2_BUILD_TESTS)
  enable_testing()
  add_executable(test_cybership2 test_cybership2.c test_cybership2_vectors.h)
  set_target_properties(test_cybership2 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(test_cybership2 PRIVATE cybership2_analysis cybership2_analysis_f32)
  add_test(NAME test_cybership2 COMMAND test_cybership2)
endif()
