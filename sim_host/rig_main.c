/* The rig (sim_host): time master of the DECU boxes in lockstep.
 *
 * Minimal rig of the foundation: per minor frame k and per engine it sends
 * the sensor test signals (ENG_SPEEDS: an N2 sine around 10000 rpm) and
 * SIM_SYNC(k), then waits for every DECU's DECU_SYNC_ACK(k).  It checks the
 * answers' content (the DECU's foundation speed loop, see app/decu_app.h),
 * counts lost and late answers, watches each DECU for silence (the watchdog
 * supervisor of the box) and writes every frame to a candump-format log.
 * The plant models replace the test signals in later work; the main loop,
 * bus I/O and log are the real structure.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal_time.h"
#include "pssm_can_engine_io.h"
#include "pssm_e2e.h"
#include "rig_bus.h"
#include "rig_canlog.h"

#define RIG_MAX_ENGINES 2

/* Foundation DECU speed loop, restated from its specification (app/decu_app.h)
 * so the rig checks the box rather than sharing its code. */
#define RIG_DECU_N2_REF_RPM   15000.0
#define RIG_DECU_K_MA_PER_RPM 0.002
#define RIG_DECU_TM_MAX_MA    20.0

typedef struct {
    rig_bus_t bus;
    pssm_e2e_tx_t e2e_speeds;
    pssm_e2e_rx_t e2e_rx;
    pssm_e2e_rx_msg_t e2e_msgs[PSSM_CAN_ENGINE_IO_RIG_MSG_COUNT];
    /* per-frame state */
    bool ack_seen;
    double n2_sent_rpm[2]; /* N2 sent in the last even and odd frame */
    /* results */
    uint64_t acks;
    uint64_t lost;           /* no ACK within the timeout */
    uint64_t late;           /* ACK for an older frame arriving after its timeout */
    uint64_t wrong_frame;    /* ACK with an unexpected frame number */
    uint64_t tm_frames;      /* DECU_TM_CURRENTS received */
    uint64_t tm_mismatch;    /* current differs from the specified law */
    uint64_t rx_rejected;    /* E2E-rejected frames from the DECU */
    uint64_t version_frames; /* DECU_VERSION received */
    uint32_t dbc_hash_seen;  /* from DECU_VERSION */
    uint64_t last_rx_ns;     /* monotonic time of the last frame from the DECU */
    uint64_t silence_max_ns; /* longest silence seen (watchdog supervisor) */
    uint64_t exec_us_max;    /* from SYNC_ACK */
    double rtt_sum_us;
    double rtt_max_us;
    double last_mfmu_ma; /* last DECU_TM_CURRENTS value */
    double last_rtt_us;
} rig_engine_t;

typedef struct {
    rig_engine_t eng[RIG_MAX_ENGINES];
    int n_eng;
    uint64_t frames;
    uint64_t ack_timeout_ns;
    uint64_t watchdog_ns;
    bool check_content;
    rig_canlog_t log;
    FILE *trace; /* per-frame CSV trace, may be NULL */
    volatile sig_atomic_t stop;
} rig_t;

static rig_t g_rig;

static void on_signal(int sig)
{
    (void)sig;
    g_rig.stop = 1;
}

static double test_n2_rpm(uint64_t k)
{
    return 10000.0 + 5000.0 * sin(2.0 * M_PI * (double)k / 1400.0);
}

static int send_msg(rig_engine_t *e, uint32_t id, uint8_t *buf, int len, pssm_e2e_tx_t *tx,
                    uint16_t data_id)
{
    if (len < 0) {
        fprintf(stderr, "rig: pack of 0x%03x failed (%d)\n", (unsigned)id, len);
        return -1;
    }
    if ((tx != NULL) && (pssm_e2e_protect(tx, data_id, buf, (size_t)len) != 0)) {
        return -1;
    }
    hal_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.dlc = (uint8_t)len;
    memcpy(f.data, buf, (size_t)len);
    return rig_bus_send(&e->bus, &f);
}

static int send_frame_inputs(rig_engine_t *e, uint64_t k)
{
    uint8_t buf[8] = {0};
    struct pssm_can_eng_speeds_t s;
    (void)pssm_can_eng_speeds_init(&s);
    const double n2 = test_n2_rpm(k);
    s.n1a_rpm = pssm_can_eng_speeds_n1a_rpm_encode(0.62 * n2);
    s.n2a_rpm = pssm_can_eng_speeds_n2a_rpm_encode(n2);
    s.ats_rpm = 0u;
    /* The DECU sees the quantised value: check against that. */
    e->n2_sent_rpm[k & 1u] = pssm_can_eng_speeds_n2a_rpm_decode(s.n2a_rpm);
    if (send_msg(e, PSSM_CAN_ENG_SPEEDS_FRAME_ID, buf,
                 pssm_can_eng_speeds_pack(buf, &s, sizeof buf), &e->e2e_speeds,
                 PSSM_CAN_ENG_SPEEDS_E2E_DATA_ID) != 0) {
        return -1;
    }
    struct pssm_can_sim_sync_t y;
    (void)pssm_can_sim_sync_init(&y);
    y.frame_number = (uint32_t)k;
    y.sim_mode = PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE;
    y.clock_mode = PSSM_CAN_SIM_SYNC_CLOCK_MODE_LOCKSTEP_CHOICE;
    return send_msg(e, PSSM_CAN_SIM_SYNC_FRAME_ID, buf, pssm_can_sim_sync_pack(buf, &y, sizeof buf),
                    NULL, 0u);
}

static double expected_mfmu_ma(const rig_engine_t *e)
{
    /* 70 Hz law on even frames; the odd frame holds the even frame's value. */
    const double n2 = e->n2_sent_rpm[0];
    double ma = RIG_DECU_K_MA_PER_RPM * (RIG_DECU_N2_REF_RPM - n2);
    if (ma > RIG_DECU_TM_MAX_MA) {
        ma = RIG_DECU_TM_MAX_MA;
    }
    if (ma < -RIG_DECU_TM_MAX_MA) {
        ma = -RIG_DECU_TM_MAX_MA;
    }
    return ma;
}

static void handle_rx(rig_t *rig, rig_engine_t *e, const hal_can_frame_t *f, uint64_t k)
{
    e->last_rx_ns = hal_time_mono_ns();
    if ((f->flags & HAL_CAN_FLAG_ERR) != 0u) {
        return;
    }
    int row = -1;
    const pssm_e2e_status_t st = pssm_e2e_rx_frame(
        &e->e2e_rx, f->id, (f->flags & HAL_CAN_FLAG_EXT) != 0u, f->data, f->dlc, &row);
    if ((st != PSSM_E2E_OK) && (st != PSSM_E2E_INITIAL)) {
        e->rx_rejected++;
        return;
    }
    switch (f->id) {
    case PSSM_CAN_DECU_SYNC_ACK_FRAME_ID: {
        struct pssm_can_decu_sync_ack_t a;
        if (pssm_can_decu_sync_ack_unpack(&a, f->data, f->dlc) != 0) {
            e->rx_rejected++;
            break;
        }
        if (a.frame_number == (uint32_t)k) {
            e->ack_seen = true;
            e->acks++;
            if (a.exec_us > e->exec_us_max) {
                e->exec_us_max = a.exec_us;
            }
        } else if (a.frame_number < (uint32_t)k) {
            e->late++;
        } else {
            e->wrong_frame++;
        }
        break;
    }
    case PSSM_CAN_DECU_TM_CURRENTS_FRAME_ID: {
        struct pssm_can_decu_tm_currents_t m;
        if (pssm_can_decu_tm_currents_unpack(&m, f->data, f->dlc) != 0) {
            e->rx_rejected++;
            break;
        }
        e->tm_frames++;
        e->last_mfmu_ma = pssm_can_decu_tm_currents_mfmu_ma_decode(m.mfmu_ma);
        if (rig->check_content) {
            const double got = e->last_mfmu_ma;
            const double want = expected_mfmu_ma(e);
            /* The DECU computes in float: allow one LSB of the signal. */
            if (fabs(got - want) > 0.0101) {
                if (e->tm_mismatch < 5u) {
                    fprintf(stderr, "rig: frame %llu: mfmu current %.3f mA, expected %.3f\n",
                            (unsigned long long)k, got, want);
                }
                e->tm_mismatch++;
            }
        }
        break;
    }
    case PSSM_CAN_DECU_VERSION_FRAME_ID: {
        struct pssm_can_decu_version_t v;
        if (pssm_can_decu_version_unpack(&v, f->data, f->dlc) == 0) {
            e->version_frames++;
            e->dbc_hash_seen = v.dbc_hash;
        }
        break;
    }
    default:
        break;
    }
}

static int drain_engine(rig_t *rig, rig_engine_t *e, uint64_t k)
{
    for (int i = 0; i < 4096; i++) {
        hal_can_frame_t f;
        const int r = rig_bus_recv(&e->bus, &f);
        if (r < 0) {
            return -1;
        }
        if (r == 0) {
            return 0;
        }
        handle_rx(rig, e, &f, k);
    }
    return 0;
}

/* One lockstep minor frame for every engine: inputs, SYNC, wait for ACKs. */
static int run_frame(rig_t *rig, uint64_t k)
{
    for (int i = 0; i < rig->n_eng; i++) {
        rig->eng[i].ack_seen = false;
        if (send_frame_inputs(&rig->eng[i], k) != 0) {
            return -1;
        }
    }
    const uint64_t t_sync = hal_time_mono_ns();
    const uint64_t deadline = t_sync + rig->ack_timeout_ns;
    for (int i = 0; i < rig->n_eng; i++) {
        rig_engine_t *e = &rig->eng[i];
        while (!e->ack_seen) {
            if (drain_engine(rig, e, k) != 0) {
                return -1;
            }
            if (e->ack_seen) {
                break;
            }
            const uint64_t now = hal_time_mono_ns();
            if ((now >= deadline) || (rig->stop != 0)) {
                e->lost++;
                break;
            }
            if (rig_bus_wait(&e->bus, deadline - now) < 0) {
                return -1;
            }
        }
        const uint64_t now = hal_time_mono_ns();
        if (e->ack_seen) {
            const double rtt_us = (double)(now - t_sync) / 1000.0;
            e->last_rtt_us = rtt_us;
            e->rtt_sum_us += rtt_us;
            if (rtt_us > e->rtt_max_us) {
                e->rtt_max_us = rtt_us;
            }
        }
        /* Frames the DECU sent after its ACK (none expected) are read next frame. */
        if ((e->last_rx_ns != 0u) && (now > e->last_rx_ns) &&
            ((now - e->last_rx_ns) > e->silence_max_ns)) {
            e->silence_max_ns = now - e->last_rx_ns;
        }
        if (rig->trace != NULL) {
            fprintf(rig->trace, "%llu,%.6f,%d,%.2f,%.3f,%.1f,%d\n", (unsigned long long)k,
                    (double)k / 140.0, i + 1, e->n2_sent_rpm[k & 1u], e->last_mfmu_ma,
                    e->ack_seen ? e->last_rtt_us : -1.0, e->ack_seen ? 1 : 0);
        }
    }
    return 0;
}

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: rig --engine-bus IF [--engine-bus IF2] [options]\n"
            "PSSM rig: lockstep time master of one or two DECU boxes.\n"
            "\n"
            "  -e, --engine-bus IF    engine I/O bus of engine 1, then engine 2\n"
            "  -f, --frames N         minor frames to run (default 1400 = 10 s)\n"
            "  -L, --log FILE         candump-format log of every frame (default none)\n"
            "  -o, --out DIR          write the per-frame trace DIR/trace.csv (frame, time,\n"
            "                         engine, N2 sent, MFMU current, round trip, answered)\n"
            "  -T, --ack-timeout MS   lockstep: an answer later than this is lost (default 200)\n"
            "  -W, --watchdog MS      report a DECU silent for longer than MS (default 100)\n"
            "  -s, --wait-decu MS     wait up to MS for each DECU's version frame first\n"
            "                         (default 5000)\n"
            "  -N, --no-check         do not check the DECU's answers' content\n"
            "  -h, --help             this text\n"
            "\n"
            "Exit status: 0 when every frame was answered in time with the expected\n"
            "content, 1 otherwise, 2 on a bad command line or interface.\n");
}

static int parse_u64(const char *s, uint64_t *out)
{
    char *end = NULL;
    if ((s[0] == '\0') || (s[0] == '-')) {
        return -1;
    }
    *out = strtoull(s, &end, 10);
    return ((end == NULL) || (*end != '\0')) ? -1 : 0;
}

/* Wait for every DECU's version frame (the box announces itself at start). */
static int wait_for_decus(rig_t *rig, uint64_t timeout_ms)
{
    const uint64_t deadline = hal_time_mono_ns() + timeout_ms * 1000000u;
    for (int i = 0; i < rig->n_eng; i++) {
        rig_engine_t *e = &rig->eng[i];
        while (e->version_frames == 0u) {
            if (drain_engine(rig, e, 0u) != 0) {
                return -1;
            }
            if (e->version_frames != 0u) {
                break;
            }
            const uint64_t now = hal_time_mono_ns();
            if ((now >= deadline) || (rig->stop != 0)) {
                fprintf(stderr,
                        "rig: engine %d: no DECU_VERSION from the box on '%s' within %llu ms\n",
                        i + 1, e->bus.ifname, (unsigned long long)timeout_ms);
                return -1;
            }
            if (rig_bus_wait(&e->bus, deadline - now) < 0) {
                return -1;
            }
        }
        if (e->dbc_hash_seen != PSSM_CAN_DBC_HASH) {
            fprintf(stderr, "rig: engine %d: DECU built from DBC %08x, rig from %08x\n", i + 1,
                    e->dbc_hash_seen, PSSM_CAN_DBC_HASH);
            return -1;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"engine-bus", required_argument, NULL, 'e'},
        {"frames", required_argument, NULL, 'f'},
        {"log", required_argument, NULL, 'L'},
        {"out", required_argument, NULL, 'o'},
        {"ack-timeout", required_argument, NULL, 'T'},
        {"watchdog", required_argument, NULL, 'W'},
        {"wait-decu", required_argument, NULL, 's'},
        {"no-check", no_argument, NULL, 'N'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    rig_t *rig = &g_rig;
    const char *ifs[RIG_MAX_ENGINES] = {NULL, NULL};
    const char *log_path = NULL;
    const char *out_dir = NULL;
    uint64_t ack_ms = 200u;
    uint64_t wd_ms = 100u;
    uint64_t wait_ms = 5000u;
    rig->frames = 1400u;
    rig->check_content = true;
    int c;
    while ((c = getopt_long(argc, argv, "e:f:L:o:T:W:s:Nh", opts, NULL)) != -1) {
        switch (c) {
        case 'e':
            if (rig->n_eng >= RIG_MAX_ENGINES) {
                fprintf(stderr, "rig: at most %d engine buses\n", RIG_MAX_ENGINES);
                return 2;
            }
            ifs[rig->n_eng++] = optarg;
            break;
        case 'f':
        case 'T':
        case 'W':
        case 's': {
            uint64_t v = 0u;
            if (parse_u64(optarg, &v) != 0) {
                fprintf(stderr, "rig: -%c takes a whole number, not '%s'\n", c, optarg);
                return 2;
            }
            if (c == 'f') {
                rig->frames = v;
            } else if (c == 'T') {
                ack_ms = v;
            } else if (c == 'W') {
                wd_ms = v;
            } else {
                wait_ms = v;
            }
            break;
        }
        case 'L':
            log_path = optarg;
            break;
        case 'o':
            out_dir = optarg;
            break;
        case 'N':
            rig->check_content = false;
            break;
        case 'h':
            usage(stdout);
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    if ((rig->n_eng == 0) || (optind < argc)) {
        usage(stderr);
        return 2;
    }
    rig->ack_timeout_ns = ack_ms * 1000000u;
    rig->watchdog_ns = wd_ms * 1000000u;
    if ((log_path != NULL) && (rig_canlog_open(&rig->log, log_path) != 0)) {
        fprintf(stderr, "rig: cannot write log '%s': %s\n", log_path, strerror(errno));
        return 2;
    }
    if (out_dir != NULL) {
        char path[4096];
        snprintf(path, sizeof path, "%s/trace.csv", out_dir);
        rig->trace = fopen(path, "w");
        if (rig->trace == NULL) {
            fprintf(stderr, "rig: cannot write trace '%s': %s\n", path, strerror(errno));
            return 2;
        }
        fprintf(rig->trace, "frame,t_s,engine,n2_sent_rpm,mfmu_ma,rtt_us,answered\n");
    }
    for (int i = 0; i < rig->n_eng; i++) {
        rig_engine_t *e = &rig->eng[i];
        if (rig_bus_open(&e->bus, ifs[i], (log_path != NULL) ? &rig->log : NULL) != 0) {
            return 2;
        }
        pssm_e2e_tx_init(&e->e2e_speeds);
        if (pssm_e2e_rx_init(&e->e2e_rx, pssm_can_engine_io_rig_msgs,
                             PSSM_CAN_ENGINE_IO_RIG_MSG_COUNT, e->e2e_msgs,
                             PSSM_CAN_ENGINE_IO_RIG_MSG_COUNT) != 0) {
            return 2;
        }
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);

    int rc = 0;
    if (wait_for_decus(rig, wait_ms) != 0) {
        rc = 1;
    }
    const uint64_t t0 = hal_time_mono_ns();
    uint64_t k = 0u;
    for (; (rc == 0) && (k < rig->frames) && (rig->stop == 0); k++) {
        if (run_frame(rig, k) != 0) {
            fprintf(stderr, "rig: bus error in frame %llu\n", (unsigned long long)k);
            rc = 1;
        }
    }
    const double wall_s = (double)(hal_time_mono_ns() - t0) / 1e9;
    printf("rig: %llu minor frames (%.1f s simulated) in %.2f s wall, %.0f frames/s\n",
           (unsigned long long)k, (double)k / 140.0, wall_s,
           (wall_s > 0.0) ? (double)k / wall_s : 0.0);
    for (int i = 0; i < rig->n_eng; i++) {
        rig_engine_t *e = &rig->eng[i];
        printf("engine %d (%s): acks %llu lost %llu late %llu wrong %llu; tm frames %llu "
               "mismatches %llu; rejected %llu; rtt us mean %.1f max %.1f; decu exec max %llu us; "
               "longest silence %.1f ms\n",
               i + 1, e->bus.ifname, (unsigned long long)e->acks, (unsigned long long)e->lost,
               (unsigned long long)e->late, (unsigned long long)e->wrong_frame,
               (unsigned long long)e->tm_frames, (unsigned long long)e->tm_mismatch,
               (unsigned long long)e->rx_rejected,
               (e->acks != 0u) ? e->rtt_sum_us / (double)e->acks : 0.0, e->rtt_max_us,
               (unsigned long long)e->exec_us_max, (double)e->silence_max_ns / 1e6);
        if ((e->lost != 0u) || (e->wrong_frame != 0u) || (e->tm_mismatch != 0u) || (e->acks != k) ||
            (e->rx_rejected != 0u)) {
            rc = (rc == 0) ? 1 : rc;
        }
        if (e->silence_max_ns > rig->watchdog_ns) {
            printf("engine %d: watchdog: DECU silent for %.1f ms (limit %llu ms)\n", i + 1,
                   (double)e->silence_max_ns / 1e6, (unsigned long long)wd_ms);
        }
        rig_bus_close(&e->bus);
    }
    if (log_path != NULL) {
        if (rig_canlog_close(&rig->log) != 0) {
            fprintf(stderr, "rig: writing log '%s' failed\n", log_path);
            rc = 1;
        }
        printf("rig: candump log %s (%llu frames)\n", log_path, (unsigned long long)rig->log.lines);
    }
    if ((rig->trace != NULL) && (fclose(rig->trace) != 0)) {
        fprintf(stderr, "rig: writing the trace failed\n");
        rc = 1;
    }
    printf("rig: %s\n", (rc == 0) ? "PASS" : "FAIL");
    return rc;
}
