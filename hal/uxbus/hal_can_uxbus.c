/* uxbus CAN backend: a bus of UNIX-domain SOCK_SEQPACKET sockets in the
 * abstract namespace, no broker, no IP.
 *
 * Each member (one hal_can_open) claims a slot s of bus B by binding a
 * listening socket to "\0[<ns>/]pssm-uxbus/B/s" (EADDRINUSE: taken, try the
 * next; the kernel frees the name when the owner dies).  Every ordered pair of
 * members has one connection, opened by the sender: member i sends on
 * out[j], a connection to j's listener, and reads what j sends on a
 * connection it accepted.  The first record of a connection is an 8-byte
 * hello naming the sender's slot; then each record is one struct can_frame,
 * byte for byte.  At start a member connects to every bound slot (hello
 * JOIN); a member that accepts a JOIN connects back (hello REPLY), replacing
 * a stale connection to a dead owner of that slot.  Connected SOCK_SEQPACKET
 * pairs are limited by the socket buffer (~270 frames), not by
 * net.unix.max_dgram_qlen (10), which rules out unconnected datagrams.
 *
 * Send is MSG_DONTWAIT to every connected peer: a peer whose queue is full
 * loses that copy (counted), a peer that died (EPIPE) is forgotten.
 */
#define _GNU_SOURCE /* accept4 */
#include "hal_can_uxbus.h"

#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "board_config.h"
#include "hal_can_impl.h"
#include "hal_can_wire.h"
#include "hal_log.h"
#include "hal_posix_io.h"

#if (HAL_UXBUS_MAX_SLOTS < 2u) || (HAL_UXBUS_MAX_SLOTS > 100u)
#error "HAL_UXBUS_MAX_SLOTS must be 2..100 (two decimal digits in the name)"
#endif

#define HAL_UXBUS_NS_MAX      48u     /* longest namespace prefix */
#define HAL_UXBUS_BURST       32u     /* frames read from one connection before moving on */
#define HAL_UXBUS_CTRL_BUDGET 4u      /* control/malformed records per connection per read */
#define HAL_UXBUS_FLUSH_MAX   100000u /* records discarded at start, at most */
#define HAL_UXBUS_NO_SLOT     0xFFu

typedef struct {
    int listen_fd;
    uint8_t slot;
    uint8_t started;
    int out_fd[HAL_UXBUS_MAX_SLOTS]; /* indexed by peer slot */
    int in_fd[HAL_UXBUS_MAX_SLOTS];  /* accepted connections, any order */
    uint8_t in_slot[HAL_UXBUS_MAX_SLOTS];
    uint32_t cur;   /* in_fd index being read */
    uint32_t burst; /* frames taken from cur in a row */
    uint64_t last_ts_ns;
    char name[HAL_CAN_NAME_MAX + 1u];
    char ns[HAL_UXBUS_NS_MAX + 1u]; /* namespace prefix, fixed at open */
} hal_ux_port_t;

static hal_ux_port_t hal_ux_ports[BOARD_CAN_MAX_BUSES];

/* Append SRC to BUF of CAP bytes holding *POS characters, keeping one byte
 * for the terminating NUL; false (BUF unchanged) when it does not fit. */
static bool hal_ux_put(char *buf, size_t cap, size_t *pos, const char *src)
{
    size_t n = strlen(src);
    if (n >= (cap - *pos)) {
        return false;
    }
    memcpy(&buf[*pos], src, n);
    *pos += n;
    buf[*pos] = '\0';
    return true;
}

/* Append V in decimal (no stdio in the backend). */
static bool hal_ux_put_u32(char *buf, size_t cap, size_t *pos, uint32_t v)
{
    static const char digits[] = "0123456789";
    char text[11]; /* 4294967295 and the NUL */
    uint32_t i = 10u;
    uint32_t rest = v;
    text[10] = '\0';
    do {
        i--;
        text[i] = digits[rest % 10u];
        rest /= 10u;
    } while ((rest != 0u) && (i > 0u));
    return hal_ux_put(buf, cap, pos, &text[i]);
}

/* Address of SLOT on BUS_NAME in namespace NS (may be NULL or ""):
 * "\0[<ns>/]pssm-uxbus/<bus>/<slot>". */
static hal_status_t hal_ux_address(const char *ns, const char *bus_name, uint32_t slot,
                                   struct sockaddr_un *addr, socklen_t *len)
{
    memset(addr, 0, sizeof(*addr));
    addr->sun_family = AF_UNIX;
    char *path = &addr->sun_path[1];
    const size_t cap = sizeof(addr->sun_path) - 1u;
    size_t n = 0u;
    bool ok = true;
    if ((ns != NULL) && (ns[0] != '\0')) {
        ok = hal_ux_put(path, cap, &n, ns) && hal_ux_put(path, cap, &n, "/");
    }
    ok = ok && hal_ux_put(path, cap, &n, "pssm-uxbus/") && hal_ux_put(path, cap, &n, bus_name) &&
         hal_ux_put(path, cap, &n, "/") && hal_ux_put_u32(path, cap, &n, slot);
    if (!ok) {
        return HAL_E_INVAL;
    }
    *len = (socklen_t)(offsetof(struct sockaddr_un, sun_path) + 1u + n);
    return HAL_OK;
}

/* The namespace prefix from the environment; NULL when it is too long. */
static const char *hal_ux_namespace(void)
{
    const char *ns = getenv(HAL_UXBUS_NAMESPACE_ENV);
    if (ns == NULL) {
        return "";
    }
    if (strlen(ns) > HAL_UXBUS_NS_MAX) {
        hal_log("uxbus: %s longer than %u characters", HAL_UXBUS_NAMESPACE_ENV, HAL_UXBUS_NS_MAX);
        return NULL;
    }
    return ns;
}

hal_status_t hal_can_uxbus_address(const char *bus_name, uint32_t slot, struct sockaddr_un *addr,
                                   socklen_t *len)
{
    const char *ns = hal_ux_namespace();
    if ((ns == NULL) || (bus_name == NULL) || (addr == NULL) || (len == NULL) ||
        (slot >= HAL_UXBUS_MAX_SLOTS)) {
        return HAL_E_INVAL;
    }
    return hal_ux_address(ns, bus_name, slot, addr, len);
}

static void hal_ux_close_fd(int *fd)
{
    if (*fd >= 0) {
        (void)close(*fd);
        *fd = -1;
    }
}

static void hal_ux_reset(hal_ux_port_t *p)
{
    memset(p, 0, sizeof(*p));
    p->listen_fd = -1;
    for (uint32_t i = 0u; i < HAL_UXBUS_MAX_SLOTS; i++) {
        p->out_fd[i] = -1;
        p->in_fd[i] = -1;
        p->in_slot[i] = HAL_UXBUS_NO_SLOT;
    }
}

hal_status_t hal_can_impl_open(hal_can_bus_t bus, const char *ifname)
{
    hal_ux_port_t *p = &hal_ux_ports[bus];
    hal_ux_reset(p);
    (void)strncpy(p->name, ifname, HAL_CAN_NAME_MAX);
    const char *ns = hal_ux_namespace();
    if (ns == NULL) {
        return HAL_E_INVAL;
    }
    (void)strncpy(p->ns, ns, HAL_UXBUS_NS_MAX);
    for (uint32_t s = 0u; s < HAL_UXBUS_MAX_SLOTS; s++) {
        struct sockaddr_un a;
        socklen_t alen;
        if (hal_ux_address(p->ns, ifname, s, &a, &alen) != HAL_OK) {
            hal_log("uxbus: open '%s': socket name too long", ifname);
            return HAL_E_INVAL;
        }
        int fd = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
        if (fd < 0) {
            hal_log("uxbus: open '%s': socket(AF_UNIX, SOCK_SEQPACKET) failed: %s", ifname,
                    strerror(errno));
            return HAL_E_IO;
        }
        if (bind(fd, (const struct sockaddr *)&a, alen) != 0) {
            int err = errno;
            (void)close(fd);
            if (err == EADDRINUSE) {
                continue;
            }
            hal_log("uxbus: open '%s': bind slot %u failed: %s", ifname, s, strerror(err));
            return HAL_E_IO;
        }
        if (listen(fd, (int)HAL_UXBUS_MAX_SLOTS) != 0) {
            hal_log("uxbus: open '%s': listen failed: %s", ifname, strerror(errno));
            (void)close(fd);
            return HAL_E_IO;
        }
        p->listen_fd = fd;
        p->slot = (uint8_t)s;
        return HAL_OK;
    }
    hal_log("uxbus: open '%s': all %u slots of the bus are taken", ifname, HAL_UXBUS_MAX_SLOTS);
    return HAL_E_FULL;
}

hal_status_t hal_can_impl_set_filters(hal_can_bus_t bus, const hal_can_filter_t *flt, uint32_t n)
{
    /* Every member gets every frame; the shared layer filters in software. */
    (void)bus;
    (void)flt;
    (void)n;
    return HAL_OK;
}

/* Open (or replace) the connection to SLOT and introduce ourselves. */
static void hal_ux_connect(hal_ux_port_t *p, uint32_t slot, uint8_t hello_type)
{
    struct sockaddr_un a;
    socklen_t alen;
    if ((slot == p->slot) || (hal_ux_address(p->ns, p->name, slot, &a, &alen) != HAL_OK)) {
        return;
    }
    hal_ux_close_fd(&p->out_fd[slot]);
    int fd = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) {
        return;
    }
    if (connect(fd, (const struct sockaddr *)&a, alen) != 0) {
        /* ECONNREFUSED / ENOENT: nobody there; EAGAIN: its backlog is full */
        (void)close(fd);
        return;
    }
    hal_uxbus_hello_t h = {{HAL_UXBUS_MAGIC0, HAL_UXBUS_MAGIC1, HAL_UXBUS_MAGIC2, HAL_UXBUS_MAGIC3},
                           HAL_UXBUS_VERSION,
                           hello_type,
                           p->slot,
                           0u};
    if (send(fd, &h, sizeof(h), MSG_DONTWAIT | MSG_NOSIGNAL) != (ssize_t)sizeof(h)) {
        (void)close(fd);
        return;
    }
    p->out_fd[slot] = fd;
}

/* Accept pending connections (bounded by the table); 1 if any was added. */
static int hal_ux_accept(hal_ux_port_t *p)
{
    int added = 0;
    for (uint32_t i = 0u; i < HAL_UXBUS_MAX_SLOTS; i++) {
        if (p->in_fd[i] >= 0) {
            continue;
        }
        int fd = accept4(p->listen_fd, NULL, NULL, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) {
            break; /* EAGAIN: none pending */
        }
        int on = 1;
        (void)setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on));
        p->in_fd[i] = fd;
        p->in_slot[i] = HAL_UXBUS_NO_SLOT;
        added = 1;
    }
    return added;
}

typedef enum { UX_REC_FRAME, UX_REC_CONTROL, UX_REC_MALFORMED, UX_REC_EMPTY } hal_ux_rec_t;

static void hal_ux_hello(hal_ux_port_t *p, uint32_t idx, const hal_uxbus_hello_t *h)
{
    if ((h->slot >= HAL_UXBUS_MAX_SLOTS) || (h->slot == p->slot)) {
        return;
    }
    p->in_slot[idx] = h->slot;
    /* JOIN: (re)connect, the old link may lead to a dead owner of that slot.
     * REPLY: connect only when missing, so that hellos never ping-pong. */
    bool join = (h->type == HAL_UXBUS_HELLO_JOIN);
    bool reply_missing = (h->type == HAL_UXBUS_HELLO_REPLY) && (p->out_fd[h->slot] < 0);
    if (join || reply_missing) {
        hal_ux_connect(p, h->slot, HAL_UXBUS_HELLO_REPLY);
    }
}

/* Read one record from in_fd[idx]. */
static hal_ux_rec_t hal_ux_read_rec(hal_ux_port_t *p, uint32_t idx, hal_can_frame_t *frame)
{
    uint8_t buf[32];
    uint8_t cbuf[HAL_POSIX_CMSG_SPACE];
    struct iovec iov = {buf, sizeof(buf)};
    struct msghdr msg;
    memset(&msg, 0, sizeof(msg));
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = cbuf;
    msg.msg_controllen = sizeof(cbuf);
    ssize_t n = recvmsg(p->in_fd[idx], &msg, MSG_DONTWAIT);
    if ((n < 0) && ((errno == EAGAIN) || (errno == EWOULDBLOCK) || (errno == EINTR))) {
        return UX_REC_EMPTY;
    }
    if (n <= 0) {
        /* 0: the sender closed or died; < 0: reset */
        hal_ux_close_fd(&p->in_fd[idx]);
        p->in_slot[idx] = HAL_UXBUS_NO_SLOT;
        return UX_REC_EMPTY;
    }
    if ((msg.msg_flags & MSG_TRUNC) != 0) {
        return UX_REC_MALFORMED;
    }
    if ((size_t)n == sizeof(struct can_frame)) {
        struct can_frame cf;
        memcpy(&cf, buf, sizeof(cf));
        if (hal_can_from_wire(&cf, frame) != HAL_OK) {
            return UX_REC_MALFORMED;
        }
        uint64_t ts = hal_posix_rx_timestamp_ns(&msg);
        /* Several connections are read in turn: keep stamps non-decreasing. */
        if (ts < p->last_ts_ns) {
            ts = p->last_ts_ns;
        }
        p->last_ts_ns = ts;
        frame->ts_ns = ts;
        return UX_REC_FRAME;
    }
    if ((size_t)n == sizeof(hal_uxbus_hello_t)) {
        hal_uxbus_hello_t h;
        memcpy(&h, buf, sizeof(h));
        if ((h.magic[0] == HAL_UXBUS_MAGIC0) && (h.magic[1] == HAL_UXBUS_MAGIC1) &&
            (h.magic[2] == HAL_UXBUS_MAGIC2) && (h.magic[3] == HAL_UXBUS_MAGIC3) &&
            (h.version == HAL_UXBUS_VERSION)) {
            hal_ux_hello(p, idx, &h);
            return UX_REC_CONTROL;
        }
    }
    return UX_REC_MALFORMED;
}

/* One frame from any connection, round robin with bursts. */
static hal_status_t hal_ux_read_any(hal_ux_port_t *p, hal_can_frame_t *frame, uint32_t *n_malformed)
{
    for (uint32_t pass = 0u; pass < 2u; pass++) {
        for (uint32_t k = 0u; k <= HAL_UXBUS_MAX_SLOTS; k++) {
            uint32_t idx = p->cur;
            if ((p->in_fd[idx] >= 0) && (p->burst < HAL_UXBUS_BURST)) {
                for (uint32_t c = 0u; c < HAL_UXBUS_CTRL_BUDGET; c++) {
                    hal_ux_rec_t r = hal_ux_read_rec(p, idx, frame);
                    if (r == UX_REC_FRAME) {
                        p->burst++;
                        return HAL_OK;
                    }
                    if (r == UX_REC_MALFORMED) {
                        (*n_malformed)++;
                    }
                    if ((r == UX_REC_EMPTY) || (p->in_fd[idx] < 0)) {
                        break;
                    }
                }
            }
            p->cur = (p->cur + 1u) % HAL_UXBUS_MAX_SLOTS;
            p->burst = 0u;
            if (p->cur == 0u) {
                (void)hal_ux_accept(p); /* newcomers once per round */
            }
        }
        if (!hal_ux_accept(p)) {
            break;
        }
    }
    return HAL_E_AGAIN;
}

hal_status_t hal_can_impl_start(hal_can_bus_t bus)
{
    hal_ux_port_t *p = &hal_ux_ports[bus];
    /* Frames sent to us before start are discarded; hellos are honoured. */
    uint32_t dummy = 0u;
    for (uint32_t i = 0u; i < HAL_UXBUS_FLUSH_MAX; i++) {
        hal_can_frame_t f;
        if (hal_ux_read_any(p, &f, &dummy) != HAL_OK) {
            break;
        }
    }
    for (uint32_t s = 0u; s < HAL_UXBUS_MAX_SLOTS; s++) {
        if ((s != p->slot) && (p->out_fd[s] < 0)) {
            hal_ux_connect(p, s, HAL_UXBUS_HELLO_JOIN);
        }
    }
    p->started = 1u;
    return HAL_OK;
}

hal_status_t hal_can_impl_send(hal_can_bus_t bus, const hal_can_frame_t *frame,
                               uint32_t *n_peer_drops)
{
    hal_ux_port_t *p = &hal_ux_ports[bus];
    struct can_frame cf;
    hal_can_to_wire(frame, &cf);
    uint32_t drops = 0u;
    for (uint32_t s = 0u; s < HAL_UXBUS_MAX_SLOTS; s++) {
        if (p->out_fd[s] < 0) {
            continue;
        }
        ssize_t n = send(p->out_fd[s], &cf, sizeof(cf), MSG_DONTWAIT | MSG_NOSIGNAL);
        if (n == (ssize_t)sizeof(cf)) {
            continue;
        }
        if ((n < 0) && ((errno == EAGAIN) || (errno == EWOULDBLOCK) || (errno == ENOBUFS))) {
            drops++; /* that peer's queue is full */
        } else {
            hal_ux_close_fd(&p->out_fd[s]); /* EPIPE, ECONNRESET: the peer is gone */
        }
    }
    *n_peer_drops = drops;
    return HAL_OK;
}

hal_status_t hal_can_impl_read_nb(hal_can_bus_t bus, hal_can_frame_t *frame, uint32_t *n_malformed)
{
    return hal_ux_read_any(&hal_ux_ports[bus], frame, n_malformed);
}

hal_status_t hal_can_impl_wait(hal_can_bus_t bus, uint64_t timeout_ns)
{
    const hal_ux_port_t *p = &hal_ux_ports[bus];
    int fds[HAL_UXBUS_MAX_SLOTS + 1u];
    uint32_t n = 0u;
    fds[n] = p->listen_fd;
    n++;
    for (uint32_t i = 0u; i < HAL_UXBUS_MAX_SLOTS; i++) {
        if (p->in_fd[i] >= 0) {
            fds[n] = p->in_fd[i];
            n++;
        }
    }
    return hal_posix_wait_readable(fds, n, timeout_ns);
}

uint32_t hal_can_impl_rx_drops(hal_can_bus_t bus)
{
    (void)bus;
    return 0u; /* losses are seen by the sender (tx_peer_drops) */
}

void hal_can_impl_close(hal_can_bus_t bus)
{
    hal_ux_port_t *p = &hal_ux_ports[bus];
    hal_ux_close_fd(&p->listen_fd);
    for (uint32_t i = 0u; i < HAL_UXBUS_MAX_SLOTS; i++) {
        hal_ux_close_fd(&p->out_fd[i]);
        hal_ux_close_fd(&p->in_fd[i]);
    }
    hal_ux_reset(p);
}
