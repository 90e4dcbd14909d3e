/*
 * pssm_deck: steady-state customer-deck tool for the PSSM engine model.
 *
 *   pssm_deck [-e ENGINE.cfg] design [--json]
 *   pssm_deck [-e ENGINE.cfg] point --alt M --mach M [--disa K]
 *             (--pla DEG | --wf KGPS [--wfr KGPS] [--vigv DEG] [--a8 M2]) [--pw W] [--json]
 *   pssm_deck [-e ENGINE.cfg] sweep -o OUTDIR [-j JOBS] (CSV + gnuplot PNGs; JOBS
 *             processes, default one per online core)
 *   pssm_deck [-e ENGINE.cfg] trim --alt M --mach M [--disa K] --pla DEG [--pw W] [--json]
 *   pssm_deck [-e ENGINE.cfg] trim-thrust --alt M --mach M [--disa K] --fn N
 *             [--range dry|reheat|auto] [--pw W] [--json]
 *             (exit 0 reached, 3 not reachable: the nearest PLA is printed)
 *
 * JSON keys (SI units) are documented in docs/engine.md.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "mdl_engine.h"
#include "mdl_engine_data.h"
#include "mdl_subsys.h"
#include "rig_trim.h"
#include "sim_guess.h"
#include "sim_out.h"

#define TOOL "pssm_deck"

static const char *lim_name(mdl_limiter_t l)
{
    switch (l) {
    case MDL_LIM_N1DEM:
        return "n1_demand";
    case MDL_LIM_N1MAX:
        return "n1_max";
    case MDL_LIM_N2MAX:
        return "n2_max";
    case MDL_LIM_TBT:
        return "tbt_max";
    case MDL_LIM_P3:
        return "p3_max";
    case MDL_LIM_IDLE:
        return "idle_n2_min";
    case MDL_LIM_WFP3MIN:
        return "wfp3_min";
    case MDL_LIM_WFMAX:
        return "wf_max";
    case MDL_LIM_NONE:
    default:
        return "open_loop";
    }
}

/* The simplified steady-state models of the oil system, hydraulic supply and
 * vibration at the solved point (model/sub, docs/subsystems.md): speeds
 * scaled to the engine's 100 % speeds, fuel and nacelle air at the free-stream
 * total temperature, gearbox power = the offtake (+ the hydraulic pump),
 * quiescent hydraulic demand 5 l/min. */
typedef struct {
    mdl_subsys_out_t o;
    int rc;
} deck_subsys_t;

static void subsys_steady(const mdl_engine_t *e, const mdl_engine_out_t *o, deck_subsys_t *r)
{
    mdl_subsys_params_t p;
    mdl_subsys_params_default(&p, e->data.n1_ref_rpm, e->data.n2_ref_rpm);
    const double t0 = o->st[MDL_ST_0].tt_k;
    const mdl_subsys_in_t in = {.n1_rpm = o->n1_rpm,
                                .n2_rpm = o->n2_rpm,
                                .p3_pa = o->p3_pa,
                                .t3_k = o->t3_k,
                                .wf_kgps = o->wf_kgps,
                                .wf_rh_kgps = o->wfr_kgps,
                                .t_fuel_k = t0,
                                .t_amb_k = t0,
                                .p_gbx_w = o->pw_offtake_w,
                                .q_hyd_demand_m3ps = 5.0e-3 / 60.0};
    memset(r, 0, sizeof *r);
    r->rc = mdl_subsys_steady(&p, &in, &r->o);
}

static void print_table(const mdl_engine_t *e, const mdl_engine_in_t *in, const mdl_engine_out_t *o,
                        const mdl_solve_status_t *st)
{
    printf("engine %s   alt %.0f m  Mach %.3f  dISA %+.1f K   %s", e->data.name, in->alt_m,
           in->mach, in->disa_k, in->mode == MDL_MODE_PLA ? "PLA" : "handles");
    if (in->mode == MDL_MODE_PLA) {
        printf(" %.1f deg (active: %s)", in->pla_deg, lim_name(o->limiter));
    }
    printf("\nconverged %s in %d iterations, %d Jacobians, max residual %.2e (%s)\n",
           st->converged ? "yes" : "NO", st->iterations, st->jac_refreshes, st->max_resid,
           st->worst_name);
    printf("\n station     W kg/s      Tt K       Pt kPa      FAR\n");
    for (int i = 0; i < MDL_ST_COUNT; ++i) {
        const mdl_station_t *s = &o->st[i];
        printf(" %-6s %10.3f %10.2f %11.3f %9.5f\n", mdl_station_names[i], s->w_kgps, s->tt_k,
               s->pt_pa / 1000.0, s->far);
    }
    printf("\n N1 %.0f rpm %.2f %% (corr %.2f %%)   N2 %.0f rpm %.2f %% (corr %.2f %%)\n",
           o->n1_rpm, o->n1_pct, o->n1c_pct, o->n2_rpm, o->n2_pct, o->n2c_pct);
    printf(" fan: R-line %.3f Nc(map) %.3f PR %.3f (core %.3f) eff %.4f (core %.4f) SM %.1f %% "
           "Wc %.2f kg/s VIGV %.1f deg\n",
           o->fan_rline, o->fan_nc_map, o->fan_pr, o->fan_pr_core, o->fan_eff, o->fan_eff_core,
           o->fan_sm_pct, o->fan_wc_kgps, o->vigv_deg);
    printf(" HPC: R-line %.3f Nc(map) %.3f PR %.3f eff %.4f SM %.1f %% Wc %.2f kg/s\n",
           o->hpc_rline, o->hpc_nc_map, o->hpc_pr, o->hpc_eff, o->hpc_sm_pct, o->hpc_wc_kgps);
    printf(" HPT: PR %.3f eff %.4f Np(map) %.1f   LPT: PR %.3f eff %.4f Np(map) %.1f\n", o->hpt_pr,
           o->hpt_eff, o->hpt_np_map, o->lpt_pr, o->lpt_eff, o->lpt_np_map);
    printf(" BPR %.4f  OPR %.3f  T3 %.1f K  P3 %.1f kPa  T41 %.1f K  TBT %.1f K\n", o->bpr, o->opr,
           o->t3_k, o->p3_pa / 1000.0, o->t41_k, o->tbt_k);
    printf(" burner eta %.4f  reheat eta %.3f  A8 %.4f m2  A9 %.4f m2  NPR %.3f %s\n",
           o->eta_burner, o->eta_rh, o->a8_m2, o->a9_m2, o->nozzle_npr,
           o->nozzle_choked ? "choked" : "unchoked");
    printf(" WF %.4f kg/s  WFR %.4f kg/s  total %.4f kg/s\n", o->wf_kgps, o->wfr_kgps,
           o->wf_total_kgps);
    printf(" FG %.3f kN  ram drag %.3f kN  afterbody %.3f kN  FN %.3f kN  SFC %.3f g/(kN s)\n",
           o->fg_n / 1e3, o->ram_drag_n / 1e3, o->afterbody_drag_n / 1e3, o->fn_n / 1e3,
           o->sfc_gpkns);
    deck_subsys_t sub;
    subsys_steady(e, o, &sub);
    if (sub.rc == 0) {
        printf(
            " oil %.1f kPa %.1f K (filter dp %.1f kPa)  hydraulic %.2f MPa  vibration %.2f mm/s\n",
            sub.o.oil.p_oil_pa / 1e3, sub.o.oil.t_oil_k, sub.o.oil.filter_dp_pa / 1e3,
            sub.o.hyd.p_hyd_pa / 1e6, sub.o.vib.vib_mmps);
    }
    if (!st->converged) {
        printf(" NOT CONVERGED: %s\n", st->message);
    }
}

/* JSON number, or null when not finite (JSON has no NaN) */
static void jnum(const char *k, double v)
{
    if (isfinite(v)) {
        printf("\"%s\":%.9g,", k, v);
    } else {
        printf("\"%s\":null,", k);
    }
}

static void print_json(const mdl_engine_t *e, const mdl_engine_in_t *in, const mdl_engine_out_t *o,
                       const mdl_solve_status_t *st)
{
    printf("{\"engine\":\"%s\",\"alt_m\":%.6g,\"mach\":%.6g,\"disa_k\":%.6g,", e->data.name,
           in->alt_m, in->mach, in->disa_k);
    printf("\"mode\":\"%s\",\"pla_deg\":%.6g,\"limiter\":\"%s\",",
           in->mode == MDL_MODE_PLA ? "pla" : "handles", in->pla_deg, lim_name(o->limiter));
    printf("\"converged\":%s,\"iterations\":%d,\"max_residual\":%.3e,\"worst_residual\":\"%s\",",
           st->converged ? "true" : "false", st->iterations, st->max_resid, st->worst_name);
    printf("\"stations\":{");
    for (int i = 0; i < MDL_ST_COUNT; ++i) {
        const mdl_station_t *s = &o->st[i];
        printf("%s\"%s\":{\"w_kgps\":%.9g,\"tt_k\":%.9g,\"pt_pa\":%.9g,\"far\":%.9g}", i ? "," : "",
               mdl_station_names[i], s->w_kgps, s->tt_k, s->pt_pa, s->far);
    }
    printf("},");
#define J(k, v) jnum(k, (double)(v))
    J("n1_rpm", o->n1_rpm);
    J("n2_rpm", o->n2_rpm);
    J("n1_pct", o->n1_pct);
    J("n2_pct", o->n2_pct);
    J("n1c_pct", o->n1c_pct);
    J("n2c_pct", o->n2c_pct);
    J("fan_rline", o->fan_rline);
    J("fan_nc_map", o->fan_nc_map);
    J("fan_pr", o->fan_pr);
    J("fan_pr_core", o->fan_pr_core);
    J("fan_eff", o->fan_eff);
    J("fan_eff_core", o->fan_eff_core);
    J("fan_sm_pct", o->fan_sm_pct);
    J("fan_wc_kgps", o->fan_wc_kgps);
    J("hpc_rline", o->hpc_rline);
    J("hpc_nc_map", o->hpc_nc_map);
    J("hpc_pr", o->hpc_pr);
    J("hpc_eff", o->hpc_eff);
    J("hpc_sm_pct", o->hpc_sm_pct);
    J("hpc_wc_kgps", o->hpc_wc_kgps);
    J("hpt_pr", o->hpt_pr);
    J("hpt_eff", o->hpt_eff);
    J("lpt_pr", o->lpt_pr);
    J("lpt_eff", o->lpt_eff);
    J("bpr", o->bpr);
    J("opr", o->opr);
    J("vigv_deg", o->vigv_deg);
    J("a8_m2", o->a8_m2);
    J("a9_m2", o->a9_m2);
    J("fg_n", o->fg_n);
    J("ram_drag_n", o->ram_drag_n);
    J("afterbody_drag_n", o->afterbody_drag_n);
    J("fn_n", o->fn_n);
    J("wf_kgps", o->wf_kgps);
    J("wfr_kgps", o->wfr_kgps);
    J("wf_total_kgps", o->wf_total_kgps);
    J("sfc_kg_per_ns", o->sfc_gpkns * 1e-6);
    J("tbt_k", o->tbt_k);
    J("t41_k", o->t41_k);
    J("t3_k", o->t3_k);
    J("p3_pa", o->p3_pa);
    J("pw_offtake_w", o->pw_offtake_w);
    J("pw_fan_w", o->pw_fan_w);
    J("pw_hpc_w", o->pw_hpc_w);
    J("pw_hpt_w", o->pw_hpt_w);
    J("pw_lpt_w", o->pw_lpt_w);
    J("pw_hp_net_w", o->pw_hp_net_w);
    J("pw_lp_net_w", o->pw_lp_net_w);
    J("eta_burner", o->eta_burner);
    J("eta_reheat", o->eta_rh);
    deck_subsys_t sub;
    subsys_steady(e, o, &sub);
    const double nan_v = NAN;
    J("p_oil_pa", sub.rc ? nan_v : sub.o.oil.p_oil_pa);
    J("t_oil_k", sub.rc ? nan_v : sub.o.oil.t_oil_k);
    J("oil_filter_dp_pa", sub.rc ? nan_v : sub.o.oil.filter_dp_pa);
    J("p_hyd_pa", sub.rc ? nan_v : sub.o.hyd.p_hyd_pa);
    J("vib_mmps", sub.rc ? nan_v : sub.o.vib.vib_mmps);
    printf("\"nozzle_npr\":%.9g}\n", o->nozzle_npr);
#undef J
}

static int mkdir_p(const char *p)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", p);
    for (char *s = buf + 1; *s; ++s) {
        if (*s == '/') {
            *s = '\0';
            if (mkdir(buf, 0775) != 0 && errno != EEXIST) {
                return -1;
            }
            *s = '/';
        }
    }
    return (mkdir(buf, 0775) != 0 && errno != EEXIST) ? -1 : 0;
}

/* One (altitude, PLA) group of the sweep: the Mach run at that altitude and
 * PLA, warm-started along the run from a cold first point, so a group's
 * rows do not depend on what ran before (the sweep may split the groups over
 * processes). */
static void sweep_group(mdl_engine_t *e, double alt_m, double pla_deg, sim_out_t *f)
{
    bool warm = false;
    for (double m = 0.0; m <= 2.0001; m += 0.1) {
        double mmax = 1.2 + 0.8 * (alt_m > 11000.0 ? 1.0 : alt_m / 11000.0);
        double mmin = alt_m >= 13000.0 ? 0.5 : 0.0;
        if (m > mmax + 1e-9 || m < mmin - 1e-9) {
            continue;
        }
        mdl_engine_in_t in = {0};
        in.alt_m = alt_m;
        in.mach = m;
        in.mode = MDL_MODE_PLA;
        in.pla_deg = pla_deg;
        in.pw_offtake_w = e->data.pw_offtake_des_w;
        mdl_engine_out_t o;
        mdl_solve_status_t st;
        int rc = mdl_engine_solve_steady(e, &in, warm, &o, &st);
        if (rc != 0) {
            rc = mdl_engine_solve_steady(e, &in, false, &o, &st);
        }
        warm = rc == 0;
        if (rc != 0) {
            fprintf(stderr, "sweep: alt %.0f Mach %.2f PLA %.1f: %s\n", in.alt_m, in.mach,
                    in.pla_deg, st.message);
        }
        /* surge-line points at the same map speed */
        double swf = 0, spf = 0, swh = 0, sph = 0;
        {
            extern void mdl_map_surge(const mdl_map_t *m, double speed, double *wc, double *pr);
            mdl_map_surge(&e->data.map_fan, o.fan_nc_map, &swf, &spf);
            mdl_map_surge(&e->data.map_hpc, o.hpc_nc_map, &swh, &sph);
            swf *= e->size.sc_fan.s_wc;
            spf = 1.0 + e->size.sc_fan.s_pr * (spf - 1.0);
            swh *= e->size.sc_hpc.s_wc;
            sph = 1.0 + e->size.sc_hpc.s_pr * (sph - 1.0);
        }
        sim_out_printf(f,
                       "%.0f,%.2f,%.1f,%d,%.3f,%.4f,%.4f,%.3f,%.3f,%.2f,%.4f,%.4f,%.4f,%.4f,"
                       "%.4f,%.4f,%.4f,%.4f,%s\n",
                       in.alt_m, in.mach, in.pla_deg, rc == 0, o.fn_n, o.sfc_gpkns, o.st[1].w_kgps,
                       o.n1_pct, o.n2_pct, o.tbt_k, o.fan_wc_kgps, o.fan_pr, swf, spf,
                       o.hpc_wc_kgps, o.hpc_pr, swh, sph, lim_name(o.limiter));
    }
}

static double mono_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The sweep on JOBS processes (fork after the engine's init; 0: one per
 * online core): group g goes to worker g % JOBS, each group into its own
 * part file, then the parts are joined in group order, so envelope.csv is
 * the same for any JOBS. */
static int sweep(mdl_engine_t *e, const char *dir, int jobs)
{
    if (mkdir_p(dir) != 0) {
        fprintf(stderr, "pssm_deck: cannot create %s: %s\n", dir, strerror(errno));
        return 2;
    }
    if (jobs <= 0) {
        const long nc = sysconf(_SC_NPROCESSORS_ONLN);
        jobs = (nc > 0) ? (int)nc : 1;
    }
    const double t0 = mono_s();
    char path[600];
    const double alts[] = {0.0, 3000.0, 6000.0, 9000.0, 11000.0, 13000.0, 15000.0};
    const mdl_sched_t *s = &e->data.sched;
    const double plas[] = {s->pla_idle_deg, 0.5 * (s->pla_idle_deg + s->pla_max_dry_deg),
                           s->pla_max_dry_deg, s->pla_max_rh_deg};
    enum { NA = 7, NP = 4, NG = NA * NP };
    if (jobs > NG) {
        jobs = NG;
    }
    fflush(stdout);
    fflush(stderr);
    pid_t pid[NG];
    int started = 0;
    for (int w = 0; w < jobs; w++) {
        const pid_t p = fork();
        if (p < 0) {
            fprintf(stderr, "pssm_deck: sweep: fork: %s\n", strerror(errno));
            break;
        }
        if (p == 0) {
            int bad = 0;
            for (int g = w; g < NG; g += jobs) {
                char part[640];
                snprintf(part, sizeof part, "%s/.sweep-part-%02d.csv", dir, g);
                sim_out_t f = {0};
                if (sim_out_open(&f, part) != 0) {
                    _exit(2);
                }
                sweep_group(e, alts[g / NP], plas[g % NP], &f);
                bad |= sim_out_close(&f) != 0;
            }
            fflush(stderr);
            _exit(bad ? 2 : 0);
        }
        pid[started++] = p;
    }
    int wrc = (started == jobs) ? 0 : 2;
    for (int w = 0; w < started; w++) {
        int st = 0;
        if (waitpid(pid[w], &st, 0) < 0 || !WIFEXITED(st) || WEXITSTATUS(st) != 0) {
            wrc = 2;
        }
    }
    snprintf(path, sizeof path, "%s/envelope.csv", dir);
    sim_out_t f = {0};
    if (sim_out_open(&f, path) != 0) {
        wrc = 2;
    }
    sim_out_printf(&f,
                   "alt_m,mach,pla_deg,converged,fn_n,sfc_g_per_kns,w2_kgps,n1_pct,n2_pct,tbt_k,"
                   "fan_wc_kgps,fan_pr,fan_surge_wc_kgps,fan_surge_pr,hpc_wc_kgps,hpc_pr,"
                   "hpc_surge_wc_kgps,hpc_surge_pr,limiter\n");
    int n = 0, fails = 0;
    for (int g = 0; g < NG; g++) {
        char part[640];
        snprintf(part, sizeof part, "%s/.sweep-part-%02d.csv", dir, g);
        FILE *pf = fopen(part, "r");
        if (pf == NULL) {
            if (wrc == 0) {
                fprintf(stderr, "pssm_deck: sweep: part %s missing\n", part);
            }
            wrc = 2;
            continue;
        }
        char line[512];
        while (fgets(line, sizeof line, pf) != NULL) {
            sim_out_printf(&f, "%s", line);
            n++;
            /* the 4th field is converged */
            const char *c = line;
            for (int k = 0; k < 3 && c != NULL; k++) {
                c = strchr(c, ',');
                c = (c != NULL) ? c + 1 : NULL;
            }
            fails += (c != NULL && c[0] == '0');
        }
        (void)fclose(pf);
        (void)unlink(part);
    }
    if (wrc != 0) {
        (void)sim_out_close(&f);
        fprintf(stderr, "pssm_deck: sweep: a worker failed (above)\n");
        return 2;
    }
    if (sim_out_close(&f) != 0) {
        return 2;
    }
    printf("sweep: %d points, %d failed -> %s (%d jobs, %.2f s)\n", n, fails, path, jobs,
           mono_s() - t0);
    /* gnuplot */
    snprintf(path, sizeof path, "%s/plots.gp", dir);
    if (sim_out_open(&f, path) != 0) {
        return 2;
    }
    sim_out_printf(&f,
                   "set datafile separator ','\nset terminal pngcairo size 1000,700 noenhanced\n"
                   "csv='%s/envelope.csv'\nset grid\nset key outside right\n",
                   dir);
    sim_out_printf(
        &f,
        "do for [p in \"max_dry max_reheat\"] {\n"
        "  pla = (p eq 'max_dry') ? %.1f : %.1f\n"
        "  set output sprintf('%s/thrust_%%s.png', p)\n"
        "  set title sprintf('net thrust, %%s', p); set xlabel 'Mach'; set ylabel 'FN kN'\n"
        "  plot for [a in \"0 3000 6000 9000 11000 13000 15000\"] csv using "
        "($1==a+0 && $3==pla && $4==1 ? $2 : 1/0):($5/1000) with linespoints title a.' m'\n"
        "  set output sprintf('%s/sfc_%%s.png', p)\n"
        "  set title sprintf('SFC, %%s', p); set ylabel 'SFC g/(kN s)'\n"
        "  plot for [a in \"0 3000 6000 9000 11000 13000 15000\"] csv using "
        "($1==a+0 && $3==pla && $4==1 ? $2 : 1/0):6 with linespoints title a.' m'\n}\n",
        s->pla_max_dry_deg, s->pla_max_rh_deg, dir, dir);
    sim_out_printf(&f,
                   "set output '%s/fan_map.png'\nset title 'fan map: operating points and surge "
                   "line'\nset xlabel 'corrected flow kg/s'; set ylabel 'PR'\n"
                   "plot csv using ($4==1?$11:1/0):12 with points pt 7 title 'operating points', "
                   "csv using ($4==1?$13:1/0):14 with points pt 1 title 'surge line'\n",
                   dir);
    sim_out_printf(&f,
                   "set output '%s/hpc_map.png'\nset title 'HPC map: operating points and surge "
                   "line'\nplot csv using ($4==1?$15:1/0):16 with points pt 7 title 'operating "
                   "points', csv using ($4==1?$17:1/0):18 with points pt 1 title 'surge line'\n",
                   dir);
    if (sim_out_close(&f) != 0) {
        return 2;
    }
    char cmd[700];
    snprintf(cmd, sizeof cmd, "gnuplot '%s/plots.gp'", dir);
    int rc = system(cmd);
    if (rc != 0) {
        fprintf(stderr, "pssm_deck: gnuplot failed (%d)\n", rc);
        return 2;
    }
    printf("plots in %s\n", dir);
    return fails ? 1 : 0;
}

/* trim (state at a PLA) and trim-thrust (PLA for a thrust), docs/ssf.md */
static int trim_cmd(mdl_engine_t *e, const char *cmd, mdl_engine_in_t *in, bool have_fc,
                    bool have_pla, bool have_wf, double fn_dem, rig_trim_range_t range, double pw,
                    bool json)
{
    bool thrust = strcmp(cmd, "trim-thrust") == 0;
    if (!have_fc || have_wf ||
        (thrust ? (have_pla || isnan(fn_dem)) : (!have_pla || !isnan(fn_dem)))) {
        fprintf(stderr, "pssm_deck: %s needs --alt and --mach and %s\n", cmd,
                thrust ? "--fn (not --pla or --wf)" : "--pla (not --fn or --wf)");
        return 2;
    }
    rig_trim_fc_t fc = {in->alt_m, in->mach, in->disa_k, pw};
    char err[400];
    mdl_solve_status_t st;
    in->mode = MDL_MODE_PLA;
    in->pw_offtake_w = pw;
    if (!thrust) {
        mdl_engine_out_t o;
        if (rig_trim_state(e, &fc, in->pla_deg, false, &o, &st, err, sizeof err) != 0) {
            fprintf(stderr, "pssm_deck: %s\n", err);
            return 1;
        }
        json ? print_json(e, in, &o, &st) : print_table(e, in, &o, &st);
        return 0;
    }
    rig_trim_result_t r;
    if (rig_trim_for_thrust(e, &fc, fn_dem, range, 0.0, &r, err, sizeof err) != 0) {
        fprintf(stderr, "pssm_deck: %s\n", err);
        return 1;
    }
    if (json) {
        printf("{\"fn_dem_n\":%.9g,\"reach\":\"%s\",\"reachable\":%s,\"range\":\"%s\","
               "\"pla_deg\":%.9g,\"fn_n\":%.9g,\"pla_lo_deg\":%.9g,\"fn_lo_n\":%.9g,"
               "\"pla_hi_deg\":%.9g,\"fn_hi_n\":%.9g,\"limiter\":\"%s\",\"n1_pct\":%.9g,"
               "\"n2_pct\":%.9g,\"wf_kgps\":%.9g,\"wfr_kgps\":%.9g,\"solves\":%d}\n",
               r.fn_dem_n, rig_trim_reach_name(r.reach),
               r.reach == RIG_TRIM_REACHED ? "true" : "false", rig_trim_range_name(r.range),
               r.pla_deg, r.fn_n, r.pla_lo_deg, r.fn_lo_n, r.pla_hi_deg, r.fn_hi_n,
               lim_name(r.out.limiter), r.out.n1_pct, r.out.n2_pct, r.out.wf_kgps, r.out.wfr_kgps,
               r.solves);
    } else {
        printf("thrust demand %.1f N at %.0f m, Mach %.3f, dISA %+.1f K (%s range)\n", fn_dem,
               fc.alt_m, fc.mach, fc.disa_k, rig_trim_range_name(range));
        if (r.reach == RIG_TRIM_GAP) {
            printf("NOT REACHABLE (between %.1f N at PLA %.2f deg and %.1f N at PLA %.2f deg), "
                   "nearest: PLA %.4f deg gives %.1f N (%d steady solves)\n",
                   r.fn_lo_n, r.pla_lo_deg, r.fn_hi_n, r.pla_hi_deg, r.pla_deg, r.fn_n, r.solves);
        } else {
            printf("%s: PLA %.4f deg gives %.1f N (%s range %.1f .. %.1f N over PLA %.1f .. %.1f "
                   "deg; %d steady solves)\n",
                   r.reach == RIG_TRIM_REACHED ? "reached" : "NOT REACHABLE, nearest", r.pla_deg,
                   r.fn_n, rig_trim_range_name(r.range), r.fn_lo_n, r.fn_hi_n, r.pla_lo_deg,
                   r.pla_hi_deg, r.solves);
        }
        printf("N1 %.2f %%, N2 %.2f %%, WF %.4f kg/s, WFR %.4f kg/s, limiter %s\n", r.out.n1_pct,
               r.out.n2_pct, r.out.wf_kgps, r.out.wfr_kgps, lim_name(r.out.limiter));
    }
    return r.reach == RIG_TRIM_REACHED ? 0 : 3;
}

static void usage(void)
{
    fprintf(stderr,
            "usage: pssm_deck [-e ENGINE.cfg] design [--json]\n"
            "       pssm_deck [-e ENGINE.cfg] point --alt M --mach M [--disa K]\n"
            "                 (--pla DEG | --wf KGPS [--wfr KGPS] [--vigv DEG] [--a8 M2]) [--pw W] "
            "[--json]\n"
            "       pssm_deck [-e ENGINE.cfg] sweep -o OUTDIR [-j JOBS]\n"
            "       pssm_deck [-e ENGINE.cfg] trim --alt M --mach M [--disa K] --pla DEG [--pw W] "
            "[--json]\n"
            "       pssm_deck [-e ENGINE.cfg] trim-thrust --alt M --mach M [--disa K] --fn N\n"
            "                 [--range dry|reheat|auto] [--pw W] [--json]\n");
}

int main(int argc, char **argv)
{
    sim_out_set_tool(TOOL);
    const char *engine = "data/engines/ej200_class.cfg";
    const char *cmd = NULL, *outdir = NULL;
    int jobs = 0;
    bool json = false, have_pla = false, have_wf = false;
    mdl_engine_in_t in = {0};
    double vigv = NAN, a8 = NAN, pw = NAN, fn_dem = NAN;
    rig_trim_range_t trim_range = RIG_TRIM_AUTO;
    bool have_alt = false, have_mach = false;
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        double *tgt = NULL;
        double lo = 0.0, hi = 0.0;
        const char *unit = "";
        if (strcmp(a, "-e") == 0 && i + 1 < argc) {
            engine = argv[++i];
        } else if (strcmp(a, "-o") == 0 && i + 1 < argc) {
            outdir = argv[++i];
        } else if (strcmp(a, "-j") == 0 && i + 1 < argc) {
            double jv = 0.0;
            if (sim_cli_num("-j", argv[++i], 1.0, 256.0, "jobs", &jv) != 0 || jv != floor(jv)) {
                fprintf(stderr, "pssm_deck: -j takes a whole number 1..256\n");
                return 2;
            }
            jobs = (int)jv;
        } else if (strcmp(a, "--json") == 0) {
            json = true;
        } else if (strcmp(a, "--alt") == 0) {
            tgt = &in.alt_m;
            lo = -500.0;
            hi = 25000.0;
            unit = "m";
            have_alt = true;
        } else if (strcmp(a, "--mach") == 0) {
            tgt = &in.mach;
            lo = 0.0;
            hi = 3.0;
            unit = "(Mach)";
            have_mach = true;
        } else if (strcmp(a, "--disa") == 0) {
            tgt = &in.disa_k;
            lo = -60.0;
            hi = 60.0;
            unit = "K";
        } else if (strcmp(a, "--pla") == 0) {
            tgt = &in.pla_deg;
            lo = -10.0;
            hi = 200.0;
            unit = "deg";
            have_pla = true;
        } else if (strcmp(a, "--wf") == 0) {
            tgt = &in.wf_kgps;
            lo = 0.0;
            hi = 20.0;
            unit = "kg/s";
            have_wf = true;
        } else if (strcmp(a, "--wfr") == 0) {
            tgt = &in.wfr_kgps;
            lo = 0.0;
            hi = 20.0;
            unit = "kg/s";
        } else if (strcmp(a, "--vigv") == 0) {
            tgt = &vigv;
            lo = -30.0;
            hi = 60.0;
            unit = "deg";
        } else if (strcmp(a, "--a8") == 0) {
            tgt = &a8;
            lo = 0.01;
            hi = 5.0;
            unit = "m2";
        } else if (strcmp(a, "--pw") == 0) {
            tgt = &pw;
            lo = 0.0;
            hi = 1e7;
            unit = "W";
        } else if (strcmp(a, "--fn") == 0) {
            tgt = &fn_dem;
            lo = -1e6;
            hi = 1e6;
            unit = "N";
        } else if (strcmp(a, "--range") == 0) {
            if (i + 1 >= argc || rig_trim_range_parse(argv[i + 1], &trim_range) != 0) {
                fprintf(stderr, "pssm_deck: option --range needs dry, reheat or auto\n");
                return 2;
            }
            ++i;
        } else if (!cmd && a[0] != '-') {
            cmd = a;
        } else {
            usage();
            return 2;
        }
        if (tgt) {
            if (i + 1 >= argc) {
                fprintf(stderr, "pssm_deck: option %s needs a number\n", a);
                return 2;
            }
            if (sim_cli_num(a, argv[i + 1], lo, hi, unit, tgt) != 0) {
                return 2;
            }
            ++i;
        }
    }
    if (!cmd) {
        usage();
        return 2;
    }
    static mdl_engine_data_t data;
    static mdl_engine_t eng;
    char err[512];
    if (mdl_engine_data_load(engine, &data, err, sizeof err) != 0) {
        fprintf(stderr, "pssm_deck: %s\n", err);
        return 2;
    }
    if (sim_guess_engine_init(&eng, &data, NULL, NULL, err, sizeof err) != 0) {
        fprintf(stderr, "pssm_deck: %s: %s\n", engine, err);
        return 2;
    }
    int rc = 0;
    mdl_engine_out_t o;
    mdl_solve_status_t st;
    if (strcmp(cmd, "design") == 0) {
        mdl_engine_design_inputs(&eng, &in);
        rc = mdl_engine_solve_steady(&eng, &in, false, &o, &st) == 0 ? 0 : 1;
        json ? print_json(&eng, &in, &o, &st) : print_table(&eng, &in, &o, &st);
    } else if (strcmp(cmd, "point") == 0) {
        if (have_pla == have_wf) {
            fprintf(stderr, "pssm_deck: point needs either --pla or --wf\n");
            rc = 2;
        } else {
            in.pw_offtake_w = isnan(pw) ? data.pw_offtake_des_w : pw;
            if (have_pla) {
                in.mode = MDL_MODE_PLA;
            } else {
                in.mode = MDL_MODE_HANDLES;
                in.vigv_deg = isnan(vigv) ? data.vigv_des_deg : vigv;
                in.a8_m2 = isnan(a8) ? eng.size.a8_des_m2 : a8;
            }
            int r = mdl_engine_solve_steady(&eng, &in, false, &o, &st);
            if (r == -2) {
                fprintf(stderr, "pssm_deck: %s\n", st.message);
                rc = 2;
            } else {
                rc = r == 0 ? 0 : 1;
                json ? print_json(&eng, &in, &o, &st) : print_table(&eng, &in, &o, &st);
            }
        }
    } else if (strcmp(cmd, "trim") == 0 || strcmp(cmd, "trim-thrust") == 0) {
        rc = trim_cmd(&eng, cmd, &in, have_alt && have_mach, have_pla, have_wf, fn_dem, trim_range,
                      isnan(pw) ? data.pw_offtake_des_w : pw, json);
    } else if (strcmp(cmd, "pattern") == 0) {
        int n, nnz;
        const int *ap, *ai;
        mdl_engine_jac_pattern(&eng, &n, &nnz, &ap, &ai);
        static char grid[128][129];
        for (int i = 0; i < n; ++i) {
            memset(grid[i], '.', (size_t)n);
            grid[i][n] = '\0';
        }
        for (int j = 0; j < n; ++j) {
            for (int q = ap[j]; q < ap[j + 1]; ++q) {
                grid[ai[q]][j] = 'x';
            }
        }
        printf("Jacobian %d x %d, %d non-zeros; rows = residuals, columns = unknowns\n", n, n, nnz);
        for (int i = 0; i < n; ++i) {
            printf("%-12s %s\n", mdl_engine_matrix_row_name(&eng, i), grid[i]);
        }
        printf("columns:");
        for (int j = 0; j < n; ++j) {
            printf(" %d=%s", j, mdl_engine_unknown_name(j));
        }
        printf("\n");
    } else if (strcmp(cmd, "sweep") == 0) {
        if (!outdir) {
            fprintf(stderr, "pssm_deck: sweep needs -o OUTDIR\n");
            rc = 2;
        } else {
            rc = sweep(&eng, outdir, jobs);
        }
    } else {
        usage();
        rc = 2;
    }
    mdl_engine_free(&eng);
    if (!sim_out_stdout_ok()) {
        return 2;
    }
    return rc;
}
