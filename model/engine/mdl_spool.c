/*
 * Spools: polar inertia, bearing/windage drag, power offtake and the
 * air-turbine starter.
 *
 * Spool dynamics in TORQUE form, J dw/dt = Q_turbine eta_mech - Q_compressor
 * - Q_offtake - Q_drag + Q_starter (Q = P / w), integrated by implicit
 * (backward) Euler inside the matching Newton: the shaft residual is
 * evaluated with the end-of-step speed, so the scheme is A-stable at any step
 * (docs/engine.md, Transient).  The power form J w dw/dt = P degenerates at
 * w -> 0 (every term vanishes, the row becomes singular); in torque form the
 * inertia term J (w - w_old) / dt keeps the row regular at rest, and every
 * component torque is finite at zero speed (compressor work branch
 * mdl_compressor_offmap, turbine efficiency ~ blade-speed ratio below the
 * lowest speed line, offtake and bearing drag fading with speed).
 * Drag: bearings ~ w (friction torque constant) above 5 % speed and fading
 * linearly to zero torque at rest (no break-away torque: the speed cannot be
 * driven through zero), windage ~ w^3 (power).
 * Offtake: the accessory load holds its power above 45 % speed and fades as
 * (N / 0.45)^2 below (generator off line, pumps unloaded at low speed).
 * Starter: air-turbine torque falls linearly from stall to zero at its
 * free-running speed (a pneumatic turbine at constant supply pressure,
 * Walsh & Fletcher ch. 9 starting); an over-running clutch keeps it >= 0.
 */
#include <math.h>

#include "mdl_engine_comp.h"

#define RPM_TO_RADPS (2.0 * 3.14159265358979323846 / 60.0)

#define N_BEARING_FADE 0.05
#define N_OFFTAKE_FADE 0.45

double mdl_spool_drag_w(double p_des_w, double bearing_frac, double n_rel)
{
    double n = n_rel > 0.0 ? n_rel : 0.0;
    double nb = n >= N_BEARING_FADE ? n : n * n / N_BEARING_FADE;
    return p_des_w * (bearing_frac * nb + (1.0 - bearing_frac) * n * n * n);
}

double mdl_spool_offtake_frac(double n2_rel)
{
    if (n2_rel >= N_OFFTAKE_FADE) {
        return 1.0;
    }
    double f = n2_rel > 0.0 ? n2_rel / N_OFFTAKE_FADE : 0.0;
    return f * f;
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

static double omega(double n_rel, double n_des_rpm)
{
    double n = n_rel > MDL_N_REST_REL ? n_rel : MDL_N_REST_REL;
    return n * n_des_rpm * RPM_TO_RADPS;
}

/* (net torque - J dw/dt) / design torque, with the net shaft power (drag
 * and offtake included) of the end-of-step iterate */
double mdl_spool_hp_residual(mdl_engine_t *e, double n2_rel, double net_w)
{
    const mdl_engine_data_t *d = &e->data;
    mdl_trans_state_t *t = &e->trans;
    double w = omega(n2_rel, d->des_n2_rpm);
    double w_old = t->n2_old_rel * d->des_n2_rpm * RPM_TO_RADPS;
    double n2_pct = 100.0 * n2_rel * d->des_n2_rpm / d->n2_ref_rpm;
    double tq =
        mdl_spool_starter_nm(d, t->in.starter_cmd, t->in.malf.starter_torque_factor, n2_pct);
    t->pw_starter_w = tq * w;
    t->pw_drag_w[1] = mdl_spool_drag_w(d->drag_hp_w, d->drag_bearing_frac, n2_rel);
    double q_ref = e->size.pw_hpc_des_w / (d->des_n2_rpm * RPM_TO_RADPS);
    return (net_w / w + tq - d->j_hp_kgm2 * (w - w_old) / t->dt_s) / q_ref;
}

double mdl_spool_lp_residual(mdl_engine_t *e, double n1_rel, double net_w)
{
    const mdl_engine_data_t *d = &e->data;
    mdl_trans_state_t *t = &e->trans;
    double w = omega(n1_rel, d->des_n1_rpm);
    double w_old = t->n1_old_rel * d->des_n1_rpm * RPM_TO_RADPS;
    t->pw_drag_w[0] = mdl_spool_drag_w(d->drag_lp_w, d->drag_bearing_frac, n1_rel);
    double q_ref = e->size.pw_fan_des_w / (d->des_n1_rpm * RPM_TO_RADPS);
    return (net_w / w - d->j_lp_kgm2 * (w - w_old) / t->dt_s) / q_ref;
}
