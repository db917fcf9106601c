/*
 * pysim.h — the host simulator's sample stream (host_sim: truth + gyro error model) for Python:
 * the same samples and truth `coneatt-sim` uses for the same flags, so Python code can feed them
 * to the binding and compare. Flags are parsed by host_sim's own SimParseArgs.
 */
#ifndef CONEATT_PYSIM_H
#define CONEATT_PYSIM_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    uint64_t count; /* samples of the run */
    double rateHz;
    int32_t correction;       /* ConeattCorrection */
    int32_t precision;        /* 0 f32, 1 f64 */
    double initial[3];        /* library initial precession, nutation, spin (rad) and */
    double referenceNutation; /* reference nutation, as coneatt-sim sets them */
} CpySimInfo;

/* Parses argv (argv[0] = program name) like coneatt-sim; 0, or -1 with a message in err. */
int32_t CpySimInfoFromArgs(int32_t argc, char **argv, CpySimInfo *info, char *err, size_t errLen);

/* Writes the n = info.count samples: measured rates (n×3, rad/s, double and the float copy),
 * and the truth at each sample: time (s), precession and spin as whole turns + fraction, nutation
 * (rad). Returns 0, or -1 with a message. */
int32_t CpySimSamples(int32_t argc, char **argv, uint64_t n, double *rates64, float *rates32,
                      double *tS, int64_t *precessionTurns, double *precessionFrac,
                      double *nutationRad, int64_t *spinTurns, double *spinFrac, char *err,
                      size_t errLen);

/* coneatt-sim's frame-independent errors (host_sim/attitude.h) of m attitudes against the truth
 * at their sample times: estimate as the library's wrapped parts (precession, spin: angle +
 * angleLow, rad) and nutation; truth as turns + fraction (precession, spin) and nutation (rad).
 * The estimate's DCM is built from its wrapped angles and the truth's by TruthDcm, as host_sim/run.c
 * does; the roll (twist) is continued from row to row starting at 0 for row 0 (pass the initial
 * attitude first, as coneatt-sim scores it). Writes the attitude error angle (deg, [0, 180]) and
 * the continued roll error (deg). Returns 0, or -1 for a NULL pointer. */
int32_t CpyAttitudeErrors(uint64_t m, const double *estPrecessionRad, const double *estNutationRad,
                          const double *estSpinRad, const int64_t *truePrecessionTurns,
                          const double *truePrecessionFrac, const double *trueNutationRad,
                          const int64_t *trueSpinTurns, const double *trueSpinFrac,
                          double *attitudeErrDeg, double *rollErrDeg);

#endif /* CONEATT_PYSIM_H */
