/* Measures the stack glibc's formatting and output functions use, for the
 * assumptions of tests/gates/stack_extern.txt (`gates.py libc-stack`).
 *
 * Each case runs on a fresh thread whose stack is painted with a pattern;
 * the bytes no longer painted after the join are the case's high-water mark,
 * minus the same figure for an empty case (thread start-up). Linked -static
 * like the DECU image, so it measures the glibc the image carries. */
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PROBE_STACK_BYTES (256u * 1024u)
#define PAINT             0xA5u

typedef struct {
    const char *name;
    int which;
} probe_case_t;

static char g_out[512];

static void *probe_body(void *arg)
{
    const probe_case_t *c = arg;
    switch (c->which) {
    case 1:
        (void)snprintf(g_out, sizeof(g_out), "decu: %s: %d %u %llu %.3f %x %s", "info", -5, 7u,
                       123456789ull, 3.14159, 0xabu, "xyz");
        break;
    case 2:
        (void)snprintf(g_out, sizeof(g_out), "%f %.17g %e", 1.7976931348623157e308, 4.9e-324,
                       1e-300);
        break;
    case 3:
        (void)fprintf(stderr, "probe: %s: %d %u %llu %.3f %x %s\n", "info", -5, 7u, 123456789ull,
                      3.14159, 0xabu, "xyz");
        break;
    case 4:
        (void)fprintf(stderr, "probe: %f %.17g\n", 1.7976931348623157e308, 4.9e-324);
        break;
    case 5:
        (void)fputs("probe: fputs\n", stderr);
        break;
    default:
        break;
    }
    return NULL;
}

static size_t probe_run(const probe_case_t *c)
{
    unsigned char *stk = aligned_alloc(4096u, PROBE_STACK_BYTES);
    size_t used = 0u;
    pthread_attr_t at;
    pthread_t th;
    if (stk == NULL) {
        return 0u;
    }
    memset(stk, (int)PAINT, PROBE_STACK_BYTES);
    if ((pthread_attr_init(&at) == 0) &&
        (pthread_attr_setstack(&at, stk, PROBE_STACK_BYTES) == 0) &&
        (pthread_create(&th, &at, probe_body, (void *)(uintptr_t)c) == 0)) {
        (void)pthread_join(th, NULL);
        size_t i = 0u;
        while ((i < PROBE_STACK_BYTES) && (stk[i] == PAINT)) {
            i++;
        }
        used = PROBE_STACK_BYTES - i;
    }
    free(stk);
    return used;
}

int main(void)
{
    static const probe_case_t cases[] = {
        {"(thread start-up)", 0},
        {"snprintf, log formats", 1},
        {"snprintf, %f of DBL_MAX", 2},
        {"fprintf(stderr), log formats", 3},
        {"fprintf(stderr), %f of DBL_MAX", 4},
        {"fputs(stderr)", 5},
    };
    const size_t base = probe_run(&cases[0]);
    for (size_t i = 1u; i < (sizeof(cases) / sizeof(cases[0])); i++) {
        const size_t used = probe_run(&cases[i]);
        printf("libc stack: %-32s %6zu B\n", cases[i].name, (used > base) ? (used - base) : 0u);
    }
    return 0;
}
