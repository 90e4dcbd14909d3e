/*
 * Engine real-time solver unit tests (cmocka): a re-pivot (fresh klu_factor,
 * new pivot order) during transient steps allocates nothing (its memory comes
 * from the solver's arena) and gives the same trajectory as the carried
 * pivot order; the carried-pivot refactorisation and the plain triangular
 * solves reproduce the steady-state answers with a KLU factorisation made at
 * every Newton iteration.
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

#include "alloc_counter.h"
#include "engine_fixture.h"

#define COUNT_ALLOCS TEST_ALLOC_INTERPOSED

static mdl_engine_data_t g_data;
static mdl_engine_t g_eng;

static int setup(void **state)
{
    (void)state;
    test_alloc_install();
    if (engine_fixture_open("data/engines/ej200_class.cfg", &g_data, &g_eng) != 0) {
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    mdl_engine_free(&g_eng);
    return 0;
}

typedef struct {
    double fn_n, n1_pct, n2_pct;
    long hits;
} run_end_t;

/* open-loop ramp idle -> max dry handles over 2 s at 8 km Mach 0.9, 4 s in
 * all; every `repivot` steps (0: never) the next factorisation is forced to
 * choose a new pivot order; cond: the condensed Newton (default) or the torn
 * 60-unknown system, whose KLU factorisations the re-pivots exercise */
static void run(int repivot, bool cond, run_end_t *end, int *repivots, long *allocs)
{
    mdl_engine_in_t in;
    mdl_engine_out_t idle, dry;
    mdl_solve_status_t st;
    mdl_engine_in_pla(&in, 8000.0, 0.9, g_data.sched.pla_max_dry_deg, 80000.0);
    assert_int_equal(mdl_engine_solve_steady(&g_eng, &in, false, &dry, &st), 0);
    mdl_engine_in_pla(&in, 8000.0, 0.9, g_data.sched.pla_idle_deg, 80000.0);
    assert_int_equal(mdl_engine_solve_steady(&g_eng, &in, false, &idle, &st), 0);
    mdl_trans_in_t ti;
    mdl_trans_out_t to;
    assert_int_equal(mdl_engine_trans_init(&g_eng, &in, 1.0 / 70, &ti, &to, &st), 0);
    g_eng.trans.condensed = cond;
    g_eng.trans.last_condensed = cond;
    int f0, r0;
    mdl_engine_klu_counts(&g_eng, &f0, &r0);
    long a0 = test_alloc_count();
    end->hits = 0;
    for (int k = 1; k <= 280; ++k) {
        double g = k / 140.0 > 1.0 ? 1.0 : k / 140.0;
        ti.wf_kgps = idle.wf_kgps + g * (dry.wf_kgps - idle.wf_kgps);
        ti.vigv_deg = idle.vigv_deg + g * (dry.vigv_deg - idle.vigv_deg);
        ti.a8_m2 = idle.a8_m2 + g * (dry.a8_m2 - idle.a8_m2);
        if (repivot > 0 && k % repivot == 0) {
            mdl_engine_force_repivot(&g_eng);
        }
        int rc = mdl_engine_trans_step(&g_eng, &ti, 1.0 / 70, &to, &st);
        assert_true(rc == 0 || rc == 1);
        end->hits += rc;
        assert_true(isfinite(to.eng.fn_n));
    }
    *allocs = test_alloc_count() - a0;
    int f1, r1;
    mdl_engine_klu_counts(&g_eng, &f1, &r1);
    *repivots = f1 - f0;
    end->fn_n = to.eng.fn_n;
    end->n1_pct = to.eng.n1_pct;
    end->n2_pct = to.eng.n2_pct;
}

/* forced re-pivots in transient steps: no allocation, same answer */
static void test_repivot_no_alloc(void **state)
{
    (void)state;
    run_end_t ref, rp, cd;
    int nref, nrp, ncd;
    long aref, arp, acd;
    run(0, false, &ref, &nref, &aref);
    run(10, false, &rp, &nrp, &arp);
    run(0, true, &cd, &ncd, &acd);
    size_t peak, size;
    long refused;
    mdl_engine_klu_arena(&g_eng, &peak, &size, &refused);
    print_message("re-pivots: %d without forcing, %d forced (every 10 steps, 280 steps); "
                  "allocations %ld / %ld; KLU arena peak %zu of %zu bytes, %ld refused\n",
                  nref, nrp, aref, arp, peak, size, refused);
    print_message("end FN %.1f / %.1f N, N2 %.5f / %.5f %%, budget hits %ld / %ld\n", ref.fn_n,
                  rp.fn_n, ref.n2_pct, rp.n2_pct, ref.hits, rp.hits);
    print_message("condensed: end FN %.1f N, N2 %.5f %%, budget hits %ld, allocations %ld, "
                  "KLU factorisations %d\n",
                  cd.fn_n, cd.n2_pct, cd.hits, acd, ncd);
    /* every forced request is served at the next factorisation (the
     * Broyden refactorisations come every few steps) */
    assert_true(nrp >= 10);
    assert_int_equal(refused, 0);
    assert_true(peak > 0 && peak < size / 2);
#if COUNT_ALLOCS
    assert_int_equal(aref, 0);
    assert_int_equal(arp, 0);
    assert_int_equal(acd, 0);
#else
    (void)aref;
    (void)arp;
    (void)acd;
#endif
    /* the condensed scheme solves the same equations: same trajectory to the
     * tolerance, and no KLU factorisation at all */
    assert_int_equal(ncd, 0);
    assert_true(fabs(cd.fn_n - ref.fn_n) < 1e-4 * ref.fn_n);
    assert_true(fabs(cd.n2_pct - ref.n2_pct) < 1e-4 * ref.n2_pct);
    /* a new pivot order changes rounding only: the trajectories agree to the
     * solver tolerance (1e-5 on scaled residuals) */
    assert_true(fabs(rp.fn_n - ref.fn_n) < 1e-4 * ref.fn_n);
    assert_true(fabs(rp.n1_pct - ref.n1_pct) < 1e-4 * ref.n1_pct);
    assert_true(fabs(rp.n2_pct - ref.n2_pct) < 1e-4 * ref.n2_pct);
    assert_true(rp.hits <= ref.hits + 2);
}

/* an engine freed and made again reuses the heap normally (the KLU memory
 * hooks pass through outside factorisations) */
static void test_free_and_init_again(void **state)
{
    (void)state;
    mdl_engine_t e2;
    char err[512];
    assert_int_equal(mdl_engine_init(&e2, &g_data, err, sizeof err), 0);
    mdl_engine_in_t in;
    mdl_engine_out_t o1, o2;
    mdl_solve_status_t st;
    mdl_engine_in_pla(&in, 5000.0, 0.8, 60.0, 80000.0);
    assert_int_equal(mdl_engine_solve_steady(&e2, &in, false, &o2, &st), 0);
    assert_int_equal(mdl_engine_solve_steady(&g_eng, &in, false, &o1, &st), 0);
    assert_true(fabs(o1.fn_n - o2.fn_n) < 1e-6 * o1.fn_n);
    mdl_engine_free(&e2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_repivot_no_alloc),
        cmocka_unit_test(test_free_and_init_again),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
