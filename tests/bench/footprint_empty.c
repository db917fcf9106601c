/*
 * footprint_empty.c — the reference image for the footprint: the same volatile traffic as
 * footprint_lib.c, without the library.
 */
#include <stdint.h>

volatile float footprintIn[3];
volatile float footprintOut[3];
volatile uint32_t footprintStatus;

int main(void)
{
    uint32_t i;
    for (i = 0u; i < 3u; i++) {
        footprintOut[i] = footprintIn[i];
    }
    footprintStatus = 0u;
    return 0;
}
