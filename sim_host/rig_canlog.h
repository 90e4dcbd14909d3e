/* candump-format CAN log writer: one line per frame,
 *   (seconds.microseconds) iface ID#DATA
 * exactly as `candump -L` writes and `canplayer` replays: 3 hex digits for a
 * standard ID, 8 for an extended or error frame (with the CAN_EFF_FLAG /
 * CAN_ERR_FLAG bits folded in as SocketCAN does), upper-case hex data,
 * "R" for a remote frame.  Integer formatting by hand into one large
 * buffer written when full (the log is written for every frame).
 * rig_canlog_write only queues the frame (stamp, bus, frame); the lines are
 * formatted, in queue order, by rig_canlog_catch_up (the rig calls it after
 * SIM_SYNC is sent, while the DECUs compute), when the queue is full, and at
 * close: the log is the same, its formatting is off the frame's critical
 * path. */
#ifndef RIG_CANLOG_H
#define RIG_CANLOG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "hal_can.h"

#define RIG_CANLOG_BUF_BYTES (1u << 20) /* lines collect here: one write per MiB */
#define RIG_CANLOG_QUEUE     512u       /* frames queued before they are formatted */

typedef struct {
    uint64_t ts_ns;
    const char *iface; /* the bus's name (lives as long as the rig's buses) */
    hal_can_frame_t frame;
} rig_canlog_entry_t;

typedef struct {
    FILE *fp;
    char *buf;   /* line buffer (allocated at open) */
    size_t used; /* bytes in buf */
    uint64_t lines;
    uint64_t last_ts_ns; /* timestamps are clamped to never go backwards */
    uint64_t clamped;    /* lines whose stamp was raised to the previous one */
    uint64_t sec;        /* cached "(seconds." prefix */
    char sec_txt[24];
    uint8_t sec_len;
    bool have_sec;
    int write_error;       /* errno of the first failed write, 0 when none */
    rig_canlog_entry_t *q; /* RIG_CANLOG_QUEUE entries (allocated at open) */
    uint32_t q_n;
} rig_canlog_t;

/* Format one frame into BUF (no newline); returns the length, or -1 when BUF
 * is too small.  ts_ns is CLOCK_REALTIME nanoseconds. */
int rig_canlog_format(char *buf, size_t size, uint64_t ts_ns, const char *iface,
                      const hal_can_frame_t *frame);
/* Open PATH for writing (truncate). 0 on success, -1 with errno. */
int rig_canlog_open(rig_canlog_t *log, const char *path);
/* Log one frame (queued; IFACE must stay valid until the next catch-up). */
void rig_canlog_write(rig_canlog_t *log, uint64_t ts_ns, const char *iface,
                      const hal_can_frame_t *frame);
/* Format the queued frames into the line buffer. */
void rig_canlog_catch_up(rig_canlog_t *log);
/* Flush and close; returns 0, or -1 when any write failed. */
int rig_canlog_close(rig_canlog_t *log);

#endif /* RIG_CANLOG_H */
