/*
 * hal_gyro.h — one triaxial gyro (body rates, rad/s).
 *
 * Body axes: x = longitudinal (spin) axis, y and z radial, right-handed, as in coneatt.h.
 *
 * Ports: hal/linux (host "bus gyro": samples decoded from gyro frames on a CAN channel),
 * hal/blank (never has data), hal/stm32g4 (longitudinal ADXRS649 analog gyro on the ADC +
 * BMI088 radial gyro on SPI, sampled on a timer; the sequence number counts sampling instants, so
 * a missed conversion shows up as a sequence gap).
 *
 * The HAL delivers samples in arrival order with their sequence numbers and does NOT repair gaps,
 * duplicates or reordering: the firmware detects and handles those (firmware/app.c).
 *
 * CMock-friendly on purpose: plain C99 types, no function-like macros, no variadics, every function
 * returns a status, every parameter named.
 */
#ifndef HAL_GYRO_H
#define HAL_GYRO_H

#include <stdint.h>

/* Axis bits of HalGyroSample.saturatedMask. */
#define HAL_GYRO_AXIS_X 0x01u
#define HAL_GYRO_AXIS_Y 0x02u
#define HAL_GYRO_AXIS_Z 0x04u

typedef enum {
    HAL_GYRO_OK = 0, /* a new sample: see its quality */
    HAL_GYRO_ERR_NULL_POINTER = 1,
    HAL_GYRO_NO_DATA = 2,   /* no new sample within the timeout */
    HAL_GYRO_ERR_PARAM = 3, /* bad settings */
    HAL_GYRO_ERR_NOT_INITIALISED = 4,
    HAL_GYRO_ERR_TRANSPORT = 5 /* the link to the sensor failed (SPI error, CAN channel
                                          * could not be opened or read) */
} HalGyroStatus;

/* Human-readable name of a status (static string, never NULL; hal/common/hal_status.c). */
const char *HalGyroStatusName(HalGyroStatus status);

/* What a delivered sample is worth (a field of the sample, not a read status). */
typedef enum {
    HAL_GYRO_QUALITY_OK = 0,        /* valid */
    HAL_GYRO_QUALITY_SATURATED = 1, /* at least one axis clipped at full scale (see
                                          * saturatedMask); the values are the clipped ones */
    HAL_GYRO_QUALITY_FAULT = 2      /* the sensor flagged this sample invalid (self-test,
                                          * PLL, ...); sequence and timestamp are valid, rates not */
} HalGyroQuality;

typedef struct {
    float sampleRateHz;   /* nominal output data rate fs (Hz), > 0 */
    float fullScaleRadps; /* measuring range ±fullScale (rad/s), > 0 */
} HalGyroSettings;        /* portable settings only: a port's own (the host bus
                                          * gyro's interface and channel) are in its header */

/* Defaults (hal/common/hal_settings.c, one definition for every port): fs = 1000 Hz, full scale
 * 1745.33 rad/s (100,000 °/s). */
extern const HalGyroSettings halGyroSettingsDefault;

typedef struct {
    float xRadps;          /* rate about x, longitudinal (rad/s) */
    float yRadps;          /* rate about y, radial (rad/s) */
    float zRadps;          /* rate about z, radial (rad/s) */
    uint64_t timestampUs;  /* sampling instant on the HAL clock (µs) */
    uint32_t sequence;     /* +1 per sampling instant, wraps at 2^32 */
    uint8_t saturatedMask; /* HAL_GYRO_AXIS_* of clipped axes */
    HalGyroQuality quality;
} HalGyroSample;

/* Link/transport diagnostics, cumulative since HalGyroInitialise. */
typedef struct {
    uint32_t samples;         /* samples delivered (any status) */
    uint32_t transportFrames; /* frames/transfers received from the sensor link */
    uint32_t integrityErrors; /* frames/transfers with a bad CRC: dropped */
    uint32_t lengthErrors;    /* frames with a wrong length or malformed content */
    uint32_t counterErrors;   /* E2E alive-counter jumps or repeats seen */
    uint32_t overruns;        /* samples/frames lost inside the HAL or its queues */
} HalGyroDiagnostics;

HalGyroStatus HalGyroInitialise(const HalGyroSettings *settings);

/* Reads the next sample, waiting up to timeoutMs (ms; 0 = do not wait). On HAL_GYRO_OK,
 * *sample is filled (its quality says whether it is valid); otherwise it is untouched. */
HalGyroStatus HalGyroRead(HalGyroSample *sample, uint32_t timeoutMs);

HalGyroStatus HalGyroGetDiagnostics(HalGyroDiagnostics *diagnostics);

#endif /* HAL_GYRO_H */
