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
