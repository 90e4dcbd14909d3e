/* ISA atmosphere (ICAO Doc 7488 / ISO 2533 layers to 32 km) with a temperature
 * deviation, and the free-stream total state with real-gas properties. */
#include <math.h>

#include "mdl_engine_comp.h"
#include "mdl_gas.h"

void mdl_atmos_isa(double alt_m, double disa_k, double *t_k, double *p_pa)
{
    const double g0 = 9.80665, r = 287.05287;
    double h = alt_m < -1000.0 ? -1000.0 : (alt_m > 32000.0 ? 32000.0 : alt_m);
    double t, p;
    if (h <= 11000.0) {
        t = 288.15 - 0.0065 * h;
        p = 101325.0 * pow(t / 288.15, g0 / (0.0065 * r));
    } else if (h <= 20000.0) {
        t = 216.65;
        p = 22632.06 * exp(-g0 * (h - 11000.0) / (r * t));
    } else {
        t = 216.65 + 0.001 * (h - 20000.0);
        p = 5474.889 * pow(t / 216.65, -g0 / (0.001 * r));
    }
    *t_k = t + disa_k;
    *p_pa = p; /* a temperature deviation does not change the pressure-altitude relation */
}

void mdl_freestream(double t_k, double p_pa, double mach, double *tt_k, double *pt_pa,
                    double *v_mps)
{
    double v = mach * sqrt(mdl_gas_gamma(t_k, 0.0) * mdl_gas_r(0.0) * t_k);
    double h0 = mdl_gas_h(t_k, 0.0) + 0.5 * v * v;
    double tt = mdl_gas_t_from_h(h0, 0.0, t_k * (1.0 + 0.2 * mach * mach));
    *tt_k = tt;
    *pt_pa = p_pa * exp((mdl_gas_phi(tt, 0.0) - mdl_gas_phi(t_k, 0.0)) / mdl_gas_r(0.0));
    *v_mps = v;
}
