/* Helpers shared by the socket backends (socketcan, uxbus): bounded waits on
 * file descriptors and receive timestamps from control messages. */
#ifndef HAL_POSIX_IO_H
#define HAL_POSIX_IO_H

#include <stdint.h>
#include <sys/socket.h>

#include "hal_status.h"

/* Wait until one of FDS[0..N) is readable or TIMEOUT_NS passes (0: just
 * look).  HAL_OK, HAL_E_TIMEOUT or HAL_E_IO; EINTR is retried with the time
 * that is left. */
hal_status_t hal_posix_wait_readable(const int *fds, uint32_t n, uint64_t timeout_ns);
/* CLOCK_REALTIME ns of an SCM_TIMESTAMPNS / SCM_TIMESTAMP control message in
 * MSG, or of clock_gettime now when there is none. */
uint64_t hal_posix_rx_timestamp_ns(struct msghdr *msg);
/* Cmsg buffer big enough for a timestamp and an SO_RXQ_OVFL counter. */
#define HAL_POSIX_CMSG_SPACE 128u

#endif /* HAL_POSIX_IO_H */
