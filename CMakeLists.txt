# attitude: the generated C99 attitude library (generated/c/attitude.h with
# attitude_f64.c and attitude_f32.c).
#
# Use from another project (no Python needed, the C files are committed):
#
#   add_subdirectory(path/to/attitude-codegen attitude)   # binary dir needed if outside your tree
#   target_link_libraries(app PRIVATE attitude)           # or attitude::attitude
#
# Targets: attitude::f32 (attitude_f32.c only: the float functions, no double
# code compiled), attitude::f64 (attitude_f64.c only), attitude / attitude::attitude
# (both).
#
# Options:
#   ATTITUDE_LINK_LIBM     link the C math library (-lm) (default ON, OFF for MSVC)
#   ATTITUDE_BUILD_TESTS   build tests/c/test_attitude.c and register it with
#                          CTest (default ON only when this is the top-level project)
cmake_minimum_required(VERSION 3.13)
project(attitude C)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(_attitude_top_level ON)
else()
  set(_attitude_top_level OFF)
endif()
if(MSVC)
  set(_attitude_libm_default OFF)   # the math functions are in the C runtime
else()
  set(_attitude_libm_default ON)
endif()

option(ATTITUDE_LINK_LIBM "Link the C math library (-lm) with attitude" ${_attitude_libm_default})
option(ATTITUDE_BUILD_TESTS "Build the C test program (tests/c) and register it with CTest"
       ${_attitude_top_level})

foreach(_prec f64 f32)
  add_library(attitude_${_prec} "${CMAKE_CURRENT_SOURCE_DIR}/generated/c/attitude_${_prec}.c")
  add_library(attitude::${_prec} ALIAS attitude_${_prec})
  target_include_directories(attitude_${_prec} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/generated/c")
  set_target_properties(attitude_${_prec} PROPERTIES
    C_STANDARD 99
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
  if(ATTITUDE_LINK_LIBM)
    # Plain "m" (not a full path), so cross compilers pick their own multilib libm.
    target_link_libraries(attitude_${_prec} PUBLIC m)
  endif()
endforeach()
add_library(attitude INTERFACE)
add_library(attitude::attitude ALIAS attitude)
target_link_libraries(attitude INTERFACE attitude_f64 attitude_f32)

if(ATTITUDE_BUILD_TESTS)
  enable_testing()
  add_executable(test_attitude "${CMAKE_CURRENT_SOURCE_DIR}/tests/c/test_attitude.c")
  target_link_libraries(test_attitude PRIVATE attitude)
  set_target_properties(test_attitude PROPERTIES
    C_STANDARD 99
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(test_attitude PRIVATE -Wall -Wextra -Wpedantic)
  endif()
  add_test(NAME test_attitude COMMAND test_attitude)   # fails on a non-zero exit status
endif()
