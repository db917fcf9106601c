# Zephyr build of lib/coneatt (module root: this file's parent folder). The source list is the one
# lib/coneatt/module.mk and lib/coneatt/CMakeLists.txt compile (tests/py/test_consumer.py checks it).
if(CONFIG_CONEATT)
    set(CONEATT_DIR ${CMAKE_CURRENT_LIST_DIR}/..)
    zephyr_library_named(coneatt)
    zephyr_library_sources(
        ${CONEATT_DIR}/src/coneatt_f32.c
        ${CONEATT_DIR}/src/coneatt_common.c)
    if(CONFIG_CONEATT_F64)
        zephyr_library_sources(${CONEATT_DIR}/src/coneatt_f64.c)
        zephyr_compile_definitions(CONEATT_ENABLE_F64)
    endif()
    zephyr_include_directories(${CONEATT_DIR}/include)
    # float32 reproducibility: no multiply-adds fused behind the source's back
    zephyr_library_compile_options(-ffp-contract=off -fno-math-errno)
endif()
