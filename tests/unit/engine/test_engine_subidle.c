/*
 * Engine sub-idle (issue 5): windmilling vs Mach, start from the Mach 0.08
 * windmill with starter, igniters and the stand-in start fuel schedule
 * (sim_host/transient/start_sched.h), no light-off without igniters, hung
 * start with a weak starter, hot start with excess fuel, run-down to windmill
 * (in flight) and towards rest (Mach 0.08), relight from windmill in flight.
 * Numbers are printed and written to docs/engine.md.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "mdl_engine.h"
#include "mdl_engine_data.h"
#include "start_sched.h"

#include "alloc_counter.h"
#include "engine_fixture.h"

/* Allocations are counted in the plain build only (ASan owns malloc). */
#define COUNT_ALLOCS  TEST_ALLOC_INTERPOSED
/* the sanitizer build runs fewer random sequences */
#define SAN_STEPS_DIV (TEST_ALLOC_INTERPOSED ? 1 : 3)

#define DT                (1.0 / 70.0)
/* over-temperature limit of a start (TGT = T45, LP turbine entry) */
#define TGT_START_LIMIT_K 950.0

static mdl_engine_data_t g_data;
static mdl_engine_t g_eng;

static int setup(void **state)
{
    (void)state;
    return engine_fixture_open("data/engines/ej200_class.cfg", &g_data, &g_eng);
}

static int teardown(void **state)
{
    (void)state;
    mdl_engine_free(&g_eng);
    return 0;
}

static bool finite_out(const mdl_trans_out_t *o)
{
    return isfinite(o->eng.n1_pct) && isfinite(o->eng.n2_pct) && isfinite(o->eng.fn_n) &&
           isfinite(o->eng.st[MDL_ST_45].tt_k) && isfinite(o->eng.p3_pa);
}

/* windmill N1, N2 rise with Mach at sea level and 6 km; Mach 0.08 SLS: N2
 * near zero, converged, and stepping from it stays converged */
static void test_windmill_vs_mach(void **state)
{
    (void)state;
    static const double mach[] = {0.08, 0.2, 0.4, 0.6, 0.8, 1.0};
    static const double alt[] = {0.0, 6000.0};
    for (int a = 0; a < 2; ++a) {
        double n1p = -1.0, n2p = -1.0;
        for (int m = 0; m < 6; ++m) {
            mdl_trans_in_t ti;
            mdl_trans_out_t to;
            mdl_solve_status_t st;
            int rc =
                mdl_engine_trans_init_windmill(&g_eng, alt[a], mach[m], 0.0, DT, &ti, &to, &st);
            if (rc != 0) {
                print_message("%s\n", st.message);
            }
            assert_int_equal(rc, 0);
            int hits = 0;
            for (int k = 0; k < 140; ++k) {
                int r = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
                assert_true(r >= 0);
                hits += r;
                assert_true(finite_out(&to));
            }
            print_message(
                "windmill alt %5.0f m Mach %.2f: N1 %6.2f %%  N2 %6.2f %%  W2 %6.3f kg/s  "
                "FN %7.0f N  (2 s held: %d budget hits)\n",
                alt[a], mach[m], to.eng.n1_pct, to.eng.n2_pct, to.eng.st[MDL_ST_2].w_kgps,
                to.eng.fn_n, hits);
            assert_true(to.eng.n1_pct > n1p && to.eng.n2_pct > n2p);
            assert_true(hits <= 2);
            assert_false(to.flame_on);
            assert_true(to.eng.fn_n < 0.0); /* windmill drag */
            if (a == 0 && m == 0) {
                assert_true(to.eng.n2_pct < 2.0); /* the paper's Mach 0.08: N2 near zero */
                assert_true(to.eng.n2_pct > 0.0);
            }
            n1p = to.eng.n1_pct;
            n2p = to.eng.n2_pct;
        }
        assert_true(n2p > 25.0); /* Mach 1: a real windmill */
    }
}

typedef struct {
    double n1_0, n2_0; /* windmill (rest) speeds at the start */
    double t_lit_s, t_idle_s, tgt_max_k, n2_end, n2_mid, tgt_mid_k, tgt_end_k;
    int hits;
    long steps, allocs;
} start_res_t;

/* start from the Mach 0.08 SLS windmill, t_end seconds */
static void run_start_at(double mach, double starter_factor, double fuel_factor, bool igniters,
                         double t_end, start_res_t *r)
{
    mdl_engine_in_t in;
    mdl_engine_in_pla(&in, 0.0, mach, g_data.sched.pla_idle_deg, 0.0);
    mdl_engine_out_t so;
    mdl_solve_status_t st;
    assert_int_equal(mdl_engine_solve_steady(&g_eng, &in, false, &so, &st), 0);
    mdl_trans_in_t ti;
    mdl_trans_out_t to;
    assert_int_equal(mdl_engine_trans_init_windmill(&g_eng, 0.0, mach, 0.0, DT, &ti, &to, &st), 0);
    r->n2_0 = to.eng.n2_pct;
    r->n1_0 = to.eng.n1_pct;
    sim_start_sched_t s;
    sim_start_sched_init(&s, so.wf_kgps, so.n2_pct);
    s.fuel_factor = fuel_factor;
    s.igniters_enabled = igniters;
    ti.malf.starter_torque_factor = starter_factor;
    r->t_lit_s = r->t_idle_s = -1.0;
    r->tgt_max_k = r->n2_mid = r->tgt_mid_k = 0.0;
    r->hits = 0;
    int n = (int)(t_end * 70.0 + 0.5);
    long a0 = test_alloc_count();
    for (int k = 1; k <= n; ++k) {
        double t = k * DT;
        sim_start_sched_step(&s, t, &to, &ti);
        int rc = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
        assert_true(rc >= 0);
        assert_true(finite_out(&to));
        r->hits += rc;
        if (r->t_lit_s < 0.0 && to.flame_on) {
            r->t_lit_s = t;
        }
        if (r->t_idle_s < 0.0 && to.eng.n2_pct >= so.n2_pct - 1.0) {
            r->t_idle_s = t;
        }
        double tgt = to.eng.st[MDL_ST_45].tt_k;
        r->tgt_max_k = tgt > r->tgt_max_k ? tgt : r->tgt_max_k;
        if (k == n / 2) {
            r->n2_mid = to.eng.n2_pct;
            r->tgt_mid_k = tgt;
        }
    }
    r->allocs = test_alloc_count() - a0;
    r->n2_end = to.eng.n2_pct;
    r->tgt_end_k = to.eng.st[MDL_ST_45].tt_k;
    r->steps = n;
}

static void run_start(double starter_factor, double fuel_factor, bool igniters, double t_end,
                      start_res_t *r)
{
    run_start_at(0.08, starter_factor, fuel_factor, igniters, t_end, r);
}

/* Mach 0: no windmill, the start begins at rest */
static void test_start_from_rest(void **state)
{
    (void)state;
    start_res_t r;
    run_start_at(0.0, 0.0, 1.0, true, 60.0, &r);
    print_message(
        "start from rest, Mach 0 SLS: from N1 %.2f %% N2 %.2f %%, light-off %.2f s, idle at "
        "%.1f s, peak TGT %.0f K, budget hits %d of %ld steps\n",
        r.n1_0, r.n2_0, r.t_lit_s, r.t_idle_s, r.tgt_max_k, r.hits, r.steps);
    assert_true(r.n1_0 < 1.0 && r.n2_0 < 1.0);
    assert_true(r.t_idle_s >= 20.0 && r.t_idle_s <= 60.0);
    assert_true(r.tgt_max_k < TGT_START_LIMIT_K - 100.0);
    assert_true(r.hits < 30);
}

static void test_start_nominal(void **state)
{
    (void)state;
    start_res_t r;
    run_start(0.0, 1.0, true, 70.0, &r);
    print_message(
        "start Mach 0.08 SLS: light-off %.2f s, idle (N2 within 1 %%) at %.1f s, peak TGT "
        "%.0f K, N2 at 70 s %.1f %%, budget hits %d of %ld steps, allocations %ld\n",
        r.t_lit_s, r.t_idle_s, r.tgt_max_k, r.n2_end, r.hits, r.steps, r.allocs);
#if COUNT_ALLOCS
    assert_int_equal(r.allocs, 0); /* zero allocations per step, sub-idle too */
#endif
    assert_true(r.t_lit_s > 0.0 && r.t_lit_s < 10.0);
    assert_true(r.t_idle_s >= 20.0 && r.t_idle_s <= 60.0);
    assert_true(r.tgt_max_k < TGT_START_LIMIT_K - 100.0);
    assert_true(r.hits < 30);
}

static void test_start_no_igniters(void **state)
{
    (void)state;
    start_res_t r;
    run_start(0.0, 1.0, false, 40.0, &r);
    print_message("start without igniters: lit %d, N2 at 40 s %.1f %% (starter only), TGT %.0f K\n",
                  r.t_lit_s > 0.0, r.n2_end, r.tgt_max_k);
    assert_true(r.t_lit_s < 0.0);
    assert_true(r.n2_end < 45.0);     /* the starter alone stops short of idle */
    assert_true(r.tgt_max_k < 350.0); /* no combustion: the fuel passes unburnt */
}

static void test_start_hung(void **state)
{
    (void)state;
    start_res_t r;
    run_start(0.2, 1.0, true, 120.0, &r);
    print_message(
        "hung start (starter torque x0.2): light-off %.1f s, N2 at 60 / 120 s %.1f / %.1f "
        "%%, TGT at 60 / 120 s %.0f / %.0f K, idle reached %d\n",
        r.t_lit_s, r.n2_mid, r.n2_end, r.tgt_mid_k, r.tgt_end_k, r.t_idle_s > 0.0);
    assert_true(r.t_lit_s > 0.0);
    assert_true(r.t_idle_s < 0.0);                 /* no idle in 120 s */
    assert_true(r.n2_end < 55.0);                  /* hangs well below idle (63 %) */
    assert_true(fabs(r.n2_end - r.n2_mid) < 5.0);  /* stagnating */
    assert_true(r.tgt_end_k > r.tgt_mid_k + 10.0); /* turbine temperature rising */
}

static void test_start_hot(void **state)
{
    (void)state;
    start_res_t r;
    run_start(0.0, 2.0, true, 40.0, &r);
    print_message("hot start (start fuel x2): peak TGT %.0f K (limit %.0f K), idle at %.1f s\n",
                  r.tgt_max_k, TGT_START_LIMIT_K, r.t_idle_s);
    assert_true(r.tgt_max_k > TGT_START_LIMIT_K);
}

/* fuel cut from flight idle at 6 km: run-down towards the windmill point */
static void test_rundown_windmill(void **state)
{
    (void)state;
    static const double machs[] = {0.6, 0.9};
    for (int m = 0; m < 2; ++m) {
        mdl_engine_in_t in;
        mdl_engine_in_pla(&in, 6000.0, machs[m], g_data.sched.pla_idle_deg, 0.0);
        mdl_trans_in_t ti, wm;
        mdl_trans_out_t to, wo;
        mdl_solve_status_t st;
        assert_int_equal(
            mdl_engine_trans_init_windmill(&g_eng, 6000.0, machs[m], 0.0, DT, &wm, &wo, &st), 0);
        double n2_wm = wo.eng.n2_pct;
        assert_int_equal(mdl_engine_trans_init(&g_eng, &in, DT, &ti, &to, &st), 0);
        double n2_idle = to.eng.n2_pct, n2_20 = 0.0;
        ti.hp_shutoff_open = false;
        int hits = 0;
        for (int k = 1; k <= 70 * 60; ++k) {
            int rc = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
            assert_true(rc >= 0 && finite_out(&to));
            hits += rc;
            n2_20 = k == 70 * 20 ? to.eng.n2_pct : n2_20;
        }
        print_message(
            "6 km Mach %.1f: fuel cut at idle N2 %.1f %% -> %.1f %% (20 s) -> %.1f %% (60 "
            "s); steady windmill point %.1f %%; budget hits %d of 4200\n",
            machs[m], n2_idle, n2_20, to.eng.n2_pct, n2_wm, hits);
        assert_false(to.flame_on);
        assert_true(to.eng.n2_pct < n2_20 && n2_20 < n2_idle);
        assert_true(to.eng.n2_pct - n2_wm > -0.5 && to.eng.n2_pct - n2_wm < 5.0);
        assert_true(hits < 50);
    }
}

/* relight from the steady windmill point at 6 km Mach 0.6 and 0.9:
 * igniters and relight fuel, then the stand-in schedule (no starter) to the
 * flight idle */
static void test_windmill_relight(void **state)
{
    (void)state;
    static const double machs[] = {0.6, 0.9};
    for (int m = 0; m < 2; ++m) {
        mdl_engine_in_t in;
        mdl_engine_in_pla(&in, 6000.0, machs[m], g_data.sched.pla_idle_deg, 0.0);
        mdl_engine_out_t so;
        mdl_solve_status_t st;
        assert_int_equal(mdl_engine_solve_steady(&g_eng, &in, false, &so, &st), 0);
        mdl_trans_in_t ti;
        mdl_trans_out_t to;
        assert_int_equal(
            mdl_engine_trans_init_windmill(&g_eng, 6000.0, machs[m], 0.0, DT, &ti, &to, &st), 0);
        double n2_wm = to.eng.n2_pct;
        sim_start_sched_t s;
        sim_start_sched_init(&s, so.wf_kgps, so.n2_pct);
        s.starter_done = true; /* windmill relight: no starter, so the relight */
        s.wfp3_lo = s.wfp3_hi; /* schedule runs on the upper WF/P3 line throughout */
        s.fuel_n2_pct = 0.0;
        s.ign_off_n2_pct = 100.0;
        double t_lit = -1.0, t_idle = -1.0, tgt_max = 0.0;
        int hits = 0;
        for (int k = 1; k <= 70 * 60; ++k) {
            double t = k * DT;
            sim_start_sched_step(&s, t, &to, &ti);
            if (to.flame_on) {
                ti.igniters = false;
            }
            int rc = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
            assert_true(rc >= 0 && finite_out(&to));
            hits += rc;
            t_lit = t_lit < 0.0 && to.flame_on ? t : t_lit;
            t_idle = t_idle < 0.0 && to.eng.n2_pct >= so.n2_pct - 1.0 ? t : t_idle;
            tgt_max = to.eng.st[MDL_ST_45].tt_k > tgt_max ? to.eng.st[MDL_ST_45].tt_k : tgt_max;
        }
        print_message("windmill relight 6 km Mach %.1f: from N2 %.1f %%, light-off %.2f s, flight "
                      "idle (N2 %.1f %%) at %.1f s, peak TGT %.0f K, budget hits %d of 4200\n",
                      machs[m], n2_wm, t_lit, so.n2_pct, t_idle, tgt_max, hits);
        assert_true(t_lit > 0.0 && t_lit < 2.0);
        assert_true(t_idle > 0.0 && t_idle < 60.0);
        assert_true(to.flame_on);
        assert_true(tgt_max < TGT_START_LIMIT_K);
        assert_true(hits < 50);
    }
}

/* fuel cut at SLS Mach 0.08 idle: run-down towards rest (no windmill at
 * that ram pressure), converged all the way */
static void test_rundown_to_rest(void **state)
{
    (void)state;
    mdl_engine_in_t in;
    mdl_engine_in_pla(&in, 0.0, 0.08, g_data.sched.pla_idle_deg, 0.0);
    mdl_trans_in_t ti;
    mdl_trans_out_t to;
    mdl_solve_status_t st;
    assert_int_equal(mdl_engine_trans_init(&g_eng, &in, DT, &ti, &to, &st), 0);
    double n2_0 = to.eng.n2_pct, n2_10 = 0.0;
    ti.hp_shutoff_open = false;
    int hits = 0;
    long fb0 = g_eng.trans.stats.fallbacks;
    for (int k = 1; k <= 70 * 60; ++k) {
        int rc = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
        assert_true(rc >= 0 && finite_out(&to));
        hits += rc;
        if (k == 700) {
            n2_10 = to.eng.n2_pct;
        }
    }
    print_message(
        "run-down Mach 0.08 SLS: N2 %.1f -> %.1f %% (10 s) -> %.2f %% (60 s), N1 %.2f %%; "
        "budget hits %d of 4200, fallbacks %ld\n",
        n2_0, n2_10, to.eng.n2_pct, to.eng.n1_pct, hits, g_eng.trans.stats.fallbacks - fb0);
    assert_true(to.eng.n2_pct < 3.0);
    assert_true(n2_10 < 0.5 * n2_0);
    assert_true(hits < 200);
    assert_int_equal(g_eng.trans.stats.fallbacks - fb0, 0);
}

/* ground shut-down at Mach 0: fuel cut at idle, run-down into the rest
 * regime (spools stopped, no Newton solve, no budget hit), held there for
 * two minutes, then a normal start from rest reaches idle */
static void test_ground_shutdown_restart(void **state)
{
    (void)state;
    mdl_engine_in_t in;
    mdl_engine_in_pla(&in, 0.0, 0.0, g_data.sched.pla_idle_deg, 0.0);
    mdl_engine_out_t so;
    mdl_trans_in_t ti;
    mdl_trans_out_t to;
    mdl_solve_status_t st;
    assert_int_equal(mdl_engine_solve_steady(&g_eng, &in, false, &so, &st), 0);
    assert_int_equal(mdl_engine_trans_init(&g_eng, &in, DT, &ti, &to, &st), 0);
    ti.hp_shutoff_open = false;
    double t_rest = -1.0, n2_prev = to.eng.n2_pct;
    long hits_rundown = 0, hits_rest = 0;
    bool monotonic = true;
    for (int k = 1; k <= 70 * 200; ++k) {
        int rc = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
        assert_true(rc >= 0 && finite_out(&to));
        monotonic = monotonic && to.eng.n2_pct <= n2_prev + 1e-9;
        n2_prev = to.eng.n2_pct;
        if (t_rest < 0.0) {
            hits_rundown += rc;
            if (to.at_rest) {
                t_rest = k * DT;
            }
        } else {
            hits_rest += rc;
            assert_true(to.at_rest);
        }
    }
    print_message("ground shut-down Mach 0: at rest after %.1f s (run-down budget hits %ld), "
                  "held to 200 s: N1 %.3f %% N2 %.3f %% W2 %.4f kg/s FN %.2f N, budget hits "
                  "at rest %ld, metal (burner) %.0f K\n",
                  t_rest, hits_rundown, to.eng.n1_pct, to.eng.n2_pct, to.eng.st[MDL_ST_2].w_kgps,
                  to.eng.fn_n, hits_rest, to.t_metal_k[MDL_SOAK_BURNER]);
    assert_true(t_rest > 20.0 && t_rest < 120.0); /* a spool run-down takes a minute */
    assert_true(monotonic);
    assert_int_equal(hits_rest, 0);
    assert_true(to.eng.n1_pct == 0.0 && to.eng.n2_pct == 0.0);
    assert_true(fabs(to.eng.fn_n) < 1.0);
    assert_true(hits_rundown < 300);
    /* restart from rest */
    sim_start_sched_t s;
    sim_start_sched_init(&s, so.wf_kgps, so.n2_pct);
    double t_lit = -1.0, t_idle = -1.0;
    int hits = 0;
    for (int k = 1; k <= 70 * 60; ++k) {
        sim_start_sched_step(&s, k * DT, &to, &ti);
        int rc = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
        assert_true(rc >= 0 && finite_out(&to));
        hits += rc;
        t_lit = t_lit < 0.0 && to.flame_on ? k * DT : t_lit;
        t_idle = t_idle < 0.0 && to.eng.n2_pct >= so.n2_pct - 1.0 ? k * DT : t_idle;
    }
    print_message("restart from rest: light-off %.1f s, idle at %.1f s, budget hits %d\n", t_lit,
                  t_idle, hits);
    assert_false(to.at_rest);
    assert_true(t_lit > 0.0);
    assert_true(t_idle >= 20.0 && t_idle <= 60.0);
    assert_true(hits < 30);
}

/* the second engine (F404-class file: starter group, other transient groups
 * at their defaults) starts from its Mach 0.08 windmill with the stand-in
 * start logic and its own fuel-on speed and light-off fuel: data, not code */
static void test_second_engine_start(void **state)
{
    (void)state;
    static mdl_engine_data_t d;
    static mdl_engine_t e;
    assert_int_equal(engine_fixture_open("data/engines/f404_class.cfg", &d, &e), 0);
    mdl_engine_in_t in;
    mdl_engine_in_pla(&in, 0.0, 0.08, d.sched.pla_idle_deg, 0.0);
    mdl_engine_out_t so;
    mdl_trans_in_t ti;
    mdl_trans_out_t to;
    mdl_solve_status_t st;
    assert_int_equal(mdl_engine_solve_steady(&e, &in, false, &so, &st), 0);
    assert_int_equal(mdl_engine_trans_init_windmill(&e, 0.0, 0.08, 0.0, DT, &ti, &to, &st), 0);
    double n2_wm = to.eng.n2_pct, t_lit = -1.0, t_idle = -1.0, tgt_max = 0.0;
    sim_start_sched_t s;
    sim_start_sched_init(&s, so.wf_kgps, so.n2_pct);
    /* its own start schedule: fuel on at 22 % N2 with 0.015 kg/s light-off fuel
     * (the EJ200-class 15 % / 0.02 kg/s over-temperatures this smaller core:
     * 1173 K at light-off) */
    s.fuel_n2_pct = 22.0;
    s.wf_lightoff_kgps = 0.015;
    int hits = 0;
    for (int k = 1; k <= 70 * 60; ++k) {
        sim_start_sched_step(&s, k * DT, &to, &ti);
        int rc = mdl_engine_trans_step(&e, &ti, DT, &to, &st);
        assert_true(rc >= 0 && finite_out(&to));
        hits += rc;
        t_lit = t_lit < 0.0 && to.flame_on ? k * DT : t_lit;
        t_idle = t_idle < 0.0 && to.eng.n2_pct >= so.n2_pct - 1.0 ? k * DT : t_idle;
        tgt_max = to.eng.st[MDL_ST_45].tt_k > tgt_max ? to.eng.st[MDL_ST_45].tt_k : tgt_max;
    }
    print_message("%s start, Mach 0.08 SLS windmill (N2 %.2f %%): light-off %.1f s, idle "
                  "(N2 %.1f %%) at %.1f s, peak TGT %.0f K, budget hits %d of 4200\n",
                  d.name, n2_wm, t_lit, so.n2_pct, t_idle, tgt_max, hits);
    assert_true(t_lit > 0.0 && t_lit < 10.0);
    assert_true(t_idle > 5.0 && t_idle <= 60.0);
    assert_true(tgt_max < TGT_START_LIMIT_K);
    assert_true(fabs(to.eng.n2_pct - so.n2_pct) < 1.0);
    assert_true(hits < 30);
    mdl_engine_free(&e);
}

/* xorshift64* */
static double urand(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

/* seeded random sub-idle sequences: windmill points over alt 0-10 km, Mach
 * 0.08-1.0, then random segments of 1-6 s with random starter, igniters,
 * shut-off and fuel (0..0.25 kg/s, rate-limited): no NaN, speeds in range,
 * the budget-hit fraction reported */
static void test_random_subidle(void **state)
{
    (void)state;
    uint64_t seed = 0x5eed5ULL;
    long steps = 0, hits = 0, bad = 0, fb = 0, lit_steps = 0;
    int n_seq = SAN_STEPS_DIV > 1 ? 4 : 12;
    for (int q = 0; q < n_seq; ++q) {
        double alt = 10000.0 * urand(&seed), mach = 0.08 + 0.92 * urand(&seed);
        mdl_trans_in_t ti;
        mdl_trans_out_t to;
        mdl_solve_status_t st;
        if (mdl_engine_trans_init_windmill(&g_eng, alt, mach, 0.0, DT, &ti, &to, &st) != 0) {
            print_message("random: windmill init alt %.0f Mach %.2f: %s\n", alt, mach, st.message);
            fail();
        }
        long fb0 = g_eng.trans.stats.fallbacks;
        double wf_target = 0.0, t_seg = 0.0;
        for (int k = 0; k < 70 * 60; ++k) {
            if (t_seg <= 0.0) {
                t_seg = 1.0 + 5.0 * urand(&seed);
                ti.starter_cmd = urand(&seed) < 0.4 ? 1.0 : 0.0;
                ti.igniters = urand(&seed) < 0.5;
                ti.hp_shutoff_open = urand(&seed) < 0.8;
                wf_target = urand(&seed) < 0.3 ? 0.0 : 0.25 * urand(&seed);
            }
            t_seg -= DT;
            double dwf = wf_target - ti.wf_kgps, lim = 0.05 * DT; /* 0.05 kg/s per s */
            ti.wf_kgps += dwf > lim ? lim : (dwf < -lim ? -lim : dwf);
            int rc = mdl_engine_trans_step(&g_eng, &ti, DT, &to, &st);
            ++steps;
            hits += rc == 1;
            lit_steps += to.flame_on;
            if (rc < 0 || !finite_out(&to) || to.eng.n2_pct < 0.0 || to.eng.n2_pct > 130.0 ||
                to.eng.n1_pct < 0.0 || to.eng.n1_pct > 130.0) {
                ++bad;
            }
        }
        fb += g_eng.trans.stats.fallbacks - fb0;
    }
    print_message("random sub-idle: %ld steps in %d sequences, %ld bad, budget hit in %ld (%.2f "
                  "%%), %ld held steps (fallbacks), burner lit in %.0f %% of the steps\n",
                  steps, n_seq, bad, hits, 100.0 * (double)hits / (double)steps, fb,
                  100.0 * (double)lit_steps / (double)steps);
    assert_int_equal(bad, 0);
    assert_true((double)hits / (double)steps < 0.02);
    assert_true(fb <= steps / 1000); /* held (non-recovered) steps stay rare */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_windmill_vs_mach),    cmocka_unit_test(test_start_nominal),
        cmocka_unit_test(test_start_from_rest),     cmocka_unit_test(test_start_no_igniters),
        cmocka_unit_test(test_start_hung),          cmocka_unit_test(test_start_hot),
        cmocka_unit_test(test_rundown_windmill),    cmocka_unit_test(test_windmill_relight),
        cmocka_unit_test(test_rundown_to_rest),     cmocka_unit_test(test_ground_shutdown_restart),
        cmocka_unit_test(test_second_engine_start), cmocka_unit_test(test_random_subidle),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
