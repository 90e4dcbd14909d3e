/* Unit tests of input processing (lane selection, validity, corrected
 * speeds), the HW/SW interface (position loops, saturation, calibration,
 * feedback loss) and the indications (thrust estimate, DBC enums). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "decu_hwsw.h"
#include "decu_ind.h"
#include "decu_inproc.h"
#include "decu_test_params.h"

static decu_test_params_t g_p;

static void healthy_in(decu_eio_in_t *in)
{
    (void)memset(in, 0, sizeof *in);
    in->n1_rpm[0] = 5200.0f;
    in->n1_rpm[1] = 5210.0f;
    in->n2_rpm[0] = 12000.0f;
    in->n2_rpm[1] = 12010.0f;
    in->spd_fresh[0] = true;
    in->spd_fresh[1] = true;
    in->t1_k = 288.15f * 1.21f; /* theta 1.21: sqrt 1.1 */
    in->tbt_k[0] = 1000.0f;
    in->tbt_k[1] = 1010.0f;
    in->temps_fresh = true;
    in->p1_pa = 101325.0f;
    in->p3_pa = 1.0e6f;
    in->pjp_pa = 2.0e5f;
    in->press_fresh = true;
    in->mmv_frac = 0.3f;
    in->pos_fresh = true;
    in->rh_pos_fresh = true;
    in->oil_fresh = true;
    in->fuel_fresh = true;
    in->status_fresh = true;
}

static void test_lane_selection(void **state)
{
    (void)state;
    float v[2] = {100.0f, 101.0f};
    bool ok[2] = {true, true};
    float out = -1.0f;
    bool dis = true;
    assert_true(decu_inproc_select2(v, ok, 2.0f, &out, &dis));
    assert_float_equal(out, 100.5f, 1e-6);
    assert_false(dis);
    v[1] = 110.0f; /* disagree: the higher, flagged */
    assert_true(decu_inproc_select2(v, ok, 2.0f, &out, &dis));
    assert_float_equal(out, 110.0f, 1e-6);
    assert_true(dis);
    ok[1] = false; /* one lane */
    assert_true(decu_inproc_select2(v, ok, 2.0f, &out, &dis));
    assert_float_equal(out, 100.0f, 1e-6);
    ok[0] = false;
    out = -1.0f;
    assert_false(decu_inproc_select2(v, ok, 2.0f, &out, &dis));
    assert_float_equal(out, -1.0f, 0.0f); /* untouched */
}

static void test_inproc_step(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_inproc_t ip;
    decu_inproc_init(&ip);
    decu_eio_in_t in;
    healthy_in(&in);
    decu_inproc_step(&ip, &g_p.ip, &in);
    const decu_meas_t *m = &ip.m;
    assert_true(m->engine_io_ok);
    assert_float_equal(m->n1_rpm.v, 5205.0f, 1e-2);
    assert_float_equal(m->n1_pct, 50.048f, 1e-2);
    assert_float_equal(m->n1c_pct, 50.048f / 1.1f, 1e-2);
    assert_float_equal(m->n2_pct, 100.0f * 12005.0f / 16800.0f, 1e-2);
    assert_float_equal(m->theta1, 1.21f, 1e-5);
    assert_float_equal(m->tbt_k.v, 1005.0f, 1e-3);
    assert_int_equal(m->tbt_lanes_ok, 2);
    /* lane B of the speeds stale: lane A alone */
    in.spd_fresh[1] = false;
    in.n1_rpm[0] = 6000.0f;
    decu_inproc_step(&ip, &g_p.ip, &in);
    assert_float_equal(m->n1_rpm.v, 6000.0f, 1e-3);
    assert_true(m->n1_rpm.ok);
    /* both stale: held, invalid, counted */
    in.spd_fresh[0] = false;
    in.n1_rpm[0] = 9000.0f;
    decu_inproc_step(&ip, &g_p.ip, &in);
    assert_false(m->n1_rpm.ok);
    assert_float_equal(m->n1_rpm.v, 6000.0f, 1e-3);
    assert_false(m->engine_io_ok);
    assert_int_equal(ip.invalid_frames, 1);
    /* disagreeing speed lanes counted */
    healthy_in(&in);
    in.n2_rpm[1] = 13000.0f;
    decu_inproc_step(&ip, &g_p.ip, &in);
    assert_int_equal(ip.n2_disagree, 1);
    assert_float_equal(m->n2_rpm.v, 13000.0f, 1e-3);
    /* a TBT lane reading open circuit (500 K) is lost; both lost: invalid */
    in.tbt_k[0] = 500.0f;
    decu_inproc_step(&ip, &g_p.ip, &in);
    assert_int_equal(m->tbt_lanes_ok, 1);
    assert_float_equal(m->tbt_k.v, 1010.0f, 1e-3);
    in.tbt_k[1] = 500.0f;
    decu_inproc_step(&ip, &g_p.ip, &in);
    assert_int_equal(m->tbt_lanes_ok, 0);
    assert_false(m->tbt_k.ok);
}

static void test_position_loop(void **state)
{
    (void)state;
    const decu_loop_gain_t g = {120.0f, 0.0f};
    float integ = 0.0f;
    /* proportional: 120 mA per unit fraction */
    assert_float_equal(decu_hwsw_loop(&g, 20.0f, 5.0f, 0.5f, 0.45f, true, &integ, 1.0f / 140.0f),
                       6.0f, 1e-4);
    assert_float_equal(decu_hwsw_loop(&g, 20.0f, 5.0f, 0.5f, 0.6f, true, &integ, 1.0f / 140.0f),
                       -12.0f, 1e-4);
    /* saturated at the wire range */
    assert_float_equal(decu_hwsw_loop(&g, 20.0f, 5.0f, 1.0f, 0.0f, true, &integ, 1.0f / 140.0f),
                       20.0f, 0.0f);
    assert_float_equal(decu_hwsw_loop(&g, 20.0f, 5.0f, 0.0f, 1.0f, true, &integ, 1.0f / 140.0f),
                       -20.0f, 0.0f);
    /* no feedback: null current */
    assert_float_equal(decu_hwsw_loop(&g, 20.0f, 5.0f, 1.0f, 0.0f, false, &integ, 1.0f / 140.0f),
                       0.0f, 0.0f);
    /* integral: accumulates, bounded, no wind-up while saturated */
    const decu_loop_gain_t gi = {100.0f, 140.0f};
    integ = 0.0f;
    (void)decu_hwsw_loop(&gi, 20.0f, 5.0f, 0.51f, 0.5f, true, &integ, 1.0f / 140.0f);
    assert_float_equal(integ, 0.01f, 1e-6);
    for (uint32_t i = 0u; i < 100000u; i++) {
        (void)decu_hwsw_loop(&gi, 20.0f, 5.0f, 0.55f, 0.5f, true, &integ, 1.0f / 140.0f);
    }
    assert_float_equal(integ, 5.0f, 1e-6);
    integ = 0.0f;
    (void)decu_hwsw_loop(&gi, 20.0f, 5.0f, 1.0f, 0.0f, true, &integ, 1.0f / 140.0f);
    assert_float_equal(integ, 0.0f, 0.0f); /* saturated: not integrated */
}

static void test_hwsw_step_and_calibration(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    /* calibration: 1.0 kg/s at 0.7 of the stroke (MFMU table at 0.35 MPa) */
    assert_float_equal(decu_hwsw_mmv_frac(&g_p.hw, 1.0f), 0.7f, 1e-5);
    assert_float_equal(decu_hwsw_mmv_frac(&g_p.hw, 0.0f), 0.0f, 0.0f);
    assert_float_equal(decu_hwsw_mmv_frac(&g_p.hw, 9.0f), 1.0f, 0.0f);
    decu_hwsw_t h;
    decu_hwsw_init(&h);
    decu_demands_t d;
    (void)memset(&d, 0, sizeof d);
    d.wf_dem_kgps = 1.0f;
    d.wfr_z_kgps[0] = 0.6f;
    d.wfr_z_kgps[1] = 1.0f;
    d.vigv_dem_frac = 0.8f;
    d.noz_dem_frac = 0.3f;
    decu_logic_t lg;
    decu_logic_init(&lg);
    lg.hpsov_open = true;
    lg.ign_rh_on = true;
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 90.0f, 90.0f);
    m.mmv_frac.v = 0.69f;
    m.rh0_frac.v = 0.5f;
    m.rh1_frac.v = 0.45f;
    m.vigv_frac.v = 0.8f;
    m.noz_frac.v = 0.3f;
    decu_hwsw_step(&h, &g_p.hw, &d, &lg, &m, 1.0f / 140.0f);
    assert_float_equal(h.dem_frac[DECU_ACT_MMV], 0.7f, 1e-5);
    assert_float_equal(h.cur_ma[DECU_ACT_MMV], 1.2f, 1e-3);
    assert_float_equal(h.dem_frac[DECU_ACT_RH0], 0.5f, 1e-5);
    assert_float_equal(h.cur_ma[DECU_ACT_RH0], 0.0f, 1e-3);
    assert_float_equal(h.cur_ma[DECU_ACT_RH1], 200.0f * 0.05f, 1e-3);
    assert_float_equal(h.cur_ma[DECU_ACT_VIGV], 0.0f, 1e-4);
    assert_true(h.hpsov_open && h.ign_rh_on && !h.ign_a_on);
    /* the one feedback accessor (loops and actuator check): each actuator
     * reads its own LVDT signal (the positions above are all different) */
    assert_ptr_equal(decu_hwsw_act_pos(&m, DECU_ACT_MMV), &m.mmv_frac);
    assert_ptr_equal(decu_hwsw_act_pos(&m, DECU_ACT_RH0), &m.rh0_frac);
    assert_ptr_equal(decu_hwsw_act_pos(&m, DECU_ACT_RH1), &m.rh1_frac);
    assert_ptr_equal(decu_hwsw_act_pos(&m, DECU_ACT_VIGV), &m.vigv_frac);
    assert_ptr_equal(decu_hwsw_act_pos(&m, DECU_ACT_NOZ), &m.noz_frac);
    /* stale LVDT message: every loop to null, counted */
    m.mmv_frac.ok = false;
    decu_hwsw_step(&h, &g_p.hw, &d, &lg, &m, 1.0f / 140.0f);
    assert_float_equal(h.cur_ma[DECU_ACT_MMV], 0.0f, 0.0f);
    assert_int_equal(h.fb_invalid[DECU_ACT_MMV], 1);
}

static void test_thrust_estimate(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 100.0f, 94.0f);
    /* choked, static: FG = A8 (1.2595 pjp - pamb), A8 = 0.2 + 0.3 * 0.1 */
    m.pjp_pa.v = 3.0e5f;
    m.noz_frac.v = 0.1f;
    const float fg = 0.23f * ((1.2595f * 3.0e5f) - 101325.0f);
    assert_float_equal(decu_ind_thrust_n(&g_p.ind, &m, 0.0f, false), fg, 1.0f);
    /* subsonic jet: FG = A8 pamb 8 (pr^0.25 - 1) */
    m.pjp_pa.v = 1.5f * 101325.0f;
    const float fs = 0.23f * 101325.0f * 8.0f * (powf(1.5f, 0.25f) - 1.0f);
    assert_float_equal(decu_ind_thrust_n(&g_p.ind, &m, 0.0f, false), fs, 1.0f);
    /* in flight: ram drag W1 V0 taken off; p_amb from the ram ratio */
    m.pjp_pa.v = 3.0e5f;
    const float mach = 0.5f;
    const float r = 1.05f;
    const float pamb = 101325.0f / powf(r, 3.5f);
    const float fg2 = 0.23f * ((1.2595f * 3.0e5f) - pamb);
    const float v0 = 0.5f * sqrtf(1.4f * 287.05f * 288.15f / r);
    assert_float_equal(decu_ind_thrust_n(&g_p.ind, &m, mach, false), fg2 - (76.0f * v0), 5.0f);
    /* reheat lit: the nozzle sees the pressure after the hot loss (10 % here) */
    g_p.ind.rh_loss_frac = 0.1f;
    const float frh = 0.23f * ((1.2595f * 2.7e5f) - 101325.0f);
    assert_float_equal(decu_ind_thrust_n(&g_p.ind, &m, 0.0f, true), frh, 1.0f);
    /* invalid pressures: no estimate */
    m.pjp_pa.ok = false;
    assert_float_equal(decu_ind_thrust_n(&g_p.ind, &m, 0.0f, false), 0.0f, 0.0f);
}

static void test_enums(void **state)
{
    (void)state;
    decu_logic_t lg;
    decu_logic_init(&lg);
    lg.eng = DECU_ENG_RUNNING;
    assert_int_equal(decu_ind_eng_state(&lg, 20.0f, 20.0f), 2); /* IDLE */
    assert_int_equal(decu_ind_eng_state(&lg, 60.0f, 20.0f), 3); /* RUNNING */
    lg.eng = DECU_ENG_LIGHTOFF;
    assert_int_equal(decu_ind_eng_state(&lg, 20.0f, 20.0f), 1); /* STARTING */
    lg.eng = DECU_ENG_WINDMILL;
    assert_int_equal(decu_ind_eng_state(&lg, 20.0f, 20.0f), 6);
    lg.eng = DECU_ENG_SHUTDOWN;
    lg.hung_start = true;
    assert_int_equal(decu_ind_eng_state(&lg, 20.0f, 20.0f), 7); /* HUNG_START */
    lg.eng = DECU_ENG_RELIGHT;
    lg.flameout_seen = true;
    assert_int_equal(decu_ind_eng_state(&lg, 20.0f, 20.0f), 8); /* FLAMEOUT */
    assert_int_equal(decu_ind_rh_state(DECU_RH_STAGING), 3);    /* LIT */
    assert_int_equal(decu_ind_rh_state(DECU_RH_EXTINGUISHED), 4);
    assert_int_equal(decu_ind_rh_state(DECU_RH_INHIBITED), 5); /* EMERGENCY_OFF */
    assert_int_equal(decu_ind_limiter(DECU_LIM_IDLE_GOV), 2);  /* N2 */
    assert_int_equal(decu_ind_limiter(DECU_LIM_TBT), 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lane_selection),  cmocka_unit_test(test_inproc_step),
        cmocka_unit_test(test_position_loop),   cmocka_unit_test(test_hwsw_step_and_calibration),
        cmocka_unit_test(test_thrust_estimate), cmocka_unit_test(test_enums),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
