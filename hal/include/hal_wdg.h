/* HAL watchdog.  There is no watchdog device on the x86 box: the HAL arms a
 * monotonic POSIX timer that ends the process (exit status 3, message on
 * stderr) when it is not kicked within the timeout, as a hardware watchdog
 * would reset the box.  The rig, as supervisor, also notices a DECU that
 * stops sending (its heartbeat frames). */
#ifndef HAL_WDG_H
#define HAL_WDG_H

#include <stdint.h>

#include "hal_status.h"

HAL_MUST_CHECK hal_status_t hal_wdg_start(uint32_t timeout_ms);
void hal_wdg_kick(void);
HAL_MUST_CHECK hal_status_t hal_wdg_stop(void);

#endif /* HAL_WDG_H */
