/* DECU protection output stage (see decu_mon_prot.h). */
#include "decu_mon_prot.h"

#include <string.h>

#include "decu_tab.h"

void decu_mon_prot_init(decu_mon_prot_t *p)
{
    (void)memset(p, 0, sizeof *p);
}

void decu_mon_prot_step(decu_mon_prot_t *p, const decu_demands_t *d, const decu_mon_evt_t *e,
                        const decu_mon_act_t *a, const decu_mon_comms_t *c,
                        const decu_hwsw_params_t *hp)
{
    if (c->eng_lost) {
        p->held = true; /* fail-fixed: the last good frame's demands */
        p->held_frames++;
        return;
    }
    p->held = false;
    p->d = *d;
    p->d.wf_dem_kgps = d->wf_dem_kgps * e->wf_factor;
    p->d.noz_dem_frac = decu_clampf(d->noz_dem_frac + e->noz_open_frac, 0.0f, 1.0f);
    if (a->fail[DECU_ACT_MMV] != (uint8_t)DECU_ACTF_NONE) {
        p->d.wf_dem_kgps = decu_tab_lookup(&hp->mmv_cal, a->hold_frac[DECU_ACT_MMV]);
    }
    /* over-temperature: the reduced fuel limit, over a held metering valve
     * too (a slow valve still moves: the turbine comes first) */
    if ((e->wf_cap_kgps > 0.0f) && (p->d.wf_dem_kgps > e->wf_cap_kgps)) {
        p->d.wf_dem_kgps = e->wf_cap_kgps;
    }
    if (a->fail[DECU_ACT_VIGV] != (uint8_t)DECU_ACTF_NONE) {
        p->d.vigv_dem_frac = a->hold_frac[DECU_ACT_VIGV];
    }
    if (a->fail[DECU_ACT_NOZ] != (uint8_t)DECU_ACTF_NONE) {
        p->d.noz_dem_frac = a->hold_frac[DECU_ACT_NOZ];
    }
}
