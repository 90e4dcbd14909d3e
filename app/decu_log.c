/* DECU console log (see decu_log.h). */
#include "decu_log.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static decu_log_level_t g_level = DECU_LOG_INFO;
static char g_buf[512];

static const char *const k_level_names[] = {"error", "warn", "info", "debug"};

void decu_log_set_level(decu_log_level_t level)
{
    g_level = level;
}

decu_log_level_t decu_log_get_level(void)
{
    return g_level;
}

int decu_log_parse_level(const char *s, decu_log_level_t *level)
{
    for (unsigned i = 0u; i < (sizeof k_level_names / sizeof k_level_names[0]); i++) {
        if (strcmp(s, k_level_names[i]) == 0) {
            *level = (decu_log_level_t)i;
            return 0;
        }
    }
    return -1;
}

void decu_log(decu_log_level_t level, const char *fmt, ...)
{
    if (level > g_level) {
        return;
    }
    int n = snprintf(g_buf, sizeof g_buf, "decu: %s: ", k_level_names[level]);
    if (n < 0) {
        return;
    }
    size_t len = (size_t)n;
    va_list ap;
    va_start(ap, fmt);
    int m = vsnprintf(g_buf + len, sizeof g_buf - len - 1u, fmt, ap);
    va_end(ap);
    if (m > 0) {
        len += (size_t)m;
    }
    if (len > (sizeof g_buf - 2u)) {
        len = sizeof g_buf - 2u;
    }
    g_buf[len] = '\n';
    len++;
    /* Best effort: a console write that fails has nowhere to be reported. */
    ssize_t w = write(STDERR_FILENO, g_buf, len);
    (void)w;
}
