/*
 * Engine matching solver: component blocks, fixed sparse Jacobian, KLU.
 *
 * Formulation (docs/engine.md): every component (block) reads only unknowns
 * (its input group: upstream torn station W/Tt/Pt/FAR, its own map
 * coordinate, its shaft speed, the power it must balance) and owns the
 * residuals it produces (map-flow continuity, shaft balance, static-pressure
 * balance, nozzle flow, and "computed exit station minus torn unknown").
 * The Jacobian is therefore block sparse with a pattern fixed at init; a
 * refresh perturbs each block's inputs and re-evaluates that block only.
 * KLU: klu_analyze once at init, klu_factor once, klu_refactor afterwards.
 */
#include <klu.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mdl_engine_comp.h"
#include "mdl_engine_int.h"
#include "mdl_gas.h"

#define MAX_IN   24
#define MAX_ROWS 20

typedef void (*block_fn_t)(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *out);

typedef struct {
    const char *name;
    block_fn_t fn;
    int n_in, in[MAX_IN];
    int own_row[MAX_IN]; /* >= 0: the input is this block's own torn output, r = (c - x)/s
                            depends on it through that row only, with d r / d u = -1 */
    int n_rows, rows[MAX_ROWS];
    int n_own, own_x[MAX_IN], own_r[MAX_IN]; /* own outputs: unknown, row (sequential pass) */
} block_t;

enum { B_FAN = 0, B_DUCT, B_HPC, B_BURN, B_HPT, B_LPT, B_MIX, B_RH, B_NOZ, B_CTL, B_COUNT };

/* residual rows: named, numbered in block order */
enum {
    R_FAN_FLOW = 0,
    R_FAN_PW,
    R_ST21,
    R_ST13 = R_ST21 + 4,
    R_ST16 = R_ST13 + 4,
    R_HPC_FLOW = R_ST16 + 4,
    R_HPC_PW,
    R_ST3,
    R_C1 = R_ST3 + 4,
    R_C2 = R_C1 + 4,
    R_C3 = R_C2 + 4,
    R_ST4 = R_C3 + 4,
    R_HPT_FLOW = R_ST4 + 4,
    R_HP_SHAFT,
    R_ST45,
    R_LPT_FLOW = R_ST45 + 4,
    R_LP_SHAFT,
    R_ST5,
    R_MIX_PS = R_ST5 + 4,
    R_ST6,
    R_ST7 = R_ST6 + 4,
    R_NOZ_FLOW = R_ST7 + 4,
    R_CTL_WF,
    R_CTL_A8,
    R_COUNT
};

_Static_assert(R_COUNT == NX, "residual count must equal unknown count");

/*
 * KLU memory.  KLU allocates through SuiteSparse_config (SuiteSparse 5.x:
 * malloc_func, calloc_func, realloc_func, free_func).  Those are pointed once
 * (process-wide) at wrappers that pass through to the previous functions,
 * except while a solver's numeric factorisation is built or freed: then the
 * thread's active arena (t_arena) serves them from a block the solver
 * allocated at init (bump allocation, free is a no-op, reset before each
 * klu_factor).  The arena is the only memory of a Numeric object, so a
 * re-pivot (fresh klu_factor) at run time does not touch the heap.
 */
typedef struct {
    unsigned char *base;
    size_t size, used, peak;
    long fails; /* requests refused (arena full): klu_factor fails cleanly */
} klu_arena_t;

typedef struct {
    _Alignas(max_align_t) size_t n; /* block size; the header keeps blocks max-aligned */
} arena_hdr_t;

static _Thread_local klu_arena_t *t_arena;
static void *(*prev_malloc)(size_t);
static void *(*prev_calloc)(size_t, size_t);
static void *(*prev_realloc)(void *, size_t);
static void (*prev_free)(void *);

static void *arena_alloc(klu_arena_t *a, size_t n)
{
    size_t need = sizeof(arena_hdr_t) +
                  ((n + sizeof(arena_hdr_t) - 1) / sizeof(arena_hdr_t)) * sizeof(arena_hdr_t);
    if (n > a->size || need > a->size - a->used) {
        a->fails++;
        return NULL;
    }
    arena_hdr_t *h = (arena_hdr_t *)(void *)(a->base + a->used);
    h->n = n;
    a->used += need;
    if (a->used > a->peak) {
        a->peak = a->used;
    }
    return h + 1;
}

static bool in_arena(const klu_arena_t *a, const void *p)
{
    const unsigned char *c = p;
    return a && c >= a->base && c < a->base + a->size;
}

static void *ss_malloc(size_t n)
{
    return t_arena ? arena_alloc(t_arena, n) : prev_malloc(n);
}

static void *ss_calloc(size_t n, size_t m)
{
    if (!t_arena) {
        return prev_calloc(n, m);
    }
    if (m != 0 && n > SIZE_MAX / m) {
        return NULL;
    }
    void *p = arena_alloc(t_arena, n * m);
    if (p) {
        memset(p, 0, n * m);
    }
    return p;
}

static void *ss_realloc(void *p, size_t n)
{
    if (!t_arena || (p && !in_arena(t_arena, p))) {
        return prev_realloc(p, n);
    }
    void *q = arena_alloc(t_arena, n);
    if (q && p) {
        size_t old = ((arena_hdr_t *)p - 1)->n;
        memcpy(q, p, old < n ? old : n);
    }
    return q;
}

static void ss_free(void *p)
{
    if (p && !in_arena(t_arena, p)) {
        prev_free(p);
    }
}

static void klu_memory_install(void)
{
    if (SuiteSparse_config.malloc_func != ss_malloc) {
        prev_malloc = SuiteSparse_config.malloc_func ? SuiteSparse_config.malloc_func : malloc;
        prev_calloc = SuiteSparse_config.calloc_func ? SuiteSparse_config.calloc_func : calloc;
        prev_realloc = SuiteSparse_config.realloc_func ? SuiteSparse_config.realloc_func : realloc;
        prev_free = SuiteSparse_config.free_func ? SuiteSparse_config.free_func : free;
        SuiteSparse_config.malloc_func = ss_malloc;
        SuiteSparse_config.calloc_func = ss_calloc;
        SuiteSparse_config.realloc_func = ss_realloc;
        SuiteSparse_config.free_func = ss_free;
    }
}

/* arena for one numeric factorisation of the 60 x 60 system: measured peak
 * 35 KB per klu_factor (test_engine_rt); 3.7x margin.  If it were full,
 * klu_factor would fail cleanly (singular-Jacobian path, counted as refused). */
#define KLU_ARENA_BYTES ((size_t)128 * 1024)

struct mdl_solver {
    block_t blk[B_COUNT];
    int nnz;
    int ap[NX + 1];
    int ai[NX * NX];
    double ax[NX * NX];
    int pos[B_COUNT][MAX_IN][MAX_ROWS];
    klu_symbolic *sym;
    klu_numeric *num;
    klu_common common;
    bool force_repivot; /* next factorisation: klu_factor (tests) */
    /* the pattern by rows (Broyden update): entries rq[rp[i]..rp[i+1]) of
     * matrix row i, at CSC position rq and column rj; the first rx[i] of
     * them are exact (-1, a block's own torn output), not updated */
    int rp[NX + 1], rx[NX], rq[NX * NX], rj[NX * NX];
    klu_arena_t arena; /* memory of klu_factor (no heap after init) */
    double xs[NX], lo[NX], hi[NX], maxstep[NX];
    double lo_beta_steady[2], lo_beta_trans[2]; /* turbine PR floors (HPT, LPT), see set_bounds */
    double r[NX], rt[NX], dx[NX], xt[NX];
    int perm[NX], iperm[NX]; /* residual row -> matrix row (and back) */
    int refactor_count, factor_count;
    unsigned jac_stamp;         /* incremented by every finite-difference Jacobian */
    bool dirty;                 /* Broyden updates not yet factorised */
    double upd_abs;             /* sum |Broyden changes| since the last factorisation */
    mdl_engine_out_t *eval_out; /* residual passes also fill these outputs (transient) */
    double ax_abs;              /* sum |entries| at the last factorisation */
    long lazy_refactors;
    double xbest[NX];
    char rname[NX][24];
    /* sequential passes: the nozzle thrust waits for the final iterate */
    bool defer_thrust;
    mdl_station_t noz_in;
    mdl_noz_res_t noz;
    double noz_a8_m2;
};

static const char *const xname_scalar[X_NSCALAR] = {"w2",     "n1",       "bpr",       "fan_rline",
                                                    "pw_fan", "n2",       "hpc_rline", "pw_hpc",
                                                    "wf",     "hpt_beta", "lpt_beta",  "a8"};
static const char *const tear_name[T_COUNT] = {"st21", "st13", "st16", "st3", "c1",  "c2",
                                               "c3",   "st4",  "st45", "st5", "st6", "st7"};
static const int tear_station[T_COUNT] = {MDL_ST_21, MDL_ST_13, MDL_ST_16, MDL_ST_3,
                                          MDL_ST_C1, MDL_ST_C2, MDL_ST_C3, MDL_ST_4,
                                          MDL_ST_45, MDL_ST_5,  MDL_ST_6,  MDL_ST_7};
static const char *const comp_name[4] = {"W", "Tt", "Pt", "FAR"};

int mdl_station_of_tear(int t)
{
    return tear_station[t];
}

int mdl_engine_n_unknowns(void)
{
    return NX;
}

const char *mdl_engine_unknown_name(int i)
{
    static char buf[NX][16];
    if (i < 0 || i >= NX) {
        return "?";
    }
    if (i < X_NSCALAR) {
        return xname_scalar[i];
    }
    int t = (i - X_NSCALAR) / 4, k = (i - X_NSCALAR) % 4;
    snprintf(buf[i], sizeof buf[i], "%s.%s", tear_name[t], comp_name[k]);
    return buf[i];
}

xkind_t mdl_solver_kind(int i)
{
    switch (i) {
    case X_W2:
        return K_W;
    case X_N1:
    case X_N2:
        return K_N;
    case X_PWFAN:
    case X_PWHPC:
        return K_PW;
    case X_WF:
        return K_WF;
    default:
        break;
    }
    if (i < X_NSCALAR) {
        return K_PLAIN;
    }
    static const xkind_t k4[4] = {K_W, K_T, K_P, K_F};
    return k4[(i - X_NSCALAR) % 4];
}

double mdl_solver_scale(const mdl_engine_t *e, int i)
{
    const mdl_engine_size_t *s = &e->size;
    switch (i) {
    case X_W2:
        return e->data.des_w2_kgps;
    case X_N1:
    case X_N2:
    case X_BPR:
    case X_RF:
    case X_RH:
    case X_BH:
    case X_BL:
        return 1.0;
    case X_PWFAN:
        return s->pw_fan_des_w;
    case X_PWHPC:
        return s->pw_hpc_des_w;
    case X_WF:
        return s->wf_des_kgps;
    case X_A8:
        return s->a8_des_m2;
    default:
        break;
    }
    int t = (i - X_NSCALAR) / 4, k = (i - X_NSCALAR) % 4;
    const mdl_station_t *d = &s->st_des[tear_station[t]];
    switch (k) {
    case 0:
        return d->w_kgps > 1e-6 ? d->w_kgps : e->data.des_w2_kgps * 0.01;
    case 1:
        return d->tt_k;
    case 2:
        return d->pt_pa;
    default:
        return 0.01;
    }
}

/* ----- helpers ----- */
static mdl_station_t xst(const double *x, int t)
{
    mdl_station_t s;
    s.w_kgps = x[XST(t, 0)];
    s.tt_k = x[XST(t, 1)];
    s.pt_pa = x[XST(t, 2)];
    s.far = x[XST(t, 3)];
    return s;
}

static void rst(const mdl_engine_t *e, double *r, int row, const mdl_station_t *c, const double *x,
                int t)
{
    const double *xs = e->solver->xs; /* = mdl_solver_scale(), cached at create */
    r[row + 0] = (c->w_kgps - x[XST(t, 0)]) / xs[XST(t, 0)];
    r[row + 1] = (c->tt_k - x[XST(t, 1)]) / xs[XST(t, 1)];
    r[row + 2] = (c->pt_pa - x[XST(t, 2)]) / xs[XST(t, 2)];
    r[row + 3] = (c->far - x[XST(t, 3)]) / 0.01;
}

static double fan_vigv(const mdl_engine_t *e, double n1_rel)
{
    if (e->in.mode == MDL_MODE_HANDLES) {
        return e->in.vigv_deg;
    }
    double n1c = 100.0 * n1_rel * e->data.des_n1_rpm / e->data.n1_ref_rpm / sqrt(e->tt2_k / 288.15);
    return mdl_sched_vigv(&e->data.sched, n1c);
}

/* ----- blocks ----- */
static void blk_fan(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t in = {x[X_W2], e->tt2_k, mdl_inlet_pt2(e, x[X_W2]), 0.0};
    mdl_fan_res_t f;
    double vigv = fan_vigv(e, x[X_N1]);
    mdl_fan_eval(e, &in, x[X_N1], x[X_RF], x[X_BPR], vigv, &f);
    r[R_FAN_FLOW] = (f.wmap_kgps - x[X_W2]) / e->data.des_w2_kgps;
    r[R_FAN_PW] = (f.pw_w - x[X_PWFAN]) / e->size.pw_fan_des_w;
    rst(e, r, R_ST21, &f.core, x, T_21);
    rst(e, r, R_ST13, &f.byp, x, T_13);
    if (o) {
        o->st[MDL_ST_2] = in;
        o->fan_rline = x[X_RF];
        o->fan_nc_map = f.nc_map;
        o->fan_pr = f.pr_byp;
        o->fan_pr_core = f.pr_core;
        o->fan_eff = f.eff_byp;
        o->fan_eff_core = f.eff_core;
        o->fan_sm_pct = f.sm_pct;
        o->fan_wc_kgps = f.wc_kgps;
        o->pw_fan_w = f.pw_w;
        o->vigv_deg = vigv;
        o->bpr = x[X_BPR];
    }
}

static void blk_duct(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t in = xst(x, T_13), out;
    mdl_duct_kernel(&in, mdl_duct_loss(e->data.dp_bypass, e->size.wc16_des, &in), &out);
    rst(e, r, R_ST16, &out, x, T_16);
    (void)o;
}

static void blk_hpc(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t in = xst(x, T_21);
    mdl_hpc_res_t h;
    mdl_hpc_eval(e, &in, x[X_N2], x[X_RH], &h);
    r[R_HPC_FLOW] = (h.wmap_kgps - in.w_kgps) / e->size.st_des[MDL_ST_21].w_kgps;
    r[R_HPC_PW] = (h.pw_w - x[X_PWHPC]) / e->size.pw_hpc_des_w;
    rst(e, r, R_ST3, &h.out, x, T_3);
    rst(e, r, R_C1, &h.bleed[MDL_BLEED_HPT_IN], x, T_C1);
    rst(e, r, R_C2, &h.bleed[MDL_BLEED_HPT_OUT], x, T_C2);
    rst(e, r, R_C3, &h.bleed[MDL_BLEED_LPT_OUT], x, T_C3);
    if (o) {
        o->hpc_rline = x[X_RH];
        o->hpc_nc_map = h.nc_map;
        o->hpc_pr = h.pr;
        o->hpc_eff = h.eff;
        o->hpc_sm_pct = h.sm_pct;
        o->hpc_wc_kgps = h.wc_kgps;
        o->pw_hpc_w = h.pw_w;
        o->t3_k = h.out.tt_k;
        o->p3_pa = h.out.pt_pa;
    }
}

static void blk_burn(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t in = xst(x, T_3), out;
    double eta = mdl_burner_efficiency(e, &in);
    double wf = x[X_WF] > 0.0 ? x[X_WF] : 0.0;
    eta *= mdl_burner_atomisation(e, wf);
    if (e->trans.active && !e->trans.flame_on) {
        eta = 0.0; /* unlit: the fuel passes unburnt */
    }
    /* fuel beyond what the air flow can carry drains (sub-idle, mdl_burner.c) */
    double wf_gas = mdl_burner_fuel_carried(&in, wf);
    eta = mdl_burner_eta_oxygen_cap(&in, wf_gas, eta);
    mdl_burner_kernel(&in, wf_gas, eta, e->data.lhv_jpkg,
                      mdl_duct_loss(e->data.dp_burner, e->size.wc3_des, &in), &out);
    double q = mdl_soak_heat_w(e, MDL_SOAK_BURNER, &out);
    if (q != 0.0) {
        mdl_soak_apply(&out, q);
    }
    rst(e, r, R_ST4, &out, x, T_4);
    if (o) {
        o->eta_burner = eta;
        o->wf_kgps = wf;
    }
}

static double tbt_of(const mdl_engine_t *e, const mdl_station_t *t41, const mdl_station_t *c1)
{
    double eps = e->data.tbt_cool_eff;
    double cf = e->trans.active ? e->trans.in.malf.cooling_factor : 0.0;
    if (cf > 0.0) { /* weak cooling: effectiveness falls with the coolant flow (assumed linear) */
        eps *= cf < 1.0 ? cf : 1.0;
    }
    return t41->tt_k - eps * (t41->tt_k - c1->tt_k);
}

static void blk_hpt(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t in = xst(x, T_4), c1 = xst(x, T_C1), c2 = xst(x, T_C2);
    mdl_turb_res_t t;
    mdl_turbine_eval(e, true, &in, &c1, &c2, x[X_N2], x[X_BH], &t);
    r[R_HPT_FLOW] = (t.wmap_kgps - t.rotor_in.w_kgps) / e->size.st_des[MDL_ST_41].w_kgps;
    double hp_net = t.pw_w * e->data.eta_mech_hp - x[X_PWHPC] -
                    e->in.pw_offtake_w * mdl_spool_offtake_frac(x[X_N2]) -
                    mdl_spool_drag_w(e->data.drag_hp_w, e->data.drag_bearing_frac, x[X_N2]);
    /* steady scheme: power balance; fixed-speed scheme: N2 given, the
     * imbalance is an output; transient scheme: implicit Euler on the spool in
     * torque form, J (w - w_old) / dt = net torque (drag included) + starter
     * (mdl_spool.c: finite at zero speed) */
    if (e->fixed_speeds) {
        r[R_HP_SHAFT] = x[X_N2] - e->n2_fixed_rel;
    } else if (e->trans.active) {
        r[R_HP_SHAFT] = mdl_spool_hp_residual(e, x[X_N2], hp_net);
    } else {
        r[R_HP_SHAFT] = hp_net / e->size.pw_hpc_des_w;
    }
    double q = mdl_soak_heat_w(e, MDL_SOAK_HPT, &t.rotor_in);
    if (q != 0.0) {
        mdl_soak_apply(&t.out, q);
    }
    rst(e, r, R_ST45, &t.out, x, T_45);
    if (o) {
        o->st[MDL_ST_41] = t.rotor_in;
        o->t41_k = t.rotor_in.tt_k;
        o->hpt_pr = t.pr;
        o->hpt_eff = t.eff;
        o->hpt_np_map = t.np_map;
        o->pw_hpt_w = t.pw_w;
        o->pw_hp_net_w = hp_net;
        o->tbt_k = tbt_of(e, &t.rotor_in, &c1);
    }
}

static void blk_lpt(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t in = xst(x, T_45), c3 = xst(x, T_C3);
    mdl_station_t none = {0.0, in.tt_k, in.pt_pa, 0.0};
    mdl_turb_res_t t;
    mdl_turbine_eval(e, false, &in, &none, &c3, x[X_N1], x[X_BL], &t);
    r[R_LPT_FLOW] = (t.wmap_kgps - t.rotor_in.w_kgps) / e->size.st_des[MDL_ST_45].w_kgps;
    double lp_net = t.pw_w * e->data.eta_mech_lp - x[X_PWFAN] -
                    mdl_spool_drag_w(e->data.drag_lp_w, e->data.drag_bearing_frac, x[X_N1]);
    if (e->fixed_speeds) {
        r[R_LP_SHAFT] = x[X_N1] - e->n1_fixed_rel;
    } else if (e->trans.active) {
        r[R_LP_SHAFT] = mdl_spool_lp_residual(e, x[X_N1], lp_net);
    } else {
        r[R_LP_SHAFT] = lp_net / e->size.pw_fan_des_w;
    }
    double q = mdl_soak_heat_w(e, MDL_SOAK_LPT, &t.rotor_in);
    if (q != 0.0) {
        mdl_soak_apply(&t.out, q);
    }
    rst(e, r, R_ST5, &t.out, x, T_5);
    if (o) {
        o->lpt_pr = t.pr;
        o->lpt_eff = t.eff;
        o->lpt_np_map = t.np_map;
        o->pw_lpt_w = t.pw_w;
        o->pw_lp_net_w = lp_net;
    }
}

static void blk_mix(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t c = xst(x, T_5), b = xst(x, T_16), m;
    double psc, psb;
    mdl_mixer_kernel(&c, &b, e->size.a5_m2, e->size.a16_m2, mdl_mixer_loss(e, &c, &b), &m, &psc,
                     &psb);
    r[R_MIX_PS] = (psc - psb) / e->size.st_des[MDL_ST_5].pt_pa;
    rst(e, r, R_ST6, &m, x, T_6);
    (void)o;
}

static double rh_fuel(const mdl_engine_t *e, const mdl_station_t *in)
{
    if (e->in.mode == MDL_MODE_HANDLES) {
        return e->in.wfr_kgps > 0.0 ? e->in.wfr_kgps : 0.0;
    }
    /* reheat law on the jet-pipe pressure, up to the zones' capacity */
    const double wfr = e->wfr_per_pjp_pa * in->pt_pa, cap = e->data.sched.wfr_max_kgps;
    return (cap > 0.0 && wfr > cap) ? cap : wfr;
}

static void blk_rh(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    mdl_station_t in = xst(x, T_6), out;
    double wfr = rh_fuel(e, &in);
    double eta = mdl_reheat_eval(e, &in, wfr, &out);
    rst(e, r, R_ST7, &out, x, T_7);
    if (o) {
        o->wfr_kgps = wfr;
        o->eta_rh = eta;
    }
}

static void blk_noz(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    struct mdl_solver *s = e->solver;
    mdl_station_t in = xst(x, T_7);
    mdl_noz_res_t n;
    mdl_nozzle_flow(&in, x[X_A8], e->data.cd8, e->p_amb_pa, &n);
    r[R_NOZ_FLOW] = (n.w_cap_kgps - in.w_kgps) / e->size.st_des[MDL_ST_7].w_kgps;
    if (o) {
        /* thrust (an output only): now, or once for the final iterate of a
         * sequential Newton (mdl_solver_seq_finish) */
        if (s->defer_thrust) {
            s->noz_in = in;
            s->noz = n;
            s->noz_a8_m2 = x[X_A8];
        } else {
            mdl_nozzle_thrust(&in, x[X_A8], e->data.cd8, e->data.a9_a8_max, e->data.cfg,
                              e->p_amb_pa, &n);
        }
        o->st[MDL_ST_8] = in;
        o->fg_n = n.fg_n;
        o->a8_m2 = x[X_A8];
        o->a9_m2 = n.a9_m2;
        o->nozzle_npr = n.npr;
        o->nozzle_choked = n.choked;
    }
}

static void blk_ctl(mdl_engine_t *e, const double *x, double *r, mdl_engine_out_t *o)
{
    const mdl_engine_data_t *d = &e->data;
    double n1_pct = 100.0 * x[X_N1] * d->des_n1_rpm / d->n1_ref_rpm;
    double n2_pct = 100.0 * x[X_N2] * d->des_n2_rpm / d->n2_ref_rpm;
    double th1 = sqrt(e->tt2_k / 288.15);
    double n1c = n1_pct / th1;
    (void)o;
    if (e->in.mode == MDL_MODE_HANDLES) {
        r[R_CTL_WF] = (x[X_WF] - e->in.wf_kgps) / e->size.wf_des_kgps;
        r[R_CTL_A8] = (x[X_A8] - e->in.a8_m2) / e->size.a8_des_m2;
        return;
    }
    switch (e->lim_target) {
    case MDL_LIM_N1MAX:
        r[R_CTL_WF] = (n1_pct - e->lim_value) / 100.0;
        break;
    case MDL_LIM_N2MAX:
    case MDL_LIM_IDLE:
        r[R_CTL_WF] = (n2_pct - e->lim_value) / 100.0;
        break;
    case MDL_LIM_TBT: {
        mdl_station_t s4 = xst(x, T_4), c1 = xst(x, T_C1), t41;
        mdl_mix_streams(&s4, &c1, &t41);
        r[R_CTL_WF] = (tbt_of(e, &t41, &c1) - e->lim_value) / 1000.0;
        break;
    }
    case MDL_LIM_WFP3MIN: /* WF = WF/P3 min (N2c) x P3 */
        r[R_CTL_WF] = (x[X_WF] - mdl_sched_wfp3_min(&d->sched, n2_pct / th1) * x[XST(T_3, 2)]) /
                      e->size.wf_des_kgps;
        break;
    case MDL_LIM_P3:
        r[R_CTL_WF] = (x[XST(T_3, 2)] - e->lim_value) / e->size.st_des[MDL_ST_3].pt_pa;
        break;
    case MDL_LIM_WFMAX: /* the metering valve at its capacity */
        r[R_CTL_WF] = (x[X_WF] - e->lim_value) / e->size.wf_des_kgps;
        break;
    case MDL_LIM_N1DEM:
    case MDL_LIM_NONE:
    default:
        r[R_CTL_WF] = (n1c - e->lim_value) / 100.0;
        break;
    }
    if (e->a8_free) {
        /* the nozzle holds the scheduled jet-pipe pressure ratio Pt6/Pt2 */
        r[R_CTL_A8] = x[XST(T_6, 2)] / e->pt2_pa - mdl_sched_pjp_p1(&d->sched, n1c);
    } else {
        r[R_CTL_A8] = (x[X_A8] - e->in.a8_m2) / e->size.a8_des_m2;
    }
}

/* ----- layout ----- */
static void add_in(block_t *b, int j)
{
    b->own_row[b->n_in] = -1;
    b->in[b->n_in++] = j;
}

static void add_out(block_t *b, int j, int row)
{
    b->own_x[b->n_own] = j;
    b->own_r[b->n_own++] = row;
    b->own_row[b->n_in] = row;
    b->in[b->n_in++] = j;
}

static void add_st_out(block_t *b, int t, int row)
{
    for (int k = 0; k < 4; ++k) {
        add_out(b, XST(t, k), row + k);
    }
}

static void add_st_in(block_t *b, int t)
{
    for (int k = 0; k < 4; ++k) {
        add_in(b, XST(t, k));
    }
}

static void add_rows(block_t *b, int first, int n)
{
    for (int k = 0; k < n; ++k) {
        b->rows[b->n_rows++] = first + k;
    }
}

static void layout(struct mdl_solver *s)
{
    block_t *b;
    memset(s->blk, 0, sizeof s->blk);
    b = &s->blk[B_FAN];
    b->name = "fan";
    b->fn = blk_fan;
    add_in(b, X_W2);
    add_in(b, X_N1);
    add_in(b, X_BPR);
    add_in(b, X_RF);
    add_out(b, X_PWFAN, R_FAN_PW);
    add_st_out(b, T_21, R_ST21);
    add_st_out(b, T_13, R_ST13);
    add_rows(b, R_FAN_FLOW, 10);

    b = &s->blk[B_DUCT];
    b->name = "duct";
    b->fn = blk_duct;
    add_st_in(b, T_13);
    add_st_out(b, T_16, R_ST16);
    add_rows(b, R_ST16, 4);

    b = &s->blk[B_HPC];
    b->name = "hpc";
    b->fn = blk_hpc;
    add_st_in(b, T_21);
    add_in(b, X_N2);
    add_in(b, X_RH);
    add_out(b, X_PWHPC, R_HPC_PW);
    add_st_out(b, T_3, R_ST3);
    add_st_out(b, T_C1, R_C1);
    add_st_out(b, T_C2, R_C2);
    add_st_out(b, T_C3, R_C3);
    add_rows(b, R_HPC_FLOW, 18);

    b = &s->blk[B_BURN];
    b->name = "burner";
    b->fn = blk_burn;
    add_st_in(b, T_3);
    add_in(b, X_WF);
    add_st_out(b, T_4, R_ST4);
    add_rows(b, R_ST4, 4);

    b = &s->blk[B_HPT];
    b->name = "hpt";
    b->fn = blk_hpt;
    add_st_in(b, T_4);
    add_st_in(b, T_C1);
    add_st_in(b, T_C2);
    add_in(b, X_N2);
    add_in(b, X_BH);
    add_in(b, X_PWHPC);
    add_st_out(b, T_45, R_ST45);
    add_rows(b, R_HPT_FLOW, 6);

    b = &s->blk[B_LPT];
    b->name = "lpt";
    b->fn = blk_lpt;
    add_st_in(b, T_45);
    add_st_in(b, T_C3);
    add_in(b, X_N1);
    add_in(b, X_BL);
    add_in(b, X_PWFAN);
    add_st_out(b, T_5, R_ST5);
    add_rows(b, R_LPT_FLOW, 6);

    b = &s->blk[B_MIX];
    b->name = "mixer";
    b->fn = blk_mix;
    add_st_in(b, T_5);
    add_st_in(b, T_16);
    add_st_out(b, T_6, R_ST6);
    add_rows(b, R_MIX_PS, 5);

    b = &s->blk[B_RH];
    b->name = "reheat";
    b->fn = blk_rh;
    add_st_in(b, T_6);
    add_st_out(b, T_7, R_ST7);
    add_rows(b, R_ST7, 4);

    b = &s->blk[B_NOZ];
    b->name = "nozzle";
    b->fn = blk_noz;
    add_st_in(b, T_7);
    add_in(b, X_A8);
    add_rows(b, R_NOZ_FLOW, 1);

    b = &s->blk[B_CTL];
    b->name = "control";
    b->fn = blk_ctl;
    add_in(b, X_WF);
    add_in(b, X_A8);
    add_in(b, X_N1);
    add_in(b, X_N2);
    add_in(b, X_RF); /* not read since the nozzle law is on Pt6/Pt2; kept in the pattern (the
                      * sub-idle torn transient's pivoting was tuned on it) */
    add_st_in(b, T_3);
    add_st_in(b, T_4);
    add_st_in(b, T_C1);
    add_in(b, XST(T_6, 2)); /* jet-pipe pressure: the nozzle law */
    add_rows(b, R_CTL_WF, 2);
}

static void name_rows(struct mdl_solver *s)
{
    static const struct {
        int row;
        const char *name;
    } fixed[] = {{R_FAN_FLOW, "fan.flow"},    {R_FAN_PW, "fan.power"},  {R_HPC_FLOW, "hpc.flow"},
                 {R_HPC_PW, "hpc.power"},     {R_HPT_FLOW, "hpt.flow"}, {R_HP_SHAFT, "hp.shaft"},
                 {R_LPT_FLOW, "lpt.flow"},    {R_LP_SHAFT, "lp.shaft"}, {R_MIX_PS, "mixer.ps"},
                 {R_NOZ_FLOW, "nozzle.flow"}, {R_CTL_WF, "control.wf"}, {R_CTL_A8, "control.a8"}};
    static const struct {
        int row, tear;
    } st[] = {{R_ST21, T_21}, {R_ST13, T_13}, {R_ST16, T_16}, {R_ST3, T_3},
              {R_C1, T_C1},   {R_C2, T_C2},   {R_C3, T_C3},   {R_ST4, T_4},
              {R_ST45, T_45}, {R_ST5, T_5},   {R_ST6, T_6},   {R_ST7, T_7}};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; ++i) {
        snprintf(s->rname[fixed[i].row], sizeof s->rname[0], "%s", fixed[i].name);
    }
    for (size_t i = 0; i < sizeof st / sizeof st[0]; ++i) {
        for (int k = 0; k < 4; ++k) {
            snprintf(s->rname[st[i].row + k], sizeof s->rname[0], "%s.%s", tear_name[st[i].tear],
                     comp_name[k]);
        }
    }
}

const char *mdl_engine_residual_name(int i)
{
    static struct mdl_solver names;
    static bool done = false;
    if (!done) {
        name_rows(&names);
        done = true;
    }
    return (i >= 0 && i < NX) ? names.rname[i] : "?";
}

/* Matrix row order: each torn-station and power residual sits on the row of
 * its own unknown (entry exactly -1, a pivot that never vanishes); the other
 * residuals on the scalar they chiefly determine. */
static void build_perm(struct mdl_solver *s)
{
    static const struct {
        int row, col;
    } sc[] = {{R_FAN_FLOW, X_W2}, {R_LP_SHAFT, X_N1}, {R_MIX_PS, X_BPR},   {R_NOZ_FLOW, X_RF},
              {R_HP_SHAFT, X_N2}, {R_HPC_FLOW, X_RH}, {R_CTL_WF, X_WF},    {R_HPT_FLOW, X_BH},
              {R_LPT_FLOW, X_BL}, {R_CTL_A8, X_A8},   {R_FAN_PW, X_PWFAN}, {R_HPC_PW, X_PWHPC}};
    static const struct {
        int row, tear;
    } st[] = {{R_ST21, T_21}, {R_ST13, T_13}, {R_ST16, T_16}, {R_ST3, T_3},
              {R_C1, T_C1},   {R_C2, T_C2},   {R_C3, T_C3},   {R_ST4, T_4},
              {R_ST45, T_45}, {R_ST5, T_5},   {R_ST6, T_6},   {R_ST7, T_7}};
    for (size_t i = 0; i < sizeof sc / sizeof sc[0]; ++i) {
        s->perm[sc[i].row] = sc[i].col;
    }
    for (size_t i = 0; i < sizeof st / sizeof st[0]; ++i) {
        for (int k = 0; k < 4; ++k) {
            s->perm[st[i].row + k] = XST(st[i].tear, k);
        }
    }
    for (int i = 0; i < NX; ++i) {
        s->iperm[s->perm[i]] = i;
    }
}

static void build_pattern(struct mdl_solver *s)
{
    /* column j: rows of every block having j as an input (rows unique per block) */
    int nnz = 0;
    for (int j = 0; j < NX; ++j) {
        s->ap[j] = nnz;
        bool mark[NX] = {false};
        for (int b = 0; b < B_COUNT; ++b) {
            const block_t *bk = &s->blk[b];
            for (int m = 0; m < bk->n_in; ++m) {
                if (bk->in[m] == j) {
                    for (int k = 0; k < bk->n_rows; ++k) {
                        if (bk->own_row[m] < 0 || bk->own_row[m] == bk->rows[k]) {
                            mark[s->perm[bk->rows[k]]] = true;
                        }
                    }
                }
            }
        }
        for (int i = 0; i < NX; ++i) {
            if (mark[i]) {
                s->ai[nnz++] = i;
            }
        }
    }
    s->ap[NX] = nnz;
    s->nnz = nnz;
    for (int b = 0; b < B_COUNT; ++b) {
        const block_t *bk = &s->blk[b];
        for (int m = 0; m < bk->n_in; ++m) {
            int j = bk->in[m];
            for (int k = 0; k < bk->n_rows; ++k) {
                int p = -1;
                if (bk->own_row[m] >= 0 && bk->own_row[m] != bk->rows[k]) {
                    s->pos[b][m][k] = -1;
                    continue;
                }
                for (int q = s->ap[j]; q < s->ap[j + 1]; ++q) {
                    if (s->ai[q] == s->perm[bk->rows[k]]) {
                        p = q;
                    }
                }
                s->pos[b][m][k] = p;
            }
        }
    }
    bool exact[NX * NX] = {false};
    for (int b = 0; b < B_COUNT; ++b) {
        const block_t *bk = &s->blk[b];
        for (int m = 0; m < bk->n_in; ++m) {
            for (int k = 0; k < bk->n_rows; ++k) {
                if (bk->own_row[m] >= 0 && s->pos[b][m][k] >= 0) {
                    exact[s->pos[b][m][k]] = true;
                }
            }
        }
    }
    int n = 0;
    for (int i = 0; i < NX; ++i) {
        s->rp[i] = n;
        for (int pass = 0; pass < 2; ++pass) { /* exact entries first */
            for (int j = 0; j < NX; ++j) {
                for (int q = s->ap[j]; q < s->ap[j + 1]; ++q) {
                    if (s->ai[q] == i && exact[q] == (pass == 0)) {
                        s->rq[n] = q;
                        s->rj[n++] = j;
                    }
                }
            }
            if (pass == 0) {
                s->rx[i] = n - s->rp[i];
            }
        }
    }
    s->rp[NX] = n;
}

static void set_bounds(mdl_engine_t *e, struct mdl_solver *s)
{
    const mdl_engine_data_t *d = &e->data;
    for (int i = 0; i < NX; ++i) {
        s->xs[i] = mdl_solver_scale(e, i);
        s->lo[i] = -1e30;
        s->hi[i] = 1e30;
        s->maxstep[i] = 0.5;
        switch (mdl_solver_kind(i)) {
        case K_W:
            s->lo[i] = 1e-5; /* a trickle: divisions by the flow stay finite */
            break;
        case K_T:
            s->lo[i] = 150.0;
            s->hi[i] = 3000.0;
            s->maxstep[i] = 0.3;
            break;
        case K_P:
            s->lo[i] = 200.0;
            s->maxstep[i] = 0.3;
            break;
        case K_F:
            s->lo[i] = 0.0;
            s->hi[i] = 0.3; /* above stoichiometric: unburnt fuel (unlit or rich) */
            s->maxstep[i] = 2.0;
            break;
        default:
            break;
        }
    }
    s->lo[X_N1] = s->lo[X_N2] = MDL_N_REST_REL; /* torque-form spools: down to rest */
    s->hi[X_N1] = s->hi[X_N2] = 1.5;
    s->maxstep[X_N1] = s->maxstep[X_N2] = 0.08;
    s->lo[X_BPR] = -0.5; /* below 0: bypass closed, virtual flow (mdl_fan.c) */
    s->lo[XST(T_13, 0)] = s->lo[XST(T_16, 0)] = -0.5 * d->des_w2_kgps;
    s->hi[X_BPR] = 20.0;
    s->maxstep[X_BPR] = 0.2;
    s->lo[X_RF] = mdl_map_beta_min(&d->map_fan) - MDL_MAP_RLINE_STALL; /* zero flow */
    s->hi[X_RF] = mdl_map_beta_max(&d->map_fan) + 2.0;                 /* choke side: windmilling */
    s->lo[X_RH] = mdl_map_beta_min(&d->map_hpc) - MDL_MAP_RLINE_STALL;
    s->hi[X_RH] = mdl_map_beta_max(&d->map_hpc) + 2.0;
    s->maxstep[X_RF] = s->maxstep[X_RH] = 0.3;
    /* turbine pressure ratio floor: PR 1 + 1e-5 for powered (steady) points;
     * the transient goes down to PR 1 + 1e-9, where the flow of a spool at
     * rest (a few g/s at Mach 0) still has a matching pressure drop (with
     * 1e-5 the floor forced a flow above it: lpt.flow residual ~5e-4 at every
     * step at rest).  Steady points keep 1e-5: cold Newton iterates clipped
     * there do not reach the ill-conditioned PR ~ 1 corner (with 1e-9 some
     * cold points needed a KLU re-pivot). newton_core picks the pair. */
    s->lo_beta_steady[0] = 1.0 + 1e-5 / e->size.sc_hpt.s_pr;
    s->lo_beta_steady[1] = 1.0 + 1e-5 / e->size.sc_lpt.s_pr;
    s->lo_beta_trans[0] = 1.0 + 1e-9 / e->size.sc_hpt.s_pr;
    s->lo_beta_trans[1] = 1.0 + 1e-9 / e->size.sc_lpt.s_pr;
    s->lo[X_BH] = s->lo_beta_steady[0];
    s->hi[X_BH] = mdl_map_beta_max(&d->map_hpt) * 1.5;
    s->lo[X_BL] = s->lo_beta_steady[1];
    s->hi[X_BL] = mdl_map_beta_max(&d->map_lpt) * 1.5;
    s->maxstep[X_BH] = s->maxstep[X_BL] = 0.6;
    s->lo[X_WF] = 0.0;
    s->lo[X_A8] = 0.05 * e->size.a8_des_m2;
    s->hi[X_A8] = 5.0 * e->size.a8_des_m2;
    s->maxstep[X_A8] = 0.2;
    s->maxstep[X_WF] = 0.3;
}

int mdl_solver_create(mdl_engine_t *e, char *err, size_t err_len)
{
    struct mdl_solver *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, err_len, "engine solver: out of memory");
        return -1;
    }
    layout(s);
    name_rows(s);
    build_perm(s);
    build_pattern(s);
    set_bounds(e, s);
    klu_memory_install();
    s->arena.base = malloc(KLU_ARENA_BYTES);
    s->arena.size = s->arena.base ? KLU_ARENA_BYTES : 0;
    klu_defaults(&s->common);
    s->sym = klu_analyze(NX, s->ap, s->ai, &s->common);
    if (s->sym && s->sym->nblocks != 1) {
        /* the plain solve has no off-diagonal BTF blocks: one block */
        klu_free_symbolic(&s->sym, &s->common);
        s->common.btf = 0;
        s->sym = klu_analyze(NX, s->ap, s->ai, &s->common);
    }
    if (!s->sym || !s->arena.base) {
        snprintf(err, err_len, "engine solver: klu_analyze failed (status %d)", s->common.status);
        if (s->sym) {
            klu_free_symbolic(&s->sym, &s->common);
        }
        free(s->arena.base);
        free(s);
        return -1;
    }
    e->solver = s;
    if (mdl_cond_create(e) != 0) {
        snprintf(err, err_len, "engine solver: condensed solver layout or memory failed");
        mdl_solver_destroy(e);
        return -1;
    }
    return 0;
}

void mdl_solver_destroy(mdl_engine_t *e)
{
    struct mdl_solver *s = e->solver;
    if (!s) {
        return;
    }
    mdl_cond_destroy(e);
    if (s->num) {
        t_arena = &s->arena;
        klu_free_numeric(&s->num, &s->common);
        t_arena = NULL;
    }
    if (s->sym) {
        klu_free_symbolic(&s->sym, &s->common);
    }
    free(s->arena.base);
    free(s);
    e->solver = NULL;
}

int mdl_engine_jac_pattern(const mdl_engine_t *e, int *n, int *nnz, const int **ap, const int **ai)
{
    if (!e->solver) {
        return -1;
    }
    *n = NX;
    *nnz = e->solver->nnz;
    *ap = e->solver->ap;
    *ai = e->solver->ai;
    return 0;
}

void mdl_solver_residual(mdl_engine_t *e, const double *x, double *r)
{
    struct mdl_solver *s = e->solver;
    for (int b = 0; b < B_COUNT; ++b) {
        s->blk[b].fn(e, x, r, s->eval_out);
    }
}

void mdl_solver_set_eval_out(mdl_engine_t *e, mdl_engine_out_t *o)
{
    e->solver->eval_out = o;
}

void mdl_solver_outputs(mdl_engine_t *e, const double *x, mdl_engine_out_t *out)
{
    struct mdl_solver *s = e->solver;
    double r[NX];
    for (int b = 0; b < B_COUNT; ++b) {
        s->blk[b].fn(e, x, r, out);
    }
}

/* ----- sequential (condensed) evaluation, used by mdl_engine_cond.c -----
 * The blocks are evaluated in their (topological) order; after each block
 * its own outputs (torn stations, component powers) are set to the values it
 * computed, so every "computed minus torn" row is zero by construction and
 * only the free rows remain.  A computed value outside the unknown's bounds
 * is clipped and the clipped amount stays in its row (the iterate is then
 * not a solution, as in the torn scheme). */
bool mdl_solver_seq_pass(mdl_engine_t *e, double *x, double *r, int first, bool out)
{
    struct mdl_solver *s = e->solver;
    mdl_engine_out_t *o = out ? s->eval_out : NULL;
    bool clipped = false;
    s->defer_thrust = true;
    for (int b = first; b < B_COUNT; ++b) {
        const block_t *bk = &s->blk[b];
        bk->fn(e, x, r, o);
        for (int m = 0; m < bk->n_own; ++m) {
            int j = bk->own_x[m], row = bk->own_r[m];
            double v = x[j] + r[row] * s->xs[j];
            if (v >= s->lo[j] && v <= s->hi[j]) {
                x[j] = v;
                r[row] = 0.0;
            } else { /* outside, or NaN (stays in its row) */
                double c = v < s->lo[j] ? s->lo[j] : (v > s->hi[j] ? s->hi[j] : v);
                x[j] = c;
                r[row] = isfinite(v) ? (v - c) / s->xs[j] : v;
                clipped = true;
            }
        }
    }
    s->defer_thrust = false;
    return clipped;
}

void mdl_solver_seq_finish(mdl_engine_t *e)
{
    struct mdl_solver *s = e->solver;
    if (s->eval_out) {
        mdl_nozzle_thrust(&s->noz_in, s->noz_a8_m2, e->data.cd8, e->data.a9_a8_max, e->data.cfg,
                          e->p_amb_pa, &s->noz);
        s->eval_out->fg_n = s->noz.fg_n;
        s->eval_out->a9_m2 = s->noz.a9_m2;
    }
}

int mdl_solver_seq_layout(const mdl_engine_t *e, int *cols, int *rows, int *first, int nmax)
{
    const struct mdl_solver *s = e->solver;
    bool own_x[NX] = {false}, own_r[NX] = {false};
    for (int b = 0; b < B_COUNT; ++b) {
        const block_t *bk = &s->blk[b];
        for (int m = 0; m < bk->n_in; ++m) {
            if (bk->own_row[m] >= 0) {
                own_x[bk->in[m]] = true;
                own_r[bk->own_row[m]] = true;
            }
        }
    }
    int nc = 0, nr = 0;
    for (int j = 0; j < NX; ++j) {
        if (!own_x[j]) {
            if (nc >= nmax) {
                return -1;
            }
            int fb = B_COUNT;
            for (int b = B_COUNT - 1; b >= 0; --b) {
                for (int m = 0; m < s->blk[b].n_in; ++m) {
                    if (s->blk[b].in[m] == j) {
                        fb = b;
                    }
                }
            }
            first[nc] = fb;
            cols[nc++] = j;
        }
        if (!own_r[j]) {
            if (nr >= nmax) {
                return -1;
            }
            rows[nr++] = j;
        }
    }
    return nc == nr ? nc : -1;
}

int mdl_solver_n_blocks(void)
{
    return B_COUNT;
}

void mdl_solver_bounds(mdl_engine_t *e, const double **xs, const double **lo, const double **hi,
                       const double **maxstep)
{
    struct mdl_solver *s = e->solver;
    const double *lob = e->trans.active ? s->lo_beta_trans : s->lo_beta_steady;
    s->lo[X_BH] = lob[0];
    s->lo[X_BL] = lob[1];
    *xs = s->xs;
    *lo = s->lo;
    *hi = s->hi;
    *maxstep = s->maxstep;
}

const char *mdl_solver_row_name(const mdl_engine_t *e, int row)
{
    return (row >= 0 && row < NX) ? e->solver->rname[row] : "?";
}

/* finite-difference Jacobian, block by block, in scaled columns */
static int jacobian(mdl_engine_t *e, double *x, const double *r0, int *passes_x100)
{
    struct mdl_solver *s = e->solver;
    int evals = 0;
    for (int b = 0; b < B_COUNT; ++b) {
        block_t *bk = &s->blk[b];
        for (int m = 0; m < bk->n_in; ++m) {
            int j = bk->in[m];
            if (bk->own_row[m] >= 0) {
                for (int k = 0; k < bk->n_rows; ++k) {
                    if (s->pos[b][m][k] >= 0) {
                        s->ax[s->pos[b][m][k]] = -1.0; /* exact: r = (c - x) / s */
                    }
                }
                continue;
            }
            double xj = x[j];
            double h = 1e-7 * s->xs[j];
            if (xj + h > s->hi[j]) {
                h = -h;
            }
            x[j] = xj + h;
            bk->fn(e, x, s->rt, NULL);
            x[j] = xj;
            ++evals;
            for (int k = 0; k < bk->n_rows; ++k) {
                int row = bk->rows[k];
                s->ax[s->pos[b][m][k]] = (s->rt[row] - r0[row]) / h * s->xs[j];
            }
        }
    }
    *passes_x100 += evals * 100 / B_COUNT;
    s->jac_stamp++;
    return 0;
}

/*
 * Linear algebra (KLU).  klu_analyze once at init (AMD + BTF ordering);
 * klu_factor (partial pivoting) chooses the pivot order, its memory from the
 * solver's arena (no heap after init); later factorisations are
 * klu_refactor on that pivot order (no allocation) with klu_rcond as the
 * check; klu_solve for the Newton steps.
 */
/* fresh pivot order: klu_factor, its memory from the solver's arena */
static int factor_fresh(struct mdl_solver *s)
{
    t_arena = &s->arena;
    if (s->num) {
        klu_free_numeric(&s->num, &s->common);
    }
    s->arena.used = 0;
    s->num = klu_factor(s->ap, s->ai, s->ax, s->sym, &s->common);
    t_arena = NULL;
    s->factor_count++;
    return s->num ? 0 : -1;
}

static int factor(mdl_engine_t *e)
{
    struct mdl_solver *s = e->solver;
    s->upd_abs = 0.0;
    s->ax_abs = 0.0;
    for (int q = 0; q < s->nnz; ++q) {
        s->ax_abs += fabs(s->ax[q]);
    }
    if (s->num && !s->force_repivot) {
        s->refactor_count++;
        if (klu_refactor(s->ap, s->ai, s->ax, s->sym, s->num, &s->common) &&
            klu_rcond(s->sym, s->num, &s->common) && s->common.rcond >= 1e-16) {
            return 0;
        }
    }
    /* first factorisation, or the pivots no longer fit: new pivot order
     * (no heap: the arena; counted, see docs/engine.md) */
    s->force_repivot = false;
    return factor_fresh(s);
}

/* Schubert's sparse Broyden update: the secant condition row by row,
 * restricted to the fixed pattern (L. K. Schubert, Math. Comp. 24, 1970);
 * the exactly known entries (-1 of a block's own torn output) stay fixed and
 * the correction goes to the other entries of the row only (fewer iterations
 * and budget hits than updating them too, docs/engine.md "Benchmark"). */
static void schubert_update(mdl_engine_t *e, const double *x0, const double *x1, const double *r0,
                            const double *r1)
{
    struct mdl_solver *s = e->solver;
    double du[NX];
    for (int j = 0; j < NX; ++j) {
        du[j] = (x1[j] - x0[j]) / s->xs[j];
    }
    double upd = 0.0;
    for (int i = 0; i < NX; ++i) {
        int k0 = s->rp[i], kx = k0 + s->rx[i], k1 = s->rp[i + 1];
        double jd = 0.0, rn = 0.0;
        for (int k = k0; k < kx; ++k) {
            jd += s->ax[s->rq[k]] * du[s->rj[k]];
        }
        for (int k = kx; k < k1; ++k) {
            double d = du[s->rj[k]];
            jd += s->ax[s->rq[k]] * d;
            rn += d * d;
        }
        if (!(rn > 1e-300)) {
            continue;
        }
        int ri = s->iperm[i];
        double c = (r1[ri] - r0[ri] - jd) / rn;
        for (int k = kx; k < k1; ++k) {
            double d = c * du[s->rj[k]];
            s->ax[s->rq[k]] += d;
            upd += fabs(d);
        }
    }
    s->upd_abs += upd;
}

static double norm2(const double *r)
{
    double v = 0.0;
    for (int i = 0; i < NX; ++i) {
        v += r[i] * r[i];
    }
    return v;
}

static double norminf(const double *r, int *arg)
{
    double v = 0.0;
    int a = 0;
    for (int i = 0; i < NX; ++i) {
        double q = fabs(r[i]);
        if (!(q <= v)) { /* NaN counts as worst */
            v = q;
            a = i;
        }
    }
    if (arg) {
        *arg = a;
    }
    return v;
}

unsigned mdl_solver_jac_stamp(const mdl_engine_t *e)
{
    return e->solver->jac_stamp;
}

/* Newton core.  carry: start on the Jacobian (and factorisation) left by the
 * previous call instead of refreshing it; broyden / refresh_ratio as in
 * mdl_solver_opts_t.  x returns the iterate of smallest residual. */
static int newton_core(mdl_engine_t *e, double *x, int max_iter, double tol, bool carry,
                       bool broyden, bool lazy, double refac_rel, double refresh_ratio,
                       double refresh_floor, mdl_solve_status_t *st)
{
    struct mdl_solver *s = e->solver;
    int passes_x100 = 0;
    memset(st, 0, sizeof *st);
    const double *lob = e->trans.active ? s->lo_beta_trans : s->lo_beta_steady;
    s->lo[X_BH] = lob[0];
    s->lo[X_BL] = lob[1];
    for (int i = 0; i < NX; ++i) {
        if (x[i] < s->lo[i]) {
            x[i] = s->lo[i];
        }
        if (x[i] > s->hi[i]) {
            x[i] = s->hi[i];
        }
    }
    mdl_solver_residual(e, x, s->r);
    passes_x100 += 100;
    double f = norm2(s->r);
    double fbest = f;
    memcpy(s->xbest, x, sizeof(double) * NX);
    bool refresh = !(carry && s->num);
    bool refactor = false, tried = false;
    int it;
    for (it = 0; it < max_iter; ++it) {
        int worst;
        double rinf = norminf(s->r, &worst);
        st->max_resid = rinf;
        st->worst_index = worst;
        if (rinf < tol) {
            st->converged = true;
            break;
        }
        if (!isfinite(f)) {
            break;
        }
        if (refresh) {
            jacobian(e, x, s->r, &passes_x100);
            st->jac_refreshes++;
            s->dirty = false;
            if (factor(e) != 0) {
                snprintf(st->message, sizeof st->message, "singular Jacobian (KLU status %d)",
                         s->common.status);
                break;
            }
        } else if (refactor) {
            s->dirty = false;
            s->lazy_refactors++;
            if (factor(e) != 0) {
                jacobian(e, x, s->r, &passes_x100);
                st->jac_refreshes++;
                if (factor(e) != 0) {
                    snprintf(st->message, sizeof st->message, "singular Jacobian (KLU status %d)",
                             s->common.status);
                    break;
                }
            }
        }
        refactor = false;
        for (int i = 0; i < NX; ++i) {
            s->dx[s->perm[i]] = -s->r[i];
        }
        klu_solve(s->sym, s->num, NX, 1, s->dx, &s->common);
        /* step limit and bounds */
        double alpha = 1.0;
        for (int i = 0; i < NX; ++i) {
            double d = s->dx[i] * s->xs[i];
            s->dx[i] = d;
            double lim = s->maxstep[i] * (fabs(x[i]) > s->xs[i] ? fabs(x[i]) : s->xs[i]);
            if (fabs(d) * alpha > lim) {
                alpha = lim / fabs(d);
            }
            if (d < 0.0 && x[i] + alpha * d < s->lo[i]) {
                double a = 0.9 * (s->lo[i] - x[i]) / d;
                alpha = a > 1e-6 ? a : (x[i] > s->lo[i] ? a : alpha);
            }
            if (d > 0.0 && x[i] + alpha * d > s->hi[i]) {
                double a = 0.9 * (s->hi[i] - x[i]) / d;
                alpha = a > 1e-6 ? a : alpha;
            }
        }
        /* backtracking line search on ||r||^2 */
        double fnew = f;
        for (int ls = 0; ls < 8; ++ls) {
            for (int i = 0; i < NX; ++i) {
                double v = x[i] + alpha * s->dx[i];
                s->xt[i] = v < s->lo[i] ? s->lo[i] : (v > s->hi[i] ? s->hi[i] : v);
            }
            mdl_solver_residual(e, s->xt, s->rt);
            passes_x100 += 100;
            fnew = norm2(s->rt);
            if (isfinite(fnew) && fnew < (1.0 - 1e-4 * alpha) * f) {
                break;
            }
            alpha *= 0.5;
        }
        if (!isfinite(fnew)) {
            snprintf(st->message, sizeof st->message, "non-finite residual in line search");
            break;
        }
        double ratio = sqrt(fnew / (f > 0.0 ? f : 1e-300));
        bool poor = !(ratio < refresh_ratio);
        if (poor && refresh_floor > 0.0 && norminf(s->rt, NULL) < refresh_floor) {
            poor = false; /* nearly there: the carried Jacobian will do */
        }
        if (broyden && !poor) {
            schubert_update(e, x, s->xt, s->r, s->rt);
        }
        memcpy(x, s->xt, sizeof(double) * NX);
        memcpy(s->r, s->rt, sizeof(double) * NX);
        f = fnew;
        if (f < fbest) {
            fbest = f;
            memcpy(s->xbest, x, sizeof(double) * NX);
        }
        /* refresh by finite differences when the step contracted poorly;
         * otherwise keep the (Broyden-updated) Jacobian */
        if (lazy) {
            /* real-time scheme: chord steps on the factorisation in hand while
             * the Broyden-updated matrix waits; on poor contraction refactor
             * the updated matrix first, refresh by differences only if that
             * was already tried in this step */
            if (broyden && !poor) {
                s->dirty = true;
            }
            refresh = poor && !(s->dirty && !tried);
            refactor = poor && !refresh;
            tried = tried || refactor;
            continue;
        }
        refresh = poor;
        /* refactorise the updated matrix when the updates add up to more
         * than refac_rel of it (0: after every update); real-time: not again
         * in a call that has refreshed (the factorisation in hand is of a
         * fresh Jacobian; the updates wait for the next step), which takes
         * 2-4 refactorisations of 44 k instructions out of the slowest steps */
        bool fresh = refac_rel > 0.0 && st->jac_refreshes > 0;
        if (!refresh && broyden && !fresh && s->upd_abs > refac_rel * s->ax_abs && factor(e) != 0) {
            refresh = true;
        }
    }
    if (!st->converged && fbest < f) {
        memcpy(x, s->xbest, sizeof(double) * NX); /* best estimate */
        mdl_solver_residual(e, x, s->r);
        passes_x100 += 100;
        st->max_resid = norminf(s->r, &st->worst_index);
    }
    st->iterations = it;
    st->passes = passes_x100 / 100;
    memcpy(st->worst_name, s->rname[st->worst_index], /* names fit, NUL-terminated */
           sizeof st->worst_name < sizeof s->rname[0] ? sizeof st->worst_name : sizeof s->rname[0]);
    st->worst_name[sizeof st->worst_name - 1] = '\0';
    if (!st->converged && st->message[0] == '\0') {
        snprintf(st->message, sizeof st->message,
                 "no convergence after %d iterations: largest residual %s = %.3e", it,
                 s->rname[st->worst_index], st->max_resid);
    }
    return st->converged ? 0 : -1;
}

int mdl_solver_newton(mdl_engine_t *e, double *x, int max_iter, double tol, mdl_solve_status_t *st)
{
    return newton_core(e, x, max_iter, tol, false, e->solver_opts.broyden, false, 0.0,
                       e->solver_opts.refresh_ratio, 0.0, st);
}

int mdl_solver_prepare(mdl_engine_t *e, double *x)
{
    struct mdl_solver *s = e->solver;
    int p = 0;
    mdl_solver_residual(e, x, s->r);
    jacobian(e, x, s->r, &p);
    return factor(e);
}

int mdl_solver_newton_rt(mdl_engine_t *e, double *x, int max_iter, double tol, bool carry,
                         bool broyden, double refresh_ratio, mdl_solve_status_t *st)
{
    return newton_core(e, x, max_iter, tol, carry, broyden, e->trans.lazy, e->trans.refactor_rel,
                       refresh_ratio, e->trans.refresh_floor, st);
}

void mdl_engine_klu_counts(const mdl_engine_t *e, int *factors, int *refactors)
{
    *factors = e->solver ? e->solver->factor_count : 0;
    *refactors = e->solver ? e->solver->refactor_count : 0;
}

void mdl_engine_force_repivot(mdl_engine_t *e)
{
    if (e->solver) {
        e->solver->force_repivot = true;
    }
}

void mdl_engine_klu_arena(const mdl_engine_t *e, size_t *peak_bytes, size_t *size_bytes,
                          long *refused)
{
    const struct mdl_solver *s = e->solver;
    *peak_bytes = s ? s->arena.peak : 0;
    *size_bytes = s ? s->arena.size : 0;
    *refused = s ? s->arena.fails : 0;
}

const char *mdl_engine_matrix_row_name(const mdl_engine_t *e, int row)
{
    if (!e->solver || row < 0 || row >= NX) {
        return "?";
    }
    return e->solver->rname[e->solver->iperm[row]];
}
