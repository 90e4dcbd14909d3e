/*
 * Spools: polar inertia, bearing/windage drag and the air-turbine starter.
 *
 * Spool dynamics J w dw/dt = P_turbine eta_mech - P_compressor - P_offtake
 * + P_starter - P_drag, integrated by implicit (backward) Euler inside the
 * matching Newton: the shaft residual is evaluated with the end-of-step
 * speed, so the scheme is A-stable at any step (docs/engine.md, Transient).
 * Drag: bearings ~ w (friction torque constant), windage ~ w^3 (power).
 * Starter: air-turbine torque falls linearly from stall to zero at its
 * free-running speed (a pneumatic turbine at constant supply pressure,
 * Walsh & Fletcher ch. 9 starting); an over-running clutch keeps it >= 0.
 */
#include <math.h>

#include "mdl_engine_comp.h"

#define RPM_TO_RADPS (2.0 * 3.14159265358979323846 / 60.0)

double mdl_spool_drag_w(double p_des_w, double bearing_frac, double n_rel)
{
    double n = n_rel > 0.0 ? n_rel : 0.0;
    return p_des_w * (bearing_frac * n + (1.0 - bearing_frac) * n * n * n);
}

double mdl_spool_starter_nm(const mdl_engine_data_t *d, double cmd, double factor, double n2_pct)
{
    if (cmd <= 0.0) {
        return 0.0;
    }
    if (cmd > 1.0) {
        cmd = 1.0;
    }
    double t = d->starter_stall_nm * cmd * (1.0 - n2_pct / d->starter_free_n2_pct);
    if (factor > 0.0) {
        t *= factor;
    }
    return t > 0.0 ? t : 0.0;
}

static double accel_w(double j, double w, double w_old, double dt_s)
{
    return j * w * (w - w_old) / dt_s;
}

double mdl_spool_hp_extra_w(mdl_engine_t *e, double n2_rel)
{
    const mdl_engine_data_t *d = &e->data;
    mdl_trans_state_t *t = &e->trans;
    double w = n2_rel * d->des_n2_rpm * RPM_TO_RADPS;
    double w_old = t->n2_old_rel * d->des_n2_rpm * RPM_TO_RADPS;
    double n2_pct = 100.0 * n2_rel * d->des_n2_rpm / d->n2_ref_rpm;
    double tq =
        mdl_spool_starter_nm(d, t->in.starter_cmd, t->in.malf.starter_torque_factor, n2_pct);
    double p_st = tq * w;
    t->pw_starter_w = p_st;
    t->pw_drag_w[1] = mdl_spool_drag_w(d->drag_hp_w, d->drag_bearing_frac, n2_rel);
    return p_st - accel_w(d->j_hp_kgm2, w, w_old, t->dt_s);
}

double mdl_spool_lp_extra_w(mdl_engine_t *e, double n1_rel)
{
    const mdl_engine_data_t *d = &e->data;
    mdl_trans_state_t *t = &e->trans;
    double w = n1_rel * d->des_n1_rpm * RPM_TO_RADPS;
    double w_old = t->n1_old_rel * d->des_n1_rpm * RPM_TO_RADPS;
    t->pw_drag_w[0] = mdl_spool_drag_w(d->drag_lp_w, d->drag_bearing_frac, n1_rel);
    return -accel_w(d->j_lp_kgm2, w, w_old, t->dt_s);
}
