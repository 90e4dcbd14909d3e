/* Board configuration: x86_box. Static table sizes and defaults for the HAL and
 * the DECU image. Everything that differs between boards lives here and in
 * board.mk beside it. */
#ifndef BOARD_CONFIG_H
#define BOARD_CONFIG_H

#define BOARD_NAME "x86_box"

/* HAL CAN: static table sizes. */
#define BOARD_CAN_MAX_BUSES       4u   /* buses one process may open */
#define BOARD_CAN_MAX_FILTERS     32u  /* acceptance filters per bus */
#define BOARD_CAN_RX_QUEUE_LEN    256u /* frames per bus receive queue (power of 2) */
#define BOARD_CAN_POLL_MAX_FRAMES 128u /* bound on frames drained per poll */

#endif /* BOARD_CONFIG_H */
