/* Benchmark: one 140 Hz minor frame of the full actuator and sensor set of
 * one engine (MFMU, ABFCU with 2 zones, VACU, NACU, 20 sensor lanes), with
 * proportional position laws moving every valve so that no path is idle.
 *   bench_act time        median ns per frame (batches of 140 frames)
 *   bench_act count N     run N frames and exit (for callgrind) */
#include "mdl_abfcu.h"
#include "mdl_mfmu.h"
#include "mdl_nacu.h"
#include "mdl_sens.h"
#include "mdl_vacu.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct {
    mdl_mfmu_params_t mp;
    mdl_abfcu_params_t ap;
    mdl_vacu_params_t vp;
    mdl_nacu_params_t np;
    mdl_sens_params_t sp;
    mdl_mfmu_state_t ms;
    mdl_abfcu_state_t as;
    mdl_vacu_state_t vs;
    mdl_nacu_state_t ns;
    mdl_sens_state_t ss;
    mdl_mfmu_out_t mo;
    mdl_abfcu_out_t ao;
    mdl_vacu_out_t vo;
    mdl_nacu_out_t no;
    mdl_sens_out_t so;
    long k;
} engine_t;

static engine_t eng;
static volatile double sink;

static int setup(engine_t *e)
{
    mdl_mfmu_params_default(&e->mp);
    mdl_abfcu_params_default(&e->ap);
    mdl_vacu_params_default(&e->vp);
    mdl_nacu_params_default(&e->np);
    mdl_sens_params_default(&e->sp);
    if (mdl_mfmu_init(&e->ms, &e->mp, 0.01) || mdl_abfcu_init(&e->as, &e->ap) ||
        mdl_vacu_init(&e->vs, &e->vp, 0.03) || mdl_nacu_init(&e->ns, &e->np, 0.05) ||
        mdl_sens_init(&e->ss, &e->sp, 12345u)) {
        return -1;
    }
    e->k = 0;
    return 0;
}

static double lim(double v)
{
    return v < -10.0 ? -10.0 : (v > 10.0 ? 10.0 : v);
}

static int frame(engine_t *e)
{
    const double dt = 1.0 / MDL_ACT_FRAME_HZ;
    double t = (double)e->k * dt;
    double w = sin(2.0 * M_PI * 0.5 * t); /* slow demand sweep */
    mdl_mfmu_in_t mi = {.i_mmv_ma = lim(6000.0 * (0.010 + 0.005 * w - e->ms.mmv.x_m)),
                        .hpsov_open = 1,
                        .n2_rpm = 15000.0 + 1000.0 * w,
                        .p_lp_pa = 0.2e6,
                        .p_comb_pa = 2.0e6};
    mdl_abfcu_in_t ai = {.pump_on = 1,
                         .sov_open = 1,
                         .n2_rpm = mi.n2_rpm,
                         .p_supply_pa = 7.1e6,
                         .p_return_pa = 0.1e6,
                         .p_jp_pa = 0.35e6};
    for (int z = 0; z < MDL_ABFCU_NZONE; z++) {
        ai.i_ma[z] = lim(8000.0 * (0.0125 + 0.005 * w - e->as.valve[z].x_m));
    }
    mdl_vacu_in_t vi = {.i_ma = lim(1000.0 * (0.03 + 0.01 * w - e->vs.ram.x_m)),
                        .p_supply_pa = 7.1e6,
                        .p_return_pa = 0.1e6};
    mdl_nacu_in_t ni = {.i_ma = lim(1000.0 * (0.05 + 0.02 * w - e->ns.ram.x_m)),
                        .p_supply_pa = 7.1e6,
                        .p_return_pa = 0.1e6,
                        .p_jp_pa = 0.3e6,
                        .p_amb_pa = 0.1e6};
    int r = mdl_mfmu_step(&e->ms, &e->mp, &mi, &e->mo, dt);
    r |= mdl_abfcu_step(&e->as, &e->ap, &ai, &e->ao, dt);
    r |= mdl_vacu_step(&e->vs, &e->vp, &vi, &e->vo, dt);
    r |= mdl_nacu_step(&e->ns, &e->np, &ni, &e->no, dt);
    mdl_sens_in_t si = {.n1_rpm = 9000.0 + 500.0 * w,
                        .n2_rpm = mi.n2_rpm,
                        .t1_k = 288.15,
                        .p1_pa = 101325.0,
                        .p3_pa = 2.0e6,
                        .pjp_pa = 0.3e6,
                        .tbt_k = 1200.0 + 50.0 * w,
                        .p_fuel_pa = e->mo.p_hp_pa,
                        .p_oil_pa = 0.4e6,
                        .t_oil_k = 360.0,
                        .vib_mmps = 5.0,
                        .rh_flame_frac = 0.8,
                        .lvdt_mmv_frac = e->mo.x_mmv_frac,
                        .lvdt_rh_frac = {e->ao.x_frac[0], e->ao.x_frac[1]},
                        .lvdt_vigv_frac = e->vo.lvdt_frac,
                        .lvdt_noz_frac = e->no.lvdt_frac};
    r |= mdl_sens_step(&e->ss, &e->sp, &si, &e->so, dt);
    e->k++;
    return r;
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    if (setup(&eng)) {
        fprintf(stderr, "bench_act: init failed\n");
        return 1;
    }
    if (argc == 3 && strcmp(argv[1], "count") == 0) {
        long n = strtol(argv[2], NULL, 10);
        for (long i = 0; i < n; i++) {
            if (frame(&eng)) {
                return 1;
            }
        }
        sink = eng.mo.wf_engine_kgps + eng.so.reading[0];
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "time") == 0) {
        enum { BATCHES = 301, PER = 140 };
        static double per[BATCHES];
        for (int i = 0; i < 1400; i++) { /* warm-up */
            frame(&eng);
        }
        for (int b = 0; b < BATCHES; b++) {
            double t0 = now_ns();
            for (int i = 0; i < PER; i++) {
                if (frame(&eng)) {
                    return 1;
                }
            }
            per[b] = (now_ns() - t0) / PER;
        }
        qsort(per, BATCHES, sizeof per[0], cmpd);
        printf("median_ns %.1f p10_ns %.1f p90_ns %.1f max_batch_ns %.1f\n", per[BATCHES / 2],
               per[BATCHES / 10], per[BATCHES * 9 / 10], per[BATCHES - 1]);
        sink = eng.mo.wf_engine_kgps;
        return 0;
    }
    fprintf(stderr, "usage: %s time | count N\n", argv[0]);
    return 2;
}
