# supply: generated C libraries (GENERATED FILE, DO NOT EDIT).
#
# In a firmware project:   add_subdirectory(path/to/generated/supply/c supply)
#                          target_link_libraries(app PRIVATE supply_f32)   # or supply (double)
# The lean libraries supply, supply_f32 hold the model and the tracking laws (supply.h);
# supply_analysis, supply_analysis_f32 the analysis functions (supply_analysis.h), linked
# to the lean library of the same precision.
# Stand-alone, with the test program:
#   cmake -S . -B build && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.13)
project(supply_generated LANGUAGES C)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(SUPPLY_TOP_LEVEL ON)
else()
  set(SUPPLY_TOP_LEVEL OFF)
endif()
option(SUPPLY_BUILD_TESTS "Build the test program of the generated supply libraries" ${SUPPLY_TOP_LEVEL})

foreach(lib supply supply_f32)
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(UNIX)
    target_link_libraries(${lib} PUBLIC m)
  endif()
endforeach()

foreach(precision "" _f32)
  set(lib supply_analysis${precision})
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(${lib} PUBLIC supply${precision})
endforeach()

if(SUPPLY_BUILD_TESTS)
  enable_testing()
  add_executable(test_supply test_supply.c test_supply_vectors.h)
  set_target_properties(test_supply PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(test_supply PRIVATE supply_analysis supply_analysis_f32)
  add_test(NAME test_supply COMMAND test_supply)
endif()
