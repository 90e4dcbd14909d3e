/* fd wait and receive timestamps for the socket backends. */
#define _GNU_SOURCE /* ppoll */
#include "hal_posix_io.h"

#include <errno.h>
#include <poll.h>
#include <string.h>
#include <sys/time.h>
#include <time.h>

#include "hal_log.h"
#include "hal_time.h"

#define HAL_POSIX_MAX_FDS 64u

/* The OS monotonic clock (not the host board's manual clock): OS waits are
 * measured in OS time. */
static uint64_t hal_posix_os_mono_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return ((uint64_t)ts.tv_sec * HAL_NS_PER_S) + (uint64_t)ts.tv_nsec;
}
#define HAL_POSIX_MAX_EINTR 1000u

hal_status_t hal_posix_wait_readable(const int *fds, uint32_t n, uint64_t timeout_ns)
{
    struct pollfd pfd[HAL_POSIX_MAX_FDS];
    if ((n == 0u) || (n > HAL_POSIX_MAX_FDS)) {
        return HAL_E_INVAL;
    }
    for (uint32_t i = 0u; i < n; i++) {
        pfd[i].fd = fds[i];
        pfd[i].events = POLLIN;
        pfd[i].revents = 0;
    }
    uint64_t start = hal_posix_os_mono_ns();
    for (uint32_t i = 0u; i < HAL_POSIX_MAX_EINTR; i++) {
        uint64_t spent = hal_posix_os_mono_ns() - start;
        uint64_t rem = (spent >= timeout_ns) ? 0u : (timeout_ns - spent);
        uint64_t rem_s = rem / HAL_NS_PER_S;
        uint64_t rem_ns = rem % HAL_NS_PER_S;
        struct timespec ts;
        ts.tv_sec = (time_t)rem_s;
        ts.tv_nsec = (long)rem_ns;
        int rc = ppoll(pfd, (nfds_t)n, &ts, NULL);
        if (rc > 0) {
            return HAL_OK;
        }
        if (rc == 0) {
            return HAL_E_TIMEOUT;
        }
        if (errno != EINTR) {
            hal_log("ppoll failed (errno %d: %s)", errno, strerror(errno));
            return HAL_E_IO;
        }
    }
    return HAL_E_TIMEOUT;
}

uint64_t hal_posix_rx_timestamp_ns(struct msghdr *msg)
{
    for (struct cmsghdr *c = CMSG_FIRSTHDR(msg); c != NULL; c = CMSG_NXTHDR(msg, c)) {
        if (c->cmsg_level != SOL_SOCKET) {
            continue;
        }
        if ((c->cmsg_type == SCM_TIMESTAMPNS) &&
            (c->cmsg_len >= CMSG_LEN(sizeof(struct timespec)))) {
            struct timespec ts;
            memcpy(&ts, CMSG_DATA(c), sizeof(ts));
            return ((uint64_t)ts.tv_sec * HAL_NS_PER_S) + (uint64_t)ts.tv_nsec;
        }
        if ((c->cmsg_type == SCM_TIMESTAMP) && (c->cmsg_len >= CMSG_LEN(sizeof(struct timeval)))) {
            struct timeval tv;
            memcpy(&tv, CMSG_DATA(c), sizeof(tv));
            return ((uint64_t)tv.tv_sec * HAL_NS_PER_S) + ((uint64_t)tv.tv_usec * 1000u);
        }
    }
    return hal_time_real_ns();
}
