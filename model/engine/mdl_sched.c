/* Steady-state control schedules: the DECU's laws as data (mdl_sched_t),
 * evaluated by plain table look-ups so the firmware can be generated from
 * the same source. */
#include "mdl_engine_comp.h"

double mdl_sched_n1c_demand(const mdl_sched_t *s, double pla_deg)
{
    double p = pla_deg > s->pla_max_dry_deg ? s->pla_max_dry_deg : pla_deg;
    return mdl_tab1(&s->n1c_dem_pct, p);
}

double mdl_sched_vigv(const mdl_sched_t *s, double n1c_pct)
{
    return mdl_tab1(&s->vigv_deg, n1c_pct);
}

double mdl_sched_fan_rline(const mdl_sched_t *s, double n1c_pct)
{
    return mdl_tab1(&s->fan_rline, n1c_pct);
}

double mdl_sched_rh_far(const mdl_sched_t *s, double pla_deg)
{
    if (pla_deg < s->pla_min_rh_deg) {
        return 0.0;
    }
    return mdl_tab1(&s->rh_far, pla_deg);
}
