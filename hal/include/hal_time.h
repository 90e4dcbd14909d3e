/* HAL time: monotonic clock and absolute sleep.  On the host board the clock
 * can be put under test control (hal_time_manual_*). */
#ifndef HAL_TIME_H
#define HAL_TIME_H

#include <stdint.h>

#include "hal_status.h"

#define HAL_NS_PER_S 1000000000ull

/* Monotonic time, ns since an arbitrary origin; never goes back. */
uint64_t hal_time_mono_ns(void);
/* Wall-clock time, ns since the Unix epoch (for logs only). */
uint64_t hal_time_real_ns(void);
/* Sleep until monotonic time ABS_NS (absolute, so periods never drift).
 * Returns at once when ABS_NS has passed; retries after signals (EINTR). */
HAL_MUST_CHECK hal_status_t hal_time_sleep_until_ns(uint64_t abs_ns);

#if defined(BOARD_HOST) && BOARD_HOST
/* Test control of the clock, host board only (never in a firmware image).
 * While the manual clock is on, hal_time_mono_ns() returns its value and
 * hal_time_sleep_until_ns() moves it forward to the deadline and returns at
 * once, so a single-threaded lockstep test runs as fast as the CPU allows.
 * hal_time_real_ns() stays the wall clock.  HAL timeouts that block in the
 * OS (uxbus/socketcan waits) still use the OS clock for their length. */
void hal_time_manual_enable(uint64_t start_ns);
/* Move the manual clock forward by DT_NS. */
void hal_time_manual_advance_ns(uint64_t dt_ns);
/* Back to CLOCK_MONOTONIC (which may read less than the manual clock did). */
void hal_time_manual_disable(void);
#endif

#endif /* HAL_TIME_H */
