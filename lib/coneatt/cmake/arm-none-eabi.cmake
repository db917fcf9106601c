# CMake toolchain file for Cortex-M with Debian's gcc-arm-none-eabi (12.2) and newlib:
#     cmake -S . -B build -DCMAKE_TOOLCHAIN_FILE=path/to/lib/coneatt/cmake/arm-none-eabi.cmake \
#           -DCONEATT_ARM_CPU=cortex-m4f
# CONEATT_ARM_CPU: cortex-m4f (default; hard float, fpv4-sp-d16), cortex-m7 (fpv5-d16),
#                  cortex-m3, cortex-m0plus (soft float: use the q31 twin there when it exists).
# ARM_TOOLCHAIN_PREFIX (default arm-none-eabi-) selects another installation.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

if(NOT DEFINED ARM_TOOLCHAIN_PREFIX)
    set(ARM_TOOLCHAIN_PREFIX arm-none-eabi-)
endif()
set(CMAKE_C_COMPILER ${ARM_TOOLCHAIN_PREFIX}gcc)
set(CMAKE_ASM_COMPILER ${ARM_TOOLCHAIN_PREFIX}gcc)
set(CMAKE_AR ${ARM_TOOLCHAIN_PREFIX}ar)
set(CMAKE_RANLIB ${ARM_TOOLCHAIN_PREFIX}ranlib)
set(CMAKE_OBJCOPY ${ARM_TOOLCHAIN_PREFIX}objcopy)
set(CMAKE_SIZE ${ARM_TOOLCHAIN_PREFIX}size)
# A bare-metal compiler cannot link a test program without a board's startup code.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

if(NOT DEFINED CONEATT_ARM_CPU)
    set(CONEATT_ARM_CPU cortex-m4f)
endif()
set(CONEATT_ARM_CPU ${CONEATT_ARM_CPU} CACHE STRING "cortex-m4f, cortex-m7, cortex-m3 or cortex-m0plus")
if(CONEATT_ARM_CPU STREQUAL "cortex-m4f")
    set(_arch "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
elseif(CONEATT_ARM_CPU STREQUAL "cortex-m7")
    set(_arch "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
elseif(CONEATT_ARM_CPU STREQUAL "cortex-m3")
    set(_arch "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
elseif(CONEATT_ARM_CPU STREQUAL "cortex-m0plus")
    set(_arch "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
else()
    message(FATAL_ERROR "CONEATT_ARM_CPU '${CONEATT_ARM_CPU}': use cortex-m4f, cortex-m7, cortex-m3 or cortex-m0plus")
endif()
set(CMAKE_C_FLAGS_INIT "${_arch} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${_arch}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_arch} --specs=nano.specs -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
