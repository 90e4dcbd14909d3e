/* Unit tests of the DECU control laws: every limiter wins the selection when
 * its quantity reaches its limit, with the active limiter reported; the
 * position-form PI around one shared integrator (two loops in their bands
 * settle on the set point under quantisation noise, a band entrant
 * continues WF); the start fuel schedule; guide vanes; nozzle; reheat fuel
 * and staging; quick start without a bump; and a closed loop on a
 * first-order spool model that settles without wind-up. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "decu_ctl.h"
#include "decu_test_params.h"

#define DT (1.0f / 70.0f)

static decu_test_params_t g_p;

static void running(decu_logic_t *lg)
{
    decu_logic_init(lg);
    lg->eng = DECU_ENG_RUNNING;
    lg->fuel = DECU_FUEL_RUN;
    lg->idle_n2_pct = 62.0f;
}

static void test_pla_to_rating(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    const decu_ctl_params_t *p = &g_p.ctl;
    assert_float_equal(decu_ctl_n1c_demand(p, 20.0f), 38.0f, 1e-4);
    assert_float_equal(decu_ctl_n1c_demand(p, 10.0f), 38.0f, 1e-4); /* below idle: idle */
    assert_float_equal(decu_ctl_n1c_demand(p, 50.0f), 78.0f, 1e-4);
    assert_float_equal(decu_ctl_n1c_demand(p, 75.0f), 100.0f, 1e-4);
    assert_float_equal(decu_ctl_n1c_demand(p, 110.0f), 100.0f, 1e-4); /* reheat: max dry held */
    assert_float_equal(decu_ctl_rh_frac(p, 79.9f), 0.0f, 1e-6);
    assert_float_equal(decu_ctl_rh_frac(p, 80.0f), 0.25f, 1e-6);
    assert_float_equal(decu_ctl_rh_frac(p, 95.0f), 0.625f, 1e-6);
    assert_float_equal(decu_ctl_rh_frac(p, 120.0f), 1.0f, 1e-6);
}

static void test_pi_candidate_and_select(void **state)
{
    (void)state;
    /* velocity form: wf + kp (e - e_prev) + ki e dt */
    assert_float_equal(decu_ctl_pi_candidate(1.0f, 2.0f, 1.0f, 0.1f, 0.5f, 0.1f), 1.2f, 1e-6);
    float c[DECU_LOOP_N] = {1.0f, 2.0f, 2.0f, 2.0f, 2.0f, 0.0f};
    decu_limiter_t l = DECU_LIM_N;
    assert_float_equal(decu_ctl_select(c, 5.0f, 0.0f, 0.0f, 9.0f, &l), 1.0f, 1e-6);
    assert_int_equal(l, DECU_LIM_NONE);
    static const decu_limiter_t want[] = {DECU_LIM_N1, DECU_LIM_N2, DECU_LIM_TBT, DECU_LIM_P3};
    for (uint32_t i = 1u; i <= 4u; i++) {
        float d[DECU_LOOP_N] = {1.0f, 2.0f, 2.0f, 2.0f, 2.0f, 0.0f};
        d[i] = 0.5f; /* lowest demand wins */
        assert_float_equal(decu_ctl_select(d, 5.0f, 0.0f, 0.0f, 9.0f, &l), 0.5f, 1e-6);
        assert_int_equal(l, want[i - 1u]);
    }
    c[DECU_LOOP_IDLE] = 1.5f; /* idle governor floor beats the set-point */
    assert_float_equal(decu_ctl_select(c, 5.0f, 0.0f, 0.0f, 9.0f, &l), 1.5f, 1e-6);
    assert_int_equal(l, DECU_LIM_IDLE_GOV);
    assert_float_equal(decu_ctl_select(c, 1.2f, 0.0f, 0.0f, 9.0f, &l), 1.2f, 1e-6);
    assert_int_equal(l, DECU_LIM_ACCEL);
    assert_float_equal(decu_ctl_select(c, 5.0f, 1.7f, 0.0f, 9.0f, &l), 1.7f, 1e-6);
    assert_int_equal(l, DECU_LIM_DECEL);
    assert_float_equal(decu_ctl_select(c, 5.0f, 0.0f, 1.8f, 9.0f, &l), 1.8f, 1e-6);
    assert_int_equal(l, DECU_LIM_MIN_FUEL);
    assert_float_equal(decu_ctl_select(c, 5.0f, 0.0f, 0.0f, 1.1f, &l), 1.1f, 1e-6);
    assert_int_equal(l, DECU_LIM_MAX_FUEL);
    /* the lean floor wins over the acceleration limit (flame-out protection) */
    assert_float_equal(decu_ctl_select(c, 1.0f, 1.3f, 0.0f, 9.0f, &l), 1.3f, 1e-6);
    assert_int_equal(l, DECU_LIM_DECEL);
}

/* Run the law on a fixed measurement for n steps from fuel state wf0. */
static decu_ctl_t run_fixed(const decu_meas_t *m, float pla, float wf0, uint32_t n)
{
    decu_ctl_t c;
    decu_logic_t lg;
    running(&lg);
    decu_ctl_init(&c, &g_p.ctl);
    c.wf_kgps = wf0;
    for (uint32_t i = 0u; i < n; i++) {
        decu_ctl_step(&c, &g_p.ctl, m, &lg, pla, DT);
    }
    return c;
}

static void test_each_limiter_in_the_law(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    /* N1c below demand: fuel rises under the accel limit */
    decu_test_meas(&m, &g_p, 90.0f, 88.0f);
    decu_ctl_t c = run_fixed(&m, 75.0f, 0.8f, 3u);
    assert_int_equal(c.d.limiter, DECU_LIM_NONE);
    assert_true(c.wf_kgps > 0.8f);
    /* N1 at its physical limit (103 %) while the N1c demand is higher
     * (cold day: N1c = N1 / sqrt(theta) below N1) */
    decu_test_meas(&m, &g_p, 103.5f, 93.0f);
    m.n1c_pct = 98.0f;
    c = run_fixed(&m, 75.0f, 1.2f, 5u);
    assert_int_equal(c.d.limiter, DECU_LIM_N1);
    assert_true(c.wf_kgps < 1.2f);
    /* N2 over its limit */
    decu_test_meas(&m, &g_p, 98.0f, 103.5f);
    c = run_fixed(&m, 75.0f, 1.2f, 5u);
    assert_int_equal(c.d.limiter, DECU_LIM_N2);
    assert_true(c.wf_kgps < 1.2f);
    /* TBT over its limit */
    decu_test_meas(&m, &g_p, 98.0f, 93.0f);
    m.tbt_k.v = 1420.0f;
    c = run_fixed(&m, 75.0f, 1.2f, 5u);
    assert_int_equal(c.d.limiter, DECU_LIM_TBT);
    assert_true(c.wf_kgps < 1.2f);
    /* P3 over its limit */
    decu_test_meas(&m, &g_p, 98.0f, 93.0f);
    m.p3_pa.v = 3.3e6f;
    c = run_fixed(&m, 75.0f, 1.5f, 5u);
    assert_int_equal(c.d.limiter, DECU_LIM_P3);
    assert_true(c.wf_kgps < 1.5f);
    /* acceleration limit: WF/P3 max at N2c 76 % = 3.8e-7 * P3 */
    decu_test_meas(&m, &g_p, 60.0f, 76.0f);
    m.p3_pa.v = 1.0e6f;
    c = run_fixed(&m, 75.0f, 0.35f, 20u);
    assert_int_equal(c.d.limiter, DECU_LIM_ACCEL);
    assert_float_equal(c.wf_kgps, 0.38f, 1e-5);
    /* deceleration floor: WF/P3 min 1.75e-7 at 76 % */
    decu_test_meas(&m, &g_p, 95.0f, 76.0f);
    m.p3_pa.v = 1.0e6f;
    c = run_fixed(&m, 20.0f, 0.3f, 70u);
    assert_int_equal(c.d.limiter, DECU_LIM_DECEL);
    assert_float_equal(c.wf_kgps, 0.175f, 1e-5);
    /* a slam down (PLA 75 -> 20 at N1c 95 %): the N1c candidate drops below
     * zero at once; under the floor the integrator tracks the N1c loop (the
     * idle governor, far above idle, must not take its place: its step back
     * onto the N1c loop then jumped by the difference of their parts) */
    c = run_fixed(&m, 75.0f, 0.3f, 3u);
    decu_logic_t lg_d;
    running(&lg_d);
    decu_ctl_step(&c, &g_p.ctl, &m, &lg_d, 20.0f, DT);
    assert_int_equal(c.d.limiter, DECU_LIM_DECEL);
    assert_int_equal(c.sel_loop, (uint32_t)DECU_LOOP_N1C);
    /* idle governor: N2 below the idle floor while the N1c demand is met */
    decu_test_meas(&m, &g_p, 38.0f, 60.0f);
    m.p3_pa.v = 3.0e5f;
    c = run_fixed(&m, 20.0f, 0.07f, 5u);
    assert_int_equal(c.d.limiter, DECU_LIM_IDLE_GOV);
    assert_true(c.wf_kgps > 0.07f);
    /* minimum fuel at a low P3 (decel floor below it) */
    decu_test_meas(&m, &g_p, 60.0f, 70.0f);
    m.p3_pa.v = 1.0e5f;
    c = run_fixed(&m, 20.0f, 0.05f, 70u);
    assert_int_equal(c.d.limiter, DECU_LIM_MIN_FUEL);
    assert_float_equal(c.wf_kgps, 0.03f, 1e-6);
    /* maximum fuel */
    decu_test_meas(&m, &g_p, 60.0f, 94.0f);
    m.p3_pa.v = 2.5e6f;
    c = run_fixed(&m, 75.0f, 1.55f, 10u);
    assert_int_equal(c.d.limiter, DECU_LIM_MAX_FUEL);
    assert_float_equal(c.wf_kgps, 1.6f, 1e-6);
    /* every limiter was counted */
    assert_true(c.limiter_frames[DECU_LIM_MAX_FUEL] > 0u);
    assert_string_equal(decu_ctl_limiter_name(DECU_LIM_TBT), "TBT");
}

static void test_tbt_reversion(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    /* both TBT lanes lost: TBT loop off, N1 limit reduced to 90 % */
    decu_test_meas(&m, &g_p, 95.0f, 92.0f);
    m.tbt_lanes_ok = 0u;
    m.tbt_k.ok = false;
    m.tbt_k.v = 1500.0f; /* held last value over the limit: ignored */
    decu_ctl_t c = run_fixed(&m, 75.0f, 1.2f, 5u);
    assert_int_equal(c.d.limiter, DECU_LIM_N1);
    m.n1_pct = 85.0f;
    m.n1c_pct = 85.0f;
    c = run_fixed(&m, 75.0f, 1.0f, 3u);
    assert_int_not_equal(c.d.limiter, DECU_LIM_TBT); /* the TBT loop is off */
    assert_true(c.wf_kgps > 1.0f);
}

static void test_start_schedule(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_ctl_t c;
    decu_logic_t lg;
    decu_meas_t m;
    decu_logic_init(&lg);
    decu_ctl_init(&c, &g_p.ctl);
    lg.idle_n2_pct = 62.0f;
    /* light-off: fixed flow */
    lg.fuel = DECU_FUEL_LIGHTOFF;
    decu_test_meas(&m, &g_p, 5.0f, 20.0f);
    m.p3_pa.v = 1.5e5f;
    m.tbt_k.v = 700.0f; /* lit, below the start TBT limit (950 K) */
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 20.0f, DT);
    assert_float_equal(c.d.wf_dem_kgps, 0.02f, 1e-7);
    /* accelerating to idle: ramp of 0.003 kg/s per s */
    lg.fuel = DECU_FUEL_START;
    for (uint32_t i = 0u; i < 70u; i++) {
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 20.0f, DT);
    }
    assert_float_equal(c.d.wf_dem_kgps, 0.023f, 1e-5);
    assert_int_equal(c.d.limiter, DECU_LIM_P3); /* the ramp rides on the P3 slot: reported as P3 */
    /* start WF/P3 limit: 3e-7 * P3 below 48 % N2 */
    c.wf_kgps = 0.05f;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 20.0f, DT);
    assert_float_equal(c.d.wf_dem_kgps, 0.045f, 1e-5);
    assert_int_equal(c.d.limiter, DECU_LIM_ACCEL);
    /* start TBT limit (hot start): over 950 K the fuel comes down */
    m.tbt_k.v = 1000.0f;
    c.wf_kgps = 0.04f;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 20.0f, DT);
    assert_int_equal(c.d.limiter, DECU_LIM_TBT);
    assert_true(c.d.wf_dem_kgps < 0.04f);
    /* off: no fuel */
    lg.fuel = DECU_FUEL_OFF;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 20.0f, DT);
    assert_float_equal(c.d.wf_dem_kgps, 0.0f, 0.0f);
}

static void test_vigv(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    /* 25 deg closed -> frac (35 - 25) / 40 = 0.25; 0 deg -> 0.875 */
    assert_float_equal(decu_ctl_vigv_frac(&g_p.ctl, 40.0f), 0.25f, 1e-6);
    assert_float_equal(decu_ctl_vigv_frac(&g_p.ctl, 80.0f), 0.625f, 1e-6);
    assert_float_equal(decu_ctl_vigv_frac(&g_p.ctl, 105.0f), 0.875f, 1e-6);
}

static void test_nozzle_holds_pressure_ratio(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 100.0f, 94.0f);
    /* demand pjp/p1 = 3.0 at 100 %: measured 3.2 -> open, 2.8 -> close */
    m.pjp_pa.v = 3.2f * 101325.0f;
    decu_ctl_t c = run_fixed(&m, 75.0f, 1.3f, 70u);
    assert_true(c.d.noz_dem_frac > (0.05f + 0.1f));
    m.pjp_pa.v = 2.8f * 101325.0f;
    c = run_fixed(&m, 75.0f, 1.3f, 70u);
    assert_true(c.d.noz_dem_frac < 0.05f);
    /* wind-up bounded: a long error keeps the demand in the stroke and it
     * comes back at once when the error reverses */
    m.pjp_pa.v = 2.0f * 101325.0f;
    c = run_fixed(&m, 75.0f, 1.3f, 7000u);
    assert_float_equal(c.d.noz_dem_frac, 0.0f, 0.0f);
    decu_logic_t lg;
    running(&lg);
    m.pjp_pa.v = 3.5f * 101325.0f;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 75.0f, DT);
    assert_true(c.d.noz_dem_frac > 0.0f);
    /* with reheat fuel the throat opens with sqrt(1 + c WFR) of the dry one */
    lg.rh = DECU_RH_STAGING;
    m.pjp_pa.v = 3.0f * 101325.0f;
    decu_ctl_t d = run_fixed(&m, 75.0f, 1.3f, 10u);
    const float a8_dry = 0.13155f + (0.178f * d.d.noz_dem_frac);
    for (uint32_t i = 0u; i < 140u; i++) {
        m.noz_frac.v = d.d.noz_dem_frac; /* the throat follows */
        decu_ctl_step(&d, &g_p.ctl, &m, &lg, 110.0f, DT);
    }
    const float a8_rh = 0.13155f + (0.178f * d.d.noz_dem_frac);
    assert_true(d.wfr_kgps > 2.0f);
    assert_float_equal(a8_rh / a8_dry, sqrtf(1.0f + (0.559f * d.wfr_kgps)), 2e-3);
    /* armed: opened by the pre-open share (0.3) of the light-up flow's throat
     * before any reheat fuel, the pressure-ratio integrator held */
    decu_ctl_t e = run_fixed(&m, 75.0f, 1.3f, 10u);
    lg.rh = DECU_RH_ARMED;
    decu_ctl_step(&e, &g_p.ctl, &m, &lg, 110.0f, DT);
    assert_float_equal(e.d.wfr_dem_kgps, 0.0f, 0.0f);
    const float light = decu_ctl_rh_light_kgps(&g_p.ctl, &m);
    const float a8_arm = 0.13155f + (0.178f * e.d.noz_dem_frac);
    assert_float_equal(a8_arm / a8_dry, sqrtf(1.0f + (0.559f * 0.3f * light)), 2e-3);
    /* lighting: fuel on, throat still pre-opened until pjp/p1 (less its
     * schedule) rises by rh_light_dpr (0.02): the flame shows, the throat
     * opens for the whole light-up flow */
    lg.rh = DECU_RH_LIGHTING;
    decu_ctl_step(&e, &g_p.ctl, &m, &lg, 110.0f, DT);
    assert_float_equal(e.d.wfr_dem_kgps, light, 1e-6);
    assert_float_equal(0.13155f + (0.178f * e.d.noz_dem_frac), a8_arm, 1e-6);
    assert_false(e.rh_burning);
    m.pjp_pa.v = 3.03f * 101325.0f;
    decu_ctl_step(&e, &g_p.ctl, &m, &lg, 110.0f, DT);
    assert_true(e.rh_burning);
    assert_true(0.13155f + (0.178f * e.d.noz_dem_frac) > a8_arm * 1.01f);
}

/* Light-up flow: a fuel-air ratio of the jet-pipe flow the DECU estimates
 * through the choked throat, W6 = w6(N1c) A8 pjp / sqrt(theta1); the reheat
 * fuel rises only while the throat follows its demand. */
static void test_reheat_light_far_and_nozzle_follow(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 100.0f, 94.0f);
    m.pjp_pa.v = 410650.0f;
    m.noz_frac.v = 0.1f;
    const float a8 = 0.13155f + (0.178f * 0.1f);
    assert_float_equal(decu_ctl_rh_light_kgps(&g_p.ctl, &m), 0.0034f * 1.208e-3f * a8 * 410650.0f,
                       1e-5);
    m.theta1 = 1.21f; /* hot inlet: less gas through the same throat at the same pjp */
    assert_float_equal(decu_ctl_rh_light_kgps(&g_p.ctl, &m),
                       0.0034f * 1.208e-3f * a8 * 410650.0f / 1.1f, 1e-5);
    m.theta1 = 1.0f;
    decu_ctl_t c;
    decu_logic_t lg;
    running(&lg);
    decu_ctl_init(&c, &g_p.ctl);
    lg.rh = DECU_RH_LIGHTING;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    lg.rh = DECU_RH_LIT;
    /* throat 0.02 behind its demand (above the 0.015 limit): the fuel holds */
    const float w0 = c.wfr_kgps;
    for (uint32_t i = 0u; i < 10u; i++) {
        m.noz_frac.v = c.d.noz_dem_frac - 0.02f;
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    }
    assert_float_equal(c.wfr_kgps, w0, 1e-3);
    /* half way between the limits: half the ramp; following: the full ramp */
    float w1 = c.wfr_kgps;
    m.noz_frac.v = c.d.noz_dem_frac - 0.01f;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    assert_float_equal(c.wfr_kgps - w1, 0.5f * 4.0f * DT, 2e-4);
    w1 = c.wfr_kgps;
    m.noz_frac.v = c.d.noz_dem_frac;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    assert_float_equal(c.wfr_kgps - w1, 4.0f * DT, 1e-5);
}

static void test_reheat_fuel_and_staging(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 100.0f, 94.0f);
    m.p3_pa.v = 2.6e6f;
    m.pjp_pa.v = 410650.0f;
    decu_ctl_t c;
    decu_logic_t lg;
    running(&lg);
    decu_ctl_init(&c, &g_p.ctl);
    lg.rh = DECU_RH_LIGHTING;
    for (uint32_t i = 0u; i < 70u; i++) {
        m.noz_frac.v = c.d.noz_dem_frac; /* the throat follows */
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    }
    /* light-up flow, zone 0 */
    assert_float_equal(c.d.wfr_dem_kgps, decu_ctl_rh_light_kgps(&g_p.ctl, &m), 1e-6);
    assert_float_equal(c.d.wfr_z_kgps[1], 0.0f, 0.0f);
    lg.rh = DECU_RH_LIT; /* zone 0 only: capped at its 1.2 kg/s */
    for (uint32_t i = 0u; i < 70u; i++) {
        m.noz_frac.v = c.d.noz_dem_frac; /* the throat follows */
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    }
    assert_float_equal(c.d.wfr_z_kgps[0], 1.2f, 1e-6);
    assert_float_equal(c.d.wfr_z_kgps[1], 0.0f, 0.0f);
    lg.rh = DECU_RH_STAGING; /* full: 7.2405e-6 * 410650 Pa = 2.9733 kg/s, ramp 4 kg/s/s */
    m.noz_frac.v = c.d.noz_dem_frac;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    assert_float_equal(c.d.wfr_dem_kgps, 1.2f + (4.0f * DT), 1e-5);
    for (uint32_t i = 0u; i < 70u; i++) {
        m.noz_frac.v = c.d.noz_dem_frac; /* the throat follows */
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    }
    assert_float_equal(c.d.wfr_dem_kgps, 2.9733f, 1e-3);
    assert_float_equal(c.d.wfr_z_kgps[0], 0.375f * 2.9733f, 1e-3); /* staging share at full */
    assert_float_equal(c.d.wfr_z_kgps[1], 0.625f * 2.9733f, 1e-3);
    /* part reheat at PLA 95: 0.625 of full */
    for (uint32_t i = 0u; i < 70u; i++) {
        m.noz_frac.v = c.d.noz_dem_frac;
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 95.0f, DT);
    }
    assert_float_equal(c.d.wfr_dem_kgps, 0.625f * 2.9733f, 1e-3);
    assert_float_equal(c.d.wfr_z_kgps[0], 1.2f, 1e-5); /* share 0.766 capped at zone 0's 1.2 kg/s */
    /* a colder inlet (theta 1.21): the same pjp carries less gas, 1/1.1 of the fuel */
    m.theta1 = 1.21f;
    for (uint32_t i = 0u; i < 70u; i++) {
        m.noz_frac.v = c.d.noz_dem_frac; /* the throat follows */
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    }
    assert_float_equal(c.d.wfr_dem_kgps, 2.9733f / 1.1f, 1e-3);
    m.theta1 = 1.0f;
    lg.rh = DECU_RH_EXTINGUISHED; /* off at once */
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    assert_float_equal(c.d.wfr_dem_kgps, 0.0f, 0.0f);
}

static void test_quickstart_no_bump(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 100.0f, 94.0f);
    m.pjp_pa.v = 410650.0f;
    m.p1_pa.v = 410650.0f / 3.0f; /* on the nozzle schedule */
    m.p3_pa.v = 2.6e6f;
    decu_ctl_t c;
    decu_logic_t lg;
    m.noz_frac.v = 0.70f; /* the throat where the quick start put it */
    const decu_quickstart_t qs = {true, DECU_QS_REHEAT, true, 1.30f, 0.70f, 0.875f, 2.9f};
    decu_ctl_quickstart(&c, &g_p.ctl, &qs);
    decu_logic_quickstart(&lg, &qs);
    lg.idle_n2_pct = 62.0f;
    lg.rh = DECU_RH_STAGING;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 110.0f, DT);
    /* on the operating point the first step continues the values */
    assert_float_equal(c.d.wf_dem_kgps, 1.30f, 2e-3);
    /* the throat continues the quick-started area (the reheat fuel moved by one ramp step) */
    const float a8_qs = 0.13155f + (0.178f * 0.70f);
    const float a8_now = 0.13155f + (0.178f * c.d.noz_dem_frac);
    assert_float_equal(
        a8_now, a8_qs * sqrtf((1.0f + (0.559f * c.wfr_kgps)) / (1.0f + (0.559f * 2.9f))), 2e-4);
    assert_float_equal(c.d.wfr_dem_kgps, 2.9f + (4.0f * DT), 1e-4);
}

/* Closed loop on a first-order spool model: N1c relaxes to a static map of
 * WF with a 0.8 s lag; N2 follows N1.  Slam idle to max dry: no overshoot of
 * the N1 limit, settles within 0.5 % of the demand. */
static void test_closed_loop_toy_spool(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 38.0f, 62.5f);
    decu_ctl_t c;
    decu_logic_t lg;
    running(&lg);
    decu_ctl_init(&c, &g_p.ctl);
    c.wf_kgps = 0.072f;
    float n1 = 38.0f;
    float n1_max_seen = 0.0f;
    float t_95 = -1.0f;
    /* the steady operating line of the EJ200-class deck at SLS */
    static const float k_n1[] = {38.0f, 68.0f, 88.0f, 100.0f, 110.0f};
    static const float k_wf[] = {0.072f, 0.183f, 0.617f, 1.303f, 1.9f};
    static const float k_p3[] = {2.39e5f, 6.3e5f, 1.5e6f, 2.58e6f, 3.3e6f};
    static const float k_n2[] = {62.87f, 75.8f, 86.3f, 94.05f, 99.0f};
    const decu_tab_t wf_of_n1 = {k_n1, k_wf, 5u};
    const decu_tab_t p3_of_n1 = {k_n1, k_p3, 5u};
    const decu_tab_t n2_of_n1 = {k_n1, k_n2, 5u};
    for (uint32_t i = 0u; i < 70u * 20u; i++) {
        const float t = (float)i * DT;
        const float pla = (t < 1.0f) ? 20.0f : 75.0f;
        const float n1_ss = decu_tab_inverse(&wf_of_n1, c.wf_kgps);
        n1 += (n1_ss - n1) * (DT / 0.8f);
        m.n1_pct = n1;
        m.n1c_pct = n1;
        m.n2_pct = decu_tab_lookup(&n2_of_n1, n1);
        m.n2c_pct = m.n2_pct;
        m.p3_pa.v = decu_tab_lookup(&p3_of_n1, n1);
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, pla, DT);
        n1_max_seen = fmaxf(n1_max_seen, n1);
        if ((t_95 < 0.0f) && (n1 >= 0.95f * 100.0f)) {
            t_95 = t - 1.0f;
        }
    }
    print_message("toy slam: t95 %.2f s, N1 max %.2f %%, final %.3f %%\n", (double)t_95,
                  (double)n1_max_seen, (double)n1);
    assert_true(n1_max_seen < 103.0f);
    assert_float_equal(n1, 100.0f, 0.5f);
    assert_true(t_95 > 0.5f);
    assert_true(t_95 <
                15.0f); /* the toy spool sets the time, not the DECU: the rig tests time it */
}

/* Two loops in their bands at one steady point, with the speed probes'
 * quantisation (N1 0.03 %, N2 0.057 % steps, dithered): the set point N1c
 * 68 % governs, N2 sits 0.15 % above the idle floor (inside the governor's
 * 0.5 % band), as at 3 km Mach 1.2 PLA 40.  The loop must settle on the N1c
 * demand; the velocity form used before rectified the noise in the
 * selection and settled N1 0.6 % high, on the idle governor part of the time. */
static float quantise_dither(float v, float q, uint32_t *rng)
{
    *rng = (*rng * 1664525u) + 1013904223u;
    const float u = (float)(*rng >> 8) / 16777216.0f; /* 0..1 */
    return q * floorf((v / q) + u);
}

static void test_two_loops_in_band_settle_on_the_set_point(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 68.0f, 75.8f);
    decu_ctl_t c;
    decu_logic_t lg;
    running(&lg);
    lg.idle_n2_pct = 75.65f;
    decu_ctl_init(&c, &g_p.ctl);
    static const float k_n1[] = {38.0f, 68.0f, 88.0f, 100.0f};
    static const float k_wf[] = {0.072f, 0.183f, 0.617f, 1.303f};
    static const float k_n2[] = {62.87f, 75.8f, 86.3f, 94.05f};
    static const float k_p3[] = {2.39e5f, 6.3e5f, 1.5e6f, 2.58e6f};
    const decu_tab_t wf_of_n1 = {k_n1, k_wf, 4u};
    const decu_tab_t n2_of_n1 = {k_n1, k_n2, 4u};
    const decu_tab_t p3_of_n1 = {k_n1, k_p3, 4u};
    const float pla = 40.0f; /* N1c demand 68 % */
    c.wf_kgps = 0.183f;
    float n1 = 68.0f;
    uint32_t rng = 12345u;
    double sum = 0.0;
    uint32_t n = 0u;
    uint32_t idle_steps = 0u;
    for (uint32_t i = 0u; i < 70u * 60u; i++) {
        n1 += (decu_tab_inverse(&wf_of_n1, c.wf_kgps) - n1) * (DT / 0.8f);
        m.n1_pct = quantise_dither(n1, 0.03f, &rng);
        m.n1c_pct = m.n1_pct;
        m.n2_pct = quantise_dither(decu_tab_lookup(&n2_of_n1, n1), 0.057f, &rng);
        m.n2c_pct = m.n2_pct;
        m.p3_pa.v = decu_tab_lookup(&p3_of_n1, n1);
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, pla, DT);
        if (i >= (70u * 30u)) {
            sum += (double)n1;
            n++;
            idle_steps += (c.d.limiter == DECU_LIM_IDLE_GOV) ? 1u : 0u;
        }
    }
    const double n1_mean = sum / (double)n;
    print_message("two loops in band: N1 mean %.4f %% (demand 68), idle governor %u of %u steps\n",
                  n1_mean, idle_steps, n);
    assert_true(fabs(n1_mean - 68.0) < 0.02);
}

/* A limiter entering its band while the winner's proportional part is larger
 * than the entrant's takes over without a step: it continues WF (shared
 * integrator shifted), then governs. */
static void test_band_entry_continues_wf(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 80.0f, 88.0f);
    m.p3_pa.v = 2.0e6f;
    m.tbt_k.v = 1350.0f; /* 50 K below the limit: outside the 40 K band */
    decu_ctl_t c = run_fixed(&m, 75.0f, 0.6f, 10u); /* N1c 20 % short: fuel rising */
    assert_int_equal(c.d.limiter, DECU_LIM_NONE);
    decu_logic_t lg;
    running(&lg);
    const float wf0 = c.wf_kgps;
    m.tbt_k.v = 1365.0f; /* inside the band */
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 75.0f, DT);
    assert_int_equal(c.d.limiter, DECU_LIM_TBT);
    /* the step is the TBT loop's integral term only (0.0005 kg/s per K, 35 K) */
    assert_float_equal(c.wf_kgps, wf0 + (0.006f * 35.0f * DT), 1e-5);
    /* and it then holds the limit: fuel falls as TBT rises over it */
    m.tbt_k.v = 1410.0f;
    decu_ctl_step(&c, &g_p.ctl, &m, &lg, 75.0f, DT);
    assert_int_equal(c.d.limiter, DECU_LIM_TBT);
    assert_true(c.wf_kgps < wf0);
}

/* The min-selected loops share the most urgent integral step: TBT 100 K
 * over its limit while N1 is 3 % over its demand (the N1c loop's
 * proportional part wins the selection): fuel comes down at the TBT loop's
 * integral rate (0.006 kg/s per K s), not the N1c loop's (0.08 per % s). */
static void test_most_urgent_integral_rate(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 103.0f, 94.0f);
    m.p3_pa.v = 2.0e6f;
    m.tbt_k.v = 1500.0f;
    const decu_ctl_t c = run_fixed(&m, 75.0f, 1.2f, 36u); /* floor 0.6, accel limit 1.3 kg/s */
    assert_int_equal(c.d.limiter, DECU_LIM_NONE);         /* the candidate that won */
    assert_float_equal(c.wf_kgps, 1.2f - (0.006f * 100.0f * 36.0f * DT), 1e-4);
}

/* Quick start on a limiter (N1 at its 103 % limit, N1c 2.5 % short of its
 * demand on a hot inlet): the frames after the first go on without a bump
 * (the first step's winner is the N1 limiter, whose candidate the others
 * are placed against; a tie resolved to the N1c loop put its proportional
 * part in the integrator: -0.37 kg/s at 3 km Mach 1.0 max reheat). */
static void test_quickstart_on_a_limiter_no_bump(void **state)
{
    (void)state;
    decu_test_params(&g_p);
    decu_meas_t m;
    decu_test_meas(&m, &g_p, 103.0f, 97.0f);
    m.n1c_pct = 97.5f;
    m.p3_pa.v = 3.0e6f;
    decu_ctl_t c;
    decu_logic_t lg;
    const decu_quickstart_t qs = {true, DECU_QS_RUNNING, false, 1.50f, 0.40f, 0.875f, 0.0f};
    decu_ctl_quickstart(&c, &g_p.ctl, &qs);
    decu_logic_quickstart(&lg, &qs);
    lg.idle_n2_pct = 62.0f;
    for (uint32_t i = 0u; i < 5u; i++) {
        decu_ctl_step(&c, &g_p.ctl, &m, &lg, 75.0f, DT);
        assert_int_equal(c.d.limiter, DECU_LIM_N1);
        assert_float_equal(c.d.wf_dem_kgps, 1.50f, 1e-3);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pla_to_rating),
        cmocka_unit_test(test_pi_candidate_and_select),
        cmocka_unit_test(test_each_limiter_in_the_law),
        cmocka_unit_test(test_tbt_reversion),
        cmocka_unit_test(test_band_entry_continues_wf),
        cmocka_unit_test(test_most_urgent_integral_rate),
        cmocka_unit_test(test_start_schedule),
        cmocka_unit_test(test_vigv),
        cmocka_unit_test(test_nozzle_holds_pressure_ratio),
        cmocka_unit_test(test_reheat_fuel_and_staging),
        cmocka_unit_test(test_reheat_light_far_and_nozzle_follow),
        cmocka_unit_test(test_quickstart_no_bump),
        cmocka_unit_test(test_quickstart_on_a_limiter_no_bump),
        cmocka_unit_test(test_closed_loop_toy_spool),
        cmocka_unit_test(test_two_loops_in_band_settle_on_the_set_point),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
