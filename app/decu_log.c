/* DECU console log (see decu_log.h). */
#include "decu_log.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static decu_log_level_t g_level = DECU_LOG_INFO;
#define DECU_LOG_BUF_LEN 512u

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
    const unsigned n_levels = (unsigned)(sizeof(k_level_names) / sizeof(k_level_names[0]));
    for (unsigned i = 0u; i < n_levels; i++) {
        if (strcmp(s, k_level_names[i]) == 0) {
            *level = (decu_log_level_t)i;
            return 0;
        }
    }
    return -1;
}

void decu_log(decu_log_level_t level, const char *fmt, ...)
{
    static char g_buf[DECU_LOG_BUF_LEN]; /* static: no stack burst, no heap */
    if (level > g_level) {
        return;
    }
    int n = snprintf(g_buf, DECU_LOG_BUF_LEN, "decu: %s: ", k_level_names[level]);
    if (n < 0) {
        return;
    }
    size_t len = (size_t)n;
    va_list ap;
    va_start(ap, fmt);
    int m = vsnprintf(&g_buf[len], (DECU_LOG_BUF_LEN - len) - 1u, fmt, ap);
    va_end(ap);
    if (m > 0) {
        len += (size_t)m;
    }
    if (len > (DECU_LOG_BUF_LEN - 2u)) {
        len = DECU_LOG_BUF_LEN - 2u;
    }
    g_buf[len] = '\n';
    len++;
    /* Best effort: a console write that fails has nowhere to be reported. */
    ssize_t w = write(STDERR_FILENO, g_buf, len);
    (void)w;
}

void decu_console(int fd, const char *fmt, ...)
{
    static char buf[DECU_CONSOLE_MAX];
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(buf, DECU_CONSOLE_MAX, fmt, ap);
    va_end(ap);
    if (n <= 0) {
        return;
    }
    size_t len = (size_t)n;
    if (len >= DECU_CONSOLE_MAX) {
        len = DECU_CONSOLE_MAX - 1u;
    }
    const ssize_t w = write(fd, buf, len);
    (void)w; /* a console write that fails has nowhere to be reported */
}
