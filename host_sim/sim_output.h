/*
 * sim_output.h — coneatt-sim's output files (host_sim/sim_output.c): each written atomically
 * (a temporary file beside the target, renamed over it only when complete), and the JSON
 * report. Host program only; sim_main.c is the program.
 */
#ifndef SIM_OUTPUT_H
#define SIM_OUTPUT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "scenario.h"

#define PROG     "coneatt-sim"
#define PATH_LEN 1024u

/* One output written atomically: FILE on a temporary file beside the target. */
typedef struct {
    const char *path;
    char tmp[PATH_LEN + 64u];
    FILE *f;
} OutFile;

/* 1 when paths a and b name the same file (or the same not-yet-existing name), else 0. */
int sameTarget(const char *a, const char *b);
/* Checks path (refused if it exists and force is 0) and opens its temporary file: 0, or -1
 * with one line in err naming flag. */
int outOpen(OutFile *o, const char *flag, const char *path, uint32_t force, char *err,
            size_t errLen);
/* Closes and removes the temporary file (the target is left as it was). */
void outAbort(OutFile *o);
/* Flushes, syncs and renames the temporary file over the target: 0, or -1 with err. */
int outCommit(OutFile *o, uint32_t force, char *err, size_t errLen);

/* Library calls of the run that returned anything but CONEATT_OK. */
uint64_t nonOkCount(const SimResult *r);
/* The JSON report of a run (keys documented in README and tools/score). */
void writeJson(FILE *f, const SimConfig *cfg, const SimResult *r, SimStatus runStatus);

#endif /* SIM_OUTPUT_H */
