/* Compressor thermodynamics shared by the fan and the HP compressor:
 * isentropic compression with the real-gas entropy function, efficiency,
 * offtakes at intermediate enthalpy, exact mass and energy balance. */
#include <math.h>

#include "mdl_engine_comp.h"
#include "mdl_gas.h"

double mdl_compressor_kernel(const mdl_station_t *in, double pr, double eff, int n_bleeds,
                             const mdl_bleed_def_t *bl, mdl_station_t *out,
                             mdl_station_t bleed_out[MDL_BLEED_NDEST])
{
    double far = in->far;
    double h_in = mdl_gas_h(in->tt_k, far);
    double t_is = mdl_gas_t_isentropic(in->tt_k, pr, far);
    double h_is = mdl_gas_h(t_is, far);
    /* pr < 1 (a compressor deep in choke while windmilling): the blading
     * expands the flow like a turbine and the efficiency multiplies */
    double h_out = pr >= 1.0 ? h_in + (h_is - h_in) / eff : h_in + (h_is - h_in) * eff;
    /* guesses (speed only): temperature linear in enthalpy between the known points */
    double dh_is = h_is - h_in;
    double t_out = mdl_gas_t_from_h(
        h_out, far, dh_is != 0.0 ? in->tt_k + (t_is - in->tt_k) * (h_out - h_in) / dh_is : t_is);
    double w_b[MDL_BLEED_NDEST] = {0}, wh_b[MDL_BLEED_NDEST] = {0}, wp_b[MDL_BLEED_NDEST] = {0};
    double w_off = 0.0, pw = in->w_kgps * (h_out - h_in);
    for (int i = 0; i < n_bleeds; ++i) {
        double w = bl[i].frac * in->w_kgps;
        double hb = h_in + bl[i].h_frac * (h_out - h_in);
        int d = (int)bl[i].dest;
        w_b[d] += w;
        wh_b[d] += w * hb;
        double prb = bl[i].h_frac == 1.0 ? pr : pow(pr, bl[i].h_frac);
        wp_b[d] += w * in->pt_pa * prb;
        w_off += w;
        pw -= w * (h_out - hb);
    }
    out->w_kgps = in->w_kgps - w_off;
    out->tt_k = t_out;
    out->pt_pa = in->pt_pa * pr;
    out->far = far;
    if (bleed_out) {
        for (int d = 0; d < MDL_BLEED_NDEST; ++d) {
            mdl_station_t *b = &bleed_out[d];
            b->w_kgps = w_b[d];
            b->far = far;
            if (w_b[d] > 0.0) {
                double hb = wh_b[d] / w_b[d], dh_io = h_out - h_in;
                b->tt_k = mdl_gas_t_from_h(
                    hb, far,
                    dh_io != 0.0 ? in->tt_k + (t_out - in->tt_k) * (hb - h_in) / dh_io : t_out);
                b->pt_pa = wp_b[d] / w_b[d];
            } else {
                b->tt_k = t_out;
                b->pt_pa = out->pt_pa;
            }
        }
    }
    return pw;
}
