"""cffi (API mode) builder of coneatt._coneatt: the library sources, the binding's C loop
(csrc/pyloop.c, which drives the firmware's gap policy firmware/sample_sequencer.c) and host_sim's
sample stream (csrc/pysim.c), compiled into one extension with
the project's floating-point flags (-O2 -ffp-contract=off), so results equal the C
programs' bit for bit.

Run by setuptools (setup.py: cffi_modules) when `make python` installs the package. `make
python` copies the package to build/python/pkg and the folders of the C sources into its cdeps/
(setuptools takes only relative paths), and names them in two environment variables (from the
make fragments, so the list follows the tree):
    CONEATT_PY_SOURCES   library + firmware/sample_sequencer.c + host_sim C sources, space
                         separated, relative to cdeps/
    CONEATT_PY_INCLUDES  include directories, space separated, relative to cdeps/
    CONEATT_PY_CFLAGS    the library's own extra compile flags (lib/coneatt's CONEATT_CFLAGS)
The -std=gnu99 instead of the project's c99 is for cffi's generated wrapper; it changes no
floating-point semantics (the bit-equality test with coneatt-sim checks it).
"""
import os

from cffi import FFI


TWIN_CDEF = """
typedef struct { REAL x; REAL y; REAL z; } ConeattVector3_SFX;
typedef struct { REAL precession; REAL nutation; REAL spin; } ConeattCone_SFX;
typedef struct {
    REAL sampleRateHz;
    ConeattCone_SFX initial;
    ConeattCorrection correction;
    REAL referenceNutationRad;
    REAL nutationLimitRad;
    REAL minRadialRateRadps;
    REAL maxRateRadps;
    ...;  /* the rest (the robust mode's settings) laid out by the C compiler */
} ConeattSettings_SFX;
extern const ConeattSettings_SFX coneattSettingsDefault_SFX;
typedef struct { int32_t revolutions; REAL angle; REAL angleLow; } ConeattAngle_SFX;
typedef struct {
    uint32_t sampleIndex;
    ConeattAngle_SFX precession;
    REAL nutation;
    ConeattAngle_SFX spin;
} ConeattAttitude_SFX;
typedef struct { ...; } ConeattState_SFX;
typedef struct { ...; } ConeattRobustState_SFX;
ConeattStatus ConeattInitialise_SFX(ConeattState_SFX *state, const ConeattSettings_SFX *settings);
ConeattStatus ConeattInitialiseRobust_SFX(ConeattState_SFX *state, ConeattRobustState_SFX *robust,
                                          const ConeattSettings_SFX *settings);
ConeattStatus ConeattUpdate_SFX(ConeattState_SFX *state, const ConeattVector3_SFX *rates);
ConeattStatus ConeattGetAttitude_SFX(const ConeattState_SFX *state, ConeattAttitude_SFX *attitude);
ConeattStatus ConeattGetRollCorrection_SFX(const ConeattState_SFX *state,
                                           ConeattAngle_SFX *correction, uint32_t *skippedSteps);
ConeattStatus ConeattBodyRatesFromCone_SFX(const ConeattCone_SFX *angles,
                                           const ConeattCone_SFX *coneRates,
                                           ConeattVector3_SFX *bodyRates);
ConeattStatus ConeattConeRatesFromBody_SFX(const ConeattCone_SFX *angles,
                                           const ConeattVector3_SFX *bodyRates,
                                           REAL sinNutationLimit, ConeattCone_SFX *coneRates);
double ConeattAngleToDouble_SFX(const ConeattAngle_SFX *angle);
ConeattStatus CpyRun_SFX(ConeattState_SFX *st, CpySequencer *sq, const REAL *rates,
                         const uint32_t *sequence, uint32_t firstImplicit, uint64_t n,
                         int32_t stopOnError, const CpyOutputs *out, CpyCounters *counters);
"""

CDEF = """
typedef enum {
    CONEATT_OK = 0, CONEATT_ERR_NULL_POINTER = 1, CONEATT_ERR_NOT_INITIALISED = 2,
    CONEATT_ERR_INVALID_SETTINGS = 3, CONEATT_ERR_NON_FINITE_INPUT = 4,
    CONEATT_ERR_SINGULAR_NUTATION = 5, CONEATT_ERR_INPUT_RANGE = 6, ...
} ConeattStatus;
typedef enum {
    CONEATT_CORRECTION_NONE = 0, CONEATT_CORRECTION_PAPER = 1, CONEATT_CORRECTION_ROBUST = 2, ...
} ConeattCorrection;
const char *ConeattStatusName(ConeattStatus status);

#define CPY_FLAG_FILLED ...
#define CPY_FLAG_LARGE_GAP ...
#define CPY_FLAG_DUPLICATE ...
#define CPY_FLAG_OUT_OF_ORDER ...
#define CPY_FLAG_RESYNC ...
#define CPY_FLAG_REJECTED ...
#define CPY_FLAG_FILL_FAILED ...
#define CPY_STATUS_DROPPED ...
typedef struct {
    uint64_t rows; uint64_t fed; uint64_t filled; uint64_t lost; uint64_t rejected;
    uint64_t duplicates; uint64_t outOfOrder; uint64_t largeGaps; uint64_t resyncs;
} CpyCounters;
typedef struct {
    uint64_t accepted;
    ...;  /* the firmware's Sequencer (firmware/sample_sequencer.h) and the double last rates */
} CpySequencer;
typedef struct {
    uint32_t *index; double *precession; double *nutation; double *spin;
    int32_t *precessionRev; double *precessionRad; int32_t *spinRev; double *spinRad;
    int8_t *status; uint8_t *flags; uint64_t *fedAfter;
} CpyOutputs;
void CpySequencerInitialise(CpySequencer *sq, uint32_t maxGapFill, uint32_t resyncAfter);
"""

CDEF_Q31 = """
typedef struct { int32_t x; int32_t y; int32_t z; } ConeattVector3_q31;
typedef struct { ...; } ConeattSettings_q31;
typedef struct { int32_t revolutions; uint32_t angle; uint16_t angleLow; } ConeattAngle_q31;
typedef struct {
    uint32_t sampleIndex;
    ConeattAngle_q31 precession;
    uint32_t nutation;
    ConeattAngle_q31 spin;
} ConeattAttitude_q31;
typedef struct { ...; } ConeattState_q31;
ConeattStatus ConeattInitialise_q31(ConeattState_q31 *state, const ConeattSettings_q31 *settings);
ConeattStatus ConeattUpdate_q31(ConeattState_q31 *state, const ConeattVector3_q31 *rates);
ConeattStatus ConeattGetAttitude_q31(const ConeattState_q31 *state, ConeattAttitude_q31 *attitude);
ConeattStatus ConeattGetRollCorrection_q31(const ConeattState_q31 *state,
                                           ConeattAngle_q31 *correction, uint32_t *skippedSteps);
int32_t ConeattQ31RateFromRadps(double radps);
double ConeattQ31AngleToRad(uint32_t angle);
double ConeattQ31AngleTotalRad(const ConeattAngle_q31 *angle);
ConeattStatus ConeattQ31SettingsFromF64(const ConeattSettings_f64 *in, ConeattSettings_q31 *out);
ConeattStatus CpyRun_q31(ConeattState_q31 *st, CpySequencer *sq, const double *rates,
                         const uint32_t *sequence, uint32_t firstImplicit, uint64_t n,
                         int32_t stopOnError, const CpyOutputs *out, CpyCounters *counters);
"""

CDEF_AFTER = """
uint64_t CpyBareLoop_f32(ConeattState_f32 *st, const float *rates, uint64_t n,
                         const CpyOutputs *out);

typedef struct {
    uint64_t count; double rateHz; int32_t correction; int32_t precision;
    double initial[3]; double referenceNutation;
} CpySimInfo;
int32_t CpySimInfoFromArgs(int32_t argc, char **argv, CpySimInfo *info, char *err, size_t errLen);
int32_t CpySimSamples(int32_t argc, char **argv, uint64_t n, double *rates64, float *rates32,
                      double *tS, int64_t *precessionTurns, double *precessionFrac,
                      double *nutationRad, int64_t *spinTurns, double *spinFrac, char *err,
                      size_t errLen);
int32_t CpyAttitudeErrors(uint64_t m, const double *estPrecessionRad, const double *estNutationRad,
                          const double *estSpinRad, const int64_t *truePrecessionTurns,
                          const double *truePrecessionFrac, const double *trueNutationRad,
                          const int64_t *trueSpinTurns, const double *trueSpinFrac,
                          double *attitudeErrDeg, double *rollErrDeg);
"""


def _twin(real, sfx):
    return TWIN_CDEF.replace("REAL", real).replace("SFX", sfx)


def _split_env(name):
    value = os.environ.get(name, "").split()
    if not value:
        raise SystemExit("coneatt/_build.py: %s is not set: build the package with `make python`"
                         % name)
    return value


def make_builder():
    sources = ["cdeps/" + s for s in _split_env("CONEATT_PY_SOURCES")]
    includes = ["cdeps/" + s for s in _split_env("CONEATT_PY_INCLUDES")]
    for path in sources + includes:
        if not os.path.exists(path):
            raise SystemExit("coneatt/_build.py: %s missing: build with `make python`" % path)
    ffi = FFI()
    # enums and the loop's structs, then both twins (types, library API, loop), then the rest
    ffi.cdef(CDEF + _twin("float", "f32") + _twin("double", "f64") + CDEF_Q31 + CDEF_AFTER)
    ffi.set_source(
        "coneatt._coneatt",
        '#include "coneatt.h"\n#include "pyloop.h"\n#include "pysim.h"\n',
        sources=sources + ["coneatt/csrc/pyloop.c", "coneatt/csrc/pysim.c"],
        include_dirs=includes + ["coneatt/csrc"],
        define_macros=[("CONEATT_ENABLE_F64", None)],
        # the project's floating-point flags: no contraction, so no fused multiply-adds
        extra_compile_args=["-std=gnu99", "-O2", "-ffp-contract=off"] +
        os.environ.get("CONEATT_PY_CFLAGS", "").split(),
        libraries=["m"])
    return ffi


if __name__ == "__main__":
    make_builder().compile(verbose=True)
