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
/* Sleep until monotonic time ABS_NS (absolute, so periods never drift). */
HAL_MUST_CHECK hal_status_t hal_time_sleep_until_ns(uint64_t abs_ns);

#endif /* HAL_TIME_H */
