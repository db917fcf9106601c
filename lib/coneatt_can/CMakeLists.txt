# lib/coneatt_can as a CMake target: the coneatt CAN frame codec and AUTOSAR E2E Profile 5.
#     add_subdirectory(path/to/lib/coneatt_can)
#     target_link_libraries(my_app PRIVATE coneatt::coneatt_can)
# It depends on the HAL's frame type (hal/include/hal_can.h) and nothing else; the DBC that
# describes the frames is lib/coneatt_can/coneatt.dbc. The source list is the one
# lib/coneatt_can/module.mk compiles (tests/py/test_consumer.py checks it).
cmake_minimum_required(VERSION 3.13)

include("${CMAKE_CURRENT_LIST_DIR}/../coneatt/cmake/coneatt_version.cmake")
coneatt_read_version(_coneatt_version)
project(coneatt_can VERSION ${_coneatt_version} LANGUAGES C)

set(CONEATT_CAN_SOURCES src/protocol.c src/protocol_telemetry.c src/protocol_command.c
    src/protocol_classic.c src/protocol_units.c src/protocol_robust.c src/e2e_p05.c)
add_library(coneatt_can STATIC ${CONEATT_CAN_SOURCES})
add_library(coneatt::coneatt_can ALIAS coneatt_can)
target_include_directories(coneatt_can PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/../../hal/include>
    $<INSTALL_INTERFACE:include>)
set_target_properties(coneatt_can PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                             VERSION ${PROJECT_VERSION})
target_compile_options(coneatt_can PRIVATE -ffp-contract=off)
target_link_libraries(coneatt_can PUBLIC m)
