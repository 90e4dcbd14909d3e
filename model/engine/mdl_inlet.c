/* Intake: ram recovery of the supersonic intake (MIL-E-5007D standard
 * recovery, 1 - 0.075 (M - 1)^1.35 above Mach 1) times the aircraft inlet's
 * subsonic share (table from the data file) times the engine duct loss. */
#include <math.h>

#include "mdl_engine_comp.h"

double mdl_inlet_recovery(const mdl_engine_data_t *d, double mach)
{
    double ram = 1.0;
    if (mach > 1.0) {
        ram = 1.0 - 0.075 * pow(mach - 1.0, 1.35);
    }
    double ac = d->intake_recovery.n > 0 ? mdl_tab1(&d->intake_recovery, mach) : 1.0;
    return ram * ac * (1.0 - d->dp_inlet_duct);
}

/* Pt2 at intake flow w2: the recovery loss is a dynamic-head loss, so at
 * very small corrected flow (windmilling at Mach 0.08, rest) it fades as
 * (Wc / 0.05 Wc_des)^2 (below 5 % of the design corrected flow only: idle and
 * above keep the tabulated recovery) */
double mdl_inlet_pt2(const mdl_engine_t *e, double w2_kgps)
{
    double wc = w2_kgps * sqrt(e->tt2_k / 288.15) / (e->pt0_pa / 101325.0);
    double wref = 0.05 * e->data.des_w2_kgps * sqrt(e->size.t2_des_k / 288.15) /
                  (e->size.st_des[MDL_ST_2].pt_pa / 101325.0);
    double f = wc / wref;
    f = f < 1.0 ? f * f : 1.0;
    return e->pt0_pa - (e->pt0_pa - e->pt2_pa) * f;
}
