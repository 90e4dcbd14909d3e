/* Splitter and bypass duct: adiabatic total-pressure loss scaling with the
 * square of the corrected flow parameter W sqrt(Tt)/Pt (dynamic head). */
#include <math.h>

#include "mdl_engine_comp.h"

double mdl_duct_loss(double dp_des, double wc_des, const mdl_station_t *in)
{
    double wc = in->w_kgps * sqrt(in->tt_k) / in->pt_pa;
    double q = wc / wc_des;
    double dp = dp_des * q * q;
    return dp > 0.5 ? 0.5 : dp;
}

void mdl_duct_kernel(const mdl_station_t *in, double dp_rel, mdl_station_t *out)
{
    *out = *in;
    out->pt_pa = in->pt_pa * (1.0 - dp_rel);
}
