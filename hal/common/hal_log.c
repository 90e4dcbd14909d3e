/* HAL diagnostics to stderr. */
#include "hal_log.h"

#include <stdarg.h>
#include <stdio.h>

void hal_log(const char *fmt, ...)
{
    char line[256];
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(line, sizeof(line), fmt, ap);
    va_end(ap);
    (void)fprintf(stderr, "hal: %s\n", line);
}
