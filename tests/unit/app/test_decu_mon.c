/* Unit tests of the DECU monitoring: fault memory (ring, one record per
 * active fault, clear, freeze-frame) and sensor validation (range, rate,
 * noise, frozen, zero-speed, cross-check isolation, accommodation, learned
 * maps). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "decu_fault.h"
#include "decu_mon_sens.h"

static void test_fault_ring(void **state)
{
    (void)state;
    static decu_fault_t f;
    decu_fault_init(&f);
    assert_int_equal(decu_fault_count(&f), 0);
    assert_null(decu_fault_get(&f, 0u));
    const decu_fault_freeze_t ff = {50.0f, 60.0f, 900.0f, 1.0e6f, 20.0f, 3u, 0u};
    decu_fault_tick(&f, 1234u);
    assert_true(decu_fault_record(&f, 0x0201u, 77u, &ff));
    /* the same active code: one record */
    assert_false(decu_fault_record(&f, 0x0201u, 78u, &ff));
    assert_int_equal(decu_fault_count(&f), 1);
    const decu_fault_rec_t *r = decu_fault_get(&f, 0u);
    assert_non_null(r);
    assert_int_equal(r->code, 0x0201u);
    assert_int_equal(r->frame, 77u);
    assert_int_equal(r->time_ms, 1234u);
    assert_true(r->ff.tbt_k == 900.0f);
    /* inactive, then again: a second record */
    decu_fault_set_inactive(&f, 0x0201u);
    assert_true(decu_fault_record(&f, 0x0201u, 90u, NULL));
    assert_int_equal(decu_fault_count(&f), 2);
    /* the ring keeps the newest DECU_FAULT_N */
    for (uint32_t i = 0u; i < (DECU_FAULT_N + 5u); i++) {
        decu_fault_set_inactive(&f, (uint16_t)(0x0300u + i));
        (void)decu_fault_record(&f, (uint16_t)(0x0300u + i), 100u + i, NULL);
    }
    assert_int_equal(decu_fault_count(&f), DECU_FAULT_N);
    assert_int_equal(f.overwritten, 7);
    assert_int_equal(decu_fault_get(&f, 0u)->code, 0x0305u);                /* oldest kept */
    assert_int_equal(decu_fault_get(&f, DECU_FAULT_N - 1u)->code, 0x0324u); /* newest */
    decu_fault_clear(&f);
    assert_int_equal(decu_fault_count(&f), 0);
    assert_int_equal(f.clears, 1);
    assert_true(decu_fault_record(&f, 0x0201u, 200u, NULL)); /* active set cleared too */
}

/* A healthy input set: engine at N1 90 %, N2 95 % of the references. */
static decu_mon_cfg_t g_cfg; /* the generated EJ200-class monitor thresholds */
static decu_mon_sens_params_t k_p = {10000.0f, 16000.0f, 2.0f, 40.0f, {NULL, NULL, 0u}, &g_cfg};

static void healthy(decu_eio_in_t *in, uint32_t k)
{
    (void)memset(in, 0, sizeof *in);
    const float w = (float)(k % 7u); /* a little movement on every analogue reading */
    in->n1_rpm[0] = 9000.0f + (0.5f * w);
    in->n1_rpm[1] = 9000.0f - (0.5f * w);
    in->n2_rpm[0] = 15200.0f + w;
    in->n2_rpm[1] = 15200.0f - w;
    in->spd_fresh[0] = true;
    in->spd_fresh[1] = true;
    in->t1_k = 288.0f + (0.05f * w);
    in->p1_pa = 101000.0f + (10.0f * w);
    in->p3_pa = 1.5e6f + (500.0f * w);
    in->pjp_pa = 200000.0f + (100.0f * w);
    in->press_fresh = true;
    in->tbt_k[0] = 1200.0f + w;
    in->tbt_k[1] = 1205.0f - w;
    in->temps_fresh = true;
    in->pfuel_pa = 5.0e6f + (1000.0f * w);
    in->fuel_fresh = true;
    in->flame_frac = 0.0f;
    in->oil_fresh = true;
    in->mmv_frac = 0.5f;
    in->vigv_frac = 0.6f;
    in->noz_frac = 0.3f;
    in->pos_fresh = true;
    in->rh_pos_fresh = true;
}

typedef struct {
    decu_mon_sens_t s;
    decu_fault_t f;
    decu_mon_air_t air;
    uint32_t k;
} sfx_t;

static void run(sfx_t *x, decu_eio_in_t *in, uint32_t frames,
                void (*inject)(decu_eio_in_t *, uint32_t))
{
    for (uint32_t i = 0u; i < frames; i++) {
        healthy(in, x->k);
        if (inject != NULL) {
            inject(in, x->k);
        }
        decu_mon_sens_step(&x->s, &k_p, in, &x->air, &x->f, x->k, NULL);
        x->k++;
    }
}

static void sfx_init(sfx_t *x)
{
    assert_true(decu_mon_cfg_load(&g_cfg));
    (void)memset(x, 0, sizeof *x);
    decu_mon_sens_init(&x->s, &k_p);
    decu_fault_init(&x->f);
    x->air.valid = true;
    x->air.tt_k = 290.0f;
    x->air.alt_m = 0.0f;
    x->air.mach = 0.0f;
}

static void fail_tbt_a_open(decu_eio_in_t *in, uint32_t k)
{
    (void)k;
    in->tbt_k[0] = 500.0f;
}

static void fail_both_tbt_open(decu_eio_in_t *in, uint32_t k)
{
    (void)k;
    in->tbt_k[0] = 500.0f;
    in->tbt_k[1] = 500.0f;
}

static void test_sens_healthy_and_tbt(void **state)
{
    (void)state;
    static sfx_t x;
    static decu_eio_in_t in;
    sfx_init(&x);
    run(&x, &in, 300u, NULL);
    for (uint32_t i = 0u; i < (uint32_t)DECU_SIG_N; i++) {
        if (x.s.ch[i].latched) {
            print_message("latched: %s (%u)\n", decu_mon_sig_name((decu_mon_sig_t)i),
                          x.s.ch[i].fail);
        }
    }
    assert_false(x.s.sensor_fail);
    assert_int_equal(decu_fault_count(&x.f), 0);
    /* one TBT lane open: latched in 2 samples, lane lost, the other kept */
    run(&x, &in, 3u, fail_tbt_a_open);
    assert_true(x.s.ch[DECU_SIG_TBTA].latched);
    assert_int_equal(x.s.status[DECU_SIG_TBTA], DECU_MON_RANGE);
    assert_true(x.s.out.tbt_k[0] < 1.0f);
    assert_true(x.s.out.tbt_k[1] > 1100.0f);
    assert_false(x.s.tbt_dual);
    assert_true(x.s.lane_fail);
    assert_int_equal(decu_fault_count(&x.f), 1);
    assert_int_equal(decu_fault_get(&x.f, 0u)->code,
                     DECU_FAULT_CLASS_SENSOR + (DECU_SIG_TBTA * 8u) + DECU_MON_RANGE);
    /* healthy again: stays latched (until reset) */
    run(&x, &in, 50u, NULL);
    assert_true(x.s.ch[DECU_SIG_TBTA].latched);
    /* second lane: dual-line reversion, one record for it */
    run(&x, &in, 3u, fail_both_tbt_open);
    assert_true(x.s.tbt_dual);
    assert_int_equal(decu_fault_count(&x.f), 3);
    assert_int_equal(decu_fault_get(&x.f, 2u)->code, DECU_FAULT_REV_TBT_DUAL);
}

static void fail_n1a_zero(decu_eio_in_t *in, uint32_t k)
{
    (void)k;
    in->n1_rpm[0] = 0.0f;
}

static float g_stuck;
static void fail_p3_stuck(decu_eio_in_t *in, uint32_t k)
{
    (void)k;
    in->p3_pa = g_stuck;
}

static void fail_p3_noise(decu_eio_in_t *in, uint32_t k)
{
    in->p3_pa += ((k % 2u) == 0u) ? 40000.0f : -40000.0f;
}

static void fail_n2b_drift(decu_eio_in_t *in, uint32_t k)
{
    in->n2_rpm[1] += 2.0f * (float)k; /* fast drift: 280 rpm/s */
}

static void test_sens_speed_and_p3(void **state)
{
    (void)state;
    static sfx_t x;
    static decu_eio_in_t in;
    sfx_init(&x);
    run(&x, &in, 300u, NULL);
    /* N1 lane A open (reads 0): zero-speed plausibility, 2 frames */
    run(&x, &in, 2u, fail_n1a_zero);
    assert_true(x.s.ch[DECU_SIG_N1A].latched);
    assert_true(x.s.out.n1_rpm[0] > 8900.0f); /* lane B's value */
    /* P3 stuck: frozen after 1 s, synthesised from the learned P3/P1 */
    g_stuck = 1.5e6f;
    run(&x, &in, 139u, fail_p3_stuck);
    assert_false(x.s.ch[DECU_SIG_P3].latched);
    run(&x, &in, 3u, fail_p3_stuck);
    assert_true(x.s.ch[DECU_SIG_P3].latched);
    assert_int_equal(x.s.status[DECU_SIG_P3], DECU_MON_FROZEN);
    assert_true(x.s.p3_synth);
    assert_true((x.s.out.p3_pa > 1.45e6f) && (x.s.out.p3_pa < 1.56e6f));
    /* N2 lane B drift: cross-check, the lane far from the N1 map isolated */
    static sfx_t y;
    sfx_init(&y);
    run(&y, &in, 300u, NULL);
    uint32_t k0 = y.k;
    for (uint32_t i = 0u; (i < 2000u) && !y.s.ch[DECU_SIG_N2B].latched; i++) {
        healthy(&in, y.k);
        in.n2_rpm[1] += 2.0f * (float)(y.k - k0);
        decu_mon_sens_step(&y.s, &k_p, &in, &y.air, &y.f, y.k, NULL);
        y.k++;
    }
    assert_true(y.s.ch[DECU_SIG_N2B].latched);
    assert_false(y.s.ch[DECU_SIG_N2A].latched);
    assert_int_equal(y.s.status[DECU_SIG_N2B], DECU_MON_XCHECK);
    (void)fail_n2b_drift;
    /* P3 noise burst: latched by the noise check */
    static sfx_t z;
    sfx_init(&z);
    run(&z, &in, 300u, NULL);
    run(&z, &in, 40u, fail_p3_noise);
    assert_true(z.s.ch[DECU_SIG_P3].latched);
}

static void fail_n1_both_zero(decu_eio_in_t *in, uint32_t k)
{
    (void)k;
    in->n1_rpm[0] = 0.0f;
    in->n1_rpm[1] = 0.0f;
}

/* Both N1 lanes read zero with N2 at 15200 rpm (together, or B after A is
 * lost): the zero-speed check against the N2 estimate fails both, and the
 * speed-probe reversion gives N1 from N2 (the healthy 9000 rpm), not 0. */
static void test_sens_n1_both_zero(void **state)
{
    (void)state;
    static sfx_t x;
    static decu_eio_in_t in;
    sfx_init(&x);
    run(&x, &in, 300u, NULL);
    run(&x, &in, 4u, fail_n1_both_zero);
    assert_true(x.s.ch[DECU_SIG_N1A].latched);
    assert_true(x.s.ch[DECU_SIG_N1B].latched);
    assert_int_equal(x.s.status[DECU_SIG_N1A], DECU_MON_ZERO);
    assert_true(x.s.n1_synth);
    assert_true((x.s.out.n1_rpm[0] > 8900.0f) && (x.s.out.n1_rpm[0] < 9100.0f));
    assert_false(x.s.ch[DECU_SIG_N2A].latched);
    assert_false(x.s.ch[DECU_SIG_N2B].latched);
    /* one after the other: A open, latched; then B */
    static sfx_t y;
    sfx_init(&y);
    run(&y, &in, 300u, NULL);
    run(&y, &in, 4u, fail_n1a_zero);
    assert_true(y.s.ch[DECU_SIG_N1A].latched);
    assert_false(y.s.ch[DECU_SIG_N1B].latched);
    run(&y, &in, 4u, fail_n1_both_zero);
    assert_true(y.s.ch[DECU_SIG_N1B].latched);
    assert_true(y.s.n1_synth);
    assert_true((y.s.out.n1_rpm[0] > 8900.0f) && (y.s.out.n1_rpm[0] < 9100.0f));
}

/* Analytic redundancy of the single lanes: the engine at N2c 86.3 % (P3/P1
 * 15.1 on the steady line), sea level static, FCS total temperature
 * 288.15 K; T1, P1 and P3 agree with their estimates within the tolerance;
 * a drift of each is found after tolerance / rate + the confirmation time
 * and reverted to its model value. */
typedef struct {
    float t1_k_per_s;
    float p1_pa_per_s;
    float p3_pa_per_s;
    float p3_step_frac; /* a sudden P3 drop (surge-like) */
} drift_t;

static void an_frame(sfx_t *x, decu_eio_in_t *in, const drift_t *d, float t_s)
{
    healthy(in, x->k);
    const float w = (float)(x->k % 7u);
    in->n2_rpm[0] = 13808.0f + w;
    in->n2_rpm[1] = 13808.0f - w;
    in->t1_k = 288.15f + (0.05f * w) + (d->t1_k_per_s * t_s);
    in->p1_pa = 99306.0f + (10.0f * w) + (d->p1_pa_per_s * t_s);
    in->p3_pa = (1.5e6f * (1.0f - d->p3_step_frac)) + (500.0f * w) + (d->p3_pa_per_s * t_s);
    decu_mon_sens_step(&x->s, &k_p, in, &x->air, &x->f, x->k, NULL);
    x->k++;
}

/* Frames from the drift's start to the latch of SIG (0: not latched in N). */
static uint32_t an_run(sfx_t *x, const drift_t *d, decu_mon_sig_t sig, uint32_t n, bool running,
                       bool event)
{
    static decu_eio_in_t in;
    static const drift_t none = {0.0f, 0.0f, 0.0f, 0.0f};
    sfx_init(x);
    x->air.tt_k = 288.15f;
    for (uint32_t i = 0u; i < 420u; i++) {
        x->s.an.engine_running = running;
        an_frame(x, &in, &none, 0.0f);
    }
    assert_false(x->s.sensor_fail);
    for (uint32_t i = 1u; i <= n; i++) {
        x->s.an.engine_running = running;
        x->s.an.engine_event = event;
        an_frame(x, &in, d, (float)i / 140.0f);
        if (x->s.ch[sig].latched) {
            return i;
        }
    }
    return 0u;
}

static void test_sens_analytic(void **state)
{
    (void)state;
    static sfx_t x;
    /* healthy, engine running: armed, nothing latched, small disagreement */
    const drift_t none = {0.0f, 0.0f, 0.0f, 0.0f};
    assert_int_equal(an_run(&x, &none, DECU_SIG_P3, 700u, true, false), 0);
    assert_false(x.s.sensor_fail);
    assert_true(x.s.an.p3_armed);
    assert_true((x.s.an.st.p3[0] > -0.02f) && (x.s.an.st.p3[1] < 0.02f));
    assert_true((x.s.an.st.p1[0] > -0.01f) && (x.s.an.st.p1[1] < 0.01f));
    assert_true((x.s.an.st.t1_k[0] > -0.5f) && (x.s.an.st.t1_k[1] < 0.5f));
    /* T1 drift 2 K/s: 3 K after 1.5 s, confirmed 0.5 s later */
    const drift_t t1 = {2.0f, 0.0f, 0.0f, 0.0f};
    uint32_t n = an_run(&x, &t1, DECU_SIG_T1, 700u, true, false);
    assert_true((n > 270u) && (n < 295u));
    assert_int_equal(x.s.status[DECU_SIG_T1], DECU_MON_XCHECK);
    assert_true(x.s.t1_air);
    assert_float_equal(x.s.out.t1_k, 288.15f, 0.01f); /* the FCS total temperature */
    assert_int_equal(decu_fault_get(&x.f, 0u)->code,
                     DECU_FAULT_CLASS_SENSOR + (DECU_SIG_T1 * 8u) + DECU_MON_XCHECK);
    /* P1 drift -3 kPa/s: 3 % (2.98 kPa) after 1 s, + 0.5 s */
    const drift_t p1 = {0.0f, -3000.0f, 0.0f, 0.0f};
    n = an_run(&x, &p1, DECU_SIG_P1, 700u, true, false);
    assert_true((n > 200u) && (n < 220u));
    assert_int_equal(x.s.status[DECU_SIG_P1], DECU_MON_XCHECK);
    assert_true(x.s.p1_air);
    assert_float_equal(x.s.out.p1_pa, 99306.0f, 300.0f); /* ISA x ram x recovery */
    /* P3 drift +200 kPa/s: 15 % after about 1.1 s, + 1 s; the schedule's P3 then */
    const drift_t p3 = {0.0f, 0.0f, 200000.0f, 0.0f};
    n = an_run(&x, &p3, DECU_SIG_P3, 700u, true, false);
    assert_true((n > 280u) && (n < 310u));
    assert_int_equal(x.s.status[DECU_SIG_P3], DECU_MON_XCHECK);
    assert_true(x.s.p3_synth);
    assert_float_equal(x.s.out.p3_pa, 1.5e6f, 0.04e6f);
    /* the same drift with the engine not running (start, shut-down) or an
     * engine event (surge, flame-out: P3 collapses at the same N2): no check */
    assert_int_equal(an_run(&x, &p3, DECU_SIG_P3, 700u, false, false), 0);
    const drift_t drop = {0.0f, 0.0f, 0.0f, 0.4f};
    assert_int_equal(an_run(&x, &drop, DECU_SIG_P3, 700u, true, true), 0);
    assert_false(x.s.sensor_fail);
    /* and the drop without an event is found at the confirmation time (1 s,
     * after the rate check's count of the step has gone down again); the
     * laws keep the lower, measured P3 (it may be the engine) */
    n = an_run(&x, &drop, DECU_SIG_P3, 700u, true, false);
    assert_true((n >= 140u) && (n < 160u));
    assert_true(x.s.p3_synth);
    assert_float_equal(x.s.out.p3_pa, 0.9e6f, 0.01e6f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fault_ring),        cmocka_unit_test(test_sens_healthy_and_tbt),
        cmocka_unit_test(test_sens_speed_and_p3), cmocka_unit_test(test_sens_n1_both_zero),
        cmocka_unit_test(test_sens_analytic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
