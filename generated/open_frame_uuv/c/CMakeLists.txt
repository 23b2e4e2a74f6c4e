# open_frame_uuv: generated C libraries (GENERATED FILE, DO NOT EDIT).
#
# In a firmware project:   add_subdirectory(path/to/generated/open_frame_uuv/c open_frame_uuv)
#                          target_link_libraries(app PRIVATE open_frame_uuv_f32)   # or open_frame_uuv (double)
# The lean libraries open_frame_uuv, open_frame_uuv_f32 hold the model and the tracking laws (open_frame_uuv.h);
# open_frame_uuv_analysis, open_frame_uuv_analysis_f32 the analysis functions (open_frame_uuv_analysis.h), linked
# to the lean library of the same precision.
# Stand-alone, with the test program:
#   cmake -S . -B build && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.13)
project(open_frame_uuv_generated LANGUAGES C)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(OPEN_FRAME_UUV_TOP_LEVEL ON)
else()
  set(OPEN_FRAME_UUV_TOP_LEVEL OFF)
endif()
option(OPEN_FRAME_UUV_BUILD_TESTS "Build the test program of the generated open_frame_uuv libraries" ${OPEN_FRAME_UUV_TOP_LEVEL})

foreach(lib open_frame_uuv open_frame_uuv_f32)
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(UNIX)
    target_link_libraries(${lib} PUBLIC m)
  endif()
endforeach()

foreach(precision "" _f32)
  set(lib open_frame_uuv_analysis${precision})
  add_library(${lib} STATIC ${lib}.c ${lib}.h)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(${lib} PUBLIC open_frame_uuv${precision})
endforeach()

if(OPEN_FRAME_UUV_BUILD_TESTS)
  enable_testing()
  add_executable(test_open_frame_uuv test_open_frame_uuv.c test_open_frame_uuv_vectors.h)
  set_target_properties(test_open_frame_uuv PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(test_open_frame_uuv PRIVATE open_frame_uuv_analysis open_frame_uuv_analysis_f32)
  add_test(NAME test_open_frame_uuv COMMAND test_open_frame_uuv)
endif()
