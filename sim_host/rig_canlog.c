/* candump-format CAN log writer (see rig_canlog.h): one large stdio buffer,
 * integer formatting by hand (no printf per frame), timestamps clamped so
 * the log never goes backwards. */
#include "rig_canlog.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* SocketCAN's flag bits in can_id (linux/can.h), restated so the log format
 * does not depend on the kernel headers. */
#define CANLOG_EFF_FLAG 0x80000000u
#define CANLOG_RTR_FLAG 0x40000000u
#define CANLOG_ERR_FLAG 0x20000000u

static const char k_hex[] = "0123456789ABCDEF";
static const char k_d2[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536"
    "37383940414243444546474849505152535455565758596061626364656667686970717273"
    "7475767778798081828384858687888990919293949596979899";
static char k_hex2[512]; /* byte b -> its two upper-case hex digits (filled at open) */

/* V < 1000000 as six digits, two at a time. */
static char *put_usec(char *p, uint32_t v)
{
    const uint32_t hi = v / 10000u;
    const uint32_t mid = (v / 100u) % 100u;
    const uint32_t lo = v % 100u;
    memcpy(p, &k_d2[(size_t)2u * hi], 2u);
    memcpy(p + 2, &k_d2[(size_t)2u * mid], 2u);
    memcpy(p + 4, &k_d2[(size_t)2u * lo], 2u);
    return p + 6;
}

static char *put_dec(char *p, unsigned long long v, int width)
{
    char tmp[24];
    int n = 0;
    do {
        tmp[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u && n < 20);
    while (n < width) {
        tmp[n++] = '0';
    }
    while (n > 0) {
        *p++ = tmp[--n];
    }
    return p;
}

static char *put_hex(char *p, uint32_t v, int digits)
{
    for (int i = digits - 1; i >= 0; i--) {
        *p++ = k_hex[(v >> (4 * i)) & 0xFu];
    }
    return p;
}

/* The line after "(seconds." */
static int format_rest(const char *buf, char *p, uint64_t ts_ns, const char *iface, size_t ilen,
                       const hal_can_frame_t *frame);

static void hex2_init(void)
{
    for (unsigned b = 0u; b < 256u; b++) {
        k_hex2[(size_t)2u * b] = k_hex[b >> 4];
        k_hex2[((size_t)2u * b) + 1u] = k_hex[b & 0x0Fu];
    }
}

int rig_canlog_format(char *buf, size_t size, uint64_t ts_ns, const char *iface,
                      const hal_can_frame_t *frame)
{
    if (k_hex2[0] == '\0') {
        hex2_init();
    }
    const size_t ilen = strlen(iface);
    /* "(" 10+ "." 6 ") " iface " " 8 "#" 16 NUL */
    if (size < 48u + ilen) {
        return -1;
    }
    char *p = buf;
    *p++ = '(';
    p = put_dec(p, (unsigned long long)(ts_ns / 1000000000ull), 10);
    *p++ = '.';
    return format_rest(buf, p, ts_ns, iface, ilen, frame);
}

static int format_rest(const char *buf, char *p, uint64_t ts_ns, const char *iface, size_t ilen,
                       const hal_can_frame_t *frame)
{
    p = put_usec(p, (uint32_t)((ts_ns % 1000000000ull) / 1000ull));
    *p++ = ')';
    *p++ = ' ';
    memcpy(p, iface, ilen);
    p += ilen;
    *p++ = ' ';
    if ((frame->flags & HAL_CAN_FLAG_ERR) != 0u) {
        p = put_hex(p, (frame->id & HAL_CAN_EXT_ID_MASK) | CANLOG_ERR_FLAG, 8);
    } else if ((frame->flags & HAL_CAN_FLAG_EXT) != 0u) {
        p = put_hex(p, frame->id & HAL_CAN_EXT_ID_MASK, 8);
    } else {
        p = put_hex(p, frame->id & HAL_CAN_STD_ID_MASK, 3);
    }
    *p++ = '#';
    if ((frame->flags & HAL_CAN_FLAG_RTR) != 0u) {
        *p++ = 'R';
    } else {
        size_t dlc = frame->dlc;
        if (dlc > HAL_CAN_MAX_DLC) {
            dlc = HAL_CAN_MAX_DLC;
        }
        for (size_t i = 0u; i < dlc; i++) {
            memcpy(p, &k_hex2[(size_t)2u * frame->data[i]], 2u);
            p += 2;
        }
    }
    *p = '\0';
    return (int)(p - buf);
}

int rig_canlog_open(rig_canlog_t *log, const char *path)
{
    memset(log, 0, sizeof *log);
    hex2_init();
    log->fp = fopen(path, "w");
    if (log->fp == NULL) {
        return -1;
    }
    log->buf = malloc(RIG_CANLOG_BUF_BYTES); /* init only: lines collect here */
    log->q = malloc(RIG_CANLOG_QUEUE * sizeof *log->q);
    if (log->buf == NULL || log->q == NULL) {
        free(log->buf);
        free(log->q);
        log->buf = NULL;
        log->q = NULL;
        (void)fclose(log->fp);
        log->fp = NULL;
        return -1;
    }
    log->used = 0u;
    return 0;
}

static void canlog_flush(rig_canlog_t *log)
{
    if (log->used != 0u && fwrite(log->buf, 1u, log->used, log->fp) != log->used &&
        log->write_error == 0) {
        log->write_error = (errno != 0) ? errno : EIO;
    }
    log->used = 0u;
}

static void format_line(rig_canlog_t *log, uint64_t ts_ns, const char *iface,
                        const hal_can_frame_t *frame)
{
    if (log->used + 128u > RIG_CANLOG_BUF_BYTES) {
        canlog_flush(log);
    }
    char *line = log->buf + log->used;
    if (ts_ns < log->last_ts_ns) {
        ts_ns = log->last_ts_ns; /* never backwards (an OS receive stamp can predate a send) */
        log->clamped++;
    }
    log->last_ts_ns = ts_ns;
    /* the "(seconds." prefix is formatted once per second */
    const uint64_t sec = ts_ns / 1000000000ull;
    const size_t ilen = strlen(iface);
    if (ilen > 32u) {
        return;
    }
    if (!log->have_sec || sec != log->sec) {
        char *q = log->sec_txt;
        *q++ = '(';
        q = put_dec(q, (unsigned long long)sec, 10);
        *q++ = '.';
        log->sec_len = (uint8_t)(q - log->sec_txt);
        log->sec = sec;
        log->have_sec = true;
    }
    memcpy(line, log->sec_txt, log->sec_len);
    const int n = format_rest(line, line + log->sec_len, ts_ns, iface, ilen, frame);
    if (n < 0) {
        return;
    }
    line[n] = '\n';
    log->used += (size_t)n + 1u;
    log->lines++;
}

void rig_canlog_catch_up(rig_canlog_t *log)
{
    for (uint32_t i = 0u; i < log->q_n; i++) {
        const rig_canlog_entry_t *e = &log->q[i];
        format_line(log, e->ts_ns, e->iface, &e->frame);
    }
    log->q_n = 0u;
}

void rig_canlog_write(rig_canlog_t *log, uint64_t ts_ns, const char *iface,
                      const hal_can_frame_t *frame)
{
    if (log->fp == NULL) {
        return;
    }
    if (log->q_n >= RIG_CANLOG_QUEUE) {
        rig_canlog_catch_up(log);
    }
    rig_canlog_entry_t *e = &log->q[log->q_n++];
    e->ts_ns = ts_ns;
    e->iface = iface;
    e->frame = *frame;
}

int rig_canlog_close(rig_canlog_t *log)
{
    int rc = 0;
    if (log->fp != NULL) {
        rig_canlog_catch_up(log);
        canlog_flush(log);
        if (fclose(log->fp) != 0) {
            rc = -1;
        }
        log->fp = NULL;
    }
    free(log->buf);
    log->buf = NULL;
    free(log->q);
    log->q = NULL;
    log->q_n = 0u;
    return (log->write_error != 0) ? -1 : rc;
}
