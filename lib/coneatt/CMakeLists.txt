# lib/coneatt as a CMake target, for firmware teams that take the library into their own build:
#     add_subdirectory(path/to/lib/coneatt)          # or find_package(coneatt) after `make install`
#     target_link_libraries(my_app PRIVATE coneatt::coneatt)
# Options: CONEATT_ENABLE_F64 (the float64 twin, host reference; OFF by default),
#          CONEATT_ENABLE_Q31 (the fixed-point twin, when the tree has it).
# The source list is the one lib/coneatt/module.mk compiles (tests/py/test_consumer.py checks it).
cmake_minimum_required(VERSION 3.13)

# The version comes from include/coneatt_version.h, the one place that defines it.
include("${CMAKE_CURRENT_LIST_DIR}/cmake/coneatt_version.cmake")
coneatt_read_version(_coneatt_version)
project(coneatt VERSION ${_coneatt_version} LANGUAGES C)

option(CONEATT_ENABLE_F64 "Build the float64 twin (host reference)" OFF)
option(CONEATT_ENABLE_Q31 "Build the fixed-point q31 twin" OFF)

set(CONEATT_SOURCES src/coneatt_f32.c src/coneatt_common.c)
if(CONEATT_ENABLE_F64)
    list(APPEND CONEATT_SOURCES src/coneatt_f64.c)
endif()
if(CONEATT_ENABLE_Q31)
    if(NOT EXISTS "${CMAKE_CURRENT_LIST_DIR}/src/coneatt_q31.c")
        message(FATAL_ERROR "CONEATT_ENABLE_Q31: this tree has no src/coneatt_q31.c")
    endif()
    list(APPEND CONEATT_SOURCES src/coneatt_q31.c src/coneatt_q31_eq.c src/coneatt_q31_prim.c)
    # the SI conversions of the q31 twin use double: host builds with the f64 twin only
    if(CONEATT_ENABLE_F64)
        list(APPEND CONEATT_SOURCES src/coneatt_q31_si.c)
    endif()
endif()

add_library(coneatt STATIC ${CONEATT_SOURCES})
add_library(coneatt::coneatt ALIAS coneatt)
target_include_directories(coneatt PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
    $<INSTALL_INTERFACE:include>)
set_target_properties(coneatt PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                         VERSION ${PROJECT_VERSION})
# What the library's own objects rely on. -ffp-contract=off keeps float32 reproducible (no fused
# multiply-adds the source did not write); it is PRIVATE because it matters where the algorithm is
# compiled, and coneatt.h has no inline code for a consumer to compile.
# -fno-math-errno: the library reads no errno, and sqrtf is then one instruction (vsqrt.f32).
target_compile_options(coneatt PRIVATE -ffp-contract=off -fno-math-errno)
# What a consumer must see too: coneatt.h declares the f64 twin only under CONEATT_ENABLE_F64.
if(CONEATT_ENABLE_F64)
    target_compile_definitions(coneatt PUBLIC CONEATT_ENABLE_F64)
endif()
# The update's sin/cos/atan2 are the library's own (src/coneatt_math.inc); sqrtf/fmaf (inline on
# an FPU that has them) and the eq. (3)/(4) helpers' sinf/cosf come from libm.
target_link_libraries(coneatt PUBLIC m)
