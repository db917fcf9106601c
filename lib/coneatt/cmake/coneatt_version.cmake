# coneatt_read_version(<var>): sets <var> to "MAJOR.MINOR.PATCH" read from coneatt_version.h, the
# one place that defines the version (used by lib/coneatt and lib/coneatt_can before project()).
set(_CONEATT_VERSION_HEADER "${CMAKE_CURRENT_LIST_DIR}/../include/coneatt_version.h")
function(coneatt_read_version var)
    file(STRINGS "${_CONEATT_VERSION_HEADER}" _lines
         REGEX "^#define CONEATT_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
    foreach(_line IN LISTS _lines)
        string(REGEX MATCH "CONEATT_VERSION_(MAJOR|MINOR|PATCH) ([0-9]+)" _m "${_line}")
        set(_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
    endforeach()
    if(NOT DEFINED _MAJOR OR NOT DEFINED _MINOR OR NOT DEFINED _PATCH)
        message(FATAL_ERROR "coneatt: cannot read the version from coneatt_version.h")
    endif()
    set(${var} "${_MAJOR}.${_MINOR}.${_PATCH}" PARENT_SCOPE)
endfunction()
