/* Checked output and strict numbers for the sim_host tools (sim_out.h). */
#include "sim_out.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static const char *g_tool = "sim";

void sim_out_set_tool(const char *tool)
{
    g_tool = tool;
}

int sim_out_open(sim_out_t *o, const char *path)
{
    snprintf(o->path, sizeof o->path, "%s", path);
    o->err = 0;
    o->f = fopen(path, "w");
    if (!o->f) {
        fprintf(stderr, "%s: cannot write %s: %s\n", g_tool, path, strerror(errno));
        return -1;
    }
    return 0;
}

void sim_out_printf(sim_out_t *o, const char *fmt, ...)
{
    va_list ap;
    if (!o->f || o->err) {
        return;
    }
    va_start(ap, fmt);
    int n = vfprintf(o->f, fmt, ap);
    va_end(ap);
    if (n < 0 || ferror(o->f)) {
        o->err = errno ? errno : EIO;
    }
}

/* Flush and close; 0, or -1 with the message when any write failed. */
int sim_out_close(sim_out_t *o)
{
    if (!o->f) {
        return -1;
    }
    errno = 0;
    if (fflush(o->f) != 0 || ferror(o->f)) {
        if (!o->err) {
            o->err = errno ? errno : EIO;
        }
    }
    if (fclose(o->f) != 0 && !o->err) {
        o->err = errno ? errno : EIO;
    }
    o->f = NULL;
    if (o->err) {
        fprintf(stderr, "%s: write error on %s: %s\n", g_tool, o->path, strerror(o->err));
        return -1;
    }
    return 0;
}

/* stdout is an output too (tables, JSON, summaries). */
int sim_out_stdout_ok(void)
{
    errno = 0;
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s: write error on standard output: %s\n", g_tool,
                strerror(errno ? errno : EIO));
        return 0;
    }
    return 1;
}

/* A number from the command line, strictly: a plain decimal (optional sign,
 * digits, point, exponent), nothing else ("0x10", " -1", "1e3m", "inf" are
 * refused), within [LO, HI] of UNIT.  0, or -1 with a message. */
int sim_cli_num(const char *opt, const char *s, double lo, double hi, const char *unit, double *v)
{
    size_t n = strlen(s);
    int ok = n > 0;
    for (size_t i = 0; i < n && ok; ++i) {
        char ch = s[i];
        ok = (ch >= '0' && ch <= '9') || ch == '.' || ch == 'e' || ch == 'E' ||
             ((ch == '-' || ch == '+') && (i == 0 || s[i - 1] == 'e' || s[i - 1] == 'E'));
    }
    char *end = NULL;
    errno = 0;
    double x = ok ? strtod(s, &end) : 0.0;
    if (!ok || errno || end == s || *end || !isfinite(x)) {
        fprintf(stderr, "%s: option %s '%s': not a decimal number\n", g_tool, opt, s);
        return -1;
    }
    if (x < lo || x > hi) {
        fprintf(stderr, "%s: option %s %s: outside %g..%g %s\n", g_tool, opt, s, lo, hi, unit);
        return -1;
    }
    *v = x;
    return 0;
}

int sim_cli_uint(const char *opt, const char *s, unsigned long long lo, unsigned long long hi,
                 const char *unit, unsigned long long *v)
{
    size_t n = strlen(s);
    int ok = n > 0 && n <= 18;
    unsigned long long x = 0;
    for (size_t i = 0; i < n && ok; ++i) {
        ok = s[i] >= '0' && s[i] <= '9';
        x = x * 10u + (unsigned long long)(s[i] - '0');
    }
    if (!ok) {
        fprintf(stderr, "%s: option %s '%s': not a whole decimal number\n", g_tool, opt, s);
        return -1;
    }
    if (x < lo || x > hi) {
        fprintf(stderr, "%s: option %s %s: outside %llu..%llu %s\n", g_tool, opt, s, lo, hi, unit);
        return -1;
    }
    *v = x;
    return 0;
}
