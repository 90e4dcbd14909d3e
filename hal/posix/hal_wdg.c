/* HAL watchdog on POSIX: a one-shot timer on CLOCK_MONOTONIC, re-armed by
 * every kick.  When it expires the signal handler (async-signal-safe: only
 * write(2) and _exit(2)) reports on stderr and ends the process with status
 * 3, as a hardware watchdog would reset the box. */
#include "hal_wdg.h"

#include <errno.h>
#include <signal.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "hal_log.h"

#define HAL_WDG_EXIT_STATUS    3
#define HAL_WDG_MAX_TIMEOUT_MS 3600000u /* one hour */

static timer_t hal_wdg_timer;
static int hal_wdg_running;
static struct itimerspec hal_wdg_period;

static void hal_wdg_expired(int sig)
{
    static const char msg[] = "hal: watchdog expired: not kicked within the timeout, exit 3\n";
    (void)sig;
    ssize_t w = write(STDERR_FILENO, msg, sizeof(msg) - 1u);
    (void)w;
    _exit(HAL_WDG_EXIT_STATUS);
}

static int hal_wdg_signal(void)
{
    return SIGRTMIN + 1;
}

hal_status_t hal_wdg_start(uint32_t timeout_ms)
{
    if ((timeout_ms == 0u) || (timeout_ms > HAL_WDG_MAX_TIMEOUT_MS)) {
        hal_log("wdg: timeout %u ms out of range 1..%u", timeout_ms, HAL_WDG_MAX_TIMEOUT_MS);
        return HAL_E_INVAL;
    }
    if (hal_wdg_running != 0) {
        return HAL_E_STATE;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof(sa));
    sa.sa_handler = hal_wdg_expired;
    (void)sigemptyset(&sa.sa_mask);
    if (sigaction(hal_wdg_signal(), &sa, NULL) != 0) {
        hal_log("wdg: sigaction failed (errno %d)", errno);
        return HAL_E_IO;
    }
    struct sigevent sev;
    memset(&sev, 0, sizeof(sev));
    sev.sigev_notify = SIGEV_SIGNAL;
    sev.sigev_signo = hal_wdg_signal();
    if (timer_create(CLOCK_MONOTONIC, &sev, &hal_wdg_timer) != 0) {
        hal_log("wdg: timer_create failed (errno %d)", errno);
        return HAL_E_IO;
    }
    memset(&hal_wdg_period, 0, sizeof(hal_wdg_period));
    uint32_t timeout_s = timeout_ms / 1000u;
    uint32_t rest_ms = timeout_ms % 1000u;
    hal_wdg_period.it_value.tv_sec = (time_t)timeout_s;
    hal_wdg_period.it_value.tv_nsec = (long)rest_ms * 1000000L;
    if (timer_settime(hal_wdg_timer, 0, &hal_wdg_period, NULL) != 0) {
        hal_log("wdg: timer_settime failed (errno %d)", errno);
        (void)timer_delete(hal_wdg_timer);
        return HAL_E_IO;
    }
    hal_wdg_running = 1;
    return HAL_OK;
}

void hal_wdg_kick(void)
{
    if (hal_wdg_running != 0) {
        (void)timer_settime(hal_wdg_timer, 0, &hal_wdg_period, NULL);
    }
}

hal_status_t hal_wdg_stop(void)
{
    if (hal_wdg_running == 0) {
        return HAL_E_STATE;
    }
    struct itimerspec off;
    memset(&off, 0, sizeof(off));
    (void)timer_settime(hal_wdg_timer, 0, &off, NULL);
    (void)timer_delete(hal_wdg_timer);
    hal_wdg_running = 0;
    return HAL_OK;
}
