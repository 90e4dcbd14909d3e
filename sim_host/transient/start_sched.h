/*
 * Stand-in DECU start logic for the open-loop engine tools and tests (not the
 * firmware's): air-turbine starter, igniters and a start fuel schedule.
 *
 *  - starter valve open from the start command until N2 reaches cutout_n2_pct;
 *  - fuel (HP shut-off open) once N2 passes fuel_n2_pct, igniters on from then
 *    until N2 passes ign_off_n2_pct;
 *  - before light-off: light-off fuel wf_lightoff_kgps;
 *  - after light-off: a fuel ramp wf_lightoff + ramp_kgps2 * t, limited by a
 *    WF/P3 acceleration schedule (wfp3_lo below 48 % N2, wfp3_hi above 52 %,
 *    linear between: the engine needs the starter below ~50 % N2) and by a
 *    proportional idle governor WF = WF_idle (1 + gain (N2_idle - N2) / N2_idle).
 * fuel_factor scales the schedule (excess fuel: hot start).
 * Values are the EJ200-class file's (docs/engine.md, "Start").
 */
#ifndef PSSM_START_SCHED_H
#define PSSM_START_SCHED_H

#include <stdbool.h>

#include "mdl_engine.h"

typedef struct {
    double cutout_n2_pct, fuel_n2_pct, ign_off_n2_pct;
    double wf_lightoff_kgps, ramp_kgps2, wfp3_lo, wfp3_hi, gov_gain;
    double wf_idle_kgps, n2_idle_pct; /* steady idle (from the model at the condition) */
    double fuel_factor;               /* 1 nominal; > 1 excess fuel */
    bool igniters_enabled;
    /* state */
    bool running, fuel_on, starter_done;
    double t_fuel_s;
} sim_start_sched_t;

static inline void sim_start_sched_init(sim_start_sched_t *s, double wf_idle_kgps,
                                        double n2_idle_pct)
{
    s->cutout_n2_pct = 55.0;
    s->fuel_n2_pct = 15.0;
    s->ign_off_n2_pct = 45.0;
    s->wf_lightoff_kgps = 0.02;
    s->ramp_kgps2 = 0.003;
    s->wfp3_lo = 3.0e-7;
    s->wfp3_hi = 4.2e-7;
    s->gov_gain = 8.0;
    s->wf_idle_kgps = wf_idle_kgps;
    s->n2_idle_pct = n2_idle_pct;
    s->fuel_factor = 1.0;
    s->igniters_enabled = true;
    s->running = true;
    s->fuel_on = false;
    s->starter_done = false;
    s->t_fuel_s = 0.0;
}

/* one control step at time t_s from the last model outputs o */
static inline void sim_start_sched_step(sim_start_sched_t *s, double t_s, const mdl_trans_out_t *o,
                                        mdl_trans_in_t *ti)
{
    double n2 = o->eng.n2_pct;
    if (!s->running) {
        return;
    }
    if (n2 >= s->cutout_n2_pct) {
        s->starter_done = true;
    }
    ti->starter_cmd = s->starter_done ? 0.0 : 1.0;
    if (!s->fuel_on && n2 >= s->fuel_n2_pct) {
        s->fuel_on = true;
        s->t_fuel_s = t_s;
    }
    ti->hp_shutoff_open = s->fuel_on;
    ti->igniters = s->igniters_enabled && s->fuel_on && n2 < s->ign_off_n2_pct;
    if (!s->fuel_on) {
        ti->wf_kgps = 0.0;
        return;
    }
    double k = s->fuel_factor;
    double ramp = k * (s->wf_lightoff_kgps + s->ramp_kgps2 * (t_s - s->t_fuel_s));
    double r = n2 < 48.0 ? s->wfp3_lo
                         : (n2 < 52.0 ? s->wfp3_lo + (n2 - 48.0) / 4.0 * (s->wfp3_hi - s->wfp3_lo)
                                      : s->wfp3_hi);
    double acc = k * r * o->eng.p3_pa;
    double gov = s->wf_idle_kgps * (1.0 + s->gov_gain * (s->n2_idle_pct - n2) / s->n2_idle_pct);
    double w = ramp < acc ? ramp : acc;
    w = gov < w ? gov : w;
    ti->wf_kgps = w > 0.005 ? w : 0.005;
}

#endif
