/* hal_selftest: open a CAN bus through the board's HAL backend, send COUNT
 * frames, listen for a while and print what arrived in candump log format,
 * then the bus state and counters.  Linked like the DECU image (-static on
 * the x86 boards), it shows the HAL links and runs there.
 *
 *   hal_selftest BUS [COUNT [LISTEN_MS]]
 * Exit: 0 ok, 1 usage, 2 the HAL refused (status printed). */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "board_config.h"
#include "hal_can.h"
#include "hal_time.h"

static int fail(const char *what, hal_status_t st)
{
    (void)fprintf(stderr, "hal_selftest: %s: %s\n", what, hal_status_str(st));
    return 2;
}

static void print_frame(const char *bus, const hal_can_frame_t *f)
{
    char data[(2u * HAL_CAN_MAX_DLC) + 1u];
    const size_t n = (f->dlc < HAL_CAN_MAX_DLC) ? (size_t)f->dlc : (size_t)HAL_CAN_MAX_DLC;
    for (size_t i = 0u; i < n; i++) {
        (void)snprintf(&data[2u * i], 3u, "%02X", f->data[i]);
    }
    data[2u * n] = '\0';
    uint64_t s = f->ts_ns / HAL_NS_PER_S;
    uint64_t us = (f->ts_ns % HAL_NS_PER_S) / 1000u;
    if ((f->flags & HAL_CAN_FLAG_ERR) != 0u) {
        (void)printf("(%" PRIu64 ".%06" PRIu64 ") %s %08" PRIX32 "#%s\n", s, us, bus,
                     f->id | 0x20000000u, data);
    } else if ((f->flags & HAL_CAN_FLAG_EXT) != 0u) {
        (void)printf("(%" PRIu64 ".%06" PRIu64 ") %s %08" PRIX32 "#%s%s\n", s, us, bus, f->id,
                     ((f->flags & HAL_CAN_FLAG_RTR) != 0u) ? "R" : "", data);
    } else {
        (void)printf("(%" PRIu64 ".%06" PRIu64 ") %s %03" PRIX32 "#%s%s\n", s, us, bus, f->id,
                     ((f->flags & HAL_CAN_FLAG_RTR) != 0u) ? "R" : "", data);
    }
}

int main(int argc, char **argv)
{
    if ((argc < 2) || (argc > 4)) {
        (void)fprintf(stderr, "usage: %s BUS [COUNT [LISTEN_MS]]   (board %s)\n", argv[0],
                      BOARD_NAME);
        return 1;
    }
    char *end = NULL;
    unsigned long count = 1UL;
    if (argc > 2) {
        errno = 0;
        count = strtoul(argv[2], &end, 10);
        if ((errno != 0) || (*end != '\0') || (count > 100000UL)) {
            (void)fprintf(stderr, "hal_selftest: COUNT '%s': want 0..100000\n", argv[2]);
            return 1;
        }
    }
    unsigned long listen_ms = 200UL;
    if (argc > 3) {
        errno = 0;
        listen_ms = strtoul(argv[3], &end, 10);
        if ((errno != 0) || (*end != '\0') || (listen_ms > 600000UL)) {
            (void)fprintf(stderr, "hal_selftest: LISTEN_MS '%s': want 0..600000\n", argv[3]);
            return 1;
        }
    }
    hal_can_bus_t bus;
    hal_status_t st = hal_can_open(argv[1], &bus);
    if (st != HAL_OK) {
        return fail("open", st);
    }
    st = hal_can_start(bus);
    if (st != HAL_OK) {
        return fail("start", st);
    }
    for (unsigned long i = 0u; i < count; i++) {
        hal_can_frame_t f;
        memset(&f, 0, sizeof(f));
        f.id = 0x7E0u;
        f.dlc = 4u;
        f.data[0] = (uint8_t)(i >> 24);
        f.data[1] = (uint8_t)(i >> 16);
        f.data[2] = (uint8_t)(i >> 8);
        f.data[3] = (uint8_t)i;
        st = hal_can_send(bus, &f);
        if ((st != HAL_OK) && (st != HAL_E_AGAIN)) {
            return fail("send", st);
        }
    }
    uint64_t t_end = hal_time_mono_ns() + (uint64_t)listen_ms * 1000000u;
    for (uint64_t now = hal_time_mono_ns(); now < t_end; now = hal_time_mono_ns()) {
        st = hal_can_wait(bus, t_end - now);
        if (st == HAL_E_TIMEOUT) {
            break;
        }
        if (st != HAL_OK) {
            return fail("wait", st);
        }
        hal_can_frame_t f;
        while (hal_can_recv(bus, &f) == HAL_OK) {
            print_frame(argv[1], &f);
        }
    }
    hal_can_state_t state;
    hal_can_counters_t c;
    st = hal_can_get_state(bus, &state, &c);
    if (st != HAL_OK) {
        return fail("get_state", st);
    }
    (void)printf("# state %d tx %" PRIu32 " tx_dropped %" PRIu32 " tx_peer_drops %" PRIu32
                 " rx %" PRIu32 " rx_overflow %" PRIu32 " error_frames %" PRIu32 "\n",
                 (int)state, c.tx_frames, c.tx_dropped, c.tx_peer_drops, c.rx_frames, c.rx_overflow,
                 c.error_frames);
    st = hal_can_close(bus);
    return (st == HAL_OK) ? 0 : fail("close", st);
}
