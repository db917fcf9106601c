/* an386_console.c — the bench console on mps2-an386, through the project's hal/mps2_an386. */
#include "bench_board.h"
#include "semihost.h"

void BenchBoardPuts(const char *text)
{
    SemihostPuts(text);
}
