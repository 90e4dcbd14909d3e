/* DECU sensor validation (140 Hz, before input processing): every engine
 * input checked for freshness, range, rate, noise and a frozen reading;
 * dual lanes (N1, N2, TBT) cross-checked, a failed lane isolated and the
 * other kept; single lanes and lost pairs accommodated from an analytic
 * estimate.  Data flows one way:
 *   decu_eio_in_t (the port's raw lanes) + air data -> decu_mon_sens ->
 *   validated decu_eio_in_t (out) -> decu_inproc,
 * and the per-signal status.  A latched fault stays until the DECU reset
 * (power-on state); each latch writes one fault-memory record.
 *
 * Checks per sample (a sample is a frame whose reading changed, or every
 * frame for the 140 Hz messages):
 *   range  reading outside the sensor span (+ margin): open/short circuit,
 *          out of range, intermittent contact;  +8 on the up/down counter
 *   rate   |x_k - x_k-1| above the physical rate limit;            +4
 *   noise  |x_k - 2 x_k-1 + x_k-2| above the noise limit, of the other
 *          sign than the last such (noise alternates);              +3
 *   frozen reading identical for 1 s where healthy noise always moves it
 *   zero   a speed lane below 1 % with the other lane above 20 % (probe open)
 *   every good sample -1; latched at 32.  Stale (message too old): status
 *   only, not latched (the comms monitor's business).
 * Dual lanes, neither latched, apart by more than the tolerance for 0.25 s:
 * the lane farther from the analytic estimate is latched (XCHECK): the
 * anchor (the last frame the pair agreed) moved along the engine's slope
 * with the other spool (N1c = N1c0 + 1.8 (N2c - N2c0), N2c likewise, TBT =
 * TBT0 + 30 K/% (N2c - N2c0)); with no anchor yet the pair is flagged
 * (inproc selects the higher lane).
 * Accommodation (what the out struct carries):
 *   one lane of a pair lost: the other lane's value on both lanes (TBT: the
 *     lost lane reads 0 K, so inproc counts one lane);
 *   both speed lanes lost: that speed from the other spool along the
 *     anchor's slope (speed-probe reversion);  both TBT lanes: 0 K on both (the
 *     paper's TBT dual-line reversion of logic and laws);
 *   T1: the FCS total temperature;  P1: ISA pressure at the FCS altitude
 *     times the ram ratio of the FCS Mach;  P3: P1 times the last valid
 *     P3/P1 times exp(0.07 (N2c - N2c0)) (the acceleration limiter on a
 *     synthesised P3);  PJP: P1
 *     times the nozzle schedule's pjp/p1 (nozzle loop held);
 *   LVDT: reads -1 (inproc: invalid feedback, null current: the servo
 *     holds);  flame detector: last good value held, reheat inhibited. */
#ifndef DECU_MON_SENS_H
#define DECU_MON_SENS_H

#include <stdbool.h>
#include <stdint.h>

#include "decu_eio_types.h"
#include "decu_fault.h"
#include "decu_tab.h"

typedef enum {
    DECU_SIG_N1A = 0,
    DECU_SIG_N1B,
    DECU_SIG_N2A,
    DECU_SIG_N2B,
    DECU_SIG_T1,
    DECU_SIG_P1,
    DECU_SIG_P3,
    DECU_SIG_PJP,
    DECU_SIG_TBTA,
    DECU_SIG_TBTB,
    DECU_SIG_PFUEL,
    DECU_SIG_FLAME,
    DECU_SIG_MMV,
    DECU_SIG_VIGV,
    DECU_SIG_NOZ,
    DECU_SIG_RH0,
    DECU_SIG_RH1,
    DECU_SIG_N
} decu_mon_sig_t;

typedef enum {
    DECU_MON_OK = 0,
    DECU_MON_RANGE = 1,
    DECU_MON_RATE = 2,
    DECU_MON_NOISE = 3,
    DECU_MON_FROZEN = 4,
    DECU_MON_ZERO = 5,
    DECU_MON_XCHECK = 6,
    DECU_MON_STALE = 7
} decu_mon_fail_t;

/* The last healthy, agreeing point of each pair (analytic redundancy). */
typedef struct {
    bool spd_ok;
    float n1c; /* N1c, N2c %, at the last frame both speed pairs agreed */
    float n2c;
    bool tbt_ok;
    float tbt; /* TBT at the last frame its lanes agreed, and N2c then */
    float tbt_n2c;
    bool p3_ok;
    float pr31; /* P3/P1 at the last valid frame, and N2c then */
    float p3_n2c;
} decu_mon_anchor_t;

/* The monitor thresholds and confirmation times: generated const tables of
 * the engine's schedule file, group `monitor` (decu_mon_cfg_load, the
 * firmware parses nothing; docs/monitoring.md). */
typedef struct {
    float lo[DECU_SIG_N]; /* range */
    float hi[DECU_SIG_N];
    float rate_per_s[DECU_SIG_N]; /* 0: no rate check */
    float noise2[DECU_SIG_N];     /* 0: no noise check */
    bool frozen[DECU_SIG_N];      /* frozen-reading check */
    uint32_t latch;               /* up/down counter: latched at this */
    uint32_t inc_range;
    uint32_t inc_rate;
    uint32_t inc_noise;
    uint32_t frozen_frames;
    uint32_t xc_confirm_frames; /* dual-lane pair apart before isolation */
    /* analytic redundancy of the single lanes */
    float t1_tol_k;
    float t1_lag_s; /* T1 probe lag applied to the FCS total temperature */
    uint32_t t1_confirm_frames;
    float p1_tol_frac;
    uint32_t p1_confirm_frames;
    float p3_tol_frac;
    uint32_t p3_confirm_frames;
    float p3_min_n2c_pct;
    uint32_t p3_hold_frames; /* after an engine event: no P3 check */
    decu_tab_t p3_p1;        /* N2c % -> P3/P1, steady operating line */
    decu_tab_t intake_rec;   /* Mach -> intake recovery (subsonic part) */
    float duct_loss_frac;    /* inlet duct total-pressure loss */
} decu_mon_cfg_t;

typedef struct {
    float n1_ref_rpm;
    float n2_ref_rpm;
    float spd_tol_pct; /* lane cross-check tolerance */
    float tbt_tol_k;
    decu_tab_t noz_pr; /* N1c % -> pjp/p1 (the nozzle schedule) */
    const decu_mon_cfg_t *cfg;
} decu_mon_sens_params_t;

/* Air data the accommodation uses (aircraft bus). */
typedef struct {
    bool valid;
    float tt_k;
    float alt_m;
    float mach;
} decu_mon_air_t;

/* Smallest and largest disagreement seen while a check was armed, since
 * the process started (kept over a quick start and a DECU reset). */
typedef struct {
    bool valid;
    float t1_k[2];         /* T1 - lagged FCS total temperature, K */
    float p1[2];           /* P1 / estimate - 1 */
    float p3[2];           /* P3 / estimate - 1 */
    uint32_t run_max[3];   /* T1, P1, P3: longest run of frames beyond the tolerance */
    uint32_t run_frame[3]; /* the SIM_SYNC frame of its last frame */
} decu_mon_an_stats_t;

/* Analytic redundancy of the single lanes: the estimate, the disagreement
 * now, the frames beyond the tolerance, and the largest disagreement seen
 * while armed (normal operation: reported at exit, docs/monitoring.md). */
typedef struct {
    bool t1_init;
    float t1_lag_k;   /* FCS total temperature through the probe's lag */
    float t1_err_k;   /* T1 - t1_lag_k */
    float p1_est_pa;  /* ISA x ram x intake recovery (the loss at full flow) */
    float p1_free_pa; /* ISA x ram (no intake loss: no flow) */
    float p1_err;     /* P1 / p1_est - 1 */
    float p3_est_pa;  /* P1 x P3/P1(N2c) */
    float p3_err;     /* P3 / p3_est - 1 */
    bool p3_armed;
    uint32_t n_t1; /* frames beyond the tolerance */
    uint32_t n_p1;
    uint32_t n_p3;
    uint32_t hold;       /* frames left without the P3 check (engine event) */
    bool engine_running; /* set by the application before the step */
    bool engine_event;   /* surge, flame-out, stall active (the frame before) */
    decu_mon_an_stats_t st;
} decu_mon_analytic_t;

typedef struct {
    float last; /* last reading */
    float prev; /* the one before (noise check) */
    uint32_t n; /* samples seen (0, 1, 2+) */
    uint32_t same_frames;
    uint32_t counter;      /* up/down */
    uint32_t counter_prev; /* at the start of the step */
    uint8_t fail;          /* decu_mon_fail_t of the last failed check */
    bool latched;
    bool d2_pos;   /* sign of the last large second difference */
    bool nz_phase; /* 140 Hz signals: noise samples every other frame */
    float nz_last; /* noise samples */
    float nz_prev;
    uint32_t nz_n;
    bool nz_skip;         /* this frame was no noise sample */
    uint32_t latch_frame; /* frames since start at the latch */
    float good;           /* last good reading */
} decu_mon_chan_t;

typedef struct {
    decu_eio_in_t out;      /* validated, accommodated inputs for decu_inproc */
    decu_mon_analytic_t an; /* single-lane analytic checks (T1, P1, P3) */
    decu_mon_chan_t ch[DECU_SIG_N];
    uint8_t status[DECU_SIG_N]; /* decu_mon_fail_t now (latched kind, or STALE) */
    uint32_t xc_frames[3];      /* N1, N2, TBT pairs apart */
    bool xc_flag[3];            /* apart now, no isolation */
    decu_mon_anchor_t anchor;
    float n1c_pct; /* of the validated inputs */
    float n2c_pct;
    uint32_t frames;
    uint32_t frame_now; /* SIM_SYNC frame of this step */
    /* summary */
    bool sensor_fail; /* any latched fault */
    bool lane_fail;   /* a lane of a pair isolated (the other kept) */
    bool tbt_dual;
    bool n1_synth;
    bool n2_synth;
    bool p3_synth;
    bool t1_air;
    bool p1_air;
    bool pjp_sched;
    bool lvdt_fail[5]; /* MMV, RH0, RH1, VIGV, NOZ (decu_act_t order) */
    bool rh_inhibit;   /* flame detector or nozzle feedback lost */
    uint32_t n_latched;
    bool rev_was[7]; /* reversions recorded (one record each) */
    float held[2];   /* last N1, N2 (rpm) selected or synthesised */
} decu_mon_sens_t;

void decu_mon_sens_init(decu_mon_sens_t *s, const decu_mon_sens_params_t *p);
/* One 140 Hz step: validate IN, fill s->out; latches go to the fault
 * memory F (frame = SIM_SYNC frame, ff = freeze-frame). */
void decu_mon_sens_step(decu_mon_sens_t *s, const decu_mon_sens_params_t *p,
                        const decu_eio_in_t *in, const decu_mon_air_t *air, decu_fault_t *f,
                        uint32_t frame, const decu_fault_freeze_t *ff);
const char *decu_mon_sig_name(decu_mon_sig_t sig);
/* Fill C from the generated tables (group `monitor`); false: unusable (a
 * table not ascending), the image was built from a broken data file. */
bool decu_mon_cfg_load(decu_mon_cfg_t *c);
const char *decu_mon_fail_name(uint8_t why);

#endif /* DECU_MON_SENS_H */
