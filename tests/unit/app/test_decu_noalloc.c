/* Static-memory proof: the DECU application runs init and then 20,000
 * lockstep minor frames over the loopback bus; every heap allocation in the
 * whole process after init is counted and must be zero.
 *
 * Plain build: malloc, calloc, realloc, free and the aligned variants are
 * interposed in this executable (so calls from libc itself are caught too)
 * and forwarded to glibc's __libc_* entry points.  Sanitizer build: ASan owns
 * malloc, so its allocation hooks count instead. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "decu_test_rig.h"

static volatile int g_counting;
static volatile uint64_t g_allocs;

#if defined(__SANITIZE_ADDRESS__)
void __sanitizer_install_malloc_and_free_hooks(void (*m)(const volatile void *, size_t),
                                               void (*f)(const volatile void *));
static void hook_malloc(const volatile void *p, size_t n)
{
    (void)p;
    (void)n;
    if (g_counting) {
        g_allocs++;
    }
}
static void hook_free(const volatile void *p)
{
    (void)p;
}
static void install_counter(void)
{
    __sanitizer_install_malloc_and_free_hooks(hook_malloc, hook_free);
}
#else
extern void *__libc_malloc(size_t n);
extern void *__libc_calloc(size_t n, size_t m);
extern void *__libc_realloc(void *p, size_t n);
extern void __libc_free(void *p);
extern void *__libc_memalign(size_t a, size_t n);
void *malloc(size_t n);
void *calloc(size_t n, size_t m);
void *realloc(void *p, size_t n);
void free(void *p);
void *memalign(size_t a, size_t n);
void *aligned_alloc(size_t a, size_t n);
int posix_memalign(void **pp, size_t a, size_t n);
static void count(void)
{
    if (g_counting) {
        g_allocs++;
    }
}
void *malloc(size_t n)
{
    count();
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t m)
{
    count();
    return __libc_calloc(n, m);
}
void *realloc(void *p, size_t n)
{
    count();
    return __libc_realloc(p, n);
}
void free(void *p)
{
    __libc_free(p);
}
void *memalign(size_t a, size_t n)
{
    count();
    return __libc_memalign(a, n);
}
void *aligned_alloc(size_t a, size_t n)
{
    count();
    return __libc_memalign(a, n);
}
int posix_memalign(void **pp, size_t a, size_t n)
{
    count();
    *pp = __libc_memalign(a, n);
    return (*pp == NULL) ? 12 : 0;
}
static void install_counter(void)
{
}
#endif

static decu_app_t g_app;

static void test_no_allocation_after_init(void **state)
{
    (void)state;
    install_counter();
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_noalloc");
    strcpy(cfg.aircraft_if, "lo_noalloc_ac"); /* aircraft bus in the counted loop too */
    test_rig_t rig;
    test_rig_open(&rig, "lo_noalloc");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);

    /* Prove the counter works: one allocation while counting is seen. */
    g_allocs = 0u;
    g_counting = 1;
    void *volatile probe = malloc(16u);
    g_counting = 0;
    free(probe);
    assert_int_equal(g_allocs, 1);

    g_allocs = 0u;
    uint64_t acks = 0u;
    for (uint32_t k = 0u; k < 20000u; k++) {
        /* Rig side outside the counted window (it is test code). */
        test_rig_send_speeds(&rig, 9000.0f + (float)(k % 700u), (k % 97u) == 5u);
        test_rig_send_sync(&rig, k, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
        g_counting = 1;
        const int r = decu_app_lockstep_frame(&g_app, 1000000u);
        g_counting = 0;
        assert_int_equal(r, 1);
        test_rig_drain(&rig);
        acks += rig.ack_seen ? 1u : 0u;
    }
    g_counting = 1;
    decu_app_report(&g_app); /* the exit report is allocation-free too */
    g_counting = 0;
    assert_int_equal(acks, 20000);
    assert_int_equal(g_app.exec.frames_run, 20000);
    assert_true(g_app.cnt.rx_rejected > 0u); /* the corrupted frames were exercised */
    assert_int_equal(g_allocs, 0);
    assert_true(g_app.acft.tx_frames > 0u); /* the aircraft-bus path ran */
    decu_app_shutdown(&g_app);
    test_rig_close(&rig);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_allocation_after_init),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
