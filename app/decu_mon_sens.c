/* DECU sensor validation (see decu_mon_sens.h). */
#include "decu_mon_sens.h"

#include "decu_log.h"

#include <math.h>
#include <string.h>

/* Engine slopes of the analytic estimates (engineering estimates from the
 * closed-loop traces, EJ200 class, 3000 m Mach 0.6 and 10000 ft Mach 1.0:
 * PLA 75 -> 60 moves N1c by 1.9 % per % of N2c; TBT 34 K per % of N2c;
 * ln(P3/P1) 0.07 per % of N2c). */
#define MON_K_N1_N2     1.8f
#define MON_K_TBT_N2    30.0f
#define MON_K_P3_N2     0.07f
#define MON_FRAME_HZ    140.0f
#define MON_T_STD_K     288.15f
#define MON_P_STD_PA    101325.0f
#define MON_LVDT_FAILED (-1.0f) /* out of stroke: inproc rejects it */
#define MON_TBT_LOST_K  0.0f    /* below the pyrometer span: inproc loses the lane */

/* Per-signal checks (the thresholds: decu_mon_cfg_t, generated from the
 * schedule file's group `monitor`).  Ranges: the sensor span
 * (docs/sensors.md) with a small margin, the open/short readings outside;
 * rate: the fastest physical change plus the sensor lag; noise: about 6
 * healthy sigma of the second difference (0: no noise check); frozen:
 * healthy noise always moves the reading (checked only well inside the
 * span).  The rate limit allows the noise too: |dx| <= rate dt + noise. */
typedef struct {
    float lo;
    float hi;
    float rate_per_s; /* 0: no rate check */
    float noise2;     /* 0: no noise check */
    bool frozen;
    uint8_t rate_div; /* 1: 140 Hz message, 2: 70 Hz */
    const decu_mon_cfg_t *c;
} sig_cfg_t;

const char *decu_mon_fail_name(uint8_t why)
{
    static const char *const names[] = {"ok",     "range", "rate",   "noise",
                                        "frozen", "zero",  "xcheck", "stale"};
    return (why < 8u) ? names[why] : "?";
}

const char *decu_mon_sig_name(decu_mon_sig_t sig)
{
    static const char *const k_sig_names[DECU_SIG_N] = {
        "n1_a",     "n1_b",      "n2_a",     "n2_b",     "t1",      "p1",
        "p3",       "pjp",       "tbt_a",    "tbt_b",    "pfuel",   "flame",
        "lvdt_mmv", "lvdt_vigv", "lvdt_noz", "lvdt_rh0", "lvdt_rh1"};
    return ((uint32_t)sig < (uint32_t)DECU_SIG_N) ? k_sig_names[(uint32_t)sig] : "?";
}

/* ------------------------------------------------------------------------ */
/* Per-channel checks                                                        */

void decu_mon_sens_init(decu_mon_sens_t *s, const decu_mon_sens_params_t *p)
{
    /* the disagreement statistics cover the process (a quick start or a
     * DECU reset re-initialises the checks, not the statistics) */
    decu_mon_an_stats_t st = s->an.st;
    (void)memset(s, 0, sizeof *s);
    (void)p;
    if (!st.valid) {
        st.t1_k[0] = 1.0e9f;
        st.t1_k[1] = -1.0e9f;
        st.p1[0] = 1.0e9f;
        st.p1[1] = -1.0e9f;
        st.p3[0] = 1.0e9f;
        st.p3[1] = -1.0e9f;
        st.valid = true;
    }
    s->an.st = st;
}

static void chan_fail(decu_mon_chan_t *c, decu_mon_fail_t why, uint32_t inc)
{
    c->counter += inc;
    c->fail = (uint8_t)why;
}

static void chan_pass(decu_mon_chan_t *c)
{
    if (c->counter > 0u) {
        c->counter--;
    }
}

static float absf(float v)
{
    return (v < 0.0f) ? -v : v;
}

/* Noise: the second difference of the noise samples (every new sample of a
 * 70 Hz message; every other frame of a 140 Hz one, because the engine
 * model steps at 70 Hz and its staircase would alternate at 140 Hz).  Noise
 * alternates: a large second difference of the other sign than the last
 * large one counts (a physical transient gives one or two of one sign). */
static bool noise_check(decu_mon_chan_t *c, const sig_cfg_t *cfg, float x)
{
    if (cfg->rate_div == 1u) {
        c->nz_phase = !c->nz_phase;
        if (c->nz_phase) {
            c->nz_skip = true; /* not a noise sample: no pass either */
            return false;
        }
    }
    c->nz_skip = false;
    bool bad = false;
    if ((cfg->noise2 > 0.0f) && (c->nz_n >= 2u)) {
        const float d2 = (x - (2.0f * c->nz_last)) + c->nz_prev;
        if (absf(d2) > cfg->noise2) {
            /* decimated (140 Hz) signals: smooth at 70 Hz, any large one
             * counts; 70 Hz signals: the other sign than the last */
            const bool pos = d2 > 0.0f;
            if ((cfg->rate_div == 1u) || (pos != c->d2_pos)) {
                chan_fail(c, DECU_MON_NOISE, cfg->c->inc_noise);
                bad = true;
            }
            c->d2_pos = pos;
        }
    }
    c->nz_prev = c->nz_last;
    c->nz_last = x;
    if (c->nz_n < 2u) {
        c->nz_n++;
    }
    return bad;
}

/* Range, rate, noise and frozen checks of one reading. */
static void chan_check(decu_mon_chan_t *c, const sig_cfg_t *cfg, float x, bool fresh)
{
    if (!fresh || c->latched) {
        return;
    }
    const bool new_sample = (cfg->rate_div == 1u) || (c->n == 0u) || (x != c->last);
    if (!new_sample && ((x < cfg->lo) || (x > cfg->hi))) {
        chan_fail(c, DECU_MON_RANGE, cfg->c->inc_range); /* every frame out of range counts */
        return;
    }
    if (!new_sample) {
        c->same_frames++;
        const float margin = 0.02f * (cfg->hi - cfg->lo);
        if (cfg->frozen && (c->same_frames >= cfg->c->frozen_frames) && (x > (cfg->lo + margin)) &&
            (x < (cfg->hi - margin))) {
            chan_fail(c, DECU_MON_FROZEN, cfg->c->latch);
        }
        return;
    }
    bool bad = false;
    if ((x < cfg->lo) || (x > cfg->hi)) {
        chan_fail(c, DECU_MON_RANGE, cfg->c->inc_range);
        bad = true;
    } else if (c->n >= 1u) {
        const float dt = ((float)c->same_frames + 1.0f) / MON_FRAME_HZ;
        if ((cfg->rate_per_s > 0.0f) &&
            (absf(x - c->last) > ((cfg->rate_per_s * dt) + cfg->noise2))) {
            chan_fail(c, DECU_MON_RATE, cfg->c->inc_rate);
            bad = true;
        } else {
            bad = noise_check(c, cfg, x);
        }
    } else {
        /* first sample: range only */
    }
    if (!bad) {
        if (!c->nz_skip) {
            chan_pass(c);
        }
        c->good = x;
    }
    c->same_frames = 0u;
    c->prev = c->last;
    c->last = x;
    if (c->n < 2u) {
        c->n++;
    }
}

static uint16_t sens_code(decu_mon_sig_t sig, uint8_t why)
{
    return (uint16_t)(DECU_FAULT_CLASS_SENSOR + ((uint32_t)sig * 8u) + (uint32_t)why);
}

static void latch_if(decu_mon_sens_t *s, const decu_mon_cfg_t *cfg, decu_mon_sig_t sig,
                     decu_fault_t *f, uint32_t frame, const decu_fault_freeze_t *ff)
{
    decu_mon_chan_t *c = &s->ch[sig];
    if (!c->latched && (c->counter >= cfg->latch)) {
        c->latched = true;
        c->latch_frame = s->frames;
        s->n_latched++;
        (void)decu_fault_record(f, sens_code(sig, c->fail), frame, ff);
        decu_log(DECU_LOG_WARN, "monitor: sensor %s failed (%s), frame %u, reading %.4g",
                 decu_mon_sig_name(sig), decu_mon_fail_name(c->fail), frame, (double)c->last);
    }
}

static void force_latch(decu_mon_sens_t *s, const decu_mon_cfg_t *cfg, decu_mon_sig_t sig,
                        decu_mon_fail_t why)
{
    decu_mon_chan_t *c = &s->ch[sig];
    if (!c->latched) {
        c->fail = (uint8_t)why;
        c->counter = cfg->latch;
    }
}

/* ------------------------------------------------------------------------ */
/* Pairs: zero-speed plausibility and cross-check with isolation             */

typedef struct {
    decu_mon_sig_t a;
    decu_mon_sig_t b;
    float tol;
    bool have_est;
    float est;
    bool zero_check;
    float ref; /* 100 % (speeds) */
} pair_t;

static void pair_check(decu_mon_sens_t *s, const decu_mon_cfg_t *cfg, uint32_t idx,
                       const pair_t *pr, const float v[2], const bool fresh[2])
{
    decu_mon_chan_t *ca = &s->ch[pr->a];
    decu_mon_chan_t *cb = &s->ch[pr->b];
    s->xc_flag[idx] = false;
    /* both lanes failing a rate or noise check together while they agree:
     * the engine moved, not the sensors (common mode: not counted) */
    if ((ca->counter > ca->counter_prev) && (cb->counter > cb->counter_prev) &&
        (absf(v[0] - v[1]) <= pr->tol) && (ca->fail != (uint8_t)DECU_MON_RANGE) &&
        (cb->fail != (uint8_t)DECU_MON_RANGE)) {
        ca->counter = ca->counter_prev;
        cb->counter = cb->counter_prev;
    }
    /* zero-speed plausibility against the other spool: while the other
     * spool's estimate says the engine runs (above 40 % of the reference), a
     * lane reading zero is failed, also when its partner is lost already or
     * reads zero too (both lanes open together): the pair check below
     * compares the lanes only with each other */
    const bool est_run = pr->zero_check && pr->have_est && (pr->est > (0.40f * pr->ref));
    if (est_run) {
        const float zlo = 0.01f * pr->ref;
        if (fresh[0] && !ca->latched && (v[0] < zlo)) {
            chan_fail(ca, DECU_MON_ZERO, cfg->inc_range);
        }
        if (fresh[1] && !cb->latched && (v[1] < zlo)) {
            chan_fail(cb, DECU_MON_ZERO, cfg->inc_range);
        }
    }
    if (!fresh[0] || !fresh[1] || ca->latched || cb->latched) {
        s->xc_frames[idx] = 0u;
        return;
    }
    if (pr->zero_check && !est_run) {
        const float lo = 0.01f * pr->ref;
        const float hi = 0.20f * pr->ref;
        if ((v[0] < lo) && (v[1] > hi)) {
            chan_fail(ca, DECU_MON_ZERO, cfg->inc_range);
        }
        if ((v[1] < lo) && (v[0] > hi)) {
            chan_fail(cb, DECU_MON_ZERO, cfg->inc_range);
        }
    }
    if (absf(v[0] - v[1]) <= pr->tol) {
        s->xc_frames[idx] = 0u;
        return;
    }
    if (s->xc_frames[idx] < cfg->xc_confirm_frames) {
        s->xc_frames[idx]++;
        return;
    }
    if (!pr->have_est) {
        s->xc_flag[idx] = true; /* apart, no third opinion: inproc selects high */
        return;
    }
    if (absf(v[0] - pr->est) > absf(v[1] - pr->est)) {
        force_latch(s, cfg, pr->a, DECU_MON_XCHECK);
    } else {
        force_latch(s, cfg, pr->b, DECU_MON_XCHECK);
    }
}

/* One lane of a pair lost: the other's value on both; returns the number of
 * good lanes. */
static uint32_t pair_take(const decu_mon_sens_t *s, decu_mon_sig_t a, decu_mon_sig_t b,
                          const bool fresh[2], float v[2])
{
    const bool ga = fresh[0] && !s->ch[a].latched;
    const bool gb = fresh[1] && !s->ch[b].latched;
    if (ga && !gb) {
        v[1] = v[0];
    }
    if (gb && !ga) {
        v[0] = v[1];
    }
    return (ga ? 1u : 0u) + (gb ? 1u : 0u);
}

static float mean2(const float v[2], const bool fresh[2])
{
    if (fresh[0] && fresh[1]) {
        return 0.5f * (v[0] + v[1]);
    }
    return fresh[0] ? v[0] : v[1];
}

static float p_isa_pa(float alt_m)
{
    if (alt_m < 11000.0f) {
        const float t = MON_T_STD_K - (0.0065f * alt_m);
        return MON_P_STD_PA * powf(t / MON_T_STD_K, 5.2559f);
    }
    return 22632.0f * expf(-(alt_m - 11000.0f) / 6341.6f);
}

static void record_once(bool now, bool *flag, uint16_t code, decu_fault_t *f, uint32_t frame,
                        const decu_fault_freeze_t *ff)
{
    if (now && !*flag) {
        (void)decu_fault_record(f, code, frame, ff);
    }
    *flag = now;
}

/* ------------------------------------------------------------------------ */
/* The step                                                                  */

static void check_all(decu_mon_sens_t *s, const decu_mon_cfg_t *c, const decu_eio_in_t *in)
{
    /* the message rate of every signal: 1 = 140 Hz (every frame a sample),
     * 2 = 70 Hz (a sample when the reading changed) */
    static const uint8_t k_div[DECU_SIG_N] = {1u, 1u, 1u, 1u, 2u, 2u, 2u, 2u, 2u,
                                              2u, 2u, 2u, 1u, 1u, 1u, 1u, 1u};
    sig_cfg_t k_cfg[DECU_SIG_N];
    for (uint32_t i = 0u; i < (uint32_t)DECU_SIG_N; i++) {
        k_cfg[i].lo = c->lo[i];
        k_cfg[i].hi = c->hi[i];
        k_cfg[i].rate_per_s = c->rate_per_s[i];
        k_cfg[i].noise2 = c->noise2[i];
        k_cfg[i].frozen = c->frozen[i];
        k_cfg[i].rate_div = k_div[i];
        k_cfg[i].c = c;
    }
    decu_mon_chan_t *ch = s->ch;
    for (uint32_t i = 0u; i < (uint32_t)DECU_SIG_N; i++) {
        ch[i].counter_prev = ch[i].counter;
    }
    chan_check(&ch[DECU_SIG_N1A], &k_cfg[DECU_SIG_N1A], in->n1_rpm[0], in->spd_fresh[0]);
    chan_check(&ch[DECU_SIG_N1B], &k_cfg[DECU_SIG_N1B], in->n1_rpm[1], in->spd_fresh[1]);
    chan_check(&ch[DECU_SIG_N2A], &k_cfg[DECU_SIG_N2A], in->n2_rpm[0], in->spd_fresh[0]);
    chan_check(&ch[DECU_SIG_N2B], &k_cfg[DECU_SIG_N2B], in->n2_rpm[1], in->spd_fresh[1]);
    chan_check(&ch[DECU_SIG_T1], &k_cfg[DECU_SIG_T1], in->t1_k, in->temps_fresh);
    chan_check(&ch[DECU_SIG_P1], &k_cfg[DECU_SIG_P1], in->p1_pa, in->press_fresh);
    chan_check(&ch[DECU_SIG_P3], &k_cfg[DECU_SIG_P3], in->p3_pa, in->press_fresh);
    /* with the reheat flame seen, jet-pipe pressure oscillation is the
     * reheat monitor's (buzz, screech): no noise check on PJP then */
    sig_cfg_t pjp = k_cfg[DECU_SIG_PJP];
    if (in->oil_fresh && (in->flame_frac > 0.3f)) {
        pjp.noise2 = 0.0f;
    }
    chan_check(&ch[DECU_SIG_PJP], &pjp, in->pjp_pa, in->press_fresh);
    chan_check(&ch[DECU_SIG_TBTA], &k_cfg[DECU_SIG_TBTA], in->tbt_k[0], in->temps_fresh);
    chan_check(&ch[DECU_SIG_TBTB], &k_cfg[DECU_SIG_TBTB], in->tbt_k[1], in->temps_fresh);
    chan_check(&ch[DECU_SIG_PFUEL], &k_cfg[DECU_SIG_PFUEL], in->pfuel_pa, in->fuel_fresh);
    chan_check(&ch[DECU_SIG_FLAME], &k_cfg[DECU_SIG_FLAME], in->flame_frac, in->oil_fresh);
    chan_check(&ch[DECU_SIG_MMV], &k_cfg[DECU_SIG_MMV], in->mmv_frac, in->pos_fresh);
    chan_check(&ch[DECU_SIG_VIGV], &k_cfg[DECU_SIG_VIGV], in->vigv_frac, in->pos_fresh);
    chan_check(&ch[DECU_SIG_NOZ], &k_cfg[DECU_SIG_NOZ], in->noz_frac, in->pos_fresh);
    chan_check(&ch[DECU_SIG_RH0], &k_cfg[DECU_SIG_RH0], in->rh_frac[0], in->rh_pos_fresh);
    chan_check(&ch[DECU_SIG_RH1], &k_cfg[DECU_SIG_RH1], in->rh_frac[1], in->rh_pos_fresh);
}

static bool sig_fresh(const decu_eio_in_t *in, uint32_t sig)
{
    switch (sig) {
    case DECU_SIG_N1A:
    case DECU_SIG_N2A:
        return in->spd_fresh[0];
    case DECU_SIG_N1B:
    case DECU_SIG_N2B:
        return in->spd_fresh[1];
    case DECU_SIG_T1:
    case DECU_SIG_TBTA:
    case DECU_SIG_TBTB:
        return in->temps_fresh;
    case DECU_SIG_P1:
    case DECU_SIG_P3:
    case DECU_SIG_PJP:
        return in->press_fresh;
    case DECU_SIG_PFUEL:
        return in->fuel_fresh;
    case DECU_SIG_FLAME:
        return in->oil_fresh;
    case DECU_SIG_RH0:
    case DECU_SIG_RH1:
        return in->rh_pos_fresh;
    default:
        return in->pos_fresh;
    }
}

/* Estimates of the analytic redundancy: from the anchor (the last frame
 * the pair was healthy and agreeing) along the engine's slopes, so a lane
 * that drifts or sticks while the other spool holds or moves is the one
 * that leaves the estimate. */
typedef struct {
    float rt; /* sqrt(theta1) */
    bool e1;
    float n1;
    bool e2;
    float n2;
    bool et;
    float tbt;
} est_t;

static void estimates(const decu_mon_sens_t *s, const decu_mon_sens_params_t *p,
                      const decu_eio_in_t *in, est_t *e)
{
    const decu_mon_anchor_t *a = &s->anchor;
    const float n1r = p->n1_ref_rpm;
    const float n2r = p->n2_ref_rpm;
    const float n2c = (100.0f * mean2(in->n2_rpm, in->spd_fresh)) / (n2r * e->rt);
    const float n1c = (100.0f * mean2(in->n1_rpm, in->spd_fresh)) / (n1r * e->rt);
    e->e1 = a->spd_ok;
    e->n1 = ((a->n1c + (MON_K_N1_N2 * (n2c - a->n2c))) * n1r * e->rt) / 100.0f;
    e->e2 = a->spd_ok;
    e->n2 = ((a->n2c + ((n1c - a->n1c) / MON_K_N1_N2)) * n2r * e->rt) / 100.0f;
    e->et = a->tbt_ok;
    e->tbt = a->tbt + (MON_K_TBT_N2 * (n2c - a->tbt_n2c));
}

static void pairs(decu_mon_sens_t *s, const decu_mon_sens_params_t *p, const decu_eio_in_t *in,
                  const est_t *e)
{
    const float n1r = p->n1_ref_rpm;
    const float n2r = p->n2_ref_rpm;
    const pair_t pn1 = {DECU_SIG_N1A, DECU_SIG_N1B, 0.01f * p->spd_tol_pct * n1r, e->e1, e->n1,
                        true,         n1r};
    const pair_t pn2 = {DECU_SIG_N2A, DECU_SIG_N2B, 0.01f * p->spd_tol_pct * n2r, e->e2, e->n2,
                        true,         n2r};
    const bool tf[2] = {in->temps_fresh, in->temps_fresh};
    const pair_t pt = {DECU_SIG_TBTA, DECU_SIG_TBTB, p->tbt_tol_k, e->et, e->tbt, false, 0.0f};
    pair_check(s, p->cfg, 0u, &pn1, in->n1_rpm, in->spd_fresh);
    pair_check(s, p->cfg, 1u, &pn2, in->n2_rpm, in->spd_fresh);
    pair_check(s, p->cfg, 2u, &pt, in->tbt_k, tf);
}

/* P1 from air data: ISA pressure at the FCS (pressure) altitude x the ram
 * ratio of the FCS Mach x the intake recovery (the engine file's subsonic
 * table, MIL-E-5007D above Mach 1) x (1 - the inlet duct loss). */
static float p1_free(const decu_mon_air_t *air)
{
    const float m = decu_maxf(air->mach, 0.0f);
    return p_isa_pa(air->alt_m) * powf(1.0f + (0.2f * m * m), 3.5f);
}

/* P1_FREE_PA: p1_free(air), computed once by the caller */
static float p1_estimate(const decu_mon_cfg_t *c, const decu_mon_air_t *air, float p1_free_pa)
{
    const float m = decu_maxf(air->mach, 0.0f);
    float rec = decu_tab_lookup(&c->intake_rec, m);
    if (m > 1.0f) {
        rec *= 1.0f - (0.075f * powf(m - 1.0f, 1.35f));
    }
    return p1_free_pa * rec * (1.0f - c->duct_loss_frac);
}

static void track(float mm[2], float e)
{
    mm[0] = decu_minf(mm[0], e);
    mm[1] = decu_maxf(mm[1], e);
}

/* One single-lane check: frames beyond the tolerance counted (reset inside
 * it); CONFIRM in a row latch the lane (XCHECK: it disagrees with its
 * analytic redundancy). */
static void confirm(decu_mon_sens_t *s, const decu_mon_cfg_t *c, decu_mon_sig_t sig, bool beyond,
                    uint32_t *n, uint32_t confirm_frames)
{
    if (beyond) {
        *n += 1u;
    } else {
        *n = 0u;
    }
    uint32_t i = 2u;
    if (sig == DECU_SIG_T1) {
        i = 0u;
    } else if (sig == DECU_SIG_P1) {
        i = 1u;
    } else {
        /* P3 */
    }
    if (*n > s->an.st.run_max[i]) {
        s->an.st.run_max[i] = *n;
        s->an.st.run_frame[i] = s->frame_now;
    }
    if (*n >= confirm_frames) {
        force_latch(s, c, sig, DECU_MON_XCHECK);
    }
}

/* The mean of a speed pair's good lanes (fresh, not latched); false: none. */
static bool good_speed(const decu_mon_sens_t *s, decu_mon_sig_t a, decu_mon_sig_t b,
                       const float v[2], const bool fresh[2], float *out)
{
    const bool ga = fresh[0] && !s->ch[a].latched;
    const bool gb = fresh[1] && !s->ch[b].latched;
    if (ga && gb) {
        *out = 0.5f * (v[0] + v[1]);
    } else if (ga || gb) {
        *out = ga ? v[0] : v[1];
    } else {
        return false;
    }
    return true;
}

/* Analytic redundancy of the single lanes (T1, P1, P3), with valid FCS air
 * data only: T1 against the FCS total temperature through the probe's lag;
 * P1 against p1_estimate; P3 against P1_est x P3/P1(N2c) (N2c on the FCS
 * total temperature), armed from p3_min_n2c_pct with the engine running
 * and no engine event for p3_hold.  A disagreement beyond the tolerance for
 * the confirmation time latches the lane (XCHECK); the existing reversions
 * take over.  Checked only while the lane has no other failure pending. */
static void analytic(decu_mon_sens_t *s, const decu_mon_sens_params_t *p, const decu_eio_in_t *in,
                     const decu_mon_air_t *air)
{
    const decu_mon_cfg_t *c = p->cfg;
    decu_mon_analytic_t *a = &s->an;
    if (a->engine_event || !a->engine_running) {
        a->hold = c->p3_hold_frames;
    } else if (a->hold > 0u) {
        a->hold--;
    } else {
        /* armed */
    }
    a->p3_armed = false;
    if (!air->valid || (air->tt_k < 150.0f)) {
        a->t1_init = false;
        a->n_t1 = 0u;
        a->n_p1 = 0u;
        a->n_p3 = 0u;
        return;
    }
    if (!a->t1_init) {
        a->t1_lag_k = air->tt_k;
        a->t1_init = true;
    } else if (c->t1_lag_s > 0.0f) {
        a->t1_lag_k +=
            (1.0f - expf(-1.0f / (MON_FRAME_HZ * c->t1_lag_s))) * (air->tt_k - a->t1_lag_k);
    } else {
        a->t1_lag_k = air->tt_k;
    }
    const decu_mon_chan_t *ch = s->ch;
    if (in->temps_fresh && !ch[DECU_SIG_T1].latched && (ch[DECU_SIG_T1].counter == 0u)) {
        a->t1_err_k = in->t1_k - a->t1_lag_k;
        track(a->st.t1_k, a->t1_err_k);
        confirm(s, c, DECU_SIG_T1, absf(a->t1_err_k) > c->t1_tol_k, &a->n_t1, c->t1_confirm_frames);
    } else {
        a->n_t1 = 0u;
    }
    /* the intake loss is a dynamic-head loss: the tabulated one at full
     * flow, none without flow (engine off, windmilling; idle in between):
     * P1 is checked against that band */
    a->p1_free_pa = p1_free(air);
    a->p1_est_pa = p1_estimate(c, air, a->p1_free_pa);
    if (in->press_fresh && !ch[DECU_SIG_P1].latched && (ch[DECU_SIG_P1].counter == 0u) &&
        (a->p1_est_pa > 1000.0f)) {
        a->p1_err = 0.0f;
        if (in->p1_pa < a->p1_est_pa) {
            a->p1_err = (in->p1_pa / a->p1_est_pa) - 1.0f;
        } else if (in->p1_pa > a->p1_free_pa) {
            a->p1_err = (in->p1_pa / a->p1_free_pa) - 1.0f;
        } else {
            /* inside the band */
        }
        track(a->st.p1, a->p1_err);
        confirm(s, c, DECU_SIG_P1, absf(a->p1_err) > c->p1_tol_frac, &a->n_p1,
                c->p1_confirm_frames);
    } else {
        a->n_p1 = 0u;
    }
    float n2 = 0.0f;
    const bool have_n2 = good_speed(s, DECU_SIG_N2A, DECU_SIG_N2B, in->n2_rpm, in->spd_fresh, &n2);
    const float n2c = (100.0f * n2) / (p->n2_ref_rpm * sqrtf(air->tt_k / MON_T_STD_K));
    a->p3_est_pa = a->p1_est_pa * decu_tab_lookup(&c->p3_p1, n2c);
    a->p3_armed = have_n2 && (a->hold == 0u) && (n2c >= c->p3_min_n2c_pct) && in->press_fresh &&
                  !ch[DECU_SIG_P3].latched && (ch[DECU_SIG_P3].counter == 0u) &&
                  (a->p3_est_pa > 1000.0f);
    if (a->p3_armed) {
        a->p3_err = (in->p3_pa / a->p3_est_pa) - 1.0f;
        track(a->st.p3, a->p3_err);
        confirm(s, c, DECU_SIG_P3, absf(a->p3_err) > c->p3_tol_frac, &a->n_p3,
                c->p3_confirm_frames);
    } else {
        a->n_p3 = 0u;
    }
}

/* Speeds: accommodation (speed-probe reversion along the anchor's slope)
 * and the anchor. */
static void speeds(decu_mon_sens_t *s, const decu_mon_sens_params_t *p, const decu_eio_in_t *in,
                   const est_t *e)
{
    decu_eio_in_t *o = &s->out;
    decu_mon_anchor_t *a = &s->anchor;
    const uint32_t g1 = pair_take(s, DECU_SIG_N1A, DECU_SIG_N1B, in->spd_fresh, o->n1_rpm);
    const uint32_t g2 = pair_take(s, DECU_SIG_N2A, DECU_SIG_N2B, in->spd_fresh, o->n2_rpm);
    const bool lost1 = s->ch[DECU_SIG_N1A].latched && s->ch[DECU_SIG_N1B].latched;
    const bool lost2 = s->ch[DECU_SIG_N2A].latched && s->ch[DECU_SIG_N2B].latched;
    s->n1_synth = lost1 && !lost2 && a->spd_ok;
    s->n2_synth = lost2 && !lost1 && a->spd_ok;
    if (s->n1_synth) {
        const float n2c = (100.0f * mean2(o->n2_rpm, o->spd_fresh)) / (p->n2_ref_rpm * e->rt);
        const float n1c = a->n1c + (MON_K_N1_N2 * (n2c - a->n2c));
        s->held[0] = decu_maxf((n1c * p->n1_ref_rpm * e->rt) / 100.0f, 0.0f);
        o->n1_rpm[0] = s->held[0];
        o->n1_rpm[1] = s->held[0];
    }
    if (s->n2_synth) {
        const float n1c = (100.0f * mean2(o->n1_rpm, o->spd_fresh)) / (p->n1_ref_rpm * e->rt);
        const float n2c = a->n2c + ((n1c - a->n1c) / MON_K_N1_N2);
        s->held[1] = decu_maxf((n2c * p->n2_ref_rpm * e->rt) / 100.0f, 0.0f);
        o->n2_rpm[0] = s->held[1];
        o->n2_rpm[1] = s->held[1];
    }
    const float n1 = mean2(o->n1_rpm, o->spd_fresh);
    const float n2 = mean2(o->n2_rpm, o->spd_fresh);
    s->n1c_pct = (100.0f * n1) / (p->n1_ref_rpm * e->rt);
    s->n2c_pct = (100.0f * n2) / (p->n2_ref_rpm * e->rt);
    /* anchor: both pairs healthy (no failed check pending) and within a
     * quarter of their tolerance (a drifting lane has not moved the mean) */
    const decu_mon_chan_t *ch = s->ch;
    const bool clean = (ch[DECU_SIG_N1A].counter == 0u) && (ch[DECU_SIG_N1B].counter == 0u) &&
                       (ch[DECU_SIG_N2A].counter == 0u) && (ch[DECU_SIG_N2B].counter == 0u);
    const bool tight =
        (absf(in->n1_rpm[0] - in->n1_rpm[1]) <= (0.0025f * p->spd_tol_pct * p->n1_ref_rpm)) &&
        (absf(in->n2_rpm[0] - in->n2_rpm[1]) <= (0.0025f * p->spd_tol_pct * p->n2_ref_rpm));
    if ((g1 == 2u) && (g2 == 2u) && clean && tight) {
        a->spd_ok = true;
        a->n1c = s->n1c_pct;
        a->n2c = s->n2c_pct;
    }
}

static void temps_press(decu_mon_sens_t *s, const decu_mon_sens_params_t *p,
                        const decu_eio_in_t *in, const decu_mon_air_t *air)
{
    decu_eio_in_t *o = &s->out;
    const decu_mon_chan_t *ch = s->ch;
    const bool ga = !ch[DECU_SIG_TBTA].latched;
    const bool gb = !ch[DECU_SIG_TBTB].latched;
    if (!ga) {
        o->tbt_k[0] = MON_TBT_LOST_K;
    }
    if (!gb) {
        o->tbt_k[1] = MON_TBT_LOST_K;
    }
    s->tbt_dual = !ga && !gb;
    if (ga && gb && in->temps_fresh && (ch[DECU_SIG_TBTA].counter == 0u) &&
        (ch[DECU_SIG_TBTB].counter == 0u) &&
        (absf(in->tbt_k[0] - in->tbt_k[1]) <= (0.25f * p->tbt_tol_k))) {
        s->anchor.tbt_ok = true;
        s->anchor.tbt = 0.5f * (in->tbt_k[0] + in->tbt_k[1]);
        s->anchor.tbt_n2c = s->n2c_pct;
    }
    /* T1: FCS total temperature */
    s->t1_air = ch[DECU_SIG_T1].latched;
    if (s->t1_air) {
        o->t1_k = (air->valid && (air->tt_k > 150.0f)) ? air->tt_k : ch[DECU_SIG_T1].good;
    }
    /* P1: ISA at the FCS altitude x ram ratio x intake recovery */
    s->p1_air = ch[DECU_SIG_P1].latched;
    if (s->p1_air) {
        if (air->valid) {
            o->p1_pa = p1_estimate(p->cfg, air, p1_free(air));
        } else {
            o->p1_pa = ch[DECU_SIG_P1].good;
        }
    }
    /* P3 from the last valid P3/P1 along the engine's slope */
    s->p3_synth = ch[DECU_SIG_P3].latched;
    decu_mon_anchor_t *an = &s->anchor;
    if (s->p3_synth && (ch[DECU_SIG_P3].fail == (uint8_t)DECU_MON_XCHECK)) {
        /* away from the P3/P1 line: the anchor moved with it, so the line,
         * but never above the reading: a P3 below the line may be the
         * engine (a fouled compressor, a stall), and a P3 above the real
         * one would let the acceleration limiter give more fuel than the
         * compressor takes */
        const float line_pa = o->p1_pa * decu_tab_lookup(&p->cfg->p3_p1, s->n2c_pct);
        o->p3_pa =
            (in->press_fresh && (in->p3_pa > 0.0f)) ? decu_minf(line_pa, in->p3_pa) : line_pa;
    } else if (s->p3_synth) {
        o->p3_pa = an->p3_ok ? (o->p1_pa * an->pr31 * expf(MON_K_P3_N2 * (s->n2c_pct - an->p3_n2c)))
                             : ch[DECU_SIG_P3].good;
    } else if (in->press_fresh && !s->p1_air && (in->p1_pa > 1000.0f) &&
               (ch[DECU_SIG_P3].counter == 0u) && (ch[DECU_SIG_P1].counter == 0u) &&
               (in->p3_pa > in->p1_pa)) {
        an->p3_ok = true;
        an->pr31 = in->p3_pa / in->p1_pa;
        an->p3_n2c = s->n2c_pct;
    } else {
        /* no anchor without a valid pair of pressures */
    }
    /* PJP from the nozzle schedule */
    s->pjp_sched = ch[DECU_SIG_PJP].latched;
    if (s->pjp_sched) {
        o->pjp_pa = o->p1_pa * decu_tab_lookup(&p->noz_pr, s->n1c_pct);
    }
    if (ch[DECU_SIG_PFUEL].latched) {
        o->pfuel_pa = ch[DECU_SIG_PFUEL].good;
    }
}

static void positions(decu_mon_sens_t *s)
{
    decu_eio_in_t *o = &s->out;
    const decu_mon_chan_t *ch = s->ch;
    s->lvdt_fail[0] = ch[DECU_SIG_MMV].latched;
    s->lvdt_fail[1] = ch[DECU_SIG_RH0].latched;
    s->lvdt_fail[2] = ch[DECU_SIG_RH1].latched;
    s->lvdt_fail[3] = ch[DECU_SIG_VIGV].latched;
    s->lvdt_fail[4] = ch[DECU_SIG_NOZ].latched;
    if (s->lvdt_fail[0]) {
        o->mmv_frac = MON_LVDT_FAILED;
    }
    if (s->lvdt_fail[1]) {
        o->rh_frac[0] = MON_LVDT_FAILED;
    }
    if (s->lvdt_fail[2]) {
        o->rh_frac[1] = MON_LVDT_FAILED;
    }
    if (s->lvdt_fail[3]) {
        o->vigv_frac = MON_LVDT_FAILED;
    }
    if (s->lvdt_fail[4]) {
        o->noz_frac = MON_LVDT_FAILED;
    }
    if (ch[DECU_SIG_FLAME].latched) {
        o->flame_frac = ch[DECU_SIG_FLAME].good;
    }
    s->rh_inhibit =
        ch[DECU_SIG_FLAME].latched || s->lvdt_fail[1] || s->lvdt_fail[2] || s->lvdt_fail[4];
}

static bool is_lane(uint32_t i)
{
    return (i == (uint32_t)DECU_SIG_N1A) || (i == (uint32_t)DECU_SIG_N1B) ||
           (i == (uint32_t)DECU_SIG_N2A) || (i == (uint32_t)DECU_SIG_N2B) ||
           (i == (uint32_t)DECU_SIG_TBTA) || (i == (uint32_t)DECU_SIG_TBTB);
}

void decu_mon_sens_step(decu_mon_sens_t *s, const decu_mon_sens_params_t *p,
                        const decu_eio_in_t *in, const decu_mon_air_t *air, decu_fault_t *f,
                        uint32_t frame, const decu_fault_freeze_t *ff)
{
    s->frames++;
    s->frame_now = frame;
    s->out = *in;
    check_all(s, p->cfg, in);
    const float t1 = (in->temps_fresh && !s->ch[DECU_SIG_T1].latched && (in->t1_k > 150.0f))
                         ? in->t1_k
                         : ((s->out.t1_k > 150.0f) ? s->out.t1_k : MON_T_STD_K);
    est_t e;
    (void)memset(&e, 0, sizeof e);
    e.rt = sqrtf(t1 / MON_T_STD_K);
    estimates(s, p, in, &e);
    pairs(s, p, in, &e);
    analytic(s, p, in, air);
    for (uint32_t i = 0u; i < (uint32_t)DECU_SIG_N; i++) {
        latch_if(s, p->cfg, (decu_mon_sig_t)i, f, frame, ff);
    }
    /* accommodation (a latch of this step takes effect at once) */
    speeds(s, p, in, &e);
    temps_press(s, p, in, air);
    positions(s);
    bool any = false;
    bool lane = false;
    for (uint32_t i = 0u; i < (uint32_t)DECU_SIG_N; i++) {
        const decu_mon_chan_t *c = &s->ch[i];
        if (c->latched) {
            s->status[i] = c->fail;
            any = true;
            lane = lane || is_lane(i);
        } else {
            s->status[i] = sig_fresh(in, i) ? (uint8_t)DECU_MON_OK : (uint8_t)DECU_MON_STALE;
        }
    }
    s->sensor_fail = any;
    s->lane_fail = lane || s->xc_flag[0] || s->xc_flag[1] || s->xc_flag[2];
    record_once(s->tbt_dual, &s->rev_was[0], DECU_FAULT_REV_TBT_DUAL, f, frame, ff);
    record_once(s->n1_synth, &s->rev_was[1], DECU_FAULT_REV_N1_SYNTH, f, frame, ff);
    record_once(s->n2_synth, &s->rev_was[2], DECU_FAULT_REV_N2_SYNTH, f, frame, ff);
    record_once(s->p3_synth, &s->rev_was[3], DECU_FAULT_REV_P3_SYNTH, f, frame, ff);
    record_once(s->t1_air, &s->rev_was[4], DECU_FAULT_REV_T1_AIRDATA, f, frame, ff);
    record_once(s->p1_air, &s->rev_was[5], DECU_FAULT_REV_P1_AIRDATA, f, frame, ff);
    record_once(s->pjp_sched, &s->rev_was[6], DECU_FAULT_REV_PJP_SCHED, f, frame, ff);
}
