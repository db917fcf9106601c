/**
 * @file coneatt_version.h
 * @brief The version of the coneatt library: the one place that defines it.
 *
 * Semantic versioning: MAJOR changes break the API or the state layout, MINOR adds to it, PATCH
 * fixes without changing it. The CMake package, the pkg-config file, the PlatformIO manifest and
 * the CAN Status frame all take their version from these three macros (tests check that they
 * agree). CHANGELOG.md (repository top) says what changed in each version.
 */
#ifndef CONEATT_VERSION_H
#define CONEATT_VERSION_H

#include <stdint.h>

/** Major version: incompatible API or state-layout changes. */
#define CONEATT_VERSION_MAJOR 0
/** Minor version: backwards-compatible additions. */
#define CONEATT_VERSION_MINOR 2
/** Patch version: backwards-compatible fixes. */
#define CONEATT_VERSION_PATCH 0

/** The version as text, "MAJOR.MINOR.PATCH" (tests check it against the three numbers above). */
#define CONEATT_VERSION_STRING "0.2.0"

/** The version as one number, 0x00MMmmpp (major, minor, patch: one byte each). */
#define CONEATT_VERSION                                                                            \
    ((((uint32_t)CONEATT_VERSION_MAJOR) << 16u) | (((uint32_t)CONEATT_VERSION_MINOR) << 8u) |      \
     ((uint32_t)CONEATT_VERSION_PATCH))

#endif /* CONEATT_VERSION_H */
