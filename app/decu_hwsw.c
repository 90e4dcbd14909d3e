/* DECU HW/SW interface (see decu_hwsw.h). */
#include "decu_hwsw.h"

#include <string.h>

void decu_hwsw_init(decu_hwsw_t *h)
{
    (void)memset(h, 0, sizeof *h);
}

float decu_hwsw_loop(const decu_loop_gain_t *g, float tm_max_ma, float int_max_ma, float dem,
                     float pos, bool pos_ok, float *integ, float dt_s)
{
    if (!pos_ok) {
        return 0.0f; /* no feedback: null current, the servo holds */
    }
    const float e = dem - pos;
    const float p_ma = g->kp_ma * e;
    /* integrate only while the total is not saturated (anti-windup) */
    const float trial = *integ + (g->ki_ma_s * e * dt_s);
    if (((p_ma + trial) < tm_max_ma) && ((p_ma + trial) > -tm_max_ma)) {
        *integ = decu_clampf(trial, -int_max_ma, int_max_ma);
    }
    return decu_clampf(p_ma + *integ, -tm_max_ma, tm_max_ma);
}

float decu_hwsw_mmv_frac(const decu_hwsw_params_t *p, float wf_kgps)
{
    return decu_clampf(decu_tab_inverse(&p->mmv_cal, wf_kgps), 0.0f, 1.0f);
}

const decu_sig_t *decu_hwsw_act_pos(const decu_meas_t *m, decu_act_t a)
{
    switch (a) {
    case DECU_ACT_RH0:
        return &m->rh0_frac;
    case DECU_ACT_RH1:
        return &m->rh1_frac;
    case DECU_ACT_VIGV:
        return &m->vigv_frac;
    case DECU_ACT_NOZ:
        return &m->noz_frac;
    case DECU_ACT_MMV:
    case DECU_ACT_N:
    default:
        return &m->mmv_frac;
    }
}

void decu_hwsw_step(decu_hwsw_t *h, const decu_hwsw_params_t *p, const decu_demands_t *d,
                    const decu_logic_t *lg, const decu_meas_t *m, float dt_s)
{
    h->dem_frac[DECU_ACT_MMV] = decu_hwsw_mmv_frac(p, d->wf_dem_kgps);
    h->dem_frac[DECU_ACT_RH0] =
        decu_clampf(decu_tab_inverse(&p->rh_cal[0], d->wfr_z_kgps[0]), 0.0f, 1.0f);
    h->dem_frac[DECU_ACT_RH1] =
        decu_clampf(decu_tab_inverse(&p->rh_cal[1], d->wfr_z_kgps[1]), 0.0f, 1.0f);
    h->dem_frac[DECU_ACT_VIGV] = decu_clampf(d->vigv_dem_frac, 0.0f, 1.0f);
    h->dem_frac[DECU_ACT_NOZ] = decu_clampf(d->noz_dem_frac, 0.0f, 1.0f);
    for (uint32_t a = 0u; a < (uint32_t)DECU_ACT_N; a++) {
        const decu_sig_t *fb = decu_hwsw_act_pos(m, (decu_act_t)a);
        if (!fb->ok) {
            h->fb_invalid[a]++;
        }
        h->cur_ma[a] = decu_hwsw_loop(&p->loop[a], p->tm_max_ma, p->int_max_ma, h->dem_frac[a],
                                      fb->v, fb->ok, &h->integ_ma[a], dt_s);
    }
    h->hpsov_open = lg->hpsov_open;
    h->lp_pump_on = lg->lp_pump_on;
    h->start_valve_open = lg->start_valve_open;
    h->ign_a_on = lg->ign_a_on;
    h->ign_b_on = lg->ign_b_on;
    h->ign_rh_on = lg->ign_rh_on;
    h->rh_pump_on = lg->rh_pump_on;
    h->rh_sov_open = lg->rh_sov_open;
}
