/* HP compressor with customer bleed and turbine cooling-air offtakes.  Off the
 * tabulated map the work comes from mdl_compressor_offmap (docs/engine.md,
 * "Sub-idle and zero speed"). */
#include <math.h>

#include "mdl_engine_comp.h"

void mdl_hpc_eval(const mdl_engine_t *e, const mdl_station_t *in, double n2_rel, double rline,
                  mdl_hpc_res_t *r)
{
    const mdl_engine_data_t *d = &e->data;
    const mdl_map_scale_t *sc = &e->size.sc_hpc;
    double nc = n2_rel / sqrt(in->tt_k / e->size.t21_des_k);
    double spd = nc * sc->s_speed;
    double wc, pr, eff, wcs, prs;
    mdl_map_lookup(&d->map_hpc, spd, rline, &wc, &pr, &eff);
    mdl_map_surge(&d->map_hpc, spd, &wcs, &prs);
    r->nc_map = spd;
    r->wc_kgps = sc->s_wc * wc;
    if (e->trans.active) { /* malfunction hook: degraded compressor */
        r->wc_kgps *= 1.0 + e->trans.in.malf.hpc_flow_delta + e->trans.surge_dw;
    }
    r->wmap_kgps = r->wc_kgps * (in->pt_pa / 101325.0) / sqrt(in->tt_k / 288.15);
    double pr_surge = 1.0 + sc->s_pr * (prs - 1.0);
    double deff = e->trans.active ? e->trans.in.malf.hpc_eff_delta + e->trans.surge_deff : 0.0;
    /* malfunction hook: weak turbine cooling (blocked or leaking cooling air):
     * the cooling offtakes to the turbines scale, the rest is unchanged */
    const mdl_bleed_def_t *bl = d->bleeds;
    mdl_bleed_def_t bl_malf[MDL_MAX_BLEEDS];
    double cf = e->trans.active ? e->trans.in.malf.cooling_factor : 0.0;
    if (cf > 0.0) {
        for (int i = 0; i < d->n_bleeds; ++i) {
            bl_malf[i] = d->bleeds[i];
            if (bl_malf[i].dest != MDL_BLEED_OVERBOARD) {
                bl_malf[i].frac *= cf;
            }
        }
        bl = bl_malf;
    }
    double s_ref, b_ref;
    if (mdl_map_offmap_ref(&d->map_hpc, spd, rline, &s_ref, &b_ref)) {
        /* off the tabulated map: torque-finite work branch (mdl_compressor_offmap) */
        double wr, prr, er, prx, dh;
        mdl_map_lookup(&d->map_hpc, s_ref, b_ref, &wr, &prr, &er);
        mdl_map_lookup(&d->map_hpc, s_ref, rline > b_ref ? rline : b_ref, NULL, &prx, NULL);
        double k = spd > 0.0 ? spd / s_ref : 0.0, nu = wc / wr;
        r->eff = sc->s_eff * er + deff;
        r->pr = mdl_compressor_offmap(in, 1.0 + sc->s_pr * (prr - 1.0), r->eff,
                                      1.0 + sc->s_pr * (prx - 1.0), k, nu, &dh);
        r->sm_pct = 100.0 * ((pr_surge / r->pr) * (wc / wcs) - 1.0);
        r->pw_w = mdl_compressor_kernel_dh(in, r->pr, dh, d->n_bleeds, bl, &r->out, r->bleed);
        return;
    }
    r->pr = 1.0 + sc->s_pr * (pr - 1.0);
    if (r->pr < MDL_COMP_PR_MIN) {
        r->pr = MDL_COMP_PR_MIN;
    }
    r->eff = sc->s_eff * eff + deff;
    if (r->eff < 0.2) {
        r->eff = 0.2;
    }
    r->sm_pct = 100.0 * ((pr_surge / r->pr) * (wc / wcs) - 1.0);
    r->pw_w = mdl_compressor_kernel(in, r->pr, r->eff, d->n_bleeds, bl, &r->out, r->bleed);
}
