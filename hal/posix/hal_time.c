/* HAL time on POSIX: CLOCK_MONOTONIC for control, CLOCK_REALTIME for logs,
 * absolute sleeps so that a periodic schedule never drifts. */
#include "hal_time.h"

#include <errno.h>
#include <time.h>

#include "hal_log.h"

/* clock_nanosleep is restarted after a signal at most this many times. */
#define HAL_TIME_MAX_EINTR 100000u

static uint64_t hal_time_ts_ns(const struct timespec *ts)
{
    return ((uint64_t)ts->tv_sec * HAL_NS_PER_S) + (uint64_t)ts->tv_nsec;
}

#if defined(BOARD_HOST) && BOARD_HOST
static int hal_time_manual_on;
static uint64_t hal_time_manual_ns;

void hal_time_manual_enable(uint64_t start_ns)
{
    hal_time_manual_ns = start_ns;
    hal_time_manual_on = 1;
}

void hal_time_manual_advance_ns(uint64_t dt_ns)
{
    hal_time_manual_ns =
        (dt_ns > UINT64_MAX - hal_time_manual_ns) ? UINT64_MAX : hal_time_manual_ns + dt_ns;
}

void hal_time_manual_disable(void)
{
    hal_time_manual_on = 0;
}
#endif

uint64_t hal_time_mono_ns(void)
{
#if defined(BOARD_HOST) && BOARD_HOST
    if (hal_time_manual_on != 0) {
        return hal_time_manual_ns;
    }
#endif
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return hal_time_ts_ns(&ts);
}

uint64_t hal_time_real_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_REALTIME, &ts);
    return hal_time_ts_ns(&ts);
}

hal_status_t hal_time_sleep_until_ns(uint64_t abs_ns)
{
#if defined(BOARD_HOST) && BOARD_HOST
    if (hal_time_manual_on != 0) {
        if (abs_ns > hal_time_manual_ns) {
            hal_time_manual_ns = abs_ns;
        }
        return HAL_OK;
    }
#endif
    uint64_t abs_s = abs_ns / HAL_NS_PER_S;
    uint64_t sub_ns = abs_ns % HAL_NS_PER_S;
    struct timespec ts;
    ts.tv_sec = (time_t)abs_s;
    ts.tv_nsec = (long)sub_ns;
    for (uint32_t i = 0u; i < HAL_TIME_MAX_EINTR; i++) {
        int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL);
        if (rc == 0) {
            return HAL_OK;
        }
        if (rc != EINTR) {
            hal_log("time: clock_nanosleep failed (errno %d)", rc);
            return HAL_E_IO;
        }
    }
    hal_log("time: clock_nanosleep interrupted %u times", HAL_TIME_MAX_EINTR);
    return HAL_E_IO;
}
