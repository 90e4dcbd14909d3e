/* DECU event detection and protection (see decu_mon_evt.h). */
#include "decu_mon_evt.h"

#include <math.h>
#include <string.h>

#include "decu_log.h"

#define HZ                140u
#define EVT_TRIGGER_FRAC  0.85f
#define EVT_WINDOW_FRAMES 42u  /* 0.3 s */
#define EVT_DIP_FRAMES    70u  /* 0.5 s at the dip */
#define EVT_RAMP_FRAMES   70u  /* then 0.5 s back */
#define EVT_NOZ_FRAMES    140u /* nozzle opened 1 s */
#define EVT_LOCK_FRAMES   280u /* locked stall: 2 s deep cut */
#define EVT_LOCK_CHECK    210u /* P3 still low 1.5 s after a surge */
#define EVT_SURGE_WARN    420u /* warn_surge held 3 s */
#define EVT_IGN_FRAMES    700u /* igniters 5 s */
#define EVT_BUZZ_FRAMES   14u
/* Over-temperature (TBT limit of the schedules, 1400 K EJ200 class): stage 1
 * above the limit + 30 K (the limiter's transient overshoot allowance) for
 * 0.5 s: the limiter is not holding it; stage 2 above the limit + 100 K for
 * 1 s. */
#define EVT_OT_FRAMES     70u
#define EVT_OT1_MARGIN_K  30.0f
#define EVT_OT2_FRAMES    140u
#define EVT_OT2_MARGIN_K  100.0f
#define EVT_OT_WF_FRAC    0.85f /* reduced fuel limit: 85 % of the demand at the detection */
/* Overspeed: stage 1 (fuel dip) above the limit + 4 %, stage 2 (HP shut-off
 * valve) above the limit + 6 % (109 % of the EJ200-class 103 % limits): over
 * the highest transient the limiters let through (N1 107.1 %, nozzle jammed
 * in reheat) and well below the rotor-integrity overspeed (CS-E 840: 120 %
 * of the maximum permissible speed). 3 frames = 21 ms. */
#define EVT_OS_FRAMES     3u
#define EVT_OS_DIP_PCT    4.0f
#define EVT_OS_CUT_PCT    7.5f
/* Hot start on the ground: 2 frames (14 ms, a single noisy reading is no
 * abort) with TBT above the start limit, or above the start limit - 150 K
 * with its value 50 ms ahead (the slope of the last 2 frames) above the
 * start limit + 50 K (impending). */
#define EVT_HOT_FRAMES    2u
#define EVT_HOT_BAND_K    150.0f
#define EVT_HOT_MARGIN_K  50.0f
#define EVT_HOT_AHEAD_S   0.05f
#define EVT_MOTOR_FRAMES  4200u /* dry motoring 30 s after a ground start abort */
#define EVT_HUNG_FRAMES   1120u /* 8 s */
#define EVT_HOLD_FRAMES   140u  /* no new trigger 1 s after a flame-out */
#define EVT_QUIET_FRAMES  70u
#define EVT_OS_FACTOR     0.60f
#define EVT_STALL_SAMPLES 21u /* 0.3 s of 70 Hz samples */
#define EVT_DIP_FACTOR    0.70f
#define EVT_FUEL_ON_FRAC  0.80f  /* flame-out: the laws' WF/P3 still >= 80 % of the trigger's */
#define EVT_TBT_COLD_K    600.0f /* the pyrometer's reading of a cold turbine */
#define EVT_LOCK_FACTOR   0.55f
#define EVT_NOZ_OPEN      0.10f
#define EVT_ROUGH_ALPHA   0.1f
/* Healthy roughness floor of the jet-pipe pressure, Pa: the transducer's
 * noise (300 Pa sd, model/sens) gives a mean |second difference| of about
 * 600 Pa; a buzz or screech is tens of kPa.  Without the floor, a relative
 * threshold alone fires on noise where pjp is low (11 km Mach 0.9: pjp
 * 80 kPa, noise 0.7 % of it). */
#define EVT_PJP_NOISE_PA  2000.0f

void decu_mon_evt_init(decu_mon_evt_t *e)
{
    (void)memset(e, 0, sizeof *e);
    e->wf_factor = 1.0f;
}

static float absf(float v)
{
    return (v < 0.0f) ? -v : v;
}

static void record(decu_fault_t *f, uint16_t code, uint32_t frame, const decu_fault_freeze_t *ff,
                   const char *what)
{
    /* events are one-shot: every occurrence is a record */
    decu_fault_set_inactive(f, code);
    (void)decu_fault_record(f, code, frame, ff);
    decu_log(DECU_LOG_WARN, "monitor: %s, frame %u", what, frame);
}

static float p3_ref_of(const decu_mon_evt_t *e)
{
    float r = 0.0f;
    for (uint32_t i = 0u; i < DECU_MON_P3_HIST; i++) {
        if (i < e->p3_n) {
            r = (e->p3_hist[i] > r) ? e->p3_hist[i] : r;
        }
    }
    return r;
}

/* The highest compressor pressure ratio P3/P1 of the history. */
static float pr_ref_of(const decu_mon_evt_t *e)
{
    float r = 0.0f;
    for (uint32_t i = 0u; i < DECU_MON_P3_HIST; i++) {
        if (i < e->p3_n) {
            r = (e->pr_hist[i] > r) ? e->pr_hist[i] : r;
        }
    }
    return r;
}

static bool in_relight_envelope(float alt_m, float mach, float n2_pct)
{
    return (alt_m < 9000.0f) && ((mach >= 0.2f) || (n2_pct >= 50.0f));
}

static bool running(const decu_logic_t *lg)
{
    return (lg->eng == DECU_ENG_RUNNING) && lg->hpsov_open;
}

/* Locked (rotating) stall without a surge seen: P3 low for the speed the
 * spool holds against 1 s ago (P3 x exp(0.07 dN2c)), with TBT up, fuel not
 * cut, for 0.3 s. */
static bool stall_step(decu_mon_evt_t *e, const decu_meas_t *m, bool p3_ok, bool run)
{
    if ((e->frames % 2u) != 0u) {
        return false;
    }
    const uint32_t i = e->sl_n % DECU_MON_SL_HIST;
    const bool full = e->sl_n >= DECU_MON_SL_HIST;
    bool low = false;
    if (full && p3_ok && run && (e->quiet_frames == 0u) && m->tbt_k.ok) {
        const float expect = e->sl_p3[i] * expf(0.07f * (m->n2c_pct - e->sl_n2c[i]));
        low = (m->p3_pa.v < (0.85f * expect)) && (m->tbt_k.v > (e->sl_tbt[i] + 50.0f));
    }
    e->sl_p3[i] = m->p3_pa.v;
    e->sl_n2c[i] = m->n2c_pct;
    e->sl_tbt[i] = m->tbt_k.v;
    e->sl_n = (p3_ok && run) ? (e->sl_n + 1u) : 0u;
    e->sl_low = low ? (e->sl_low + 1u) : 0u;
    return e->sl_low == EVT_STALL_SAMPLES;
}

/* Surge / flame-out classification and the fuel dip. */
static void surge_step(decu_mon_evt_t *e, const decu_meas_t *m, bool p3_ok, float wf_dem_kgps,
                       const decu_logic_t *lg, const decu_cmd_t *c, float alt_m, decu_fault_t *f,
                       uint32_t frame, const decu_fault_freeze_t *ff)
{
    const float p3 = m->p3_pa.v;
    const float ref = p3_ref_of(e);
    /* P3 over the inlet pressure: a flight-condition change (an altitude or
     * Mach step, the instructor's `set fc`) moves P1 and P3 together, an
     * engine event drops P3 alone */
    const float p1 = m->p1_pa.v;
    float pr = 0.0f;
    if (p1 > 1000.0f) {
        pr = p3 / p1;
    }
    const bool pr_drop = (pr > 0.0f) && (pr < (EVT_TRIGGER_FRAC * pr_ref_of(e)));
    /* Cause or reaction: WF/P3 now against 16 frames ago.  The DECU cut the
     * fuel first (deceleration, reheat off, a limiter): WF/P3 falls, and P3
     * falls for a while after: no trigger for 0.5 s after such a cut of
     * 10 %.  P3 collapsing under a held fuel demand (surge, flame-out):
     * WF/P3 rises, and the laws' reaction (the N1 loop cuts the fuel as the
     * fan unloads) is no cut of that kind. */
    float wf_max = 0.0f;
    for (uint32_t i = 0u; i < DECU_MON_P3_HIST; i++) {
        wf_max = (e->wf_hist[i] > wf_max) ? e->wf_hist[i] : wf_max;
    }
    const uint32_t old = e->p3_n % DECU_MON_P3_HIST;
    const float ratio_old =
        (e->p3_hist[old] > 1000.0f) ? (e->wf_hist[old] / e->p3_hist[old]) : 0.0f;
    float ratio = 0.0f;
    if (p3 > 1000.0f) {
        ratio = wf_dem_kgps / p3;
    }
    const bool ratio_up = (ratio > (1.02f * ratio_old));
    /* a surge heats the turbine even when the laws cut the fuel at once (a
     * fan surge unloads the fan: the N1 loop reacts before the P3 sensor) */
    const bool tbt_up = m->tbt_k.ok && (m->tbt_k.v > (e->tbt_hist[old] + 30.0f));
    if ((wf_dem_kgps < (0.9f * wf_max)) && !ratio_up) {
        e->quiet_frames = EVT_QUIET_FRAMES;
    } else if (e->quiet_frames > 0u) {
        e->quiet_frames--;
    } else {
        /* quiet */
    }
    e->t_frames++;
    if (stall_step(e, m, p3_ok, running(lg)) && (e->surge != DECU_SURGE_LOCKED)) {
        e->locked_stalls++;
        e->warn_surge = true;
        e->warn_surge_frames = EVT_SURGE_WARN;
        record(f, DECU_FAULT_EVT_LOCKED_STALL, frame, ff,
               "locked stall (P3 low for N2, TBT up): deep fuel cut");
        e->surge = DECU_SURGE_LOCKED;
        e->t_frames = 0u;
    }
    switch (e->surge) {
    case DECU_SURGE_NONE:
        e->wf_factor = 1.0f;
        if (p3_ok && running(lg) && (e->p3_n >= DECU_MON_P3_HIST) &&
            (p3 < (EVT_TRIGGER_FRAC * ref)) && pr_drop &&
            (((e->quiet_frames == 0u) && ratio_up) || tbt_up)) {
            e->surge = DECU_SURGE_WINDOW;
            e->t_frames = 0u;
            e->p3_ref = ref;
            e->p3_min = p3;
            e->wfp3_0 = wf_dem_kgps / p3;
            e->n2_trig = m->n2_pct;
            /* the pre-event TBT: the oldest of the history (a surge raises
             * TBT, a flame-out drops it) */
            e->tbt0 = e->tbt_hist[e->p3_n % DECU_MON_P3_HIST];
            e->n2c0 = m->n2c_pct;
        }
        break;
    case DECU_SURGE_WINDOW: {
        e->p3_min = (p3 < e->p3_min) ? p3 : e->p3_min;
        const float drop = e->p3_ref - e->p3_min;
        const bool rebound = (p3 > (e->p3_min + (0.1f * drop))) && (p3 > (1.03f * e->p3_min));
        /* a flame-out: TBT collapsing with the fuel still flowing (not cut
         * by the laws: a fuel cut cools the turbine too); without a rebound
         * at the end of the window also TBT down and N2 decaying, else the
         * drop was no engine event */
        const bool fuel_on =
            (p3 > 1000.0f) && ((wf_dem_kgps / p3) >= (EVT_FUEL_ON_FRAC * e->wfp3_0));
        /* TBT down by 150 K at once (100 K at the end of the window); near
         * idle (below 800 K) three quarters (a half) of the way to the
         * pyrometer's cold reading (600 K), all it can fall there */
        const bool cool = e->tbt0 < 800.0f;
        const float tbt_fall_k = cool ? (0.75f * (e->tbt0 - EVT_TBT_COLD_K)) : 150.0f;
        const float tbt_dn = cool ? (0.5f * (e->tbt0 - EVT_TBT_COLD_K)) : 100.0f;
        const bool tbt_fall = m->tbt_k.ok && (m->tbt_k.v < (e->tbt0 - tbt_fall_k)) && fuel_on;
        const bool decaying = m->tbt_k.ok && (m->tbt_k.v < (e->tbt0 - tbt_dn)) &&
                              (m->n2_pct < (e->n2_trig - 0.5f)) && fuel_on;
        const bool ended = !rebound && (e->t_frames >= EVT_WINDOW_FRAMES);
        if (ended && !tbt_fall && !decaying) {
            e->p3_steps++;
            decu_log(DECU_LOG_INFO,
                     "monitor: P3 drop without rebound, TBT and N2 held (or fuel cut by the "
                     "laws): no event, frame %u",
                     frame);
            e->surge = DECU_SURGE_HOLD;
            e->t_frames = 0u;
        } else if (tbt_fall || ended) {
            e->flameouts++;
            e->warn_flameout = true;
            record(f, DECU_FAULT_EVT_FLAMEOUT, frame, ff, "flame-out (P3 drop, no rebound)");
            if (in_relight_envelope(alt_m, c->mach, m->n2_pct)) {
                e->ign_frames = EVT_IGN_FRAMES;
                record(f, DECU_FAULT_EVT_RELIGHT, frame, ff, "auto-relight: igniters on");
            }
            e->surge = DECU_SURGE_HOLD; /* the relight's P3 rise is no surge */
            e->t_frames = 0u;
        } else if (rebound) {
            e->surges++;
            e->surge_frames[e->n_surges % 3u] = e->frames;
            e->n_surges++;
            e->warn_surge = true;
            e->warn_surge_frames = EVT_SURGE_WARN;
            record(f, DECU_FAULT_EVT_SURGE, frame, ff, "surge (P3 drop and rebound): fuel dip");
            const bool three = (e->n_surges >= 3u) &&
                               ((e->frames - e->surge_frames[(e->n_surges - 3u) % 3u]) < (5u * HZ));
            e->surge = three ? DECU_SURGE_LOCKED : DECU_SURGE_DIP;
            if (three) {
                e->locked_stalls++;
                record(f, DECU_FAULT_EVT_LOCKED_STALL, frame, ff, "locked stall: deep fuel cut");
            }
            e->t_frames = 0u;
        } else {
            /* still classifying */
        }
        break;
    }
    case DECU_SURGE_DIP:
        if (e->t_frames < EVT_DIP_FRAMES) {
            e->wf_factor = EVT_DIP_FACTOR;
        } else {
            const uint32_t dt = e->t_frames - EVT_DIP_FRAMES;
            const float u = (float)dt / (float)EVT_RAMP_FRAMES;
            e->wf_factor = EVT_DIP_FACTOR + ((1.0f - EVT_DIP_FACTOR) * ((u > 1.0f) ? 1.0f : u));
        }
        /* locked (rotating) stall: P3 still low, or low for the speed the
         * spool reached (the stalled compressor unloads, N2 and TBT rise) */
        const float expect = e->p3_ref * expf(0.07f * (m->n2c_pct - e->n2c0));
        if ((e->t_frames == EVT_LOCK_CHECK) && p3_ok &&
            ((p3 < (0.8f * e->p3_ref)) || (p3 < (0.9f * expect)))) {
            e->locked_stalls++;
            record(f, DECU_FAULT_EVT_LOCKED_STALL, frame, ff, "locked stall (P3 stays low)");
            e->surge = DECU_SURGE_LOCKED;
            e->t_frames = 0u;
        } else if (e->t_frames >= EVT_LOCK_CHECK) {
            e->surge = DECU_SURGE_NONE; /* recovered: watch again */
        } else {
            /* dipping */
        }
        break;
    case DECU_SURGE_HOLD:
        e->wf_factor = 1.0f;
        if (e->t_frames >= EVT_HOLD_FRAMES) {
            e->surge = DECU_SURGE_NONE;
        }
        break;
    case DECU_SURGE_LOCKED:
    default:
        if (e->t_frames < EVT_LOCK_FRAMES) {
            e->wf_factor = EVT_LOCK_FACTOR;
        } else {
            e->surge = DECU_SURGE_DIP;
            e->t_frames = EVT_DIP_FRAMES; /* the ramp back */
            e->wf_factor = EVT_DIP_FACTOR;
        }
        break;
    }
    e->noz_open_frac = (((e->surge == DECU_SURGE_DIP) || (e->surge == DECU_SURGE_LOCKED)) &&
                        (e->t_frames < EVT_NOZ_FRAMES))
                           ? EVT_NOZ_OPEN
                           : 0.0f;
    /* history: P3 of the last frames (held when not valid) */
    e->p3_hist[e->p3_n % DECU_MON_P3_HIST] = p3;
    e->tbt_hist[e->p3_n % DECU_MON_P3_HIST] = m->tbt_k.v;
    e->wf_hist[e->p3_n % DECU_MON_P3_HIST] = wf_dem_kgps;
    e->pr_hist[e->p3_n % DECU_MON_P3_HIST] = pr;
    e->p3_n = (e->p3_n < 0x7FFFFFFFu) ? (e->p3_n + 1u) : e->p3_n;
    if (!p3_ok) {
        e->p3_n = 0u; /* start the history again when P3 is back */
        if (e->surge == DECU_SURGE_WINDOW) {
            e->surge = DECU_SURGE_NONE;
        }
    }
    if (e->warn_surge_frames > 0u) {
        e->warn_surge_frames--;
    }
    e->warn_surge = e->warn_surge_frames > 0u;
    if (e->ign_frames > 0u) {
        e->ign_frames--;
    }
    e->ign_on = e->ign_frames > 0u;
    /* flame-out warning until lit again (TBT back near its pre-event value) */
    if (e->warn_flameout && m->tbt_k.ok && (m->tbt_k.v > (e->tbt0 - 100.0f)) &&
        (e->surge == DECU_SURGE_NONE) && !e->ign_on) {
        e->warn_flameout = false;
    }
}

static bool rh_lit(decu_rh_state_t rh)
{
    return (rh == DECU_RH_LIT) || (rh == DECU_RH_STAGING);
}

static void reheat_step(decu_mon_evt_t *e, const decu_mon_evt_params_t *p, const decu_meas_t *m,
                        const decu_logic_t *lg, const decu_cmd_t *c, decu_fault_t *f,
                        uint32_t frame, const decu_fault_freeze_t *ff)
{
    const float fl = m->flame_frac.v;
    const float pj = m->pjp_pa.v;
    /* oscillation, not a step or a ramp: the second difference of the 70 Hz
     * samples (a new sample = a changed reading), against a threshold
     * relative to the pressure plus the transducer's noise floor (an
     * extinction's or a light-up's pressure step gives two samples) */
    const bool lit = rh_lit(lg->rh) && m->flame_frac.ok && m->pjp_pa.ok && (pj > 1000.0f);
    if (!lit) {
        e->rough_flame = 0.0f;
        e->rough_pjp = 0.0f;
        e->rh_n = 0u;
    } else if ((pj != e->last_pjp) || (fl != e->last_flame)) {
        if (e->rh_n >= 2u) {
            const float d2f = (fl - (2.0f * e->last_flame)) + e->prev_flame;
            const float d2p = (pj - (2.0f * e->last_pjp)) + e->prev_pjp;
            e->rough_flame += EVT_ROUGH_ALPHA * (absf(d2f) - e->rough_flame);
            e->rough_pjp += EVT_ROUGH_ALPHA * (absf(d2p) - e->rough_pjp);
        } else {
            e->rh_n++;
        }
        e->prev_flame = e->last_flame;
        e->prev_pjp = e->last_pjp;
        e->last_flame = fl;
        e->last_pjp = pj;
    } else {
        /* no new sample */
    }
    /* the flame still seen: a buzz flickers, an extinction puts it out */
    const bool rough =
        lit && (fl > 0.3f) &&
        ((e->rough_flame > 0.12f) || (e->rough_pjp > ((0.004f * pj) + EVT_PJP_NOISE_PA)));
    e->buzz_frames = rough ? (e->buzz_frames + 1u) : 0u;
    if (!e->rh_cancel && (e->buzz_frames >= EVT_BUZZ_FRAMES)) {
        e->rh_cancel = true;
        e->buzzes++;
        record(f, DECU_FAULT_EVT_RH_BUZZ, frame, ff, "reheat buzz/screech: reheat cancelled");
    }
    /* cancelled until the pilot deselects reheat */
    if (e->rh_cancel && (!c->reheat_enable || (c->pla_deg < p->pla_min_rh_deg))) {
        e->rh_cancel = false;
    }
    if ((lg->rh == DECU_RH_EXTINGUISHED) && (e->rh_prev != DECU_RH_EXTINGUISHED)) {
        if (lg->last_rh_tr == DECU_TR_RH_LIGHTING_TO_EXTINGUISHED) {
            record(f, DECU_FAULT_EVT_RH_NO_LIGHT, frame, ff, "reheat did not light: fuel off");
        } else {
            e->extinctions++;
            record(f, DECU_FAULT_EVT_RH_EXTINCT, frame, ff, "reheat extinction: reheat fuel off");
        }
    }
    e->rh_prev = lg->rh;
    e->caut_rh_fail = e->rh_cancel;
}

/* Ground start (weight on wheels, CRANKING / LIGHTOFF / ACCEL_IDLE): hot
 * start, impending or exceeded, and hung start: the start aborted (fuel and
 * ignition off: the logic sees master off) and the engine dry-motored. */
static void start_step(decu_mon_evt_t *e, const decu_mon_evt_params_t *p, const decu_meas_t *m,
                       const decu_logic_t *lg, const decu_cmd_t *c, decu_fault_t *f, uint32_t frame,
                       const decu_fault_freeze_t *ff)
{
    const bool starting = (lg->eng == DECU_ENG_LIGHTOFF) || (lg->eng == DECU_ENG_ACCEL_IDLE) ||
                          (lg->eng == DECU_ENG_CRANKING);
    bool abort_now = false;
    if (starting && c->wow && m->tbt_k.ok) {
        /* TBT 50 ms ahead (the HP shut-off valve's travel lag: what still
         * burns after the decision) along the slope of the last 2 frames */
        const float tbt = m->tbt_k.v;
        const float rate = (e->hs_n >= 2u) ? ((tbt - e->hs_tbt2) * ((float)HZ / 2.0f)) : 0.0f;
        const float ahead = tbt + (rate * EVT_HOT_AHEAD_S);
        const bool impending = (tbt > (p->tbt_start_max_k - EVT_HOT_BAND_K)) &&
                               (ahead > (p->tbt_start_max_k + EVT_HOT_MARGIN_K));
        const bool exceeded = tbt > p->tbt_start_max_k;
        e->hot_frames = (impending || exceeded) ? (e->hot_frames + 1u) : 0u;
        e->hs_tbt2 = e->hs_tbt1;
        e->hs_tbt1 = tbt;
        e->hs_n = (e->hs_n < 2u) ? (e->hs_n + 1u) : e->hs_n;
        if ((e->hot_frames == EVT_HOT_FRAMES) && !e->warn_hot_start) {
            e->warn_hot_start = true;
            e->hot_tbt_k = tbt;
            abort_now = true;
            record(f, DECU_FAULT_EVT_HOT_START, frame, ff,
                   impending ? "hot start (impending: TBT rising to the limit): start aborted"
                             : "hot start (TBT above the start limit): start aborted");
        }
    } else {
        e->hot_frames = 0u;
        e->hs_n = 0u;
    }
    if (starting && c->wow &&
        ((lg->eng == DECU_ENG_ACCEL_IDLE) || (lg->eng == DECU_ENG_CRANKING))) {
        if ((e->start_frames == 0u) || (m->n2_pct > (e->start_n2 + 1.0f))) {
            e->start_frames = 1u;
            e->start_n2 = m->n2_pct;
        } else {
            e->start_frames++;
        }
        if ((e->start_frames >= EVT_HUNG_FRAMES) && !e->warn_hung_start) {
            e->warn_hung_start = true;
            abort_now = true;
            record(f, DECU_FAULT_EVT_HUNG_START, frame, ff, "hung start: start aborted");
        }
    } else if (!starting || !c->wow) {
        e->start_frames = 0u;
    } else {
        /* light-off: the hung-start count waits */
    }
    if (abort_now) {
        /* fuel and ignition off (the logic: SHUTDOWN), the starter kept on
         * to blow the fuel out and cool the turbine (dry motoring) */
        e->fuel_cut = true;
        e->motor_frames = EVT_MOTOR_FRAMES;
        record(f, DECU_FAULT_EVT_DRY_MOTOR, frame, ff, "start abort: dry motoring");
    }
    if (e->motor_frames > 0u) {
        e->motor_frames--;
        if (e->motor_frames == 0u) {
            decu_log(DECU_LOG_INFO, "monitor: dry motoring ended, starter off, frame %u", frame);
        }
    }
    e->motor_on = e->motor_frames > 0u;
}

/* Overspeed: stage 1 (limit + 4 % for 3 frames) warning and the fuel dip to
 * 60 % through the metering valve until below the limit + 2 %; stage 2
 * (limit + 6 % for 3 frames) the independent protection: the HP shut-off
 * valve closed directly (not through the metering valve or the logic) and
 * master off for the logic, latched until the pilot's master off. */
static void overspeed_step(decu_mon_evt_t *e, const decu_mon_evt_params_t *p, const decu_meas_t *m,
                           const decu_mon_evt_measured_t *meas, decu_fault_t *f, uint32_t frame,
                           const decu_fault_freeze_t *ff)
{
    const bool n1_ok = m->n1_rpm.ok && meas->n1;
    const bool n2_ok = m->n2_rpm.ok && meas->n2;
    const bool os1 = n1_ok && (m->n1_pct > (p->n1_max_pct + EVT_OS_DIP_PCT));
    const bool os2 = n2_ok && (m->n2_pct > (p->n2_max_pct + EVT_OS_DIP_PCT));
    e->os1_frames = os1 ? (e->os1_frames + 1u) : 0u;
    e->os2_frames = os2 ? (e->os2_frames + 1u) : 0u;
    if ((e->os1_frames == EVT_OS_FRAMES) && !e->warn_n1_os) {
        e->warn_n1_os = true;
        record(f, DECU_FAULT_EVT_N1_OVERSPEED, frame, ff, "N1 overspeed: fuel dip");
    }
    if ((e->os2_frames == EVT_OS_FRAMES) && !e->warn_n2_os) {
        e->warn_n2_os = true;
        record(f, DECU_FAULT_EVT_N2_OVERSPEED, frame, ff, "N2 overspeed: fuel dip");
    }
    /* the warning of the spool that tripped the shut-off stays until the
     * pilot's master off (the cockpit shows why the engine stopped) */
    const bool held1 = e->os_shutoff && (e->os_spool == 1u);
    const bool held2 = e->os_shutoff && (e->os_spool == 2u);
    if (e->warn_n1_os && !held1 && (!n1_ok || (m->n1_pct < (p->n1_max_pct + 2.0f)))) {
        e->warn_n1_os = false;
    }
    if (e->warn_n2_os && !held2 && (!n2_ok || (m->n2_pct < (p->n2_max_pct + 2.0f)))) {
        e->warn_n2_os = false;
    }
    e->os_dip = e->warn_n1_os || e->warn_n2_os;
    const bool cut1 = n1_ok && (m->n1_pct > (p->n1_max_pct + EVT_OS_CUT_PCT));
    const bool cut2 = n2_ok && (m->n2_pct > (p->n2_max_pct + EVT_OS_CUT_PCT));
    e->cut1_frames = cut1 ? (e->cut1_frames + 1u) : 0u;
    e->cut2_frames = cut2 ? (e->cut2_frames + 1u) : 0u;
    if (!e->os_shutoff &&
        ((e->cut1_frames >= EVT_OS_FRAMES) || (e->cut2_frames >= EVT_OS_FRAMES))) {
        e->os_shutoff = true;
        e->fuel_cut = true;
        if (e->cut2_frames >= EVT_OS_FRAMES) {
            e->os_spool = 2u;
            e->warn_n2_os = true;
            record(f, DECU_FAULT_EVT_N2_OVERSPEED, frame, ff, "N2 overspeed");
        } else {
            e->os_spool = 1u;
            e->warn_n1_os = true;
            record(f, DECU_FAULT_EVT_N1_OVERSPEED, frame, ff, "N1 overspeed");
        }
        record(f, DECU_FAULT_EVT_OS_SHUTOFF, frame, ff,
               "overspeed protection: HP shut-off valve closed");
    }
}

/* Over-temperature, the TBT limiter not holding TBT: stage 1 (limit + 30 K
 * for 0.5 s, engine running) the reduced-limit reversion: reheat cancelled
 * and the main fuel limited to 85 % of the laws' demand at the detection,
 * until the pilot pulls the PLA to idle or master off; stage 2 (limit +
 * 100 K for 1 s) on the ground a shut-down (fuel cut, HP shut-off valve
 * closed), in flight a warning only (the pilot's decision). */
static void overtemp_step(decu_mon_evt_t *e, const decu_mon_evt_params_t *p, const decu_meas_t *m,
                          const decu_logic_t *lg, const decu_cmd_t *c, float wf_dem_kgps,
                          decu_fault_t *f, uint32_t frame, const decu_fault_freeze_t *ff)
{
    const bool run = (lg->eng == DECU_ENG_RUNNING) || (lg->eng == DECU_ENG_ACCEL_IDLE);
    const bool hot1 = run && m->tbt_k.ok && (m->tbt_k.v > (p->tbt_max_k + EVT_OT1_MARGIN_K));
    const bool hot2 = run && m->tbt_k.ok && (m->tbt_k.v > (p->tbt_max_k + EVT_OT2_MARGIN_K));
    e->ot_frames = hot1 ? (e->ot_frames + 1u) : 0u;
    e->ot2_frames = hot2 ? (e->ot2_frames + 1u) : 0u;
    if ((e->ot_frames == EVT_OT_FRAMES) && !e->ot_reduced) {
        e->ot_reduced = true;
        e->wf_cap_kgps = EVT_OT_WF_FRAC * wf_dem_kgps;
        record(f, DECU_FAULT_EVT_OVERTEMP, frame, ff,
               "over-temperature: reheat cancelled, fuel limit reduced");
    }
    if ((e->ot2_frames == EVT_OT2_FRAMES) && !e->ot_severe) {
        e->ot_severe = true;
        if (c->wow) {
            e->ot_shutdown = true;
            e->fuel_cut = true;
            record(f, DECU_FAULT_EVT_OT_SEVERE, frame, ff,
                   "over-temperature severe on the ground: shut-down");
        } else {
            record(f, DECU_FAULT_EVT_OT_SEVERE, frame, ff,
                   "over-temperature severe in flight: warning (pilot's decision)");
        }
    }
    /* the pilot's recovery: PLA to idle or master off */
    if (!c->master_on || (c->pla_deg <= (p->pla_idle_deg + 1.0f))) {
        e->ot_reduced = false;
        e->ot_severe = false;
        e->wf_cap_kgps = 0.0f;
    }
    e->warn_overtemp = e->ot_reduced || e->ot_severe || e->ot_shutdown;
}

static void protect_step(decu_mon_evt_t *e, const decu_mon_evt_params_t *p, const decu_meas_t *m,
                         const decu_mon_evt_measured_t *meas, const decu_logic_t *lg,
                         const decu_cmd_t *c, float wf_dem_kgps, decu_fault_t *f, uint32_t frame,
                         const decu_fault_freeze_t *ff)
{
    start_step(e, p, m, lg, c, f, frame, ff);
    overspeed_step(e, p, m, meas, f, frame, ff);
    overtemp_step(e, p, m, lg, c, wf_dem_kgps, f, frame, ff);
    /* the pilot's master off clears the fuel cut (a new start or a relight
     * may follow: the pilot's decision); dry motoring runs to its end */
    if (!c->master_on) {
        e->fuel_cut = false;
        e->warn_hot_start = false;
        e->warn_hung_start = false;
        e->os_shutoff = false;
        e->ot_shutdown = false;
    }
    e->hpsov_shut = e->os_shutoff || e->ot_shutdown;
}

void decu_mon_evt_step(decu_mon_evt_t *e, const decu_mon_evt_params_t *p, const decu_meas_t *m,
                       const decu_mon_evt_measured_t *meas, float wf_dem_kgps,
                       const decu_logic_t *lg, const decu_cmd_t *c, float alt_m, decu_fault_t *f,
                       uint32_t frame, const decu_fault_freeze_t *ff)
{
    e->frames++;
    surge_step(e, m, m->p3_pa.ok && meas->p3, wf_dem_kgps, lg, c, alt_m, f, frame, ff);
    reheat_step(e, p, m, lg, c, f, frame, ff);
    protect_step(e, p, m, meas, lg, c, wf_dem_kgps, f, frame, ff);
    if (e->os_dip && (e->wf_factor > EVT_OS_FACTOR)) {
        e->wf_factor = EVT_OS_FACTOR;
    }
    e->rh_off = e->rh_cancel || e->ot_reduced;
}
