/*
 * fuzz_frametool.c — harness `frametool`: the line parser of build/host/coneatt-frametool
 * (firmware/frametool_main.c: tokenizer, "encode KIND COUNTER NAME=VALUE ...", "decode ID FD HEX"
 * with its hex parser). The program's source is compiled into this harness with its main renamed
 * and stdin/stdout/printf pointed at memory streams: the input is the program's stdin, its answers
 * go to a scratch stream. Checked: no crash, no sanitizer report, exit status 0 or 1, and one
 * answer line ("ok ..." or "err ...") per non-empty command line.
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "fuzz_harnesses.h"

static FILE *fuzzIn;
static FILE *fuzzOut;

int FrametoolMain(int argc, char **argv);

#undef stdin
#undef stdout
#define stdin       fuzzIn
#define stdout      fuzzOut
#define printf(...) fprintf(fuzzOut, __VA_ARGS__)
#define main        FrametoolMain
#include "frametool_main.c"
#undef main
#undef printf
#undef stdin
#undef stdout

#define MAX_INPUT 65536u

/* Lines the program answers: at least one token that is not all separators. */
static unsigned long CommandLines(const char *text, size_t n)
{
    unsigned long lines = 0u;
    size_t i = 0u;
    while (i < n) {
        int hasToken = 0;
        while ((i < n) && (text[i] != '\n')) {
            const char c = text[i];
            if ((c != ' ') && (c != '\t') && (c != '\r') && (c != '\0')) {
                hasToken = 1;
            }
            i++;
        }
        i++;
        if (hasToken != 0) {
            lines++;
        }
    }
    return lines;
}

int FuzzOne_frametool(const uint8_t *data, size_t size)
{
    static char *args[2] = { "coneatt-frametool", NULL };
    char *answers = NULL;
    size_t answersLen = 0u;
    unsigned long okErr = 0u;
    size_t i;
    int rc;
    if ((size == 0u) || (size > MAX_INPUT)) {
        return 0;
    }
    fuzzIn = fmemopen((void *)(uintptr_t)data, size, "r");
    fuzzOut = open_memstream(&answers, &answersLen);
    FUZZ_CHECK((fuzzIn != NULL) && (fuzzOut != NULL));
    rc = FrametoolMain(1, args);
    FUZZ_CHECK((rc == 0) || (rc == 1));
    (void)fclose(fuzzIn);
    (void)fclose(fuzzOut);
    for (i = 0u; i < answersLen; ++i) {
        if (((i == 0u) || (answers[i - 1u] == '\n')) &&
            ((strncmp(&answers[i], "ok ", 3u) == 0) || (strncmp(&answers[i], "err ", 4u) == 0))) {
            okErr++;
        }
    }
    /* lines longer than the program's buffer are split by fgets, and NUL bytes cut a line short,
     * so only check the count when neither happens */
    if ((memchr(data, '\0', size) == NULL) && (size < LINE_MAX_CHARS)) {
        FUZZ_CHECK(okErr == CommandLines((const char *)data, size));
    }
    free(answers);
    return 0;
}
