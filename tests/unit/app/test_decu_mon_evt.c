/* Unit tests of the DECU event monitor's protections (decu_mon_evt, MEVT
 * lane): synthetic inputs frame by frame, the requests and records checked.
 *   hot start: a rising TBT aborts before the start limit (impending), a
 *     healthy light-off does not, the abort dry-motors 30 s;
 *   overspeed: stage 2 on N2 closes the HP cock, latched until master off;
 *     not on a speed synthesised from the other spool;
 *   over-temperature: stage 1 reduced limit and reheat off, stage 2 shut-down
 *     on the ground, warning only in flight;
 *   flight-condition step: P1 and P3 dropping together trigger nothing; P3
 *     alone with TBT falling under a fuel cut by the laws is no flame-out,
 *     with TBT collapsing and the fuel flowing it is one. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "decu_fault.h"
#include "decu_mon_evt.h"

/* EJ200-class limits (data/engines/ej200_class_sched.cfg) */
static const decu_mon_evt_params_t k_p = {103.0f, 103.0f, 1400.0f, 950.0f, 90.0f, 20.0f};
static const decu_mon_evt_measured_t k_all = {true, true, true};

typedef struct {
    decu_mon_evt_t e;
    decu_fault_t f;
    decu_meas_t m;
    decu_logic_t lg;
    decu_cmd_t c;
    float wf;
    uint32_t k;
} rig_t;

static rig_t g;

static void sig(decu_sig_t *s, float v)
{
    s->v = v;
    s->ok = true;
}

/* running at 3000 m Mach 0.6, PLA 75 (the closed-loop point) */
static void running(void)
{
    (void)memset(&g, 0, sizeof g);
    decu_mon_evt_init(&g.e);
    decu_fault_init(&g.f);
    g.lg.eng = DECU_ENG_RUNNING;
    g.lg.hpsov_open = true;
    g.c.master_on = true;
    g.c.pla_deg = 75.0f;
    g.c.mach = 0.6f;
    g.m.n1_pct = 100.0f;
    g.m.n2_pct = 94.0f;
    g.m.n2c_pct = 95.0f;
    sig(&g.m.n1_rpm, 10000.0f);
    sig(&g.m.n2_rpm, 15000.0f);
    sig(&g.m.p1_pa, 90000.0f);
    sig(&g.m.p3_pa, 2.3e6f);
    sig(&g.m.tbt_k, 1230.0f);
    sig(&g.m.pjp_pa, 2.0e5f);
    g.wf = 1.15f;
}

static void step(uint32_t n)
{
    for (uint32_t i = 0u; i < n; i++) {
        decu_mon_evt_step(&g.e, &k_p, &g.m, &k_all, g.wf, &g.lg, &g.c, 3000.0f, &g.f, g.k, NULL);
        g.k++;
    }
}

static bool recorded(uint16_t code)
{
    for (uint32_t i = 0u; i < decu_fault_count(&g.f); i++) {
        if (decu_fault_get(&g.f, i)->code == code) {
            return true;
        }
    }
    return false;
}

static void ground_start(void)
{
    running();
    g.lg.eng = DECU_ENG_LIGHTOFF;
    g.c.wow = true;
    g.c.mach = 0.0f;
    g.m.n2_pct = 28.0f;
    sig(&g.m.tbt_k, 600.0f);
    step(20u);
}

static void test_hot_start_impending(void **state)
{
    (void)state;
    ground_start();
    /* the x8 rich light-off through the pyrometer: 663, 736, 811 K ... */
    const float tbt[] = {663.0f, 736.5f, 811.5f, 847.0f};
    uint32_t i = 0u;
    for (; (i < 4u) && !g.e.fuel_cut; i++) {
        g.m.tbt_k.v = tbt[i];
        step(1u);
    }
    assert_true(g.e.fuel_cut);
    assert_true(g.e.warn_hot_start);
    assert_true(g.e.motor_on);
    assert_true(g.e.hot_tbt_k < k_p.tbt_start_max_k); /* before the limit */
    assert_true(recorded(DECU_FAULT_EVT_HOT_START));
    assert_true(recorded(DECU_FAULT_EVT_DRY_MOTOR));
    /* the logic shuts down; the motoring goes on 30 s, then stops */
    g.lg.eng = DECU_ENG_SHUTDOWN;
    g.m.tbt_k.v = 600.0f;
    step(4200u - 2u);
    assert_true(g.e.motor_on);
    step(2u);
    assert_false(g.e.motor_on);
    assert_true(g.e.fuel_cut); /* until the pilot's master off */
    g.c.master_on = false;
    step(1u);
    assert_false(g.e.fuel_cut);
    assert_false(g.e.warn_hot_start);
}

static void test_healthy_light_off_no_abort(void **state)
{
    (void)state;
    ground_start();
    /* the healthy light-off: 606 .. 683 K */
    const float tbt[] = {606.5f, 627.0f, 645.5f, 654.0f, 675.5f, 683.0f, 671.5f, 674.5f};
    for (uint32_t i = 0u; i < 8u; i++) {
        g.m.tbt_k.v = tbt[i];
        step(1u);
    }
    assert_false(g.e.fuel_cut);
    assert_false(g.e.motor_on);
    assert_int_equal(decu_fault_count(&g.f), 0);
    /* above the limit (slowly) for 2 frames: exceeded */
    g.m.tbt_k.v = 951.0f;
    step(1u);
    assert_false(g.e.fuel_cut);
    step(1u);
    assert_true(g.e.fuel_cut);
}

static void test_overspeed_n2_shutoff(void **state)
{
    (void)state;
    running();
    step(20u);
    g.m.n2_pct = 108.0f; /* stage 1: dip only */
    step(3u);
    assert_true(g.e.warn_n2_os);
    assert_false(g.e.hpsov_shut);
    assert_true(g.e.wf_factor < 0.61f);
    g.m.n2_pct = 110.6f;
    step(2u);
    assert_false(g.e.hpsov_shut);
    step(1u);
    assert_true(g.e.hpsov_shut);
    assert_true(g.e.fuel_cut);
    assert_int_equal(g.e.os_spool, 2u);
    assert_true(recorded(DECU_FAULT_EVT_N2_OVERSPEED));
    assert_true(recorded(DECU_FAULT_EVT_OS_SHUTOFF));
    /* latched while the engine runs down, until the pilot's master off */
    g.m.n2_pct = 60.0f;
    step(100u);
    assert_true(g.e.hpsov_shut);
    assert_true(g.e.warn_n2_os); /* the cockpit shows why */
    assert_false(g.e.ign_on);    /* no auto-relight */
    g.c.master_on = false;
    step(1u);
    assert_false(g.e.hpsov_shut);
    step(1u);
    assert_false(g.e.warn_n2_os);
}

static void test_overspeed_not_on_synthesised_speed(void **state)
{
    (void)state;
    running();
    const decu_mon_evt_measured_t n1_synth = {true, false, true};
    g.m.n1_pct = 115.0f;
    for (uint32_t i = 0u; i < 10u; i++) {
        decu_mon_evt_step(&g.e, &k_p, &g.m, &n1_synth, g.wf, &g.lg, &g.c, 3000.0f, &g.f, g.k++,
                          NULL);
    }
    assert_false(g.e.hpsov_shut);
    assert_false(g.e.warn_n1_os);
    step(3u); /* the same speed measured */
    assert_true(g.e.hpsov_shut);
    assert_int_equal(g.e.os_spool, 1u);
}

static void test_overtemp_flight_and_ground(void **state)
{
    (void)state;
    running();
    step(20u);
    g.wf = 0.32f; /* the TBT limiter's demand */
    g.m.tbt_k.v = 1431.0f;
    step(69u);
    assert_false(g.e.ot_reduced);
    step(1u);
    assert_true(g.e.ot_reduced);
    assert_true(g.e.rh_off);
    assert_true(g.e.warn_overtemp);
    assert_true((g.e.wf_cap_kgps > 0.271f) && (g.e.wf_cap_kgps < 0.273f)); /* 85 % of 0.32 */
    assert_true(recorded(DECU_FAULT_EVT_OVERTEMP));
    /* stage 2 in flight: warning only */
    g.m.tbt_k.v = 1501.0f;
    step(140u);
    assert_true(g.e.ot_severe);
    assert_true(recorded(DECU_FAULT_EVT_OT_SEVERE));
    assert_false(g.e.hpsov_shut);
    assert_false(g.e.fuel_cut);
    /* the pilot's PLA to idle clears the reversion */
    g.m.tbt_k.v = 1300.0f;
    g.c.pla_deg = 20.0f;
    step(1u);
    assert_false(g.e.ot_reduced);
    assert_false(g.e.warn_overtemp);
    assert_true(g.e.wf_cap_kgps == 0.0f);
    /* on the ground: stage 2 shuts the engine down */
    running();
    g.c.wow = true;
    g.c.mach = 0.0f;
    g.m.tbt_k.v = 1501.0f;
    step(140u);
    assert_true(g.e.ot_severe);
    assert_true(g.e.hpsov_shut);
    assert_true(g.e.fuel_cut);
}

/* the fuel demand and P3 of the closed loop: a P3 drop of 30 % in one
 * frame, held (no rebound) */
static void p3_drop(bool with_p1)
{
    running();
    step(40u);
    g.m.p3_pa.v = 0.68f * 2.3e6f;
    if (with_p1) {
        g.m.p1_pa.v = 0.68f * 90000.0f;
    }
}

/* what the laws do after the drop: cut the fuel for the overshooting N1,
 * TBT and N2 follow; true when the classifier never left NONE */
static bool laws_cut_fuel(void)
{
    bool quiet = true;
    for (uint32_t i = 0u; i < 100u; i++) {
        g.wf = (g.wf > 0.2f) ? (g.wf - 0.02f) : g.wf;
        g.m.tbt_k.v -= 3.0f;
        g.m.n2_pct -= 0.05f;
        step(1u);
        quiet = quiet && (g.e.surge == DECU_SURGE_NONE);
    }
    return quiet;
}

static void test_flight_condition_step_no_event(void **state)
{
    (void)state;
    p3_drop(true); /* P1 with P3: no trigger at all */
    assert_true(laws_cut_fuel());
    assert_int_equal(g.e.p3_steps, 0);
    assert_int_equal(g.e.flameouts, 0);
    assert_int_equal(g.e.surges, 0);
    assert_false(g.e.ign_on);
    assert_int_equal(decu_fault_count(&g.f), 0);
}

static void test_p3_drop_fuel_cut_by_laws_no_flameout(void **state)
{
    (void)state;
    p3_drop(false); /* P3 alone: a trigger, but TBT falls because of the fuel cut */
    assert_false(laws_cut_fuel());
    assert_int_equal(g.e.p3_steps, 1);
    assert_int_equal(g.e.flameouts, 0);
    assert_int_equal(g.e.surges, 0);
    assert_false(g.e.ign_on);
}

static void test_p3_drop_with_tbt_collapse_is_flameout(void **state)
{
    (void)state;
    p3_drop(false);
    step(1u);
    assert_int_equal(g.e.surge, DECU_SURGE_WINDOW);
    /* TBT collapses with the fuel still flowing */
    for (uint32_t i = 0u; (i < 10u) && (g.e.flameouts == 0u); i++) {
        g.m.tbt_k.v -= 60.0f;
        step(1u);
    }
    assert_int_equal(g.e.flameouts, 1);
    assert_true(g.e.ign_on); /* 3000 m, Mach 0.6: in the relight envelope */
    assert_true(recorded(DECU_FAULT_EVT_FLAMEOUT));
}

static void test_p3_drop_tbt_held_no_event(void **state)
{
    (void)state;
    p3_drop(false);
    step(1u);
    assert_int_equal(g.e.surge, DECU_SURGE_WINDOW);
    step(45u); /* the window ends: no rebound, TBT and N2 held */
    assert_int_equal(g.e.flameouts, 0);
    assert_int_equal(g.e.surges, 0);
    assert_int_equal(g.e.p3_steps, 1);
    assert_false(g.e.ign_on);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hot_start_impending),
        cmocka_unit_test(test_healthy_light_off_no_abort),
        cmocka_unit_test(test_overspeed_n2_shutoff),
        cmocka_unit_test(test_overspeed_not_on_synthesised_speed),
        cmocka_unit_test(test_overtemp_flight_and_ground),
        cmocka_unit_test(test_flight_condition_step_no_event),
        cmocka_unit_test(test_p3_drop_fuel_cut_by_laws_no_flameout),
        cmocka_unit_test(test_p3_drop_with_tbt_collapse_is_flameout),
        cmocka_unit_test(test_p3_drop_tbt_held_no_event),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
