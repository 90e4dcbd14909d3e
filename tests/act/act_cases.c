/* Fig. 3 and Fig. 4 closed-loop cases: see act_cases.h. */
#include "act_cases.h"

#include "mdl_abfcu.h"
#include "mdl_mfmu.h"

#include <math.h>

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

int act_case_fig3(int law_div, act_trace_t *tr)
{
    mdl_abfcu_params_t p;
    mdl_abfcu_state_t s;
    mdl_abfcu_out_t o;
    mdl_abfcu_params_default(&p);
    if (mdl_abfcu_init(&s, &p) != MDL_ACT_OK) {
        return -1;
    }
    /* Steady max reheat: pump engaged, shut-off valve open, valve settled at
     * the initial demand. */
    s.valve[0].x_m = ACT_FIG3_X0_M;
    s.valve[1].x_m = 0.020;
    s.pump_eng = 1.0;
    s.sov_pos = 1.0;
    s.dp_meter_pa = p.dp_set_pa;
    mdl_abfcu_in_t in = {
        .i_ma = {0.0, 0.0},
        .pump_on = 1,
        .sov_open = 1,
        .n2_rpm = 16500.0,
        .p_supply_pa = 7.1e6,
        .p_return_pa = 0.1e6, /* servo dP 7 MPa = rating */
        .p_jp_pa = 0.35e6,
    };
    const double dt = 1.0 / MDL_ACT_FRAME_HZ;
    const int n = (int)(0.8 * MDL_ACT_FRAME_HZ + 0.5);
    double i_hold = 0.0;
    for (int k = 0; k < n; k++) {
        double t = k * dt;
        double dem = ACT_FIG3_X0_M + (t >= ACT_FIG3_T_STEP_S - 1e-9 ? ACT_FIG3_DX_M : 0.0);
        if (k % law_div == 0) {
            /* HW/SW interface: current proportional to position error, the
             * DECU output stage limits it to the torque-motor rating. */
            i_hold = clampd(ACT_CASE_KP_ABFCU_MA_PER_M * (dem - s.valve[0].x_m), -10.0, 10.0);
        }
        in.i_ma[0] = i_hold;
        in.i_ma[1] = ACT_CASE_KP_ABFCU_MA_PER_M * (0.020 - s.valve[1].x_m);
        tr->t_s[k] = t;
        tr->dem_m[k] = dem;
        tr->i_ma[k] = i_hold;
        if (mdl_abfcu_step(&s, &p, &in, &o, dt) != MDL_ACT_OK) {
            return -1;
        }
        tr->x_m[k] = o.x_m[0];
        tr->wf_kgps[k] = o.wf_zone_kgps[0];
    }
    tr->n = n;
    return 0;
}

/* Demand history of the main metering valve, m: idle, slam to max reheat
 * (acceleration schedule, a trim dip as reheat lights and the nozzle opens),
 * slam back to idle (deceleration schedule). */
static double fig4_demand(double t)
{
    const double idle = 3.5e-3, maxdry = 16.9e-3;
    if (t < 1.0) {
        return idle;
    }
    if (t < 1.3) { /* initial step of the acceleration schedule */
        return idle + (t - 1.0) / 0.3 * 2.0e-3;
    }
    if (t < 4.0) {
        return fmin(idle + 2.0e-3 + (t - 1.3) * 4.5e-3, maxdry);
    }
    if (t < 5.5) { /* reheat light-up: small trim dip and recovery */
        double d = 0.6e-3 * sin(M_PI * (t - 4.0) / 1.5);
        return maxdry - d;
    }
    if (t < 8.0) {
        return maxdry;
    }
    if (t < 9.5) {
        return maxdry - (t - 8.0) / 1.5 * (maxdry - idle);
    }
    return idle;
}

int act_case_fig4(act_trace_t *tr)
{
    mdl_mfmu_params_t p;
    mdl_mfmu_state_t s;
    mdl_mfmu_out_t o;
    mdl_mfmu_params_default(&p);
    if (mdl_mfmu_init(&s, &p, 3.5e-3) != MDL_ACT_OK) {
        return -1;
    }
    s.hpsov_pos = 1.0;
    s.p_hp_pa = 2.0e6;
    s.dp_meter_pa = p.dp_set_pa;
    const double dt = 1.0 / MDL_ACT_FRAME_HZ;
    const int n = 12 * MDL_ACT_FRAME_HZ;
    /* Test stand-in for the engine: N2 and combustor pressure follow the
     * valve position as first-order lags (1 s), idle 12000 rpm / 0.5 MPa,
     * max 16500 rpm / 2.5 MPa. */
    double n2 = 12000.0, p3 = 0.5e6;
    const double a_eng = exp(-dt / 1.0);
    for (int k = 0; k < n; k++) {
        double t = k * dt;
        double dem = fig4_demand(t);
        double frac = (s.mmv.x_m - 3.5e-3) / (16.9e-3 - 3.5e-3);
        double n2_ss = 12000.0 + 4500.0 * frac, p3_ss = 0.5e6 + 2.0e6 * frac;
        n2 = n2_ss + (n2 - n2_ss) * a_eng;
        p3 = p3_ss + (p3 - p3_ss) * a_eng;
        mdl_mfmu_in_t in = {
            .i_mmv_ma = clampd(ACT_CASE_KP_MFMU_MA_PER_M * (dem - s.mmv.x_m), -10.0, 10.0),
            .hpsov_open = 1,
            .start_open = 0,
            .shutdown = 0,
            .n2_rpm = n2,
            .p_lp_pa = 0.2e6,
            .p_comb_pa = p3,
        };
        tr->t_s[k] = t;
        tr->dem_m[k] = dem;
        tr->i_ma[k] = in.i_mmv_ma;
        if (mdl_mfmu_step(&s, &p, &in, &o, dt) != MDL_ACT_OK) {
            return -1;
        }
        tr->x_m[k] = o.x_mmv_m;
        tr->wf_kgps[k] = o.wf_engine_kgps;
    }
    tr->n = n;
    return 0;
}
