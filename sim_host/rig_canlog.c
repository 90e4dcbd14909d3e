/* candump-format CAN log writer (see rig_canlog.h). */
#include "rig_canlog.h"

#include <errno.h>
#include <string.h>

/* SocketCAN's flag bits in can_id (linux/can.h), restated so the log format
 * does not depend on the kernel headers. */
#define CANLOG_EFF_FLAG 0x80000000u
#define CANLOG_RTR_FLAG 0x40000000u
#define CANLOG_ERR_FLAG 0x20000000u

int rig_canlog_format(char *buf, size_t size, uint64_t ts_ns, const char *iface,
                      const hal_can_frame_t *frame)
{
    static const char hex[] = "0123456789ABCDEF";
    const unsigned long long sec = (unsigned long long)(ts_ns / 1000000000ull);
    const unsigned long usec = (unsigned long)((ts_ns % 1000000000ull) / 1000ull);
    int n;
    if ((frame->flags & HAL_CAN_FLAG_ERR) != 0u) {
        n = snprintf(buf, size, "(%010llu.%06lu) %s %08X#", sec, usec, iface,
                     (unsigned)((frame->id & HAL_CAN_EXT_ID_MASK) | CANLOG_ERR_FLAG));
    } else if ((frame->flags & HAL_CAN_FLAG_EXT) != 0u) {
        n = snprintf(buf, size, "(%010llu.%06lu) %s %08X#", sec, usec, iface,
                     (unsigned)(frame->id & HAL_CAN_EXT_ID_MASK));
    } else {
        n = snprintf(buf, size, "(%010llu.%06lu) %s %03X#", sec, usec, iface,
                     (unsigned)(frame->id & HAL_CAN_STD_ID_MASK));
    }
    if ((n < 0) || ((size_t)n >= size)) {
        return -1;
    }
    size_t len = (size_t)n;
    if ((frame->flags & HAL_CAN_FLAG_RTR) != 0u) {
        if (len + 2u > size) {
            return -1;
        }
        buf[len++] = 'R';
        buf[len] = '\0';
        return (int)len;
    }
    size_t dlc = frame->dlc;
    if (dlc > HAL_CAN_MAX_DLC) {
        dlc = HAL_CAN_MAX_DLC;
    }
    if ((len + ((size_t)2u * dlc) + 1u) > size) {
        return -1;
    }
    for (size_t i = 0u; i < dlc; i++) {
        buf[len++] = hex[frame->data[i] >> 4];
        buf[len++] = hex[frame->data[i] & 0x0Fu];
    }
    buf[len] = '\0';
    return (int)len;
}

int rig_canlog_open(rig_canlog_t *log, const char *path)
{
    log->lines = 0u;
    log->write_error = 0;
    log->fp = fopen(path, "w");
    return (log->fp == NULL) ? -1 : 0;
}

void rig_canlog_write(rig_canlog_t *log, uint64_t ts_ns, const char *iface,
                      const hal_can_frame_t *frame)
{
    char line[128];
    if (log->fp == NULL) {
        return;
    }
    int n = rig_canlog_format(line, sizeof line, ts_ns, iface, frame);
    if (n < 0) {
        return;
    }
    line[n] = '\n';
    if ((fwrite(line, 1u, (size_t)n + 1u, log->fp) != (size_t)n + 1u) && (log->write_error == 0)) {
        log->write_error = (errno != 0) ? errno : EIO;
    }
    log->lines++;
}

int rig_canlog_close(rig_canlog_t *log)
{
    int rc = 0;
    if (log->fp != NULL) {
        if (fclose(log->fp) != 0) {
            rc = -1;
        }
        log->fp = NULL;
    }
    return (log->write_error != 0) ? -1 : rc;
}
