/* HAL time (monotonic clock, absolute sleep) and watchdog (a child that stops
 * kicking is ended with status 3; a kicked child is not). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "hal_time.h"
#include "hal_wdg.h"

#define MS 1000000ull

static void nap_ns(uint64_t dt_ns)
{
    assert_int_equal(hal_time_sleep_until_ns(hal_time_mono_ns() + dt_ns), HAL_OK);
}

static void test_mono_never_goes_back(void **state)
{
    (void)state;
    uint64_t last = hal_time_mono_ns();
    for (int i = 0; i < 100000; i++) {
        uint64_t t = hal_time_mono_ns();
        assert_true(t >= last);
        last = t;
    }
    /* It advances with the wall clock. */
    uint64_t m0 = hal_time_mono_ns();
    uint64_t r0 = hal_time_real_ns();
    nap_ns(50u * MS);
    uint64_t dm = hal_time_mono_ns() - m0;
    uint64_t dr = hal_time_real_ns() - r0;
    assert_true(dm >= 50u * MS);
    assert_true(dm < 50u * MS + 500u * MS);
    assert_true(dr + 20u * MS > dm && dr < dm + 20u * MS);
}

static void test_real_clock_is_epoch(void **state)
{
    (void)state;
    uint64_t r = hal_time_real_ns();
    uint64_t t = (uint64_t)time(NULL) * HAL_NS_PER_S;
    assert_true(r + 2u * HAL_NS_PER_S > t && r < t + 2u * HAL_NS_PER_S);
}

static void test_sleep_until_absolute(void **state)
{
    (void)state;
    /* 40 periods of 1/140 s from t0 + k * 1e9 / 140: every wake is at or after
     * its deadline, and the schedule does not drift (the deadlines are
     * absolute, so one late wake does not delay the next deadline). */
    const uint64_t t0 = hal_time_mono_ns() + 2u * MS;
    uint64_t late[40];
    for (uint64_t k = 1u; k <= 40u; k++) {
        uint64_t target = t0 + k * HAL_NS_PER_S / 140u;
        assert_int_equal(hal_time_sleep_until_ns(target), HAL_OK);
        uint64_t now = hal_time_mono_ns();
        assert_true(now >= target);
        late[k - 1u] = now - target;
    }
    /* Median lateness (insertion sort): the host stalls for 100+ ms now and
     * then (measured), so only the typical wake-up is bounded here; the
     * wall-clock jitter is reported by hal_bench_loopback. */
    for (uint32_t i = 1u; i < 40u; i++) {
        for (uint32_t j = i; j > 0u && late[j - 1u] > late[j]; j--) {
            uint64_t tmp = late[j];
            late[j] = late[j - 1u];
            late[j - 1u] = tmp;
        }
    }
    assert_true(late[20] < 20u * MS); /* a minor frame is 7.1 ms */
    /* The last deadline was met within a second even with stalls: no drift
     * accumulates over the 40 periods. */
    assert_true(hal_time_mono_ns() - (t0 + 40u * HAL_NS_PER_S / 140u) < 1000u * MS);
    /* A deadline in the past returns at once. */
    uint64_t t = hal_time_mono_ns();
    assert_int_equal(hal_time_sleep_until_ns(t - 10u * MS), HAL_OK);
    assert_int_equal(hal_time_sleep_until_ns(0u), HAL_OK);
    assert_true(hal_time_mono_ns() - t < 20u * MS);
}

#if defined(BOARD_HOST) && BOARD_HOST
static void test_manual_clock(void **state)
{
    (void)state;
    uint64_t t_os = hal_time_mono_ns();
    hal_time_manual_enable(5u * HAL_NS_PER_S);
    assert_int_equal(hal_time_mono_ns(), 5u * HAL_NS_PER_S);
    hal_time_manual_advance_ns(7u);
    assert_int_equal(hal_time_mono_ns(), 5u * HAL_NS_PER_S + 7u);
    /* A 1/140 s schedule of 1000 frames: no real time passes, no drift. */
    uint64_t t0 = hal_time_mono_ns();
    for (uint64_t k = 1u; k <= 1000u; k++) {
        assert_int_equal(hal_time_sleep_until_ns(t0 + k * HAL_NS_PER_S / 140u), HAL_OK);
        assert_int_equal(hal_time_mono_ns(), t0 + k * HAL_NS_PER_S / 140u);
    }
    /* Sleeping into the past does not move the clock back. */
    assert_int_equal(hal_time_sleep_until_ns(1u), HAL_OK);
    assert_int_equal(hal_time_mono_ns(), t0 + 1000u * HAL_NS_PER_S / 140u);
    hal_time_manual_advance_ns(UINT64_MAX);
    assert_int_equal(hal_time_mono_ns(), UINT64_MAX);
    hal_time_manual_disable();
    uint64_t t = hal_time_mono_ns();
    assert_true(t >= t_os && t - t_os < 1000u * MS); /* the 7 s of frames took no real time */
}

#endif

static void test_wdg_args(void **state)
{
    (void)state;
    assert_int_equal(hal_wdg_start(0u), HAL_E_INVAL);
    assert_int_equal(hal_wdg_start(3600001u), HAL_E_INVAL);
    assert_int_equal(hal_wdg_stop(), HAL_E_STATE);
    hal_wdg_kick(); /* not started: no effect */
    assert_int_equal(hal_wdg_start(5000u), HAL_OK);
    assert_int_equal(hal_wdg_start(5000u), HAL_E_STATE);
    hal_wdg_kick();
    assert_int_equal(hal_wdg_stop(), HAL_OK);
    assert_int_equal(hal_wdg_stop(), HAL_E_STATE);
    /* Restartable after stop. */
    assert_int_equal(hal_wdg_start(5000u), HAL_OK);
    assert_int_equal(hal_wdg_stop(), HAL_OK);
}

/* Fork a child that starts a WDG_MS watchdog and kicks it every KICK_MS for
 * RUN_MS (KICK_MS 0: never), then stops it and exits 0.  Returns its exit
 * status (100+signal when killed), its lifetime and its stderr. */
static int run_child(uint32_t wdg_ms, uint32_t kick_ms, uint32_t run_ms, uint64_t *life_ns,
                     char *err, size_t n)
{
    int pfd[2];
    assert_int_equal(pipe(pfd), 0);
    uint64_t t0 = hal_time_mono_ns();
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        (void)dup2(pfd[1], STDERR_FILENO);
        (void)close(pfd[0]);
        if (hal_wdg_start(wdg_ms) != HAL_OK) {
            _exit(10);
        }
        uint64_t t_end = hal_time_mono_ns() + (uint64_t)run_ms * MS;
        uint64_t next = hal_time_mono_ns();
        while (hal_time_mono_ns() < t_end) {
            next += (uint64_t)((kick_ms != 0u) ? kick_ms : 10u) * MS;
            if (hal_time_sleep_until_ns(next) != HAL_OK) {
                _exit(11);
            }
            if (kick_ms != 0u) {
                hal_wdg_kick();
            }
        }
        _exit((hal_wdg_stop() == HAL_OK) ? 0 : 12);
    }
    (void)close(pfd[1]);
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    *life_ns = hal_time_mono_ns() - t0;
    ssize_t got = read(pfd[0], err, n - 1u);
    err[(got > 0) ? (size_t)got : 0u] = '\0';
    (void)close(pfd[0]);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

static void test_wdg_expires_without_kick(void **state)
{
    (void)state;
    uint64_t life;
    char err[256];
    int rc = run_child(100u, 0u, 3000u, &life, err, sizeof(err));
    assert_int_equal(rc, 3);
    assert_true(life >= 100u * MS);
    assert_true(life < 1500u * MS); /* well before the child's own 3 s end */
    assert_non_null(strstr(err, "watchdog expired"));
}

static void test_wdg_kicked_survives(void **state)
{
    (void)state;
    uint64_t life;
    char err[256];
    /* Kicked every 20 ms for 1.2 s, four times the 300 ms timeout: this host
     * stalls for up to ~130 ms now and then (measured), hence the margin. */
    int rc = run_child(300u, 20u, 1200u, &life, err, sizeof(err));
    assert_int_equal(rc, 0);
    assert_true(life >= 1200u * MS);
    assert_null(strstr(err, "watchdog"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mono_never_goes_back),
        cmocka_unit_test(test_real_clock_is_epoch),
        cmocka_unit_test(test_sleep_until_absolute),
#if defined(BOARD_HOST) && BOARD_HOST
        cmocka_unit_test(test_manual_clock),
#endif
        cmocka_unit_test(test_wdg_args),
        cmocka_unit_test(test_wdg_expires_without_kick),
        cmocka_unit_test(test_wdg_kicked_survives),
    };
    return cmocka_run_group_tests_name("hal_time_wdg", tests, NULL, NULL);
}
