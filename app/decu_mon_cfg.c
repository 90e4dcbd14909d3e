/* The monitor thresholds from the generated schedule tables (group
 * `monitor` of data/engines/<engine>_sched.cfg, app/schedgen: the generator
 * checks every key and range; here only the shape the firmware relies on). */
#include <string.h>

#include "decu_mon_comms.h"
#include "decu_mon_sens.h"
#include "decu_sched_tab.h"

#define CFG_FRAME_HZ 140.0f

#if (DECU_SCHED_MONITOR_SIG_LO_RANGE_LEN != 17u) ||                                                \
    (DECU_SCHED_MONITOR_SIG_HI_RANGE_LEN != 17u) ||                                                \
    (DECU_SCHED_MONITOR_SIG_RATE_PER_S_LEN != 17u) ||                                              \
    (DECU_SCHED_MONITOR_SIG_NOISE2_LEN != 17u) || (DECU_SCHED_MONITOR_SIG_FROZEN_LEN != 17u)
#error "monitor.sig: one value per signal, decu_mon_sig_t order (17)"
#endif
#if (DECU_SCHED_MONITOR_ANALYTIC_P3_P1_N2C_PCT_LEN != DECU_SCHED_MONITOR_ANALYTIC_P3_P1_RATIO_LEN)
#error "monitor.analytic.p3_p1: one ratio per breakpoint"
#endif
#if (DECU_SCHED_ENGINE_INTAKE_RECOVERY_MACH_LEN != DECU_SCHED_ENGINE_INTAKE_RECOVERY_RECOVERY_LEN)
#error "engine.losses.intake_recovery: one value per breakpoint"
#endif

/* Whole frames of S seconds, at least 1. */
static uint32_t frames_of(float s)
{
    const float n = (s * CFG_FRAME_HZ) + 0.5f;
    return (n < 1.0f) ? 1u : ((n > 1.0e6f) ? 1000000u : (uint32_t)n);
}

static uint32_t count_of(float v)
{
    return (v < 1.0f) ? 1u : ((v > 1.0e6f) ? 1000000u : (uint32_t)(v + 0.5f));
}

bool decu_mon_cfg_load(decu_mon_cfg_t *c)
{
    (void)memset(c, 0, sizeof *c);
    bool ok = true;
    for (uint32_t i = 0u; i < (uint32_t)DECU_SIG_N; i++) {
        c->lo[i] = decu_sched_monitor_sig_lo_range[i];
        c->hi[i] = decu_sched_monitor_sig_hi_range[i];
        c->rate_per_s[i] = decu_sched_monitor_sig_rate_per_s[i];
        c->noise2[i] = decu_sched_monitor_sig_noise2[i];
        c->frozen[i] = decu_sched_monitor_sig_frozen[i] > 0.5f;
        ok = ok && (c->lo[i] < c->hi[i]) && (c->rate_per_s[i] >= 0.0f) && (c->noise2[i] >= 0.0f);
    }
    c->latch = count_of(decu_sched_monitor_counter_latch);
    c->inc_range = count_of(decu_sched_monitor_counter_inc_range);
    c->inc_rate = count_of(decu_sched_monitor_counter_inc_rate);
    c->inc_noise = count_of(decu_sched_monitor_counter_inc_noise);
    c->frozen_frames = frames_of(decu_sched_monitor_counter_frozen_s);
    c->xc_confirm_frames = frames_of(decu_sched_monitor_xcheck_confirm_s);
    c->t1_tol_k = decu_sched_monitor_analytic_t1_tol_k;
    c->t1_lag_s = decu_sched_monitor_analytic_t1_lag_s;
    c->t1_confirm_frames = frames_of(decu_sched_monitor_analytic_t1_confirm_s);
    c->p1_tol_frac = decu_sched_monitor_analytic_p1_tol_frac;
    c->p1_confirm_frames = frames_of(decu_sched_monitor_analytic_p1_confirm_s);
    c->p3_tol_frac = decu_sched_monitor_analytic_p3_tol_frac;
    c->p3_confirm_frames = frames_of(decu_sched_monitor_analytic_p3_confirm_s);
    c->p3_min_n2c_pct = decu_sched_monitor_analytic_p3_min_n2c_pct;
    c->p3_hold_frames = frames_of(decu_sched_monitor_analytic_p3_hold_s);
    c->p3_p1.x = decu_sched_monitor_analytic_p3_p1_n2c_pct;
    c->p3_p1.y = decu_sched_monitor_analytic_p3_p1_ratio;
    c->p3_p1.n = DECU_SCHED_MONITOR_ANALYTIC_P3_P1_N2C_PCT_LEN;
    c->intake_rec.x = decu_sched_engine_intake_recovery_mach;
    c->intake_rec.y = decu_sched_engine_intake_recovery_recovery;
    c->intake_rec.n = DECU_SCHED_ENGINE_INTAKE_RECOVERY_MACH_LEN;
    c->duct_loss_frac = decu_sched_engine_inlet_duct_dp;
    ok = ok && decu_tab_ok(&c->p3_p1, true) && decu_tab_ok(&c->intake_rec, false) &&
         (c->latch > c->inc_range) && (c->t1_tol_k > 0.0f) && (c->p1_tol_frac > 0.0f) &&
         (c->p3_tol_frac > 0.0f);
    return ok;
}

bool decu_mon_comms_cfg_load(decu_mon_comms_cfg_t *c)
{
    (void)memset(c, 0, sizeof *c);
    c->eng_lost_frames = count_of(decu_sched_monitor_comms_eng_lost_frames);
    c->acft_lost_frames = count_of(decu_sched_monitor_comms_acft_lost_frames);
    c->acft_safe_frames = frames_of(decu_sched_monitor_comms_acft_safe_s);
    c->e2e_limit = count_of(decu_sched_monitor_comms_e2e_limit);
    c->e2e_leak_frames = count_of(decu_sched_monitor_comms_e2e_leak_frames);
    c->bus_off_check_frames = count_of(decu_sched_monitor_comms_bus_off_check_frames);
    c->acft_bus_off_recovery_frames = frames_of(decu_sched_monitor_comms_acft_bus_off_recovery_s);
    return c->acft_safe_frames > c->acft_lost_frames;
}
