/* rig: the PSSM rig process (docs/rig.md).  Plant of one or two engines,
 * time master of their DECU boxes on the engine I/O buses, cockpit and FCS
 * on the aircraft bus, scenario runner, CAN log, traces and summary. */
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rig.h"
#include "rig_malf.h"
#include "sim_out.h"

/* Upper bounds of the numeric options: a year of minor frames, a day in ms. */
#define RIG_MAX_FRAMES_OPT 4415040000ull
#define RIG_MAX_MS_OPT     86400000ull

static rig_t g_rig;

static void on_signal(int sig)
{
    (void)sig;
    g_rig.stop = 1;
}

static void usage(FILE *fp)
{
    fprintf(
        fp,
        "usage: rig --scenario FILE --engine-bus IF [--engine-bus IF2] [options]\n"
        "PSSM rig: the plant of both engines, time master of their DECU boxes.\n"
        "\n"
        "  -S, --scenario FILE      scenario (libconfig, docs/scenarios.md)\n"
        "  -e, --engine-bus IF      engine I/O bus of engine 1, then engine 2 (one per\n"
        "                           engine of the scenario)\n"
        "  -a, --aircraft-bus IF    aircraft bus: cockpit commands, air data, DECU words\n"
        "  -c, --clock MODE         lockstep | realtime (default: the scenario's, else lockstep)\n"
        "  -f, --frames N           run N minor frames instead of the scenario's duration\n"
        "  -o, --out DIR            traces DIR/engine1.csv, engine2.csv, DIR/summary.txt and\n"
        "                           (unless --log) the CAN log DIR/can.log\n"
        "  -L, --log FILE           candump-format log of every frame on every bus\n"
        "  -E, --engine-data FILE   engine data file (default data/engines/ej200_class.cfg)\n"
        "  -l, --late-ms MS         lockstep: count an answer later than MS as late (200)\n"
        "  -r, --silence-report-ms MS  report a silent DECU after MS, then every second (1000)\n"
        "  -x, --silence-limit-ms MS   abort the run after MS of DECU silence (10000)\n"
        "  -s, --wait-decu MS       wait up to MS for each DECU's version frame first (5000)\n"
        "  -p, --progress           a progress line every 10 s simulated\n"
        "  -q, --quiet              no malfunction messages\n"
        "      --check              load and check the scenario, then exit\n"
        "      --ctl PATH           instructor interface on the UNIX socket PATH (its\n"
        "                           directory private: 0700; 'default': $PSSM_CTL or\n"
        "                           /tmp/pssm-UID/rig.sock; docs/instructor.md)\n"
        "      --ctl-hold           with --ctl: frame 0 waits for a client's 'start'\n"
        "      --list-malfunctions  print the malfunction catalogue and exit\n"
        "                           (docs/malfunctions.md)\n"
        "  -h, --help               this text\n"
        "\n"
        "Exit status: 0 the run completed with every frame answered, 1 the run failed\n"
        "(message says why), 2 a bad command line, scenario, data file or interface.\n");
}

int main(int argc, char **argv)
{
    enum { OPT_CHECK = 1000, OPT_LIST_MALF, OPT_CTL, OPT_CTL_HOLD };
    static const struct option opts[] = {
        {"scenario", required_argument, NULL, 'S'},
        {"engine-bus", required_argument, NULL, 'e'},
        {"aircraft-bus", required_argument, NULL, 'a'},
        {"clock", required_argument, NULL, 'c'},
        {"frames", required_argument, NULL, 'f'},
        {"out", required_argument, NULL, 'o'},
        {"log", required_argument, NULL, 'L'},
        {"engine-data", required_argument, NULL, 'E'},
        {"late-ms", required_argument, NULL, 'l'},
        {"silence-report-ms", required_argument, NULL, 'r'},
        {"silence-limit-ms", required_argument, NULL, 'x'},
        {"wait-decu", required_argument, NULL, 's'},
        {"progress", no_argument, NULL, 'p'},
        {"quiet", no_argument, NULL, 'q'},
        {"check", no_argument, NULL, OPT_CHECK},
        {"ctl", required_argument, NULL, OPT_CTL},
        {"ctl-hold", no_argument, NULL, OPT_CTL_HOLD},
        {"list-malfunctions", no_argument, NULL, OPT_LIST_MALF},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    sim_out_set_tool("rig");
    rig_t *rig = &g_rig;
    const char *scen_path = NULL, *acft_if = NULL, *log_path = NULL;
    const char *engine_file = "data/engines/ej200_class.cfg";
    const char *ifs[RIG_MAX_ENGINES] = {NULL, NULL};
    int n_if = 0;
    int clock_opt = -1;
    bool check_only = false;
    unsigned long long frames = 0u, late_ms = 200u, rep_ms = 1000u, lim_ms = 10000u,
                       wait_ms = 5000u;
    bool have_frames = false;
    int c;
    while ((c = getopt_long(argc, argv, "S:e:a:c:f:o:L:E:l:r:x:s:pqh", opts, NULL)) != -1) {
        switch (c) {
        case 'S':
            scen_path = optarg;
            break;
        case 'e':
            if (n_if >= RIG_MAX_ENGINES) {
                fprintf(stderr, "rig: at most %d engine buses\n", RIG_MAX_ENGINES);
                return 2;
            }
            ifs[n_if++] = optarg;
            break;
        case 'a':
            acft_if = optarg;
            break;
        case 'c':
            if (strcmp(optarg, "lockstep") == 0) {
                clock_opt = RIG_CLOCK_LOCKSTEP;
            } else if (strcmp(optarg, "realtime") == 0) {
                clock_opt = RIG_CLOCK_REALTIME;
            } else {
                fprintf(stderr, "rig: --clock takes lockstep or realtime, not '%s'\n", optarg);
                return 2;
            }
            break;
        case 'f':
        case 'l':
        case 'r':
        case 'x':
        case 's': {
            /* strict whole numbers with their ranges (sim_cli_uint, shared
             * with pssm-ctl and pssm_deck; issue 11 item 14) */
            const char *name = (c == 'f')   ? "--frames"
                               : (c == 'l') ? "--late-ms"
                               : (c == 'r') ? "--silence-report-ms"
                               : (c == 'x') ? "--silence-limit-ms"
                                            : "--wait-decu";
            const unsigned long long lo = (c == 'r' || c == 'x') ? 1u : 0u;
            const unsigned long long hi = (c == 'f') ? RIG_MAX_FRAMES_OPT : RIG_MAX_MS_OPT;
            unsigned long long v = 0u;
            if (sim_cli_uint(name, optarg, lo, hi, (c == 'f') ? "frames" : "ms", &v) != 0) {
                return 2;
            }
            if (c == 'f') {
                frames = v;
                have_frames = true;
            } else if (c == 'l') {
                late_ms = v;
            } else if (c == 'r') {
                rep_ms = v;
            } else if (c == 'x') {
                lim_ms = v;
            } else {
                wait_ms = v;
            }
            break;
        }
        case 'o':
            rig->out_dir = optarg;
            break;
        case 'L':
            log_path = optarg;
            break;
        case 'E':
            engine_file = optarg;
            break;
        case 'p':
            rig->progress = true;
            break;
        case 'q':
            rig->quiet = true;
            break;
        case OPT_CHECK:
            check_only = true;
            break;
        case OPT_CTL:
            rig->ctl_path = optarg;
            break;
        case OPT_CTL_HOLD:
            rig->ctl_hold = true;
            break;
        case OPT_LIST_MALF:
            rig_malf_print_catalogue(stdout);
            return (fflush(stdout) == 0 && !ferror(stdout)) ? 0 : 1;
        case 'h':
            usage(stdout);
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    if (scen_path == NULL || optind < argc) {
        usage(stderr);
        return 2;
    }
    char err[700];
    if (rig_scen_load(scen_path, &rig->scen, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (check_only) {
        printf("rig: %s: scenario '%s' ok: %d engine(s), %.2f s\n", scen_path, rig->scen.name,
               rig->scen.n_engines, (double)rig->scen.frames / 140.0);
        return 0;
    }
    if (n_if != rig->scen.n_engines) {
        fprintf(stderr, "rig: the scenario has %d engine(s): give as many --engine-bus (got %d)\n",
                rig->scen.n_engines, n_if);
        return 2;
    }
    if (rig->ctl_hold && rig->ctl_path == NULL) {
        fprintf(stderr, "rig: --ctl-hold needs --ctl PATH\n");
        return 2;
    }
    rig->clock = (clock_opt >= 0) ? (rig_clock_t)clock_opt
                                  : (rig->scen.has_clock ? rig->scen.clock : RIG_CLOCK_LOCKSTEP);
    rig->frames = have_frames ? frames : rig->scen.frames;
    rig->late_ns = late_ms * 1000000ull;
    rig->silence_report_ns = rep_ms * 1000000ull;
    rig->silence_limit_ns = lim_ms * 1000000ull;
    rig->wait_decu_ns = wait_ms * 1000000ull;
    if (rig->out_dir != NULL && mkdir(rig->out_dir, 0775) != 0 && errno != EEXIST) {
        fprintf(stderr, "rig: cannot make the output folder '%s': %s\n", rig->out_dir,
                strerror(errno));
        return 2;
    }
    char log_buf[1024];
    if (log_path == NULL && rig->out_dir != NULL) {
        snprintf(log_buf, sizeof log_buf, "%s/can.log", rig->out_dir);
        log_path = log_buf;
    }
    if (rig_init(rig, engine_file, ifs, acft_if, log_path) != 0) {
        rig_shutdown(rig);
        return 2;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    (void)signal(SIGPIPE, SIG_IGN);

    (void)rig_run(rig);
    int rc = rig_report(rig, stdout);
    if (rig->out_dir != NULL) {
        char path[1024];
        snprintf(path, sizeof path, "%s/summary.txt", rig->out_dir);
        FILE *fp = fopen(path, "w");
        if (fp == NULL) {
            fprintf(stderr, "rig: cannot write '%s': %s\n", path, strerror(errno));
            rc = 1;
        } else {
            (void)rig_report(rig, fp);
            if (fclose(fp) != 0) {
                fprintf(stderr, "rig: writing '%s' failed\n", path);
                rc = 1;
            }
        }
    }
    if (rig_close_outputs(rig) != 0) {
        rc = 1;
    }
    if (rig->stop != 0 && rc == 0) {
        printf("rig: stopped by a signal at frame %llu\n", (unsigned long long)rig->k);
        rc = 1;
    }
    if (log_path != NULL) {
        printf("rig: candump log %s (%llu frames)\n", log_path, (unsigned long long)rig->log.lines);
    }
    printf("rig: %s\n", (rc == 0) ? "PASS" : "FAIL");
    rig_shutdown(rig);
    return rc;
}
