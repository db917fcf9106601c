# A consumer project that takes coneatt as a dependency, the way a firmware team would. Two modes:
#   -DCONEATT_FROM=subdir   (default) add_subdirectory(lib/coneatt) from this repository
#   -DCONEATT_FROM=package  find_package(coneatt CONFIG) from an install prefix (CMAKE_PREFIX_PATH)
# Cross-compiled with lib/coneatt/cmake/arm-none-eabi.cmake (CONEATT_ARM_CPU=cortex-m4f), it links
# the QEMU mps2-an386 board support of hal/mps2_an386 (startup, semihosting) so the image runs
# under qemu-system-arm -M mps2-an386.
cmake_minimum_required(VERSION 3.13)
project(coneatt_consumer C)

set(CONEATT_FROM subdir CACHE STRING "subdir or package")
get_filename_component(REPO_ROOT "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
if(CONEATT_FROM STREQUAL "package")
    find_package(coneatt 0.2 REQUIRED CONFIG)
else()
    add_subdirectory("${REPO_ROOT}/lib/coneatt" coneatt)
    add_subdirectory("${REPO_ROOT}/lib/coneatt_can" coneatt_can)
endif()

# The float consumer (main.c) everywhere but on a soft-float Cortex-M0+, where only the q31 twin
# belongs; the q31 consumer (main_q31.c) where the library was configured with CONEATT_ENABLE_Q31.
set(CONSUMER_FLOAT ON)
if(CMAKE_CROSSCOMPILING AND CONEATT_ARM_CPU STREQUAL "cortex-m0plus")
    set(CONSUMER_FLOAT OFF)
endif()

if(CONSUMER_FLOAT)
add_executable(consumer main.c)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror -pedantic -ffp-contract=off)
target_link_libraries(consumer PRIVATE coneatt::coneatt coneatt::coneatt_can)
endif()

if(CONEATT_ENABLE_Q31)
    add_executable(consumer_q31 main_q31.c)
    set_target_properties(consumer_q31 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(consumer_q31 PRIVATE -Wall -Wextra -Werror -pedantic)
    target_link_libraries(consumer_q31 PRIVATE coneatt::coneatt)
    if(CMAKE_CROSSCOMPILING)
        # QEMU microbit (Cortex-M0): the q31 test images' board support (tests/q31)
        target_sources(consumer_q31 PRIVATE "${REPO_ROOT}/tests/q31/microbit_startup.c")
        target_include_directories(consumer_q31 PRIVATE "${REPO_ROOT}/tests/bench/boards")
        target_compile_definitions(consumer_q31 PRIVATE CONSUMER_BARE_METAL)
        target_link_options(consumer_q31 PRIVATE -nostartfiles -T "${REPO_ROOT}/tests/q31/microbit.ld")
        target_link_libraries(consumer_q31 PRIVATE c gcc)
        set_target_properties(consumer_q31 PROPERTIES SUFFIX ".elf")
    endif()
endif()

if(CMAKE_CROSSCOMPILING AND CONSUMER_FLOAT)
    set(BOARD "${REPO_ROOT}/hal/mps2_an386")
    target_sources(consumer PRIVATE "${BOARD}/startup.c" "${BOARD}/syscalls.c" "${BOARD}/semihost.c")
    target_include_directories(consumer PRIVATE "${BOARD}")
    # newlib-nano formats floats only when asked (-u _printf_float); our own startup code.
    target_link_options(consumer PRIVATE -nostartfiles -T "${BOARD}/mps2_an386.ld" -u _printf_float)
    target_link_libraries(consumer PRIVATE c gcc)
    set_target_properties(consumer PROPERTIES SUFFIX ".elf")
endif()
