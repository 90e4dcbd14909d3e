/* Main burner: total-pressure loss with the square of the corrected flow,
 * combustion efficiency from a Lefebvre-type loading parameter
 * W / (P^1.75 exp(T/300)) (A. H. Lefebvre, Gas Turbine Combustion, theta
 * parameter), normalised at the design point:
 *     eta = 1 - (1 - eta_des) (load / load_des)^n, limited to [eta_min, 1),
 * times a sub-idle factor on Lefebvre's theta = 1 / load (relative to design):
 *     f = 1 - exp(-(theta / theta_des) / theta_sub)
 * Lefebvre's efficiency-theta curve falls steeply at low theta (low pressure,
 * low inlet temperature: poor atomisation and evaporation at light-off and
 * during a start); theta_sub (data file burner.sub_idle_theta, default
 * 0.0125) puts f at 0.995 at SLS idle (theta/theta_des ~ 0.065) and at
 * 0.5-0.9 over a start from light-off (theta/theta_des ~ 0.01-0.03).
 * Atomisation (mdl_burner_atomisation): a pressure atomiser's drop size grows
 * as the fuel pressure drop falls (SMD ~ dP^-0.4, dP ~ WF^2: Lefebvre,
 * Atomization and Sprays), so at start fuel flows the spray evaporates and
 * burns poorly: f_atom = 1 - exp(-WF / (frac WF_des)), burner.atomisation_wf_frac
 * (default 0.008: 0.85 at the 0.02 kg/s light-off flow of the EJ200-class
 * file, 0.998 at SLS idle, 1 at design). */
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
    if (d->burner_theta_sub > 0.0 && l > 0.0) {
        eta *= 1.0 - exp(-1.0 / (l * d->burner_theta_sub));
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

double mdl_burner_atomisation(const mdl_engine_t *e, double wf_kgps)
{
    double ref = e->data.burner_atom_frac * e->size.wf_des_kgps;
    if (!(ref > 0.0)) {
        return 1.0;
    }
    return wf_kgps > 0.0 ? 1.0 - exp(-wf_kgps / ref) : 0.0;
}

/* Fuel carried by the gas stream: at sub-idle flows a fuel flow far above
 * what the air can evaporate and carry (a wet, unlit or flooded combustor)
 * collects and leaves through the combustor drain instead of entering the
 * gas path.  Carried fuel = WF up to 80 % of FAR_CARRY_MAX * W3, then
 * approaching FAR_CARRY_MAX * W3 smoothly (C1); FAR_CARRY_MAX = 0.1 (above
 * stoichiometric: never reached idle and above, where FAR < 0.04). */
#define FAR_CARRY_MAX 0.1

double mdl_burner_fuel_carried(const mdl_station_t *in, double wf_kgps)
{
    double cap = FAR_CARRY_MAX * (in->w_kgps > 0.0 ? in->w_kgps : 0.0);
    if (wf_kgps <= 0.8 * cap) {
        return wf_kgps;
    }
    return cap - 0.2 * cap * exp(-(wf_kgps - 0.8 * cap) / (0.2 * cap));
}
