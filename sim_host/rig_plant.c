/* rig_plant: one engine's plant (see rig_plant.h and docs/rig.md). */
#include "rig_plant.h"
#include "sim_guess.h"

#include "mdl_subsys.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void rig_plant_params_default(rig_plant_params_t *p)
{
    memset(p, 0, sizeof *p);
    p->p_lp_on_pa = 0.40e6;
    p->p_lp_off_pa = 0.12e6;
    p->tau_start_valve_s = 0.15;
    p->ats_gear_ratio = 3.0;
    p->tau_ats_rundown_s = 3.0;
    p->rh_far_light = 0.0030;
    p->rh_far_lean = 0.0015;
    p->rh_far_full = 0.040;
    /* Light-up is not instantaneous: the igniter lights the pilot (core)
     * gutter and the flame front then crosses the radial gutters, about
     * 0.3 m at a turbulent flame speed of some 5 m/s in the jet-pipe flow,
     * so the whole light-up flow burns after about 60 ms (docs/rig.md). */
    p->rh_spread_s = 0.100;
    p->q_hyd_demand_m3ps = 5.0e-3 / 60.0;
    p->pjp_xdcr_fc_hz = 1000.0;
    p->flame_det_fc_hz = 500.0;
    p->seed = 1u;
}

static void set_err(char *err, size_t n, const char *what, const char *msg)
{
    if ((err != NULL) && (n > 0u)) {
        snprintf(err, n, "%s: %s", what, msg);
    }
}

int rig_plant_init(rig_plant_t *p, const mdl_engine_data_t *d, const rig_plant_params_t *prm,
                   char *err, size_t err_len)
{
    memset(p, 0, sizeof *p);
    p->prm = *prm;
    mdl_mfmu_params_default(&p->mfmu_p);
    /* start-fuel orifice sized for the light-off fuel (docs/decu.md, "Start"):
     * 0.015 kg/s at the regulated 0.35 MPa, about half the DECU's light-off
     * flow; the model default (0.06 kg/s, 3x the light-off flow) lit the
     * engine hot (1046 K / 1301 K) and surged the HPC at light-off. */
    p->mfmu_p.start_fn_kgps_rpa = 2.5e-5;
    p->start_fn_nom = p->mfmu_p.start_fn_kgps_rpa;
    mdl_abfcu_params_default(&p->abfcu_p);
    mdl_vacu_params_default(&p->vacu_p);
    mdl_nacu_params_default(&p->nacu_p);
    mdl_sens_params_default(&p->sens_p);
    mdl_oil_params_default(&p->oil_p);
    mdl_hyd_params_default(&p->hyd_p);
    mdl_vib_params_default(&p->vib_p);
    if (!(prm->p_lp_on_pa > prm->p_lp_off_pa && prm->p_lp_off_pa > 0.0) ||
        !(prm->rh_far_light > prm->rh_far_lean && prm->rh_far_lean > 0.0) ||
        !(prm->rh_far_full > prm->rh_far_light) || !(prm->rh_spread_s >= 0.0) ||
        !(prm->rh_spread_s < 10.0) || !(prm->ats_gear_ratio > 0.0) ||
        !(prm->tau_start_valve_s >= 0.0) || !(prm->tau_ats_rundown_s > 0.0) ||
        !(prm->q_hyd_demand_m3ps >= 0.0 && prm->q_hyd_demand_m3ps < 1.0) ||
        !(prm->pjp_xdcr_fc_hz > 0.0) || !(prm->flame_det_fc_hz > 0.0)) {
        set_err(err, err_len, "rig_plant", "bad plant parameters");
        return -1;
    }
    char e2[400];
    /* start-up guess table from the build ($(O)/gen/guess; sim_guess.h) */
    if (sim_guess_engine_init(&p->eng, d, NULL, NULL, e2, sizeof e2) != 0) {
        set_err(err, err_len, "engine", e2);
        return -1;
    }
    p->eng_open = true;
    /* Nozzle actuator stroke = the engine's A8 range (schedule file: nozzle
     * a8_min_m2 .. a8_max_m2), so every area the model can take is reachable
     * (docs/rig.md: this departs from the contract's 0.20..0.50). */
    p->nacu_p.a8_min_m2 = d->sched.a8_min_m2;
    p->nacu_p.a8_max_m2 = d->sched.a8_max_m2;
    /* subsystem speed references = this engine's 100 % speeds (friction heat,
     * broadband, hydraulic pump speed at 100 % N2; docs/subsystems.md) */
    mdl_subsys_params_t sub_p;
    mdl_subsys_params_default(&sub_p, d->n1_ref_rpm, d->n2_ref_rpm);
    p->oil_p = sub_p.oil;
    p->hyd_p = sub_p.hyd;
    p->vib_p = sub_p.vib;
    if ((mdl_mfmu_init(&p->mfmu, &p->mfmu_p, 0.0) != MDL_ACT_OK) ||
        (mdl_abfcu_init(&p->abfcu, &p->abfcu_p) != MDL_ACT_OK) ||
        (mdl_vacu_init(&p->vacu, &p->vacu_p, 0.0) != MDL_ACT_OK) ||
        (mdl_nacu_init(&p->nacu, &p->nacu_p, 0.0) != MDL_ACT_OK)) {
        set_err(err, err_len, "actuators", "init failed");
        rig_plant_free(p);
        return -1;
    }
    if (mdl_sens_init(&p->sens, &p->sens_p, prm->seed) != MDL_SENS_OK) {
        set_err(err, err_len, "sensors", "init failed");
        rig_plant_free(p);
        return -1;
    }
    return 0;
}

void rig_plant_free(rig_plant_t *p)
{
    if (p->eng_open) {
        mdl_engine_free(&p->eng);
        p->eng_open = false;
    }
}

void rig_plant_set_env(rig_plant_t *p, const rig_plant_env_t *env)
{
    p->env = *env;
}

double rig_plant_vigv_frac(const rig_plant_t *p, double vigv_deg_closed)
{
    const double a = -vigv_deg_closed;
    const double f =
        (a - p->vacu_p.angle_min_deg) / (p->vacu_p.angle_max_deg - p->vacu_p.angle_min_deg);
    return mdl_act_clamp(f, 0.0, 1.0);
}

double rig_plant_noz_frac(const rig_plant_t *p, double a8_m2)
{
    const double f = (a8_m2 - p->nacu_p.a8_min_m2) / (p->nacu_p.a8_max_m2 - p->nacu_p.a8_min_m2);
    return mdl_act_clamp(f, 0.0, 1.0);
}

double rig_plant_hyd_press_pa(const rig_plant_t *p)
{
    return p->hyd_o.p_hyd_pa;
}

/* Inputs of the subsystem models from the engine and fuel system. */
static void sub_inputs(const rig_plant_t *p, double pw_gbx_w, mdl_oil_in_t *oi, mdl_hyd_in_t *hi,
                       mdl_vib_in_t *vi)
{
    const mdl_engine_out_t *o = &p->tout.eng;
    memset(oi, 0, sizeof *oi);
    oi->n1_rpm = fmax(o->n1_rpm, 0.0);
    oi->n2_rpm = fmax(o->n2_rpm, 0.0);
    oi->p3_pa = o->p3_pa;
    oi->t3_k = o->st[MDL_ST_3].tt_k;
    oi->wf_kgps = fmax(p->mfmu_o.wf_engine_kgps, 0.0);
    oi->t_fuel_k = o->t_amb_k; /* fuel tank at ambient */
    oi->t_amb_k = o->t_amb_k;
    oi->p_gbx_w = fmax(pw_gbx_w, 0.0);
    oi->malf = p->malf.oil;
    memset(hi, 0, sizeof *hi);
    hi->n2_rpm = oi->n2_rpm;
    hi->q_demand_m3ps = p->prm.q_hyd_demand_m3ps;
    hi->pump_fail = p->malf.hyd_pump_fail ? 1 : 0;
    memset(vi, 0, sizeof *vi);
    vi->n1_rpm = oi->n1_rpm;
    vi->n2_rpm = oi->n2_rpm;
    vi->wf_rh_kgps = p->wfr_engine_kgps;
    vi->malf = p->malf.vib;
}

static double gbx_power_w(const rig_plant_t *p)
{
    return p->env.pw_accessory_w + p->mfmu_o.pump_power_w + p->abfcu_o.pump_power_w +
           p->hyd_o.pump_power_w;
}

/* Subsystems at the current engine point: settled (quick start) or cold. */
static int sub_start(rig_plant_t *p, bool steady)
{
    mdl_oil_in_t oi;
    mdl_hyd_in_t hi;
    mdl_vib_in_t vi;
    sub_inputs(p, gbx_power_w(p), &oi, &hi, &vi);
    const uint32_t seed = p->prm.seed ^ 0x5bd1e995u;
    int rc;
    if (steady) {
        rc = mdl_oil_init_steady(&p->oil, &p->oil_p, &oi);
        rc |= mdl_hyd_init_steady(&p->hyd, &p->hyd_p, &hi);
        rc |= mdl_vib_init_steady(&p->vib, &p->vib_p, &vi, seed);
    } else {
        rc = mdl_oil_init(&p->oil, &p->oil_p, p->tout.eng.t_amb_k);
        rc |= mdl_hyd_init_steady(&p->hyd, &p->hyd_p, &hi);
        rc |= mdl_vib_init(&p->vib, &p->vib_p, seed);
    }
    /* outputs of the initial point (one frame at held inputs) */
    rc |= mdl_hyd_step(&p->hyd, &p->hyd_p, &hi, &p->hyd_o, RIG_PLANT_DT_MINOR_S);
    rc |= mdl_oil_step(&p->oil, &p->oil_p, &oi, &p->oil_o, RIG_PLANT_DT_MINOR_S);
    rc |= mdl_vib_step(&p->vib, &p->vib_p, &vi, &p->vib_o, RIG_PLANT_DT_MINOR_S);
    return (rc == 0) ? 0 : -1;
}

/* ---------------------------------------------------------------- starts */

static void reset_common(rig_plant_t *p, const rig_plant_env_t *env)
{
    p->env = *env;
    p->frames = 0u;
    p->have_acc = false;
    p->rh_lit = false;
    p->rh_lockout = false;
    p->ign_rh_prev = false;
    p->pjp_ac_pa = 0.0;
    p->flame_ac = 0.0;
    p->wfr_engine_kgps = 0.0;
    p->start_valve_pos = 0.0;
    p->ats_rpm = 0.0;
    memset(&p->stats, 0, sizeof p->stats);
    memset(&p->malf, 0, sizeof p->malf);
    (void)mdl_mfmu_init(&p->mfmu, &p->mfmu_p, 0.0);
    (void)mdl_abfcu_init(&p->abfcu, &p->abfcu_p);
    (void)mdl_vacu_init(&p->vacu, &p->vacu_p, 0.0);
    (void)mdl_nacu_init(&p->nacu, &p->nacu_p, 0.0);
    (void)mdl_sens_init(&p->sens, &p->sens_p, p->prm.seed);
}

/* Settle the fuel system at held valve positions (zero servo current: the
 * valves do not move) so pressures and pump power match the engine point. */
static void settle_fuel(rig_plant_t *p, bool lp_on, bool hpsov, bool rh_on)
{
    const double p_lp = lp_on ? p->prm.p_lp_on_pa : p->prm.p_lp_off_pa;
    for (int i = 0; i < 140; i++) {
        mdl_mfmu_in_t mi = {.i_mmv_ma = 0.0,
                            .hpsov_open = hpsov ? 1 : 0,
                            .start_open = 0,
                            .shutdown = lp_on ? 0 : 1,
                            .n2_rpm = p->tout.eng.n2_rpm,
                            .p_lp_pa = p_lp,
                            .p_comb_pa = p->tout.eng.p3_pa};
        (void)mdl_mfmu_step(&p->mfmu, &p->mfmu_p, &mi, &p->mfmu_o, RIG_PLANT_DT_MINOR_S);
        mdl_abfcu_in_t ai = {.i_ma = {0.0, 0.0},
                             .pump_on = rh_on ? 1 : 0,
                             .sov_open = rh_on ? 1 : 0,
                             .n2_rpm = p->tout.eng.n2_rpm,
                             .p_supply_pa = p->mfmu_o.p_hp_pa,
                             .p_return_pa = p_lp,
                             .p_jp_pa = p->tout.eng.st[MDL_ST_6].pt_pa};
        (void)mdl_abfcu_step(&p->abfcu, &p->abfcu_p, &ai, &p->abfcu_o, RIG_PLANT_DT_MINOR_S);
    }
    p->p_hp_prev_pa = p->mfmu_o.p_hp_pa;
}

static void place_positioners(rig_plant_t *p, double vigv_deg, double a8_m2)
{
    (void)mdl_vacu_init(&p->vacu, &p->vacu_p,
                        rig_plant_vigv_frac(p, vigv_deg) * p->vacu_p.ram.stroke_m);
    (void)mdl_nacu_init(&p->nacu, &p->nacu_p,
                        rig_plant_noz_frac(p, a8_m2) * p->nacu_p.ram.stroke_m);
    mdl_vacu_in_t vi = {
        .i_ma = 0.0, .p_supply_pa = p->p_hp_prev_pa, .p_return_pa = p->prm.p_lp_on_pa};
    (void)mdl_vacu_step(&p->vacu, &p->vacu_p, &vi, &p->vacu_o, RIG_PLANT_DT_MINOR_S);
    mdl_nacu_in_t ni = {.i_ma = 0.0,
                        .p_supply_pa = p->p_hp_prev_pa,
                        .p_return_pa = p->prm.p_lp_on_pa,
                        .p_jp_pa = p->tout.eng.st[MDL_ST_6].pt_pa,
                        .p_amb_pa = p->tout.eng.p_amb_pa};
    (void)mdl_nacu_step(&p->nacu, &p->nacu_p, &ni, &p->nacu_o, RIG_PLANT_DT_MINOR_S);
}

static void sens_in_fill(const rig_plant_t *p, mdl_sens_in_t *si);

static void prime_sensors(rig_plant_t *p)
{
    mdl_sens_in_t si;
    sens_in_fill(p, &si);
    (void)mdl_sens_step(&p->sens, &p->sens_p, &si, &p->sens_o, RIG_PLANT_DT_MINOR_S);
}

int rig_plant_start_windmill(rig_plant_t *p, const rig_plant_env_t *env, char *err, size_t err_len)
{
    reset_common(p, env);
    if (mdl_engine_trans_init_windmill(&p->eng, env->alt_m, env->mach, env->disa_k,
                                       RIG_PLANT_DT_MAJOR_S, &p->tin, &p->tout, &p->st) != 0) {
        set_err(err, err_len, "engine windmill init", p->st.message);
        return -1;
    }
    settle_fuel(p, false, false, false);
    place_positioners(p, p->tout.eng.vigv_deg, p->tout.eng.a8_m2);
    if (sub_start(p, false) != 0) {
        set_err(err, err_len, "subsystems", "init failed");
        return -1;
    }
    prime_sensors(p);
    return 0;
}

/* Valve stroke of the MFMU for WF at the regulated drop (bisection). */
static double mfmu_x_for(const rig_plant_t *p, double wf)
{
    double lo = 0.0, hi = p->mfmu_p.mmv.stroke_m;
    for (int i = 0; i < 50; i++) {
        const double mid = 0.5 * (lo + hi);
        if (mdl_mfmu_table_wf(&p->mfmu_p, mid, p->mfmu_p.dp_set_pa) > wf) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return 0.5 * (lo + hi);
}

/* Stroke fraction of reheat zone Z for WF (bisection). */
static double abfcu_frac_for(const rig_plant_t *p, int z, double wf)
{
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 50; i++) {
        const double mid = 0.5 * (lo + hi);
        if (mdl_abfcu_table_wf(&p->abfcu_p, z, mid * p->abfcu_p.valve[z].stroke_m,
                               p->abfcu_p.dp_set_pa) > wf) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return 0.5 * (lo + hi);
}

/* Both zones for WFR in total, split as the DECU's staging commands it
 * (app/decu_ctl.c reheat_law): zone 0 takes share(frac_of_max(PLA)) of it
 * up to its full flow (share 1 below the staging point, where the DECU's
 * LIT state puts everything on zone 0), zone 1 the rest. */
static void abfcu_place(rig_plant_t *p, double pla_deg, double wfr)
{
    const mdl_sched_t *s = &p->eng.data.sched;
    double share = 1.0;
    if (s->rh_z0_share.n > 0) {
        const double pla = (pla_deg < s->pla_max_rh_deg) ? pla_deg : s->pla_max_rh_deg;
        share = mdl_tab1(&s->rh_z0_share, mdl_tab1(&s->rh_frac, pla));
        share = (share < 0.0) ? 0.0 : ((share > 1.0) ? 1.0 : share);
    }
    double wz[MDL_ABFCU_NZONE];
    double left = wfr;
    for (int z = 0; z < MDL_ABFCU_NZONE; z++) {
        const double full =
            mdl_abfcu_table_wf(&p->abfcu_p, z, p->abfcu_p.valve[z].stroke_m, p->abfcu_p.dp_set_pa);
        const double want = (z == 0) ? share * wfr : left;
        wz[z] = (want < full) ? want : full;
        left -= wz[z];
        if (left < 0.0) {
            left = 0.0;
        }
    }
    for (int z = 0; z < MDL_ABFCU_NZONE; z++) {
        p->abfcu.valve[z].x_m = abfcu_frac_for(p, z, wz[z]) * p->abfcu_p.valve[z].stroke_m;
    }
}

int rig_plant_start_running(rig_plant_t *p, const rig_plant_env_t *env, double pla_deg,
                            rig_plant_qs_t *qs, char *err, size_t err_len)
{
    reset_common(p, env);
    mdl_engine_in_t in;
    double pw_pumps = 0.0;
    /* Two passes: the second includes the pump power of the first. */
    for (int pass = 0; pass < 2; pass++) {
        mdl_engine_in_pla(&in, env->alt_m, env->mach, pla_deg, env->pw_accessory_w + pw_pumps);
        in.disa_k = env->disa_k;
        if (mdl_engine_trans_init(&p->eng, &in, RIG_PLANT_DT_MAJOR_S, &p->tin, &p->tout, &p->st) !=
            0) {
            set_err(err, err_len, "engine steady-state solve at the initial PLA", p->st.message);
            return -1;
        }
        const bool rh = p->tout.eng.wfr_kgps > 0.0;
        (void)mdl_mfmu_init(&p->mfmu, &p->mfmu_p, mfmu_x_for(p, p->tout.eng.wf_kgps));
        p->mfmu.hpsov_pos = 1.0;
        p->mfmu.dp_meter_pa = p->mfmu_p.dp_set_pa;
        (void)mdl_abfcu_init(&p->abfcu, &p->abfcu_p);
        if (rh) {
            abfcu_place(p, pla_deg, p->tout.eng.wfr_kgps);
            p->abfcu.pump_eng = 1.0;
            p->abfcu.sov_pos = 1.0;
            p->abfcu.dp_meter_pa = p->abfcu_p.dp_set_pa;
        }
        settle_fuel(p, true, true, rh);
        pw_pumps = p->mfmu_o.pump_power_w + p->abfcu_o.pump_power_w;
    }
    p->tin.pw_offtake_w = env->pw_accessory_w + pw_pumps;
    p->tin.hp_shutoff_open = true;
    p->tin.igniters = false;
    p->tin.starter_cmd = 0.0;
    p->rh_lit = p->tout.eng.wfr_kgps > 0.0;
    p->wfr_engine_kgps = p->tout.eng.wfr_kgps;
    p->rh_burn_frac = p->rh_lit ? 1.0 : 0.0;
    place_positioners(p, p->tout.eng.vigv_deg, p->tout.eng.a8_m2);
    if (sub_start(p, true) != 0) {
        set_err(err, err_len, "subsystems", "steady init failed");
        return -1;
    }
    prime_sensors(p);
    if (qs != NULL) {
        const mdl_sched_t *s = &p->eng.data.sched;
        qs->reheat_lit = p->rh_lit;
        qs->engine_state =
            p->rh_lit ? RIG_QS_REHEAT
                      : ((pla_deg <= s->pla_idle_deg + 0.5) ? RIG_QS_IDLE : RIG_QS_RUNNING);
        qs->wf_kgps = p->mfmu_o.wf_engine_kgps;
        qs->wfr_kgps = p->abfcu_o.wf_total_kgps;
        qs->noz_frac = p->nacu_o.lvdt_frac;
        qs->vigv_frac = p->vacu_o.lvdt_frac;
    }
    return 0;
}

int rig_plant_set_sensor_fail(rig_plant_t *p, int chan, mdl_sens_fail_t mode, double param)
{
    return (mdl_sens_set_fail(&p->sens, chan, mode, param) == MDL_SENS_OK) ? 0 : -1;
}

/* ---------------------------------------------------------------- step */

static void sens_in_fill(const rig_plant_t *p, mdl_sens_in_t *si)
{
    const mdl_engine_out_t *o = &p->tout.eng;
    memset(si, 0, sizeof *si);
    si->n1_rpm = o->n1_rpm;
    si->n2_rpm = o->n2_rpm;
    si->t1_k = o->st[MDL_ST_2].tt_k;
    si->p1_pa = o->st[MDL_ST_2].pt_pa;
    si->p3_pa = o->p3_pa;
    si->pjp_pa = o->st[MDL_ST_6].pt_pa;
    si->tbt_k = o->tbt_k;
    si->p_fuel_pa = p->mfmu_o.p_hp_pa;
    si->p_oil_pa = p->oil_o.p_oil_pa;
    si->t_oil_k = p->oil_o.t_oil_k;
    si->vib_mmps = p->vib_o.vib_mmps;
    if (p->rh_lit) {
        const double w6 = fmax(o->st[MDL_ST_6].w_kgps, 1e-3);
        si->rh_flame_frac = fmin(0.3 + 0.7 * (p->wfr_engine_kgps / w6) / p->prm.rh_far_full, 1.0);
        si->rh_flame_ac = p->flame_ac * si->rh_flame_frac; /* flicker relative to the mean */
    }
    si->pjp_ac_pa = p->pjp_ac_pa;
    si->lvdt_mmv_frac = p->mfmu_o.x_mmv_frac;
    si->lvdt_rh_frac[0] = p->abfcu_o.x_frac[0];
    si->lvdt_rh_frac[1] = p->abfcu_o.x_frac[1];
    si->lvdt_vigv_frac = p->vacu_o.lvdt_frac;
    si->lvdt_noz_frac = p->nacu_o.lvdt_frac;
}

/* Reheat light-off and extinction (the contract's discretes): reheat fuel
 * lights only with the reheat igniter on and the main burner lit, at a
 * jet-pipe fuel-air ratio above rh_far_light; once lit it stays lit while
 * the ratio stays above rh_far_lean and the main flame burns.  After the
 * light the burnt share of the reheat fuel grows linearly from 0 to 1 over
 * rh_spread_s (the flame front crossing the gutters); the flame detector
 * sees the pilot flame at once. */
static void reheat_logic(rig_plant_t *p, const rig_plant_cmd_t *cmd, double wfr_kgps)
{
    const double w6 = fmax(p->tout.eng.st[MDL_ST_6].w_kgps, 1e-3);
    const double far = wfr_kgps / w6;
    const bool main_lit = p->tout.flame_on;
    if (p->malf.rh_extinguish) {
        /* malfunction: reheat flame-out (the paper's afterburner extinction,
         * Fig. 7); the flame does not come back on its own: a new light-up
         * (igniter off, then on again with the fuel above the light limit) */
        p->malf.rh_extinguish = false;
        if (p->rh_lit) {
            p->rh_lit = false;
            p->stats.rh_extinctions++;
            p->stats.rh_malf_extinctions++;
        }
        p->rh_lockout = true;
    } else if (p->rh_lockout && !cmd->ign_rh_on) {
        p->rh_lockout = false; /* igniter off: its next selection is a new light-up */
    }
    p->ign_rh_prev = cmd->ign_rh_on;
    if (p->rh_lit && (!main_lit || (far < p->prm.rh_far_lean))) {
        p->rh_lit = false;
        p->stats.rh_extinctions++;
    } else if (!p->rh_lit && !p->rh_lockout && main_lit && cmd->ign_rh_on && !p->malf.rh_no_light &&
               (far >= p->prm.rh_far_light)) {
        p->rh_lit = true;
        p->rh_burn_frac = 0.0;
        p->stats.rh_lights++;
    }
    if (!p->rh_lit) {
        p->rh_burn_frac = 0.0;
    } else if (p->prm.rh_spread_s > 0.0) {
        p->rh_burn_frac = fmin(p->rh_burn_frac + RIG_PLANT_DT_MAJOR_S / p->prm.rh_spread_s, 1.0);
    } else {
        p->rh_burn_frac = 1.0;
    }
    p->wfr_engine_kgps = p->rh_lit ? p->rh_burn_frac * wfr_kgps : 0.0;
}

/* Reheat buzz and screech (malfunctions; only while the reheat burns):
 * combustion instabilities of the reheat coupled with the jet-pipe
 * acoustics.  Buzz: the low-frequency longitudinal mode (default 90 Hz,
 * range 20..250 Hz), a large heat-release oscillation, so the flame
 * detector flickers strongly (relative flicker 6 x the pressure amplitude,
 * at most 0.8).  Screech: a transverse acoustic mode (default 2500 Hz,
 * 500..6000 Hz), a pressure oscillation with little flicker (1 x).  The
 * pressure oscillation is amp x the mean jet-pipe pressure; both pass the
 * first-order bandwidth of their transducer (pjp 1 kHz, flame detector
 * 500 Hz) and are sampled at the minor frame (140 Hz; the DBC sends them at
 * 70 Hz): what the DECU sees is the aliased oscillation (90 Hz -> 20 Hz). */
static void rh_instability(rig_plant_t *p)
{
    p->pjp_ac_pa = 0.0;
    p->flame_ac = 0.0;
    if (!p->rh_lit) {
        return;
    }
    const double t = (double)p->frames * RIG_PLANT_DT_MINOR_S;
    const double pjp = p->tout.eng.st[MDL_ST_6].pt_pa;
    const struct {
        double amp, hz, def_hz, flicker;
    } m[2] = {{p->malf.rh_buzz_amp, p->malf.rh_buzz_hz, 90.0, 6.0},
              {p->malf.rh_screech_amp, p->malf.rh_screech_hz, 2500.0, 1.0}};
    for (int i = 0; i < 2; i++) {
        if (!(m[i].amp > 0.0)) {
            continue;
        }
        const double f = (m[i].hz > 0.0) ? m[i].hz : m[i].def_hz;
        const double s = sin(2.0 * M_PI * f * t);
        const double gp =
            1.0 / sqrt(1.0 + (f / p->prm.pjp_xdcr_fc_hz) * (f / p->prm.pjp_xdcr_fc_hz));
        const double gf =
            1.0 / sqrt(1.0 + (f / p->prm.flame_det_fc_hz) * (f / p->prm.flame_det_fc_hz));
        p->pjp_ac_pa += m[i].amp * pjp * gp * s;
        p->flame_ac += fmin(m[i].flicker * m[i].amp, 0.8) * gf * s;
    }
}

/* What follows the engine in a minor frame, shared by the transient step and
 * the steady-state mode's held step: starter turbine speed, the subsystems
 * (model/sub) on the engine's output, then the sensors (140 Hz).  RH_INST:
 * the reheat buzz / screech signatures first (they feed pjp and flame). */
static int step_after_engine(rig_plant_t *p, bool rh_inst, char *err, size_t err_len)
{
    const double dt = RIG_PLANT_DT_MINOR_S;
    if (p->tout.starter_engaged) {
        p->ats_rpm = p->prm.ats_gear_ratio * p->tout.eng.n2_rpm;
    } else {
        p->ats_rpm *= mdl_act_lag_coef(p->prm.tau_ats_rundown_s, dt);
    }
    mdl_oil_in_t oi;
    mdl_hyd_in_t hi;
    mdl_vib_in_t vbi;
    sub_inputs(p, gbx_power_w(p), &oi, &hi, &vbi);
    if (mdl_hyd_step(&p->hyd, &p->hyd_p, &hi, &p->hyd_o, dt) != MDL_SUB_OK ||
        mdl_oil_step(&p->oil, &p->oil_p, &oi, &p->oil_o, dt) != MDL_SUB_OK ||
        mdl_vib_step(&p->vib, &p->vib_p, &vbi, &p->vib_o, dt) != MDL_SUB_OK) {
        set_err(err, err_len, "subsystems", "input out of its domain");
        return -1;
    }
    if (rh_inst) {
        rh_instability(p);
    }
    mdl_sens_in_t si;
    sens_in_fill(p, &si);
    if (mdl_sens_step(&p->sens, &p->sens_p, &si, &p->sens_o, dt) != MDL_SENS_OK) {
        set_err(err, err_len, "sensors", "input not finite");
        return -1;
    }
    p->frames++;
    return 0;
}

int rig_plant_step(rig_plant_t *p, uint64_t k, const rig_plant_cmd_t *cmd, char *err,
                   size_t err_len)
{
    const double dt = RIG_PLANT_DT_MINOR_S;
    const double p_lp = cmd->lp_pump_on ? p->prm.p_lp_on_pa : p->prm.p_lp_off_pa;
    const mdl_engine_out_t *o = &p->tout.eng;
    /* malfunction: a rich start-fuel orifice (hot start) */
    p->mfmu_p.start_fn_kgps_rpa =
        p->start_fn_nom * ((p->malf.start_fuel_factor > 0.0) ? p->malf.start_fuel_factor : 1.0);
    /* actuators, 140 Hz */
    /* malfunction: the metering-valve driver runs away (hard over): the
     * torque motor gets the failed driver's current, not the DECU's */
    const double i_mmv = (p->malf.mmv_runaway_ma > 0.0) ? p->malf.mmv_runaway_ma : cmd->i_mmv_ma;
    mdl_mfmu_in_t mi = {.i_mmv_ma = i_mmv,
                        .hpsov_open = cmd->hpsov_open ? 1 : 0,
                        .start_open = (cmd->hpsov_open && (cmd->ign_a_on || cmd->ign_b_on)) ? 1 : 0,
                        .shutdown = cmd->lp_pump_on ? 0 : 1,
                        .n2_rpm = o->n2_rpm,
                        .p_lp_pa = p_lp,
                        .p_comb_pa = o->p3_pa,
                        .jam = p->malf.mmv_jam ? 1 : 0,
                        .slow = p->malf.mmv_slow};
    if (mdl_mfmu_step(&p->mfmu, &p->mfmu_p, &mi, &p->mfmu_o, dt) != MDL_ACT_OK) {
        set_err(err, err_len, "MFMU", "input not finite");
        return -1;
    }
    mdl_abfcu_in_t ai = {.i_ma = {cmd->i_rh_ma[0], cmd->i_rh_ma[1]},
                         .pump_on = (cmd->rh_pump_on && cmd->lp_pump_on) ? 1 : 0,
                         .sov_open = cmd->rh_sov_open ? 1 : 0,
                         .n2_rpm = o->n2_rpm,
                         .p_supply_pa = p->p_hp_prev_pa,
                         .p_return_pa = p_lp,
                         .p_jp_pa = o->st[MDL_ST_6].pt_pa};
    if (mdl_abfcu_step(&p->abfcu, &p->abfcu_p, &ai, &p->abfcu_o, dt) != MDL_ACT_OK) {
        set_err(err, err_len, "ABFCU", "input not finite");
        return -1;
    }
    mdl_vacu_in_t vi = {.i_ma = cmd->i_vigv_ma,
                        .p_supply_pa = p->p_hp_prev_pa,
                        .p_return_pa = p_lp,
                        .jam = p->malf.vigv_jam ? 1 : 0,
                        .slow = p->malf.vigv_slow};
    if (mdl_vacu_step(&p->vacu, &p->vacu_p, &vi, &p->vacu_o, dt) != MDL_ACT_OK) {
        set_err(err, err_len, "VACU", "input not finite");
        return -1;
    }
    mdl_nacu_in_t ni = {.i_ma = cmd->i_noz_ma,
                        .p_supply_pa = p->p_hp_prev_pa,
                        .p_return_pa = p_lp,
                        .p_jp_pa = o->st[MDL_ST_6].pt_pa,
                        .p_amb_pa = o->p_amb_pa,
                        .jam = p->malf.noz_jam ? 1 : 0,
                        .slow = p->malf.noz_slow};
    if (mdl_nacu_step(&p->nacu, &p->nacu_p, &ni, &p->nacu_o, dt) != MDL_ACT_OK) {
        set_err(err, err_len, "NACU", "input not finite");
        return -1;
    }
    p->p_hp_prev_pa = p->mfmu_o.p_hp_pa;
    /* air starter valve and starter turbine */
    const double c_sv = (cmd->start_valve_open && !p->malf.start_valve_fail) ? 1.0 : 0.0;
    p->start_valve_pos =
        c_sv + (p->start_valve_pos - c_sv) * mdl_act_lag_coef(p->prm.tau_start_valve_s, dt);
    const double pw = p->mfmu_o.pump_power_w + p->abfcu_o.pump_power_w + p->hyd_o.pump_power_w;
    const double wfr = p->abfcu_o.wf_total_kgps;
    const double vigv = -p->vacu_o.angle_deg;
    const double a8 = p->nacu_o.a8_m2;
    const double wf = p->mfmu_o.wf_engine_kgps;
    if ((k & 1u) != 0u) {
        p->acc_wf = wf;
        p->acc_wfr = wfr;
        p->acc_vigv_deg = vigv;
        p->acc_a8_m2 = a8;
        p->acc_pw_w = pw;
        p->have_acc = true;
    } else {
        /* engine, 70 Hz: the mean of this and the previous minor frame */
        const double h = p->have_acc ? 0.5 : 1.0;
        const double g = p->have_acc ? 0.5 : 0.0;
        reheat_logic(p, cmd, h * wfr + g * p->acc_wfr);
        mdl_trans_in_t *ti = &p->tin;
        ti->alt_m = p->env.alt_m;
        ti->mach = p->env.mach;
        ti->disa_k = p->env.disa_k;
        ti->wf_kgps = h * wf + g * p->acc_wf;
        ti->wfr_kgps = p->wfr_engine_kgps;
        ti->vigv_deg = h * vigv + g * p->acc_vigv_deg;
        ti->a8_m2 = h * a8 + g * p->acc_a8_m2;
        ti->pw_offtake_w = p->env.pw_accessory_w + h * pw + g * p->acc_pw_w;
        ti->starter_cmd = mdl_act_clamp(p->start_valve_pos, 0.0, 1.0);
        ti->igniters = cmd->ign_a_on || cmd->ign_b_on;
        ti->hp_shutoff_open = cmd->hpsov_open && cmd->lp_pump_on;
        ti->malf = p->malf.engine;
        const int rc = mdl_engine_trans_step(&p->eng, ti, RIG_PLANT_DT_MAJOR_S, &p->tout, &p->st);
        /* one-shot hooks act once */
        p->malf.engine.force_flameout = false;
        p->malf.engine.force_surge = false;
        p->malf.engine.force_stall = false;
        p->malf.engine.force_fan_surge = false;
        if (rc < 0) {
            set_err(err, err_len, "engine", p->st.message);
            return -1;
        }
        p->stats.engine_steps++;
        if (rc != 0) {
            p->stats.budget_hits++;
        }
        p->have_acc = false;
        if (!p->tout.flame_on && p->rh_lit) {
            p->rh_lit = false;
            p->wfr_engine_kgps = 0.0;
            p->stats.rh_extinctions++;
        }
    }
    return step_after_engine(p, true, err, err_len);
}

/* The SSF handler's steady-state mode (sim_host/rig_ssf.c): the engine
 * output is set by the caller; the starter run-down, the subsystems and the
 * sensors are stepped on it (no actuator, no engine step). */
int rig_plant_step_held(rig_plant_t *p, char *err, size_t err_len)
{
    return step_after_engine(p, false, err, err_len);
}
