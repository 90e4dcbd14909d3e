/*
 * Engine steady-state benchmark: warm points (from the neighbouring
 * converged point) and cold points (from the guess table); median wall time
 * per point and per full engine pass.  Prints a Markdown section.
 *   bench_engine [warm|cold|pass N]   (single mode: for callgrind, region
 *   function bench_region is toggled by tests/unit/engine/bench_engine.sh)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mdl_engine.h"
#include "mdl_engine_data.h"
#include "mdl_engine_int.h"

static mdl_engine_data_t g_d;
static mdl_engine_t g_e;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void point_in(int k, bool warm, mdl_engine_in_t *in)
{
    memset(in, 0, sizeof *in);
    in->mode = MDL_MODE_PLA;
    in->pw_offtake_w = g_d.pw_offtake_des_w;
    if (warm) { /* a slow throttle movement at 5 km, Mach 0.8, on the N1 demand law */
        in->alt_m = 5000.0;
        in->mach = 0.8;
        in->pla_deg = 45.0 + 0.3 * (double)(k % 100);
    } else { /* scattered points */
        in->alt_m = 1500.0 * (double)(k % 9);
        in->mach = 0.1 * (double)((k * 7) % 12);
        in->pla_deg = 25.0 + (double)((k * 13) % 50);
    }
}

static int stats_iter, stats_passes, stats_fail;

/* the measured region (callgrind toggles on this function) */
__attribute__((noinline)) void bench_region(int mode, int n, double *t);
__attribute__((noinline)) void bench_region(int mode, int n, double *t)
{
    mdl_engine_out_t o;
    mdl_solve_status_t st;
    mdl_engine_in_t in;
    double x[MDL_NX_MAX], r[MDL_NX_MAX];
    if (mode == 2) {
        mdl_engine_last_x(&g_e, x);
    }
    for (int k = 0; k < n; ++k) {
        double t0 = now_s();
        if (mode == 2) {
            mdl_solver_residual(&g_e, x, r);
        } else {
            point_in(k, mode == 0, &in);
            if (mdl_engine_solve_steady(&g_e, &in, mode == 0, &o, &st) != 0) {
                stats_fail++;
            }
            stats_iter += st.iterations;
            stats_passes += st.passes;
        }
        if (t) {
            t[k] = now_s() - t0;
        }
    }
}

int main(int argc, char **argv)
{
    const char *root = getenv("PSSM_ROOT");
    char p[600], err[512];
    snprintf(p, sizeof p, "%s/data/engines/ej200_class.cfg", root ? root : ".");
    if (mdl_engine_data_load(p, &g_d, err, sizeof err) != 0 ||
        mdl_engine_init(&g_e, &g_d, err, sizeof err) != 0) {
        fprintf(stderr, "bench_engine: %s\n", err);
        return 1;
    }
    mdl_engine_in_t in;
    mdl_engine_out_t o;
    mdl_solve_status_t st;
    point_in(0, true, &in);
    mdl_engine_solve_steady(&g_e, &in, false, &o, &st);
    if (argc == 3) { /* single region for callgrind */
        int mode = strcmp(argv[1], "warm") == 0 ? 0 : (strcmp(argv[1], "cold") == 0 ? 1 : 2);
        bench_region(mode, atoi(argv[2]), NULL);
        printf("iterations %d passes %d failures %d\n", stats_iter, stats_passes, stats_fail);
        return 0;
    }
    enum { N = 300 };
    static double t[N];
    const char *names[3] = {"warm point (from neighbour)", "cold point (guess table)",
                            "full engine pass (all blocks)"};
    printf("## Engine model, steady state (model/engine)\n\n");
    printf("| case | median wall time | p90 | mean iterations | mean passes | failures |\n");
    printf("| --- | --- | --- | --- | --- | --- |\n");
    for (int mode = 0; mode < 3; ++mode) {
        int n = mode == 2 ? N : N / 2;
        stats_iter = stats_passes = stats_fail = 0;
        bench_region(mode, n, t);
        qsort(t, (size_t)n, sizeof t[0], cmp);
        if (mode < 2) {
            printf("| %s | %.1f us | %.1f us | %.2f | %.1f | %d |\n", names[mode], 1e6 * t[n / 2],
                   1e6 * t[(9 * n) / 10], (double)stats_iter / n, (double)stats_passes / n,
                   stats_fail);
        } else {
            printf("| %s | %.2f us | %.2f us | - | 1 | - |\n", names[mode], 1e6 * t[n / 2],
                   1e6 * t[(9 * n) / 10]);
        }
    }
    int nv, nt;
    nv = mdl_engine_guess_table_valid(&g_e, &nt);
    printf(
        "\nGuess table: %d of %d cells converged at init. Goals: warm <= 200 us, cold <= 2 ms.\n",
        nv, nt);
    mdl_engine_free(&g_e);
    return 0;
}
