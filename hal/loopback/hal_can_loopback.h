/* Loopback CAN backend: test-only hooks.  The loopback bus lives inside one
 * process: every handle opened on the same name sees the frames the others
 * send (never its own).  It is single-threaded: call it from one thread. */
#ifndef HAL_CAN_LOOPBACK_H
#define HAL_CAN_LOOPBACK_H

#include "hal_can.h"

/* Queue FRAME (any flags, HAL_CAN_FLAG_ERR included; id of an error frame
 * holds CAN_ERR_* class bits, data as in <linux/can/error.h>) for BUS as if
 * its controller had received or raised it.  BUS must be started.  Seen at
 * the next hal_can_poll.  HAL_E_FULL when BUS's wire queue is full. */
HAL_MUST_CHECK hal_status_t hal_can_loopback_inject(hal_can_bus_t bus,
                                                    const hal_can_frame_t *frame);
/* Inject a CAN_ERR_BUSOFF error frame for BUS. */
HAL_MUST_CHECK hal_status_t hal_can_loopback_force_bus_off(hal_can_bus_t bus);
/* Inject a CAN_ERR_RESTARTED error frame for BUS (controller recovered). */
HAL_MUST_CHECK hal_status_t hal_can_loopback_restart(hal_can_bus_t bus);

#endif /* HAL_CAN_LOOPBACK_H */
