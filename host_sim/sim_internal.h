/*
 * sim_internal.h — constants and helpers shared by the host_sim scenario files (presets.c,
 * sim_config.c, flags.c, stream.c, run.c). Not a public interface: programs include scenario.h.
 */
#ifndef SIM_INTERNAL_H
#define SIM_INTERNAL_H

#include "scenario.h"

#define SIM_RAD_TO_DEG (180.0 / 3.14159265358979323846)
#define SIM_TWO_PI     6.28318530717958647692

/* Frame rate range (°/s) and the largest run (the library counts samples in uint32). */
#define SIM_MAX_RATE_DPS                                                                           \
    114000.0 /* the library takes 2000 rad/s = 114,592 deg/s, GyroFd frames 134,217 */
#define SIM_MAX_SAMPLES      2000000000u
#define SIM_MIN_NUTATION_DEG 0.1
#define SIM_MAX_NUTATION_DEG 90.0

/* Copies src into a SIM_NAME_LEN buffer, truncated and terminated. */
void SimCopyName(char *dst, const char *src);

/* The gyro model's settings of a run: the per-axis scale, bias, range and misalignment, the noise,
 * quantisation, bias walk and bandwidth of *cfg. */
void SimGyroConfigFrom(const SimConfig *cfg, GyroModelConfig *gc);

#endif /* SIM_INTERNAL_H */
