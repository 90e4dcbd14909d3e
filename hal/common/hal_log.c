/* HAL diagnostics to stderr: formatted into a static buffer and written with
 * one write(2), so a diagnostic costs a bounded, small stack (stdio on the
 * unbuffered stderr stream costs kilobytes) and never allocates. */
#include "hal_log.h"

#include <stdarg.h>
#include <stdio.h>
#include <unistd.h>

#define HAL_LOG_LINE_MAX 256u

void hal_log(const char *fmt, ...)
{
    static char line[HAL_LOG_LINE_MAX];
    static const char prefix[] = "hal: ";
    const size_t plen = sizeof(prefix) - 1u;
    size_t len = plen;
    (void)snprintf(line, HAL_LOG_LINE_MAX, "%s", prefix);
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(&line[plen], (HAL_LOG_LINE_MAX - plen) - 1u, fmt, ap);
    va_end(ap);
    if (n > 0) {
        len += (size_t)n;
    }
    if (len > (HAL_LOG_LINE_MAX - 2u)) {
        len = HAL_LOG_LINE_MAX - 2u;
    }
    line[len] = '\n';
    len++;
    const ssize_t w = write(STDERR_FILENO, line, len);
    (void)w; /* nowhere to report a failed diagnostic */
}
