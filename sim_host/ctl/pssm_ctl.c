/* pssm-ctl: command-line client of the rig's instructor interface
 * (docs/instructor.md).
 *
 *   pssm-ctl [-s SOCKET] [-t MS] COMMAND [ARG...]   one command, its reply
 *   pssm-ctl [-s SOCKET] [-t MS] -                  command lines from stdin
 *   pssm-ctl [-s SOCKET] -n COUNT sub [PERIOD]      COUNT status lines
 *   pssm-ctl [-s SOCKET] -b N COMMAND [ARG...]      N round trips, latency
 *                                                   (0..10 ms apart: every frame phase)
 *
 * SOCKET: -s, else $PSSM_CTL, else /tmp/pssm-<uid>/rig.sock.  Exit status:
 * 0 every reply "ok", 1 some reply "err", 2 usage, connection or timeout. */
#define _GNU_SOURCE
#include <errno.h>
#include <poll.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include "sim_out.h"

#define LINE_MAX_BYTES 256

static int g_fd = -1;
static char g_buf[65536];
static size_t g_len;
static int g_timeout_ms = 10000;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static void usage(FILE *fp)
{
    fprintf(fp, "usage: pssm-ctl [-s SOCKET] [-t TIMEOUT_MS] COMMAND [ARG...]\n"
                "       pssm-ctl [-s SOCKET] [-t TIMEOUT_MS] -      (command lines from stdin)\n"
                "       pssm-ctl [-s SOCKET] -n COUNT sub [PERIOD_FRAMES]\n"
                "       pssm-ctl [-s SOCKET] -b N COMMAND [ARG...]  (latency of N round trips)\n"
                "SOCKET: -s, else $PSSM_CTL, else /tmp/pssm-UID/rig.sock.  'pssm-ctl help' lists\n"
                "the rig's commands (docs/instructor.md).  Exit: 0 ok, 1 the rig said err,\n"
                "2 usage, connection or timeout.\n");
}

/* Next line from the rig into LINE (without newline); 0, or -1 on EOF/timeout. */
static int read_line(char *line, size_t n, int timeout_ms)
{
    const double t_end = now_ms() + timeout_ms;
    for (;;) {
        char *nl = memchr(g_buf, '\n', g_len);
        if (nl != NULL) {
            size_t l = (size_t)(nl - g_buf);
            size_t c = (l < n - 1u) ? l : n - 1u;
            memcpy(line, g_buf, c);
            line[c] = '\0';
            memmove(g_buf, nl + 1, g_len - l - 1u);
            g_len -= l + 1u;
            return 0;
        }
        const double left = t_end - now_ms();
        if (left <= 0.0) {
            fprintf(stderr, "pssm-ctl: no reply within %d ms\n", timeout_ms);
            return -1;
        }
        struct pollfd pf = {.fd = g_fd, .events = POLLIN};
        const int pr = poll(&pf, 1, (int)left + 1);
        if (pr < 0 && errno == EINTR) {
            continue;
        }
        if (pr <= 0) {
            continue;
        }
        if (g_len == sizeof g_buf) {
            g_len = 0u; /* a line longer than the buffer: dropped */
        }
        const ssize_t r = read(g_fd, g_buf + g_len, sizeof g_buf - g_len);
        if (r <= 0) {
            if (r < 0 && errno == EINTR) {
                continue;
            }
            fprintf(stderr, "pssm-ctl: the rig closed the connection\n");
            return -1;
        }
        g_len += (size_t)r;
    }
}

static int send_line(const char *s)
{
    char buf[LINE_MAX_BYTES + 2];
    const size_t l = strlen(s);
    if (l > LINE_MAX_BYTES) {
        fprintf(stderr, "pssm-ctl: command longer than %d bytes\n", LINE_MAX_BYTES);
        return -1;
    }
    (void)snprintf(buf, sizeof buf, "%s\n", s); /* l + 1 bytes and a NUL */
    size_t off = 0u;
    while (off < l + 1u) {
        const ssize_t w = send(g_fd, buf + off, l + 1u - off, MSG_NOSIGNAL);
        if (w < 0) {
            if (errno == EINTR) {
                continue;
            }
            fprintf(stderr, "pssm-ctl: send to the rig: %s\n", strerror(errno));
            return -1;
        }
        off += (size_t)w;
    }
    return 0;
}

/* Send CMD, print every line up to the final "ok"/"err" one: 0 ok, 1 err, 2 failure. */
static int transact(const char *cmd, bool quiet)
{
    char line[8192];
    if (send_line(cmd) != 0) {
        /* the rig may have said why before it closed (e.g. "err refused: ...") */
        if (read_line(line, sizeof line, 200) == 0 && strncmp(line, "err", 3) == 0) {
            printf("%s\n", line);
            return 1;
        }
        return 2;
    }
    for (;;) {
        if (read_line(line, sizeof line, g_timeout_ms) != 0) {
            return 2;
        }
        if (!quiet || strncmp(line, "err", 3) == 0) {
            printf("%s\n", line);
        }
        if (strncmp(line, "ok", 2) == 0 && (line[2] == '\0' || line[2] == ' ')) {
            return 0;
        }
        if (strncmp(line, "err", 3) == 0 && (line[3] == '\0' || line[3] == ' ')) {
            return 1;
        }
    }
}

static int cmp_d(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    const char *sock = getenv("PSSM_CTL");
    char def[108];
    long count = -1, bench = 0;
    int c;
    sim_out_set_tool("pssm-ctl");
    while ((c = getopt(argc, argv, "+s:t:n:b:h")) != -1) {
        switch (c) {
        case 's':
            sock = optarg;
            break;
        case 't':
        case 'n':
        case 'b': {
            unsigned long long v = 0u;
            const char *name = (c == 't') ? "-t" : ((c == 'n') ? "-n" : "-b");
            const char *unit = (c == 't') ? "ms" : ((c == 'n') ? "events" : "commands");
            if (sim_cli_uint(name, optarg, 1u, 100000000u, unit, &v) != 0) {
                return 2;
            }
            if (c == 't') {
                g_timeout_ms = (int)v;
            } else if (c == 'n') {
                count = (long)v;
            } else {
                bench = (long)v;
            }
            break;
        }
        case 'h':
            usage(stdout);
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    if (optind >= argc) {
        usage(stderr);
        return 2;
    }
    if (sock == NULL || sock[0] == '\0') {
        snprintf(def, sizeof def, "/tmp/pssm-%u/rig.sock", (unsigned)geteuid());
        sock = def;
    }
    struct sockaddr_un a;
    memset(&a, 0, sizeof a);
    a.sun_family = AF_UNIX;
    if (strlen(sock) >= sizeof a.sun_path) {
        fprintf(stderr, "pssm-ctl: socket path too long: %s\n", sock);
        return 2;
    }
    memcpy(a.sun_path, sock, strlen(sock));
    g_fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (g_fd < 0 || connect(g_fd, (const struct sockaddr *)&a, sizeof a) != 0) {
        fprintf(stderr, "pssm-ctl: cannot connect to the rig at %s: %s\n", sock, strerror(errno));
        return 2;
    }
    char cmd[LINE_MAX_BYTES + 64];
    if (strcmp(argv[optind], "-") == 0 && optind + 1 == argc) {
        int rc = 0;
        while (fgets(cmd, sizeof cmd, stdin) != NULL) {
            cmd[strcspn(cmd, "\n")] = '\0';
            if (cmd[0] == '\0' || cmd[0] == '#') {
                continue;
            }
            const int r = transact(cmd, false);
            if (r == 2) {
                return 2;
            }
            if (r > rc) {
                rc = r;
            }
        }
        return rc;
    }
    size_t off = 0u;
    for (int i = optind; i < argc; i++) {
        const int w =
            snprintf(cmd + off, sizeof cmd - off, "%s%s", (i > optind) ? " " : "", argv[i]);
        if (w < 0 || (size_t)w >= sizeof cmd - off) {
            fprintf(stderr, "pssm-ctl: command too long\n");
            return 2;
        }
        off += (size_t)w;
    }
    if (bench > 0) {
        double *t = malloc(sizeof(double) * (size_t)bench);
        if (t == NULL) {
            return 2;
        }
        for (long i = 0; i < bench; i++) {
            /* a pause of 0..10 ms (deterministic spread) so the sends fall at
             * every phase of the rig's frame, not just after its last answer */
            const struct timespec pause = {0, (long)((i * 1373L) % 10000L) * 1000L};
            (void)nanosleep(&pause, NULL);
            const double t0 = now_ms();
            const int r = transact(cmd, true);
            t[i] = now_ms() - t0;
            if (r != 0) {
                free(t);
                return r;
            }
        }
        qsort(t, (size_t)bench, sizeof t[0], cmp_d);
        double sum = 0.0;
        for (long i = 0; i < bench; i++) {
            sum += t[i];
        }
        printf("pssm-ctl: '%s' x %ld: round trip median %.3f ms, mean %.3f ms, p95 %.3f ms, max "
               "%.3f ms\n",
               cmd, bench, t[bench / 2], sum / (double)bench, t[(bench * 95) / 100], t[bench - 1]);
        free(t);
        return 0;
    }
    const int rc = transact(cmd, false);
    if (rc != 0 || count < 0) {
        return rc;
    }
    /* subscribed: COUNT status lines */
    char line[8192];
    for (long n = 0; n < count;) {
        if (read_line(line, sizeof line, g_timeout_ms) != 0) {
            return 2;
        }
        printf("%s\n", line);
        if (strncmp(line, "status ", 7) == 0) {
            n++;
        }
    }
    fflush(stdout);
    return 0;
}
