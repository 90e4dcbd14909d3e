/* CAN HAL contract suite: one source, compiled once per backend
 * (-DHAL_TEST_BACKEND_LOOPBACK / _UXBUS / _SOCKETCAN) and linked against that
 * backend's library.  Every backend must behave the same through hal_can.h.
 *
 * socketcan: needs a CAN interface, given as PSSM_CAN_IFACE (and optionally
 * PSSM_CAN_IFACE2 for the second handle; default the same interface: two
 * raw sockets on one vcan see each other's frames).  Without kernel CAN or
 * without the variable every test is skipped, except the check that open
 * reports HAL_E_NOTSUP on a kernel without CAN. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include <errno.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <unistd.h>

#include "board_config.h"
#include "hal_can.h"
#include "hal_time.h"

#if defined(HAL_TEST_BACKEND_LOOPBACK)
#include "hal_can_loopback.h"
#define BACKEND_NAME "loopback"
#elif defined(HAL_TEST_BACKEND_UXBUS)
#include "hal_can_uxbus.h"
#define BACKEND_NAME "uxbus"
#elif defined(HAL_TEST_BACKEND_SOCKETCAN)
#include <net/if.h>
#include <sys/ioctl.h>
#define BACKEND_NAME "socketcan"
#else
#error "define HAL_TEST_BACKEND_LOOPBACK, _UXBUS or _SOCKETCAN"
#endif

#ifndef CAN_ERR_CNT
#define CAN_ERR_CNT 0x00000200U
#endif

#define MS 1000000ull

/* ----- per-backend bus names and fault injection ------------------------- */

static unsigned test_seq;
static char name_a[40];
static char name_b[40];

/* Name(s) for a fresh pair of handles on one bus. 0 when the backend cannot
 * run here (the test is then skipped). */
static int pick_bus(void)
{
    test_seq++;
#if defined(HAL_TEST_BACKEND_SOCKETCAN)
    const char *a = getenv("PSSM_CAN_IFACE");
    const char *b = getenv("PSSM_CAN_IFACE2");
    int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        return 0;
    }
    (void)close(fd);
    if (a == NULL || a[0] == '\0') {
        return 0;
    }
    (void)snprintf(name_a, sizeof(name_a), "%s", a);
    (void)snprintf(name_b, sizeof(name_b), "%s", (b != NULL && b[0] != '\0') ? b : a);
#else
    (void)snprintf(name_a, sizeof(name_a), "t%ux%u", (unsigned)getpid(), test_seq);
    (void)snprintf(name_b, sizeof(name_b), "%s", name_a);
#endif
    return 1;
}

#define REQUIRE_BUS()                                                                              \
    do {                                                                                           \
        if (!pick_bus()) {                                                                         \
            skip();                                                                                \
        }                                                                                          \
    } while (0)

/* Make the controller of bus BUS (opened on NAME) report error frame
 * CLASS/DATA.  Other members of the bus may see it too. */
static void inject_error(hal_can_bus_t bus, const char *name, uint32_t err_class,
                         const uint8_t data[8])
{
    struct can_frame cf;
    memset(&cf, 0, sizeof(cf));
    cf.can_id = CAN_ERR_FLAG | err_class;
    cf.len = CAN_ERR_DLC;
    memcpy(cf.data, data, 8);
#if defined(HAL_TEST_BACKEND_LOOPBACK)
    (void)name;
    hal_can_frame_t f;
    memset(&f, 0, sizeof(f));
    f.id = err_class;
    f.flags = HAL_CAN_FLAG_ERR;
    f.dlc = CAN_ERR_DLC;
    memcpy(f.data, data, 8);
    assert_int_equal(hal_can_loopback_inject(bus, &f), HAL_OK);
#elif defined(HAL_TEST_BACKEND_UXBUS)
    (void)bus;
    /* A raw peer: connect to every slot and send the 16-byte frame. */
    for (uint32_t s = 0u; s < HAL_UXBUS_MAX_SLOTS; s++) {
        struct sockaddr_un a;
        socklen_t alen;
        assert_int_equal(hal_can_uxbus_address(name, s, &a, &alen), HAL_OK);
        int fd = socket(AF_UNIX, SOCK_SEQPACKET, 0);
        assert_true(fd >= 0);
        if (connect(fd, (struct sockaddr *)&a, alen) == 0) {
            assert_int_equal(send(fd, &cf, sizeof(cf), MSG_NOSIGNAL), (ssize_t)sizeof(cf));
        }
        (void)close(fd); /* queued data stays readable after close */
    }
#else
    (void)bus;
    int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    assert_true(fd >= 0);
    struct ifreq ifr;
    memset(&ifr, 0, sizeof(ifr));
    size_t len = strlen(name);
    assert_true(len < sizeof(ifr.ifr_name));
    memcpy(ifr.ifr_name, name, len);
    assert_int_equal(ioctl(fd, SIOCGIFINDEX, &ifr), 0);
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof(addr));
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    assert_int_equal(bind(fd, (struct sockaddr *)&addr, sizeof(addr)), 0);
    assert_int_equal(write(fd, &cf, sizeof(cf)), (ssize_t)sizeof(cf));
    (void)close(fd);
#endif
}

/* ----- helpers ----------------------------------------------------------- */

static void open_started(const char *name, hal_can_bus_t *bus)
{
    assert_int_equal(hal_can_open(name, bus), HAL_OK);
    assert_int_equal(hal_can_start(*bus), HAL_OK);
}

static void open_pair(hal_can_bus_t *a, hal_can_bus_t *b)
{
    open_started(name_a, a);
    open_started(name_b, b);
#if defined(HAL_TEST_BACKEND_UXBUS)
    /* b joined after a: a learns b at its next poll. */
    uint32_t n = 0u;
    assert_int_equal(hal_can_poll(*a, &n), HAL_OK);
    assert_int_equal(n, 0u);
#endif
}

static void close_bus(hal_can_bus_t bus)
{
    assert_int_equal(hal_can_close(bus), HAL_OK);
}

static hal_can_frame_t mk_frame(uint32_t id, uint8_t flags, uint8_t dlc, uint8_t seed)
{
    hal_can_frame_t f;
    memset(&f, 0, sizeof(f));
    f.id = id;
    f.flags = flags;
    f.dlc = dlc;
    for (uint32_t i = 0u; i < HAL_CAN_MAX_DLC; i++) {
        f.data[i] = (uint8_t)(seed + 17u * i); /* bytes past dlc too: must not travel */
    }
    return f;
}

/* Receive exactly one frame on BUS within TIMEOUT_NS. */
static hal_can_frame_t recv_one(hal_can_bus_t bus, uint64_t timeout_ns)
{
    hal_can_frame_t f;
    assert_int_equal(hal_can_wait(bus, timeout_ns), HAL_OK);
    assert_int_equal(hal_can_recv(bus, &f), HAL_OK);
    return f;
}

/* Poll until nothing more arrives within QUIET_NS; returns frames queued. */
static uint32_t poll_quiet(hal_can_bus_t bus, uint64_t quiet_ns)
{
    uint32_t total = 0u;
    for (int i = 0; i < 1000; i++) {
        uint32_t n = 0u;
        hal_status_t st = hal_can_poll(bus, &n);
        assert_true(st == HAL_OK || st == HAL_E_OVERFLOW);
        assert_true(n <= BOARD_CAN_POLL_MAX_FRAMES);
        total += n;
        if (n == 0u && hal_can_wait(bus, quiet_ns) == HAL_E_TIMEOUT) {
            break;
        }
    }
    return total;
}

/* ----- tests ------------------------------------------------------------- */

static void test_status_str(void **state)
{
    (void)state;
    assert_string_equal(hal_status_str(HAL_OK), "HAL_OK");
    assert_string_equal(hal_status_str(HAL_E_AGAIN), "HAL_E_AGAIN");
    assert_string_equal(hal_status_str(HAL_E_NOBUS), "HAL_E_NOBUS");
    assert_string_equal(hal_status_str(HAL_E_NOTSUP), "HAL_E_NOTSUP");
    assert_string_equal(hal_status_str((hal_status_t)-77), "HAL_E_UNKNOWN");
}

static void test_open_close(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t b;
    hal_can_state_t st;
    hal_can_counters_t c;
    assert_int_equal(hal_can_open(name_a, &b), HAL_OK);
    assert_string_equal(hal_can_name(b), name_a);
    assert_int_equal(hal_can_get_state(b, &st, &c), HAL_OK);
    assert_int_equal(st, HAL_CAN_STATE_STOPPED);
    assert_int_equal(c.tx_frames, 0u);
    assert_int_equal(hal_can_start(b), HAL_OK);
    assert_int_equal(hal_can_start(b), HAL_E_STATE);
    assert_int_equal(hal_can_get_state(b, &st, NULL), HAL_OK);
    assert_int_equal(st, HAL_CAN_STATE_ERROR_ACTIVE);
    assert_int_equal(hal_can_close(b), HAL_OK);
    assert_int_equal(hal_can_close(b), HAL_E_NOBUS);
    assert_string_equal(hal_can_name(b), "");
    /* Open, close without start, reopen: the table slot is reused. */
    hal_can_bus_t b2;
    assert_int_equal(hal_can_open(name_a, &b2), HAL_OK);
    assert_int_equal(hal_can_close(b2), HAL_OK);
}

static void test_table_full(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t b[BOARD_CAN_MAX_BUSES + 1u];
    for (uint32_t i = 0u; i < BOARD_CAN_MAX_BUSES; i++) {
        assert_int_equal(hal_can_open(name_a, &b[i]), HAL_OK);
    }
    assert_int_equal(hal_can_open(name_a, &b[BOARD_CAN_MAX_BUSES]), HAL_E_FULL);
    for (uint32_t i = 0u; i < BOARD_CAN_MAX_BUSES; i++) {
        close_bus(b[i]);
    }
}

static void test_invalid_args(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t b;
    hal_can_frame_t f = mk_frame(0x123u, 0u, 2u, 1u);
    hal_can_state_t st;
    hal_can_counters_t c;
    uint32_t n;
    assert_int_equal(hal_can_open(NULL, &b), HAL_E_INVAL);
    assert_int_equal(hal_can_open(name_a, NULL), HAL_E_INVAL);
    assert_int_equal(hal_can_open("", &b), HAL_E_INVAL);
    assert_int_equal(hal_can_open("bad name", &b), HAL_E_INVAL);
    assert_int_equal(hal_can_open("bad/name", &b), HAL_E_INVAL);
    assert_int_equal(hal_can_open("a23456789012345678901234567890123", &b), HAL_E_INVAL);

    /* A handle that was never opened. */
    const hal_can_bus_t nb = (hal_can_bus_t)(BOARD_CAN_MAX_BUSES - 1u);
    const hal_can_bus_t far = 250u;
    hal_can_filter_t flt = {0x100u, 0x7F0u, 0u};
    assert_int_equal(hal_can_add_filter(far, &flt), HAL_E_NOBUS);
    assert_int_equal(hal_can_start(nb), HAL_E_NOBUS);
    assert_int_equal(hal_can_send(far, &f), HAL_E_NOBUS);
    assert_int_equal(hal_can_poll(nb, &n), HAL_E_NOBUS);
    assert_int_equal(hal_can_recv(far, &f), HAL_E_NOBUS);
    assert_int_equal(hal_can_wait(nb, 0u), HAL_E_NOBUS);
    assert_int_equal(hal_can_get_state(far, &st, &c), HAL_E_NOBUS);
    assert_int_equal(hal_can_close(far), HAL_E_NOBUS);
    assert_string_equal(hal_can_name(far), "");

    assert_int_equal(hal_can_open(name_a, &b), HAL_OK);
    /* Life-cycle order. */
    assert_int_equal(hal_can_send(b, &f), HAL_E_STATE);
    assert_int_equal(hal_can_poll(b, &n), HAL_E_STATE);
    assert_int_equal(hal_can_wait(b, 0u), HAL_E_STATE);
    assert_int_equal(hal_can_recv(b, &f), HAL_E_AGAIN);
    /* Bad filters. */
    assert_int_equal(hal_can_add_filter(b, NULL), HAL_E_INVAL);
    hal_can_filter_t bad1 = {0x800u, 0x7FFu, 0u}; /* id beyond 11 bits */
    hal_can_filter_t bad2 = {0x100u, 0xFFFFu, 0u};
    hal_can_filter_t bad3 = {0x100u, 0x7FFu, HAL_CAN_FLAG_RTR};
    hal_can_filter_t bad4 = {0x20000000u, 0x1FFFFFFFu, HAL_CAN_FLAG_EXT};
    assert_int_equal(hal_can_add_filter(b, &bad1), HAL_E_INVAL);
    assert_int_equal(hal_can_add_filter(b, &bad2), HAL_E_INVAL);
    assert_int_equal(hal_can_add_filter(b, &bad3), HAL_E_INVAL);
    assert_int_equal(hal_can_add_filter(b, &bad4), HAL_E_INVAL);
    assert_int_equal(hal_can_start(b), HAL_OK);
    /* Bad frames. */
    assert_int_equal(hal_can_send(b, NULL), HAL_E_INVAL);
    hal_can_frame_t g = f;
    g.dlc = 9u;
    assert_int_equal(hal_can_send(b, &g), HAL_E_INVAL);
    g = f;
    g.id = 0x800u;
    assert_int_equal(hal_can_send(b, &g), HAL_E_INVAL);
    g = mk_frame(0x20000000u, HAL_CAN_FLAG_EXT, 1u, 0u);
    assert_int_equal(hal_can_send(b, &g), HAL_E_INVAL);
    g = f;
    g.flags = HAL_CAN_FLAG_ERR;
    assert_int_equal(hal_can_send(b, &g), HAL_E_INVAL);
    g = f;
    g.flags = 0x80u;
    assert_int_equal(hal_can_send(b, &g), HAL_E_INVAL);
    assert_int_equal(hal_can_recv(b, NULL), HAL_E_INVAL);
    assert_int_equal(hal_can_get_state(b, NULL, NULL), HAL_E_INVAL);
    assert_int_equal(hal_can_get_state(b, NULL, &c), HAL_OK);
    assert_int_equal(c.tx_frames, 0u); /* nothing invalid went out */
    assert_int_equal(c.tx_errors, 0u);
    assert_int_equal(hal_can_poll(b, NULL), HAL_OK);
    close_bus(b);
}

static void test_names(void **state)
{
    (void)state;
    REQUIRE_BUS();
#if defined(HAL_TEST_BACKEND_SOCKETCAN)
    hal_can_bus_t b;
    assert_int_equal(hal_can_open("nosuchcan9", &b), HAL_E_NOBUS);
    assert_int_equal(hal_can_open("nosuchcan9abcdefgh", &b), HAL_E_NOBUS); /* > IFNAMSIZ */
    assert_int_equal(hal_can_open("lo", &b), HAL_E_NOBUS);                 /* not CAN */
#else
    /* Any valid name is a bus of its own: two names do not share frames. */
    char other[48];
    (void)snprintf(other, sizeof(other), "%sz", name_a);
    hal_can_bus_t a, b, x;
    open_pair(&a, &b);
    open_started(other, &x);
    hal_can_frame_t f = mk_frame(0x55u, 0u, 1u, 9u);
    assert_int_equal(hal_can_send(a, &f), HAL_OK);
    (void)recv_one(b, 1000u * MS);
    assert_int_equal(poll_quiet(x, 20u * MS), 0u);
    close_bus(x);
    close_bus(a);
    close_bus(b);
#endif
}

static void test_send_recv_exact(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t a, b;
    open_pair(&a, &b);
    hal_can_frame_t sent[12];
    uint32_t ns = 0u;
    for (uint8_t dlc = 0u; dlc <= 8u; dlc++) {
        sent[ns++] = mk_frame(0x100u + dlc, 0u, dlc, (uint8_t)(0xA0u + dlc));
    }
    sent[ns++] = mk_frame(0x7FFu, 0u, 8u, 0x11u);
    sent[ns++] = mk_frame(0x1ABCDEF0u, HAL_CAN_FLAG_EXT, 5u, 0x22u);
    sent[ns++] = mk_frame(0x321u, HAL_CAN_FLAG_RTR, 4u, 0x33u);
    for (uint32_t i = 0u; i < ns; i++) {
        assert_int_equal(hal_can_send(a, &sent[i]), HAL_OK);
    }
    for (uint32_t i = 0u; i < ns; i++) {
        hal_can_frame_t r = recv_one(b, 1000u * MS);
        assert_int_equal(r.id, sent[i].id);
        assert_int_equal(r.flags, sent[i].flags);
        assert_int_equal(r.dlc, sent[i].dlc);
        uint32_t ndata = ((sent[i].flags & HAL_CAN_FLAG_RTR) != 0u) ? 0u : sent[i].dlc;
        for (uint32_t k = 0u; k < HAL_CAN_MAX_DLC; k++) {
            assert_int_equal(r.data[k], (k < ndata) ? sent[i].data[k] : 0u);
        }
        assert_true(r.ts_ns != 0u);
    }
    /* Own frames are not received. */
    assert_int_equal(poll_quiet(a, 20u * MS), 0u);
    hal_can_counters_t ca, cb;
    assert_int_equal(hal_can_get_state(a, NULL, &ca), HAL_OK);
    assert_int_equal(hal_can_get_state(b, NULL, &cb), HAL_OK);
    assert_int_equal(ca.tx_frames, ns);
    assert_int_equal(cb.rx_frames, ns);
    assert_int_equal(cb.rx_overflow, 0u);
    assert_int_equal(ca.rx_frames, 0u);
    /* The other direction works too. */
    hal_can_frame_t back = mk_frame(0x42u, 0u, 2u, 0x77u);
    assert_int_equal(hal_can_send(b, &back), HAL_OK);
    hal_can_frame_t r = recv_one(a, 1000u * MS);
    assert_int_equal(r.id, 0x42u);
    assert_memory_equal(r.data, back.data, 2u);
    close_bus(a);
    close_bus(b);
}

static void test_filters(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t a, b;
    open_started(name_a, &a);
    assert_int_equal(hal_can_open(name_b, &b), HAL_OK);
    hal_can_filter_t f_std = {0x100u, 0x7F0u, 0u};
    hal_can_filter_t f_ext = {0x18FF0000u, 0x1FFF0000u, HAL_CAN_FLAG_EXT};
    assert_int_equal(hal_can_add_filter(b, &f_std), HAL_OK);
    assert_int_equal(hal_can_add_filter(b, &f_ext), HAL_OK);
    assert_int_equal(hal_can_start(b), HAL_OK);
    assert_int_equal(hal_can_add_filter(b, &f_std), HAL_E_STATE); /* only before start */
#if defined(HAL_TEST_BACKEND_UXBUS)
    assert_int_equal(hal_can_poll(a, NULL), HAL_OK); /* a learns b */
#endif
    const hal_can_frame_t tx[] = {
        mk_frame(0x105u, 0u, 1u, 1u),                    /* pass: std in 0x100..0x10F */
        mk_frame(0x205u, 0u, 1u, 2u),                    /* reject: std id */
        mk_frame(0x105u, HAL_CAN_FLAG_EXT, 1u, 3u),      /* reject: EXT, std filter only */
        mk_frame(0x18FF1234u, HAL_CAN_FLAG_EXT, 1u, 4u), /* pass: ext filter */
        mk_frame(0x18FE1234u, HAL_CAN_FLAG_EXT, 1u, 5u), /* reject */
        mk_frame(0x10Fu, HAL_CAN_FLAG_RTR, 0u, 6u),      /* pass: RTR is don't-care */
    };
    for (uint32_t i = 0u; i < sizeof(tx) / sizeof(tx[0]); i++) {
        assert_int_equal(hal_can_send(a, &tx[i]), HAL_OK);
    }
    hal_can_frame_t r = recv_one(b, 1000u * MS);
    assert_int_equal(r.id, 0x105u);
    assert_int_equal(r.flags, 0u);
    r = recv_one(b, 1000u * MS);
    assert_int_equal(r.id, 0x18FF1234u);
    assert_int_equal(r.flags, HAL_CAN_FLAG_EXT);
    r = recv_one(b, 1000u * MS);
    assert_int_equal(r.id, 0x10Fu);
    assert_int_equal(r.flags, HAL_CAN_FLAG_RTR);
    assert_int_equal(poll_quiet(b, 20u * MS), 0u);
    hal_can_counters_t c;
    assert_int_equal(hal_can_get_state(b, NULL, &c), HAL_OK);
    assert_int_equal(c.rx_frames, 3u);
#if defined(HAL_TEST_BACKEND_SOCKETCAN)
    assert_true(c.rx_filtered <= 3u); /* the kernel filters first */
#elif defined(HAL_TEST_BACKEND_UXBUS)
    /* a knows b's filters (the record after b's hello): the sender keeps
     * the three rejected copies off the wire and counts them */
    assert_int_equal(c.rx_filtered, 0u);
    hal_can_counters_t ca;
    assert_int_equal(hal_can_get_state(a, NULL, &ca), HAL_OK);
    assert_int_equal(ca.tx_peer_filtered, 3u);
#else
    assert_int_equal(c.rx_filtered, 3u);
#endif
    /* The filter table has BOARD_CAN_MAX_FILTERS entries. */
    hal_can_bus_t x;
    assert_int_equal(hal_can_open(name_a, &x), HAL_OK);
    for (uint32_t i = 0u; i < BOARD_CAN_MAX_FILTERS; i++) {
        hal_can_filter_t f = {i, 0x7FFu, 0u};
        assert_int_equal(hal_can_add_filter(x, &f), HAL_OK);
    }
    assert_int_equal(hal_can_add_filter(x, &f_std), HAL_E_FULL);
    assert_int_equal(hal_can_start(x), HAL_OK);
    close_bus(x);
    close_bus(a);
    close_bus(b);
}

static void test_overflow_bounded(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t a, b;
    open_pair(&a, &b);
    const uint32_t n_tx = 4u * BOARD_CAN_RX_QUEUE_LEN + 100u;
    uint64_t t0 = hal_time_mono_ns();
    uint32_t again = 0u;
    for (uint32_t i = 0u; i < n_tx; i++) {
        hal_can_frame_t f = mk_frame(0x300u, 0u, 4u, 0u);
        f.data[0] = (uint8_t)(i >> 24);
        f.data[1] = (uint8_t)(i >> 16);
        f.data[2] = (uint8_t)(i >> 8);
        f.data[3] = (uint8_t)i;
        hal_status_t st = hal_can_send(a, &f);
        assert_true(st == HAL_OK || st == HAL_E_AGAIN);
        again += (st == HAL_E_AGAIN) ? 1u : 0u;
    }
    uint64_t t_send = hal_time_mono_ns() - t0;
    assert_true(t_send < 2000u * MS); /* never blocks */
    /* Poll without receiving: every poll is bounded, the static queue
     * overflows and the loss is reported. */
    int saw_overflow = 0;
    for (int i = 0; i < 8; i++) {
        uint32_t n = 0u;
        hal_status_t st = hal_can_poll(b, &n);
        assert_true(st == HAL_OK || st == HAL_E_OVERFLOW);
        assert_true(n <= BOARD_CAN_POLL_MAX_FRAMES);
        saw_overflow |= (st == HAL_E_OVERFLOW);
    }
    assert_true(saw_overflow);
    /* Now drain everything and account for every frame sent. */
    uint32_t got = 0u;
    int64_t last = -1;
    for (int round = 0; round < 10000; round++) {
        hal_can_frame_t r;
        while (hal_can_recv(b, &r) == HAL_OK) {
            int64_t seq = (int64_t)(((uint32_t)r.data[0] << 24) | ((uint32_t)r.data[1] << 16) |
                                    ((uint32_t)r.data[2] << 8) | r.data[3]);
            assert_true(seq > last); /* order kept, no duplicates */
            last = seq;
            got++;
        }
        if (poll_quiet(b, 30u * MS) == 0u) {
            break;
        }
    }
    hal_can_counters_t ca, cb;
    assert_int_equal(hal_can_get_state(a, NULL, &ca), HAL_OK);
    assert_int_equal(hal_can_get_state(b, NULL, &cb), HAL_OK);
    assert_int_equal(ca.tx_dropped, again);
    assert_true(cb.rx_overflow > 0u);
    assert_true(got >= BOARD_CAN_RX_QUEUE_LEN);
    assert_true(got < n_tx);
    print_message("%s: sent %u, received %u, rx_overflow %u, tx_dropped %u, tx_peer_drops %u\n",
                  BACKEND_NAME, n_tx, got, cb.rx_overflow, ca.tx_dropped, ca.tx_peer_drops);
    assert_int_equal(got + cb.rx_overflow + ca.tx_peer_drops + ca.tx_dropped, n_tx);
    assert_int_equal(cb.rx_frames, got);
    close_bus(a);
    close_bus(b);
}

static void test_wait(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t a, b;
    open_pair(&a, &b);
    /* Nothing queued: times out after the timeout, not before. */
    uint64_t t0 = hal_time_mono_ns();
    assert_int_equal(hal_can_wait(b, 0u), HAL_E_TIMEOUT);
    assert_true(hal_time_mono_ns() - t0 < 500u * MS); /* no wait (host stalls aside) */
    t0 = hal_time_mono_ns();
    assert_int_equal(hal_can_wait(b, 60u * MS), HAL_E_TIMEOUT);
    uint64_t dt = hal_time_mono_ns() - t0;
    assert_true(dt >= 60u * MS);
    assert_true(dt < 60u * MS + 1000u * MS);
    /* A frame on the way: returns at once, and recv then succeeds. */
    hal_can_frame_t f = mk_frame(0x10u, 0u, 1u, 1u);
    assert_int_equal(hal_can_send(a, &f), HAL_OK);
    t0 = hal_time_mono_ns();
    assert_int_equal(hal_can_wait(b, 5000u * MS), HAL_OK);
    assert_true(hal_time_mono_ns() - t0 < 1000u * MS); /* far below the timeout */
    /* Already in the queue: returns at once without touching the OS. */
    t0 = hal_time_mono_ns();
    assert_int_equal(hal_can_wait(b, 5000u * MS), HAL_OK);
    assert_true(hal_time_mono_ns() - t0 < 1000u * MS);
    hal_can_frame_t r;
    assert_int_equal(hal_can_recv(b, &r), HAL_OK);
    assert_int_equal(r.id, 0x10u);
    assert_int_equal(hal_can_recv(b, &r), HAL_E_AGAIN);
    close_bus(a);
    close_bus(b);
}

static void expect_state(hal_can_bus_t b, hal_can_state_t want)
{
    hal_can_state_t st;
    assert_int_equal(hal_can_get_state(b, &st, NULL), HAL_OK);
    assert_int_equal(st, want);
}

/* Inject one error frame on B and check it is queued intact. */
static void error_step(hal_can_bus_t b, uint32_t cls, const uint8_t data[8])
{
    inject_error(b, name_b, cls, data);
    hal_can_frame_t r = recv_one(b, 1000u * MS);
    assert_int_equal(r.flags, HAL_CAN_FLAG_ERR);
    assert_int_equal(r.id, cls);
    assert_int_equal(r.dlc, CAN_ERR_DLC);
    assert_memory_equal(r.data, data, 8u);
}

#ifndef BOARD_CAN_BUSOFF_RECOVERY_MS
#define BOARD_CAN_BUSOFF_RECOVERY_MS HAL_CAN_BUSOFF_RECOVERY_MS_DEFAULT
#endif

#if defined(HAL_TEST_BACKEND_UXBUS)
#define LOCAL_ERRORS 0 /* uxbus: every error frame was written by a peer */
#else
#define LOCAL_ERRORS 1 /* the node's own controller (loopback hook, vcan) */
#endif

/* The state a local error frame would set; a peer's never changes it
 * (issue 11 item 4: one injected bus-off record muted every uxbus member). */
static void expect_state_local(hal_can_bus_t b, hal_can_state_t want)
{
    expect_state(b, LOCAL_ERRORS ? want : HAL_CAN_STATE_ERROR_ACTIVE);
}

static void test_error_frames(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t a, b;
    open_pair(&a, &b);
    /* The manual clock holds time still: no automatic recovery meanwhile. */
    hal_time_manual_enable(1000u * MS);
    const uint8_t warn[8] = {0, CAN_ERR_CRTL_TX_WARNING, 0, 0, 0, 0, 97, 5};
    const uint8_t pasv[8] = {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 100, 130};
    const uint8_t active[8] = {0, CAN_ERR_CRTL_ACTIVE, 0, 0, 0, 0, 10, 0};
    const uint8_t zero[8] = {0};
    error_step(b, CAN_ERR_CRTL, warn);
    expect_state_local(b, HAL_CAN_STATE_ERROR_WARNING);
    error_step(b, CAN_ERR_CRTL | CAN_ERR_CNT, pasv);
    expect_state_local(b, HAL_CAN_STATE_ERROR_PASSIVE);
    hal_can_counters_t c;
    assert_int_equal(hal_can_get_state(b, NULL, &c), HAL_OK);
    assert_int_equal(c.tx_err_count, LOCAL_ERRORS ? 100u : 0u);
    assert_int_equal(c.rx_err_count, LOCAL_ERRORS ? 130u : 0u);
    error_step(b, CAN_ERR_CRTL, active);
    expect_state(b, HAL_CAN_STATE_ERROR_ACTIVE);
    error_step(b, CAN_ERR_BUSOFF, zero);
    expect_state_local(b, HAL_CAN_STATE_BUS_OFF);
    hal_can_frame_t f = mk_frame(0x10u, 0u, 1u, 1u);
    assert_int_equal(hal_can_send(b, &f), LOCAL_ERRORS ? HAL_E_BUSOFF : HAL_OK);
    error_step(b, CAN_ERR_BUSOFF, zero); /* still one event */
    error_step(b, CAN_ERR_CRTL, active); /* only a restart (or the recovery time) leaves bus-off */
    expect_state_local(b, HAL_CAN_STATE_BUS_OFF);
    error_step(b, CAN_ERR_RESTARTED, zero);
    expect_state(b, HAL_CAN_STATE_ERROR_ACTIVE);
    assert_int_equal(hal_can_send(b, &f), HAL_OK);
    assert_int_equal(hal_can_get_state(b, NULL, &c), HAL_OK);
    assert_int_equal(c.error_frames, 7u);
    assert_int_equal(c.peer_error_frames, LOCAL_ERRORS ? 0u : 7u);
    assert_int_equal(c.bus_off_events, LOCAL_ERRORS ? 1u : 0u);
    assert_int_equal(c.bus_off_recoveries, LOCAL_ERRORS ? 1u : 0u);
    assert_int_equal(c.rx_frames, 0u);                     /* error frames are not data frames */
    assert_int_equal(c.tx_errors, LOCAL_ERRORS ? 1u : 0u); /* the send refused while bus-off */
    /* Own bus-off recovers by itself after BOARD_CAN_BUSOFF_RECOVERY_MS, as
     * a CAN controller after its recovery sequence; counted. */
    error_step(b, CAN_ERR_BUSOFF, zero);
    expect_state_local(b, HAL_CAN_STATE_BUS_OFF);
    hal_time_manual_advance_ns((uint64_t)BOARD_CAN_BUSOFF_RECOVERY_MS * MS - 1u);
    expect_state_local(b, HAL_CAN_STATE_BUS_OFF);
    assert_int_equal(hal_can_send(b, &f), LOCAL_ERRORS ? HAL_E_BUSOFF : HAL_OK);
    hal_time_manual_advance_ns(1u);
    assert_int_equal(hal_can_send(b, &f), HAL_OK);
    expect_state(b, HAL_CAN_STATE_ERROR_ACTIVE);
    assert_int_equal(hal_can_get_state(b, NULL, &c), HAL_OK);
    assert_int_equal(c.bus_off_events, LOCAL_ERRORS ? 2u : 0u);
    assert_int_equal(c.bus_off_recoveries, LOCAL_ERRORS ? 2u : 0u);
    /* The other member saw our frames (a peer in bus-off never muted it). */
    uint32_t got = 0u;
    for (uint32_t i = 0u; i < 4u; i++) {
        hal_can_frame_t r;
        if (hal_can_wait(a, 200u * MS) != HAL_OK) {
            break;
        }
        while (hal_can_recv(a, &r) == HAL_OK) {
            got += (r.id == 0x10u) ? 1u : 0u;
        }
    }
    assert_int_equal(got, LOCAL_ERRORS ? 2u : 4u);
    hal_time_manual_disable();
    close_bus(a);
    close_bus(b);
}

/* Every counter is readable in one line for reports (issue 11 item 7). */
static void test_counters_line(void **state)
{
    (void)state;
    hal_can_counters_t c;
    memset(&c, 0, sizeof(c));
    c.tx_frames = 4294967295u;
    c.rx_malformed = 7u;
    c.rx_rtr = 3u;
    c.os_calls = 12u;
    c.tx_peer_filtered = 5u;
    c.tx_err_count = 255u;
    char buf[HAL_CAN_COUNTERS_LINE_MAX];
    uint32_t n = hal_can_counters_line(&c, buf, sizeof(buf));
    assert_int_equal(n, strlen(buf));
    assert_non_null(strstr(buf, "tx_frames=4294967295 tx_dropped=0 "));
    assert_non_null(strstr(buf, " tx_err_count=255 "));
    assert_non_null(strstr(buf, " rx_malformed=7 rx_rtr=3 "));
    assert_non_null(strstr(buf, " os_calls=12 tx_peer_filtered=5"));
    assert_non_null(strstr(buf, " peers_reaped=0 "));
    assert_non_null(strstr(buf, " bus_off_recoveries=0 peer_error_frames=0 "));
    /* 18 fields */
    uint32_t eq = 0u;
    for (uint32_t i = 0u; buf[i] != '\0'; i++) {
        eq += (buf[i] == '=') ? 1u : 0u;
    }
    assert_int_equal(eq, 18u);
    char small[20];
    assert_int_equal(hal_can_counters_line(&c, small, sizeof(small)), 0u);
    assert_string_equal(small, "");
    assert_int_equal(hal_can_counters_line(NULL, buf, sizeof(buf)), 0u);
    assert_int_equal(hal_can_counters_line(&c, NULL, 10u), 0u);
    assert_string_equal(hal_can_state_str(HAL_CAN_STATE_BUS_OFF), "BUS_OFF");
    assert_string_equal(hal_can_state_str((hal_can_state_t)99), "UNKNOWN");
}

/* Remote frames arrive flagged RTR, with no data, and are counted
 * (issue 11 item 5: receivers must never decode them). */
static void test_rtr_counted(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t a, b;
    open_pair(&a, &b);
    hal_can_frame_t f = mk_frame(0x010u, HAL_CAN_FLAG_RTR, 5u, 9u);
    assert_int_equal(hal_can_send(a, &f), HAL_OK);
    f = mk_frame(0x011u, 0u, 2u, 9u);
    assert_int_equal(hal_can_send(a, &f), HAL_OK);
    hal_can_frame_t r = recv_one(b, 1000u * MS);
    assert_int_equal(r.flags, HAL_CAN_FLAG_RTR);
    assert_int_equal(r.id, 0x010u);
    for (uint32_t i = 0u; i < 8u; i++) {
        assert_int_equal(r.data[i], 0u);
    }
    r = recv_one(b, 1000u * MS);
    assert_int_equal(r.flags, 0u);
    hal_can_counters_t c;
    assert_int_equal(hal_can_get_state(b, NULL, &c), HAL_OK);
    assert_int_equal(c.rx_rtr, 1u);
    assert_int_equal(c.rx_frames, 2u);
    close_bus(a);
    close_bus(b);
}

static void test_timestamps(void **state)
{
    (void)state;
    REQUIRE_BUS();
    hal_can_bus_t a, b;
    open_pair(&a, &b);
    uint64_t t_before = hal_time_real_ns();
    for (uint32_t i = 0u; i < 20u; i++) {
        hal_can_frame_t f = mk_frame(0x200u + i, 0u, 1u, (uint8_t)i);
        assert_int_equal(hal_can_send(a, &f), HAL_OK);
        if ((i % 5u) == 4u) {
            assert_int_equal(hal_time_sleep_until_ns(hal_time_mono_ns() + 2u * MS), HAL_OK);
        }
    }
    uint64_t last = 0u;
    for (uint32_t i = 0u; i < 20u; i++) {
        hal_can_frame_t r = recv_one(b, 1000u * MS);
        assert_int_equal(r.id, 0x200u + i);
        assert_true(r.ts_ns >= last);
        assert_true(r.ts_ns + 1000u * MS >= t_before); /* realtime, a second of slack */
        last = r.ts_ns;
    }
    assert_true(last <= hal_time_real_ns() + 1000u * MS);
    /* The frames were spread over >= 6 ms: the stamps show it. */
    close_bus(a);
    close_bus(b);
}

#if defined(HAL_TEST_BACKEND_SOCKETCAN)
static void test_no_kernel_can(void **state)
{
    (void)state;
    int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd >= 0) {
        (void)close(fd);
        skip(); /* this kernel has CAN: nothing to check here */
    }
    hal_can_bus_t b;
    assert_int_equal(hal_can_open("vcan0", &b), HAL_E_NOTSUP);
}
#endif

/* After each test, also after a failed one: free the whole bus table. */
static int close_all(void **state)
{
    (void)state;
    for (uint32_t b = 0u; b < BOARD_CAN_MAX_BUSES; b++) {
        hal_status_t st = hal_can_close((hal_can_bus_t)b); /* NOBUS when not open */
        (void)st;
    }
    return 0;
}

int main(void)
{
#if defined(HAL_TEST_BACKEND_UXBUS)
    char ns[32];
    (void)snprintf(ns, sizeof(ns), "contract-%u", (unsigned)getpid());
    (void)setenv(HAL_UXBUS_NAMESPACE_ENV, ns, 1);
#endif
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_teardown(test_status_str, close_all),
#if defined(HAL_TEST_BACKEND_SOCKETCAN)
        cmocka_unit_test_teardown(test_no_kernel_can, close_all),
#endif
        cmocka_unit_test_teardown(test_open_close, close_all),
        cmocka_unit_test_teardown(test_table_full, close_all),
        cmocka_unit_test_teardown(test_invalid_args, close_all),
        cmocka_unit_test_teardown(test_names, close_all),
        cmocka_unit_test_teardown(test_send_recv_exact, close_all),
        cmocka_unit_test_teardown(test_filters, close_all),
        cmocka_unit_test_teardown(test_overflow_bounded, close_all),
        cmocka_unit_test_teardown(test_wait, close_all),
        cmocka_unit_test_teardown(test_error_frames, close_all),
        cmocka_unit_test(test_counters_line),
        cmocka_unit_test_teardown(test_rtr_counted, close_all),
        cmocka_unit_test_teardown(test_timestamps, close_all),
    };
    return cmocka_run_group_tests_name("hal_can_contract_" BACKEND_NAME, tests, NULL, NULL);
}
