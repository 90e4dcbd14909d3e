/* hal_bench: CAN HAL costs, printed as a Markdown section.  One source,
 * built once per backend (HAL_BENCH_UXBUS / HAL_BENCH_LOOPBACK).
 *
 * uxbus, socketcan: round trips between two processes (fork): send a
 *           frame, the echo process answers, wait for the answer; then a
 *           windowed stream (32 frames in flight) for throughput.  socketcan
 *           uses $PSSM_CAN_IFACE (default vcan0).
 * loopback: send + poll + recv between two handles in one process, one
 *           frame at a time and in batches.
 *
 *   hal_bench [ROUND_TRIPS]   (default 100000) */
#include <errno.h>
#include <inttypes.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "board_config.h"
#include "hal_can.h"
#include "hal_time.h"

#define MAX_RT  1000000u
#define ID_PING 0x100u
#define ID_PONG 0x101u
#define ID_STOP 0x7FFu

static hal_can_frame_t mk(uint32_t id, uint32_t v)
{
    hal_can_frame_t f;
    memset(&f, 0, sizeof(f));
    f.id = id;
    f.dlc = 8u;
    f.data[0] = (uint8_t)(v >> 24);
    f.data[1] = (uint8_t)(v >> 16);
    f.data[2] = (uint8_t)(v >> 8);
    f.data[3] = (uint8_t)v;
    return f;
}

static int die(const char *what, hal_status_t st)
{
    (void)fprintf(stderr, "hal_bench: %s: %s\n", what, hal_status_str(st));
    return 2;
}

#if defined(HAL_BENCH_UXBUS) || defined(HAL_BENCH_SOCKETCAN)
/* Restore the max-heap below ROOT in V[0..N-1]; the depth bounds the loop. */
static void sift_u32(uint32_t *v, uint32_t root, uint32_t n)
{
    uint32_t r = root;
    while (((2u * r) + 1u) < n) {
        uint32_t child = (2u * r) + 1u;
        if (((child + 1u) < n) && (v[child] < v[child + 1u])) {
            child++;
        }
        if (v[r] >= v[child]) {
            break;
        }
        uint32_t t = v[r];
        v[r] = v[child];
        v[child] = t;
        r = child;
    }
}

/* Ascending heapsort (no qsort and its void * comparator, no recursion). */
static void sort_u32(uint32_t *v, uint32_t n)
{
    for (uint32_t k = n / 2u; k > 0u; k--) {
        sift_u32(v, k - 1u, n);
    }
    for (uint32_t end = n; end > 1u; end--) {
        uint32_t t = v[0];
        v[0] = v[end - 1u];
        v[end - 1u] = t;
        sift_u32(v, 0u, end - 1u);
    }
}

static double us(uint64_t ns)
{
    return (double)ns / 1000.0;
}

static int echo_child(const char *name)
{
    hal_can_bus_t b;
    if ((hal_can_open(name, &b) != HAL_OK) || (hal_can_start(b) != HAL_OK)) {
        return 10;
    }
    for (;;) {
        hal_status_t st = hal_can_wait(b, 5000000000u);
        if (st == HAL_E_TIMEOUT) {
            return 11;
        }
        if (st != HAL_OK) {
            return 12;
        }
        hal_can_frame_t f;
        while (hal_can_recv(b, &f) == HAL_OK) {
            if (f.id == ID_STOP) {
                return 0;
            }
            f.id = ID_PONG;
            if (hal_can_send(b, &f) != HAL_OK) {
                return 13;
            }
        }
    }
}

/* Wait for the next PONG; 0 on timeout. */
static int await_pong(hal_can_bus_t b, hal_can_frame_t *f)
{
    for (int i = 0; i < 1000; i++) {
        if (hal_can_recv(b, f) == HAL_OK) {
            if (f->id == ID_PONG) {
                return 1;
            }
            continue;
        }
        hal_status_t st = hal_can_wait(b, 1000000000u);
        if (st != HAL_OK) {
            return 0;
        }
    }
    return 0;
}

static int bench(uint32_t n_rt)
{
    static uint32_t rt_ns[MAX_RT];
    char name[32];
#if defined(HAL_BENCH_SOCKETCAN)
    const char *iface = getenv("PSSM_CAN_IFACE");
    (void)snprintf(name, sizeof(name), "%s", (iface != NULL && iface[0] != '\0') ? iface : "vcan0");
    const char *backend = "socketcan";
#else
    (void)snprintf(name, sizeof(name), "bench%u", (unsigned)getpid());
    const char *backend = "uxbus";
#endif
    hal_can_bus_t b;
    hal_status_t st = hal_can_open(name, &b);
    if (st == HAL_OK) {
        st = hal_can_start(b);
    }
    if (st != HAL_OK) {
        return die("open/start", st);
    }
    pid_t pid = fork();
    if (pid < 0) {
        return 2;
    }
    if (pid == 0) {
        hal_status_t cst = hal_can_close(b); /* the parent's handle: not ours */
        (void)cst;
        _exit(echo_child(name));
    }
    /* The child joins: wait until an echo comes back. */
    hal_can_frame_t f = mk(ID_PING, 0u);
    bool up = false;
    for (int i = 0; (i < 500) && !up; i++) {
        st = hal_can_send(b, &f);
        if (st != HAL_OK) {
            return die("send", st);
        }
        up = (hal_can_wait(b, 10000000u) == HAL_OK);
    }
    if (!up) {
        return die("echo process did not answer", HAL_E_TIMEOUT);
    }
    uint64_t t_flush = hal_time_mono_ns() + 50000000u;
    while (hal_time_mono_ns() < t_flush) {
        if (hal_can_wait(b, 10000000u) == HAL_OK) {
            while (hal_can_recv(b, &f) == HAL_OK) {
            }
        }
    }
    /* Round trips. */
    uint64_t t0 = hal_time_mono_ns();
    for (uint32_t i = 0u; i < n_rt; i++) {
        uint64_t t = hal_time_mono_ns();
        f = mk(ID_PING, i);
        st = hal_can_send(b, &f);
        if (st != HAL_OK) {
            return die("send", st);
        }
        if (!await_pong(b, &f)) {
            return die("round trip lost", HAL_E_TIMEOUT);
        }
        rt_ns[i] = (uint32_t)(hal_time_mono_ns() - t);
    }
    uint64_t t_rt = hal_time_mono_ns() - t0;
    /* Windowed stream. */
    const uint32_t n_stream = 4u * n_rt;
    const uint32_t window = 32u;
    uint32_t sent = 0u;
    uint32_t got = 0u;
    t0 = hal_time_mono_ns();
    while (got < n_stream) {
        while ((sent < n_stream) && ((sent - got) < window)) {
            f = mk(ID_PING, sent);
            st = hal_can_send(b, &f);
            if (st != HAL_OK) {
                return die("send", st);
            }
            sent++;
        }
        if (!await_pong(b, &f)) {
            return die("stream lost a frame", HAL_E_TIMEOUT);
        }
        got++;
    }
    uint64_t t_stream = hal_time_mono_ns() - t0;
    hal_can_counters_t c;
    st = hal_can_get_state(b, NULL, &c);
    if (st != HAL_OK) {
        return die("get_state", st);
    }
    f = mk(ID_STOP, 0u);
    st = hal_can_send(b, &f);
    if (st != HAL_OK) {
        return die("send", st);
    }
    int status = 0;
    (void)waitpid(pid, &status, 0);

    sort_u32(rt_ns, n_rt);
    (void)printf("### HAL CAN: %s between two processes (hal_bench, bus %s, board %s)\n\n", backend,
                 name, BOARD_NAME);
    (void)printf("| measure | value |\n| --- | --- |\n");
    (void)printf("| round trips (send, echo, receive) | %" PRIu32 " |\n", n_rt);
    (void)printf("| round trips per second | %.0f |\n", (double)n_rt * 1e9 / (double)t_rt);
    (void)printf("| round trip p50 / p99 / p99.9 / max | %.1f / %.1f / %.1f / %.1f us |\n",
                 us(rt_ns[n_rt / 2u]), us(rt_ns[(uint32_t)((uint64_t)n_rt * 99u / 100u)]),
                 us(rt_ns[(uint32_t)((uint64_t)n_rt * 999u / 1000u)]), us(rt_ns[n_rt - 1u]));
    (void)printf("| echoed frames per second, 32 in flight | %.0f |\n",
                 (double)n_stream * 1e9 / (double)t_stream);
    (void)printf("| frames lost (tx_peer_drops + rx_overflow) | %" PRIu32 " |\n",
                 c.tx_peer_drops + c.rx_overflow);
    (void)printf("| echo process exit status | %d |\n\n",
                 WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    return 0;
}
#elif defined(HAL_BENCH_LOOPBACK)
/* Ascending insertion sort (a few hundred values; no qsort). */
static void sort_u64(uint64_t *v, uint32_t n)
{
    for (uint32_t i = 1u; i < n; i++) {
        uint64_t x = v[i];
        uint32_t j = i;
        while ((j > 0u) && (v[j - 1u] > x)) {
            v[j] = v[j - 1u];
            j--;
        }
        v[j] = x;
    }
}

static int bench(uint32_t n_rt)
{
    hal_can_bus_t a;
    hal_can_bus_t b;
    hal_status_t st = hal_can_open("bench", &a);
    if (st == HAL_OK) {
        st = hal_can_start(a);
    }
    if (st == HAL_OK) {
        st = hal_can_open("bench", &b);
    }
    if (st == HAL_OK) {
        st = hal_can_start(b);
    }
    if (st != HAL_OK) {
        return die("open/start", st);
    }
    const uint32_t n = 10u * n_rt;
    hal_can_frame_t f = mk(ID_PING, 0u);
    uint64_t t0 = hal_time_mono_ns();
    for (uint32_t i = 0u; i < n; i++) {
        f.data[7] = (uint8_t)i;
        uint32_t n_rx = 0u;
        st = hal_can_send(a, &f);
        if (st == HAL_OK) {
            st = hal_can_poll(b, &n_rx);
        }
        if (st == HAL_OK) {
            st = hal_can_recv(b, &f);
        }
        if (st != HAL_OK) {
            return die("send/poll/recv", st);
        }
    }
    uint64_t t_single = hal_time_mono_ns() - t0;
    const uint32_t batch = BOARD_CAN_POLL_MAX_FRAMES;
    const uint32_t n_batches = n / batch;
    t0 = hal_time_mono_ns();
    for (uint32_t k = 0u; k < n_batches; k++) {
        for (uint32_t i = 0u; i < batch; i++) {
            st = hal_can_send(a, &f);
            if (st != HAL_OK) {
                return die("send", st);
            }
        }
        uint32_t n_rx = 0u;
        st = hal_can_poll(b, &n_rx);
        if ((st != HAL_OK) || (n_rx != batch)) {
            return die("poll", st);
        }
        for (uint32_t i = 0u; i < batch; i++) {
            st = hal_can_recv(b, &f);
            if (st != HAL_OK) {
                return die("recv", st);
            }
        }
    }
    uint64_t t_batch = hal_time_mono_ns() - t0;
    /* Wake-up lateness of a 140 Hz absolute schedule for 2 s. */
    static uint64_t late_ns[280];
    const uint64_t t_start = hal_time_mono_ns() + 1000000u;
    for (uint64_t k = 1u; k <= 280u; k++) {
        uint64_t target = t_start + k * HAL_NS_PER_S / 140u;
        st = hal_time_sleep_until_ns(target);
        if (st != HAL_OK) {
            return die("sleep_until", st);
        }
        late_ns[k - 1u] = hal_time_mono_ns() - target;
    }
    sort_u64(late_ns, 280u);
    (void)printf("### HAL CAN: loopback in one process (hal_bench, board %s)\n\n", BOARD_NAME);
    (void)printf("| measure | value |\n| --- | --- |\n");
    (void)printf("| send + poll + recv, one frame at a time | %.0f ns per frame (%" PRIu32
                 " frames) |\n",
                 (double)t_single / (double)n, n);
    (void)printf("| send x%" PRIu32 ", one poll, recv x%" PRIu32 " | %.0f ns per frame |\n", batch,
                 batch, (double)t_batch / (double)(n_batches * batch));
    (void)printf("| hal_time_sleep_until_ns at 140 Hz for 2 s: lateness p50 / p99 / max | "
                 "%.3f / %.3f / %.3f ms |\n\n",
                 (double)late_ns[140] / 1e6, (double)late_ns[277] / 1e6,
                 (double)late_ns[279] / 1e6);
    return 0;
}
#else
#error "define HAL_BENCH_UXBUS, HAL_BENCH_SOCKETCAN or HAL_BENCH_LOOPBACK"
#endif

int main(int argc, char **argv)
{
    uint32_t n_rt = 100000u;
    if (argc > 1) {
        char *end = NULL;
        errno = 0;
        unsigned long v = strtoul(argv[1], &end, 10);
        if ((errno != 0) || (*end != '\0') || (v < 10u) || (v > MAX_RT)) {
            (void)fprintf(stderr, "hal_bench: ROUND_TRIPS '%s': want 10..%u\n", argv[1], MAX_RT);
            return 1;
        }
        n_rt = (uint32_t)v;
    }
    return bench(n_rt);
}
