/*
 * footprint_lib.c — the smallest image that uses lib/coneatt the way firmware does: Initialise,
 * Update, GetAttitude, GetRollCorrection on a static state. Linked with -ffunction-sections and
 * --gc-sections; its size minus footprint_empty.c's is the library's footprint (code, constants,
 * the libm/libgcc routines it pulls in, and its state in .bss).
 * Inputs and outputs go through volatiles so nothing is optimised away.
 */
#include "coneatt.h"

static ConeattState_f32 footprintState;
volatile float footprintIn[3];
volatile float footprintOut[3];
volatile uint32_t footprintStatus;

int main(void)
{
    ConeattSettings_f32 cfg = coneattSettingsDefault_f32;
    ConeattAttitude_f32 att;
    ConeattAngle_f32 corr;
    ConeattVector3_f32 w;
    uint32_t skipped = 0u;
    uint32_t i;
    uint32_t status = (uint32_t)ConeattInitialise_f32(&footprintState, &cfg);
    for (i = 0u; i < 3u; i++) {
        w.x = footprintIn[0];
        w.y = footprintIn[1];
        w.z = footprintIn[2];
        status |= (uint32_t)ConeattUpdate_f32(&footprintState, &w);
    }
    status |= (uint32_t)ConeattGetAttitude_f32(&footprintState, &att);
    status |= (uint32_t)ConeattGetRollCorrection_f32(&footprintState, &corr, &skipped);
    footprintOut[0] = att.precession.angle;
    footprintOut[1] = att.nutation;
    footprintOut[2] = att.spin.angle + corr.angle;
    footprintStatus = status + skipped;
    return 0;
}
