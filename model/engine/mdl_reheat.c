/* Reheat jet pipe: fuel burnt with an efficiency, a cold loss (flame holders,
 * with the square of the corrected flow) and a hot (Rayleigh) loss that grows
 * with the temperature rise. */
#include <math.h>

#include "mdl_engine_comp.h"
#include "mdl_gas.h"

void mdl_reheat_kernel(const mdl_station_t *in, double wfr_kgps, double eta, double lhv_jpkg,
                       double dp_cold, double dp_hot_des, double t_ratio_des, mdl_station_t *out)
{
    mdl_burner_kernel(in, wfr_kgps, eta, lhv_jpkg, 0.0, out);
    double dp_hot = 0.0;
    if (t_ratio_des > 1.0 && out->tt_k > in->tt_k) {
        dp_hot = dp_hot_des * (out->tt_k / in->tt_k - 1.0) / (t_ratio_des - 1.0);
    }
    double dp = dp_cold + dp_hot;
    out->pt_pa = in->pt_pa * (1.0 - (dp > 0.5 ? 0.5 : dp));
}

double mdl_reheat_eval(const mdl_engine_t *e, const mdl_station_t *in, double wfr_kgps,
                       mdl_station_t *out)
{
    const mdl_engine_data_t *d = &e->data;
    double wc = in->w_kgps * sqrt(in->tt_k) / in->pt_pa;
    double q = wc / e->size.wc6_des;
    double eta = wfr_kgps > 0.0 ? mdl_burner_eta_oxygen_cap(in, wfr_kgps, d->eta_rh_des) : 1.0;
    double tr_des = d->des_t7_k / e->size.st_des[MDL_ST_6].tt_k;
    mdl_reheat_kernel(in, wfr_kgps, eta, d->lhv_jpkg, d->dp_rh_cold * q * q, d->dp_rh_hot * q * q,
                      tr_des, out);
    return eta;
}
