/* DECU firmware image entry point: command line, init, run, report. */
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "decu_app.h"
#include "decu_log.h"
#include "decu_version.h"

static decu_app_t g_app; /* the whole image state: static, never on the heap */

static void on_signal(int sig)
{
    (void)sig;
    g_app.stop = 1;
}

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: decu --engine-bus IF [options]\n"
            "DECU firmware image of the PSSM engine simulator (board %s).\n"
            "\n"
            "  -e, --engine-bus IF     engine I/O bus interface (SocketCAN name such as\n"
            "                          vcan0 on x86_box; bus name on x86_uxbus)\n"
            "  -a, --aircraft-bus IF   aircraft bus interface (optional)\n"
            "  -n, --engine N          engine this box controls: 1 or 2 (default 1)\n"
            "  -c, --clock MODE        realtime (own 140 Hz clock) or lockstep (each\n"
            "                          minor frame released by the rig's SIM_SYNC);\n"
            "                          default lockstep\n"
            "  -f, --frames N          stop after N minor frames (default: run until\n"
            "                          SIGINT/SIGTERM)\n"
            "  -t, --sync-timeout MS   lockstep: warn when no SIM_SYNC for MS ms (default 500)\n"
            "  -w, --watchdog MS       software watchdog: exit 3 when a frame loop stalls\n"
            "                          for MS ms (default 0 = off)\n"
            "  -l, --log-level L       error, warn, info (default) or debug\n"
            "  -V, --version           print the version record and exit\n"
            "  -h, --help              this text\n"
            "\n"
            "Exit status: 0 clean stop, 1 bus or run error, 2 bad command line or\n"
            "configuration, 3 watchdog expiry.  The statistics report goes to stderr.\n",
            decu_version.board);
}

static int parse_u64(const char *s, uint64_t *out)
{
    char *end = NULL;
    if ((s[0] == '\0') || (s[0] == '-')) {
        return -1;
    }
    unsigned long long v = strtoull(s, &end, 10);
    if ((end == NULL) || (*end != '\0')) {
        return -1;
    }
    *out = (uint64_t)v;
    return 0;
}

static int copy_ifname(char *dst, const char *src)
{
    size_t n = strlen(src);
    if ((n == 0u) || (n >= DECU_IFNAME_MAX)) {
        return -1;
    }
    memcpy(dst, src, n + 1u);
    return 0;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"engine-bus", required_argument, NULL, 'e'},
        {"aircraft-bus", required_argument, NULL, 'a'},
        {"engine", required_argument, NULL, 'n'},
        {"clock", required_argument, NULL, 'c'},
        {"frames", required_argument, NULL, 'f'},
        {"sync-timeout", required_argument, NULL, 't'},
        {"watchdog", required_argument, NULL, 'w'},
        {"log-level", required_argument, NULL, 'l'},
        {"version", no_argument, NULL, 'V'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    decu_config_t cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.engine_id = 1u;
    cfg.clock_mode = DECU_CLOCK_LOCKSTEP;
    cfg.log_level = DECU_LOG_INFO;
    cfg.sync_timeout_ms = 500u;
    int c;
    uint64_t v = 0u;
    while ((c = getopt_long(argc, argv, "e:a:n:c:f:t:w:l:Vh", opts, NULL)) != -1) {
        switch (c) {
        case 'e':
        case 'a':
            if (copy_ifname((c == 'e') ? cfg.engine_if : cfg.aircraft_if, optarg) != 0) {
                fprintf(stderr, "decu: interface name '%s' is empty or longer than %u\n", optarg,
                        DECU_IFNAME_MAX - 1u);
                return 2;
            }
            break;
        case 'n':
            if ((parse_u64(optarg, &v) != 0) || (v < 1u) || (v > 2u)) {
                fprintf(stderr, "decu: --engine takes 1 or 2, not '%s'\n", optarg);
                return 2;
            }
            cfg.engine_id = (uint8_t)v;
            break;
        case 'c':
            if (strcmp(optarg, "realtime") == 0) {
                cfg.clock_mode = DECU_CLOCK_REALTIME;
            } else if (strcmp(optarg, "lockstep") == 0) {
                cfg.clock_mode = DECU_CLOCK_LOCKSTEP;
            } else {
                fprintf(stderr, "decu: --clock takes realtime or lockstep, not '%s'\n", optarg);
                return 2;
            }
            break;
        case 'f':
            if (parse_u64(optarg, &cfg.max_frames) != 0) {
                fprintf(stderr, "decu: --frames takes a count, not '%s'\n", optarg);
                return 2;
            }
            break;
        case 't':
        case 'w':
            if ((parse_u64(optarg, &v) != 0) || (v > 600000u) || ((c == 't') && (v == 0u))) {
                fprintf(stderr, "decu: --%s takes milliseconds (%s..600000), not '%s'\n",
                        (c == 't') ? "sync-timeout" : "watchdog", (c == 't') ? "1" : "0", optarg);
                return 2;
            }
            if (c == 't') {
                cfg.sync_timeout_ms = (uint32_t)v;
            } else {
                cfg.watchdog_ms = (uint32_t)v;
            }
            break;
        case 'l':
            if (decu_log_parse_level(optarg, &cfg.log_level) != 0) {
                fprintf(stderr, "decu: --log-level takes error, warn, info or debug\n");
                return 2;
            }
            break;
        case 'V':
            printf("decu %s (rev %s, board %s, dbc %08x)\n", decu_version.version_str,
                   decu_version.git_rev_str, decu_version.board, decu_version.dbc_hash);
            return 0;
        case 'h':
            usage(stdout);
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "decu: unexpected argument '%s'\n", argv[optind]);
        return 2;
    }
    if (cfg.engine_if[0] == '\0') {
        fprintf(stderr, "decu: --engine-bus is required (see --help)\n");
        return 2;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigemptyset(&sa.sa_mask);
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);

    const decu_app_status_t st = decu_app_init(&g_app, &cfg);
    if (st != DECU_APP_OK) {
        decu_app_shutdown(&g_app);
        return (st == DECU_APP_E_CONFIG) ? 2 : 1;
    }
    const int rc = decu_app_run(&g_app);
    decu_app_report(&g_app);
    decu_app_shutdown(&g_app);
    return (rc == 0) ? 0 : 1;
}
