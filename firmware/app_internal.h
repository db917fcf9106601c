/*
 * app_internal.h — what the parts of the firmware app share (app.c, app_publish.c,
 * app_commands.c). Not a public header: programs use app.h.
 */
#ifndef APP_INTERNAL_H
#define APP_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include "app.h"

#define APP_GUARD         0x41505031u /* "APP1" */
#define APP_SLOT_ATTITUDE 0u          /* App.pending[] slots */
#define APP_SLOT_STATUS   1u
#define APP_SLOT_ROBUST   2u

/* app.c: saturating counters, settings, the library */
void AppInc(uint32_t *counter);
void AppAdd(uint32_t *counter, uint32_t amount);
uint32_t AppSatAdd(uint32_t a, uint32_t b);
bool AppOutputRateValid(uint16_t outputRateHz, uint32_t sampleRateHz);
bool AppSettingsValid(const AppSettings *s);
bool AppStartLibrary(App *app, const AppSettings *s); /* (re)initialise at s's initial cone */
void AppNoteEvent(App *app, uint8_t attitudeFlag);    /* abnormal: health, attitude flags */

/* app_publish.c */
void AppRetryPending(App *app);
ProtocolHealth AppHealth(const App *app);
void AppPublishAttitude(App *app, bool final);
void AppSendStatus(App *app);
bool AppPublishDue(App *app, uint32_t index);

/* app_commands.c */
void AppPollCommands(App *app);

#endif /* APP_INTERNAL_H */
