/*
 * vm_pingpong: round-trip cost of cansend-like traffic between two
 * processes, to measure what the TCG VM costs against a native run.
 *
 *   vm_pingpong can IFACE N    two CAN_RAW sockets on IFACE (e.g. vcan0)
 *   vm_pingpong unix N         the same frames over an AF_UNIX datagram pair
 *
 * The parent sends N classic frames (id 0x100, 8 bytes, a counter) and waits
 * for each echo; the child answers every frame with id 0x101 and the same
 * data.  Each echo is checked (id, length, counter).  Prints one line:
 *   mode=can n=N mean_us=... p50_us=... p99_us=... max_us=... frames_per_s=...
 * Exit 0 on success, 1 on any error (message on stderr).
 */
#include <errno.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define PING_ID        0x100u
#define PONG_ID        0x101u
#define MAX_ROUNDS     1000000L
#define RECV_TIMEOUT_S 5

static double now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e6 + (double)ts.tv_nsec / 1e3;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a;
    const double y = *(const double *)b;
    return (x > y) - (x < y);
}

static int set_recv_timeout(int fd)
{
    struct timeval tv = {.tv_sec = RECV_TIMEOUT_S, .tv_usec = 0};
    if (setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) {
        perror("vm_pingpong: setsockopt(SO_RCVTIMEO)");
        return -1;
    }
    return 0;
}

/* A CAN_RAW socket on ifname that receives only frames with can_id rx_id. */
static int open_can(const char *ifname, canid_t rx_id)
{
    const unsigned int ifindex = if_nametoindex(ifname);
    if (ifindex == 0) {
        fprintf(stderr, "vm_pingpong: interface '%s': %s\n", ifname, strerror(errno));
        return -1;
    }
    const int fd = socket(AF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        perror("vm_pingpong: socket(AF_CAN, SOCK_RAW, CAN_RAW)");
        return -1;
    }
    const struct can_filter flt = {.can_id = rx_id,
                                   .can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &flt, sizeof flt) != 0) {
        perror("vm_pingpong: setsockopt(CAN_RAW_FILTER)");
        close(fd);
        return -1;
    }
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = (int)ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) != 0) {
        fprintf(stderr, "vm_pingpong: bind to %s: %s\n", ifname, strerror(errno));
        close(fd);
        return -1;
    }
    if (set_recv_timeout(fd) != 0) {
        close(fd);
        return -1;
    }
    return fd;
}

static int send_frame(int fd, const struct can_frame *f)
{
    const ssize_t n = send(fd, f, sizeof *f, 0);
    if (n != (ssize_t)sizeof *f) {
        fprintf(stderr, "vm_pingpong: send: %s\n", n < 0 ? strerror(errno) : "short write");
        return -1;
    }
    return 0;
}

static int recv_frame(int fd, struct can_frame *f)
{
    const ssize_t n = recv(fd, f, sizeof *f, 0);
    if (n != (ssize_t)sizeof *f) {
        fprintf(stderr, "vm_pingpong: recv: %s\n",
                n < 0 ? (errno == EAGAIN ? "timeout" : strerror(errno)) : "short frame");
        return -1;
    }
    return 0;
}

/* The echo side: answers rounds frames, then exits. */
static int pong(int fd, long rounds)
{
    for (long i = 0; i < rounds; i++) {
        struct can_frame f;
        if (recv_frame(fd, &f) != 0) {
            return 1;
        }
        if (f.can_id != PING_ID) {
            fprintf(stderr, "vm_pingpong: pong got id 0x%X\n", (unsigned)f.can_id);
            return 1;
        }
        f.can_id = PONG_ID;
        if (send_frame(fd, &f) != 0) {
            return 1;
        }
    }
    return 0;
}

static int ping(int fd, long rounds, double *rtt_us)
{
    for (long i = 0; i < rounds; i++) {
        struct can_frame f;
        memset(&f, 0, sizeof f);
        f.can_id = PING_ID;
        f.len = 8;
        const uint64_t seq = (uint64_t)i;
        memcpy(f.data, &seq, sizeof seq);
        const double t0 = now_us();
        if (send_frame(fd, &f) != 0) {
            return -1;
        }
        struct can_frame r;
        if (recv_frame(fd, &r) != 0) {
            return -1;
        }
        rtt_us[i] = now_us() - t0;
        uint64_t back;
        memcpy(&back, r.data, sizeof back);
        if (r.can_id != PONG_ID || r.len != 8 || back != seq) {
            fprintf(stderr, "vm_pingpong: round %ld: bad echo id 0x%X len %u seq %llu\n", i,
                    (unsigned)r.can_id, (unsigned)r.len, (unsigned long long)back);
            return -1;
        }
    }
    return 0;
}

static int usage(void)
{
    fprintf(stderr, "usage: vm_pingpong can IFACE N | vm_pingpong unix N   (1 <= N <= %ld)\n",
            MAX_ROUNDS);
    return 1;
}

int main(int argc, char **argv)
{
    int is_can;
    const char *nstr;
    if (argc == 4 && strcmp(argv[1], "can") == 0) {
        is_can = 1;
        nstr = argv[3];
    } else if (argc == 3 && strcmp(argv[1], "unix") == 0) {
        is_can = 0;
        nstr = argv[2];
    } else {
        return usage();
    }
    char *end = NULL;
    errno = 0;
    const long rounds = strtol(nstr, &end, 10);
    if (errno != 0 || end == nstr || *end != '\0' || rounds < 1 || rounds > MAX_ROUNDS) {
        fprintf(stderr, "vm_pingpong: N '%s': want a whole number 1..%ld\n", nstr, MAX_ROUNDS);
        return 1;
    }

    int fd_ping = -1;
    int fd_pong = -1;
    if (is_can) {
        fd_ping = open_can(argv[2], PONG_ID);
        fd_pong = open_can(argv[2], PING_ID);
    } else {
        int sv[2];
        if (socketpair(AF_UNIX, SOCK_DGRAM, 0, sv) != 0) {
            perror("vm_pingpong: socketpair");
            return 1;
        }
        fd_ping = sv[0];
        fd_pong = sv[1];
        if (set_recv_timeout(fd_ping) != 0 || set_recv_timeout(fd_pong) != 0) {
            return 1;
        }
    }
    if (fd_ping < 0 || fd_pong < 0) {
        return 1;
    }

    double *rtt_us = calloc((size_t)rounds, sizeof *rtt_us);
    if (rtt_us == NULL) {
        fprintf(stderr, "vm_pingpong: out of memory\n");
        return 1;
    }
    const pid_t child = fork();
    if (child < 0) {
        perror("vm_pingpong: fork");
        free(rtt_us);
        return 1;
    }
    if (child == 0) {
        close(fd_ping);
        _exit(pong(fd_pong, rounds));
    }
    close(fd_pong);
    const double t_start = now_us();
    const int rc = ping(fd_ping, rounds, rtt_us);
    const double t_total = now_us() - t_start;
    if (rc != 0) {
        kill(child, SIGKILL);
    }
    int status = 0;
    if (waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "vm_pingpong: echo process failed\n");
        free(rtt_us);
        return 1;
    }
    if (rc != 0) {
        free(rtt_us);
        return 1;
    }
    double sum = 0.0;
    for (long i = 0; i < rounds; i++) {
        sum += rtt_us[i];
    }
    qsort(rtt_us, (size_t)rounds, sizeof *rtt_us, cmp_double);
    const long i50 = (rounds - 1) / 2;
    const long i99 = (long)((double)(rounds - 1) * 0.99);
    printf("mode=%s n=%ld mean_us=%.1f p50_us=%.1f p99_us=%.1f max_us=%.1f frames_per_s=%.0f\n",
           is_can ? "can" : "unix", rounds, sum / (double)rounds, rtt_us[i50], rtt_us[i99],
           rtt_us[rounds - 1], 2.0 * (double)rounds / (t_total / 1e6));
    free(rtt_us);
    close(fd_ping);
    return 0;
}
