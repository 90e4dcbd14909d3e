/* Conversion between hal_can_frame_t and Linux's struct can_frame (classic
 * CAN, 16 bytes), the wire format of the socketcan and uxbus backends. */
#ifndef HAL_CAN_WIRE_H
#define HAL_CAN_WIRE_H

#include <linux/can.h>

#include "hal_can.h"

/* FRAME must be valid (checked by the shared layer); padding is zeroed, bytes
 * past dlc are zero. */
void hal_can_to_wire(const hal_can_frame_t *frame, struct can_frame *cf);
/* HAL_E_INVAL when CF is not a valid classic frame (len > 8).  ts_ns is set
 * to 0; the caller stamps it. */
hal_status_t hal_can_from_wire(const struct can_frame *cf, hal_can_frame_t *frame);

#endif /* HAL_CAN_WIRE_H */
