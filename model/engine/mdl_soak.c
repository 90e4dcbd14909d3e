/*
 * Heat soakage: combustor liner, HP and LP turbine metal as lumped heat
 * capacities (m c) behind the gas temperature.  Heat flow gas -> metal
 *     Q = hA (T_gas - T_metal),  hA = (m c / tau_des) (W / W_des)^n
 * (film coefficient ~ Re^0.8, Dittus-Boelter; Walsh & Fletcher ch. 8 "heat
 * soakage", P. P. Walsh, Gas Turbine Performance 2nd ed.).  The heat is taken
 * from the stream leaving the component.  In steady state T_metal = T_gas and
 * Q = 0 exactly, so soakage has no steady effect.  The metal temperature is
 * advanced after each step with the exact solution of the lag at the new gas
 * temperature (unconditionally stable).
 */
#include <math.h>

#include "mdl_engine_comp.h"
#include "mdl_gas.h"

static double ha_wpk(const mdl_engine_t *e, int k, const mdl_station_t *g)
{
    const mdl_engine_data_t *d = &e->data;
    static const int st_des[MDL_SOAK_N] = {MDL_ST_4, MDL_ST_41, MDL_ST_45};
    double w_des = e->size.st_des[st_des[k]].w_kgps;
    double wr = g->w_kgps > 0.0 ? g->w_kgps / w_des : 0.0;
    /* wr^n as exp(n ln wr): the same to rounding, fewer instructions than pow */
    double f = wr > 0.0 ? exp(d->soak_flow_exp * log(wr)) : pow(wr, d->soak_flow_exp);
    return d->soak_mcp_jpk[k] / d->soak_tau_s[k] * f;
}

double mdl_soak_heat_w(const mdl_engine_t *e, int k, const mdl_station_t *g)
{
    if (!e->trans.active || !e->data.soak_on) {
        return 0.0;
    }
    return ha_wpk(e, k, g) * (g->tt_k - e->trans.t_metal_k[k]);
}

void mdl_soak_apply(mdl_station_t *s, double q_w)
{
    if (s->w_kgps <= 1e-9) {
        return;
    }
    /* the heat taken out is a small enthalpy change (|dT| of a few K): the
     * exit temperature from the mean specific heat over the change, cp at the
     * midpoint of a first estimate (error third order in dT: ~1e-5 K for
     * dT = 10 K) instead of a Newton inversion of h(T); q = 0 gives T exactly */
    double dh = q_w / s->w_kgps;
    double t0 = s->tt_k;
    double t1 = t0 - dh / mdl_gas_cp(t0, s->far);
    s->tt_k = t0 - dh / mdl_gas_cp(0.5 * (t0 + t1), s->far);
}

double mdl_soak_advance(const mdl_engine_t *e, int k, const mdl_station_t *g, double dt_s,
                        double *q_w)
{
    double tm = e->trans.t_metal_k[k];
    if (!e->data.soak_on) {
        *q_w = 0.0;
        return g->tt_k;
    }
    double ha = ha_wpk(e, k, g); /* once for both */
    *q_w = e->trans.active ? ha * (g->tt_k - tm) : 0.0;
    return g->tt_k + (tm - g->tt_k) * exp(-ha * dt_s / e->data.soak_mcp_jpk[k]);
}
