/* Main burner: total-pressure loss with the square of the corrected flow,
 * combustion efficiency from a Lefebvre-type loading parameter
 * W / (P^1.75 exp(T/300)) (A. H. Lefebvre, Gas Turbine Combustion, theta
 * parameter), normalised at the design point:
 *     eta = 1 - (1 - eta_des) (load / load_des)^n, limited to [eta_min, 1). */
#include <math.h>

#include "mdl_engine_comp.h"
#include "mdl_gas.h"

double mdl_burner_loading(const mdl_station_t *in)
{
    double p_bar = in->pt_pa / 1e5;
    return in->w_kgps / (pow(p_bar, 1.75) * exp(in->tt_k / 300.0));
}

double mdl_burner_efficiency(const mdl_engine_t *e, const mdl_station_t *in)
{
    const mdl_engine_data_t *d = &e->data;
    double l = mdl_burner_loading(in) / e->size.burner_load_des;
    double eta = 1.0 - (1.0 - d->eta_burner_des) * pow(l, d->burner_load_exp);
    if (eta < d->eta_burner_min) {
        eta = d->eta_burner_min;
    }
    return eta;
}

void mdl_burner_kernel(const mdl_station_t *in, double wf_kgps, double eta, double lhv_jpkg,
                       double dp_rel, mdl_station_t *out)
{
    double wfuel = mdl_gas_fuel_of(in->w_kgps, in->far) + wf_kgps;
    out->w_kgps = in->w_kgps + wf_kgps;
    out->far = mdl_gas_far_of(out->w_kgps, wfuel);
    double h_in = mdl_gas_h(in->tt_k, in->far);
    double h = (in->w_kgps * h_in + wf_kgps * eta * lhv_jpkg) / out->w_kgps;
    /* guess (speed only): the enthalpy rise over a mean hot-gas cp of 1250 J/(kg K) */
    out->tt_k = mdl_gas_t_from_h(h, out->far, in->tt_k + (h - h_in) / 1250.0);
    out->pt_pa = in->pt_pa * (1.0 - dp_rel);
}

double mdl_burner_eta_oxygen_cap(const mdl_station_t *in, double wf_kgps, double eta)
{
    /* no more fuel burns than the oxygen allows: beyond stoichiometric the
     * excess passes unburnt (rich extinction of the excess) */
    if (wf_kgps <= 0.0) {
        return eta;
    }
    double fuel = mdl_gas_fuel_of(in->w_kgps, in->far);
    double avail = MDL_GAS_FAR_STOICH * (in->w_kgps - fuel) - fuel;
    avail = avail > 0.0 ? avail : 0.0;
    return eta * wf_kgps > avail ? avail / wf_kgps : eta;
}
