/* DECU console log: levelled messages to stderr, formatted into a static
 * buffer (no heap, no stdio buffering).  Used at init, at exit and for rare
 * events; the cyclic path logs only through rate-limited event reports. */
#ifndef DECU_LOG_H
#define DECU_LOG_H

typedef enum {
    DECU_LOG_ERROR = 0,
    DECU_LOG_WARN = 1,
    DECU_LOG_INFO = 2,
    DECU_LOG_DEBUG = 3
} decu_log_level_t;

void decu_log_set_level(decu_log_level_t level);
decu_log_level_t decu_log_get_level(void);
/* Parse "error|warn|info|debug" -> 0 and *level, else -1. */
int decu_log_parse_level(const char *s, decu_log_level_t *level);
void decu_log(decu_log_level_t level, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Plain console text (command line, --help, --version) to file descriptor
 * FD (1 or 2), formatted into a static buffer of DECU_CONSOLE_MAX bytes and
 * written with write(2): bounded stack, no stdio. */
#define DECU_CONSOLE_MAX 2048u
void decu_console(int fd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#endif /* DECU_LOG_H */
