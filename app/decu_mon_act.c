/* DECU actuator model check (see decu_mon_act.h). */
#include "decu_mon_act.h"

#include <string.h>

#include "decu_log.h"

#define DT_S (1.0f / 140.0f)

/* Reference model and limits per loop (decu_act_t order).  The model moves
 * at the slowest rate a healthy loop must reach (a quarter to a third of
 * the fastest moves in the start/slam traces: MMV 5, reheat zones 8.5,
 * VIGV 0.8, nozzle 1.0 stroke/s), and the check is one-sided: a loop is
 * late when its position is farther from the demand than the model by
 * more than the tolerance (a healthy loop is ahead of the model). */
typedef struct {
    float tau_s;
    float v_max;
    float tol;
    uint32_t confirm;
} act_cfg_t;

static const char *const k_names[DECU_ACT_N] = {"MMV", "RH0", "RH1", "VIGV", "NOZ"};

const char *decu_mon_act_name(uint32_t act)
{
    return (act < (uint32_t)DECU_ACT_N) ? k_names[act] : "?";
}

void decu_mon_act_init(decu_mon_act_t *a)
{
    (void)memset(a, 0, sizeof *a);
}

static float absf(float v)
{
    return (v < 0.0f) ? -v : v;
}

void decu_mon_act_step(decu_mon_act_t *a, const float dem_frac[DECU_ACT_N], const decu_meas_t *m,
                       bool in_duty, decu_fault_t *f, uint32_t frame, const decu_fault_freeze_t *ff)
{
    static const act_cfg_t k_act[DECU_ACT_N] = {
        /* MMV  */ {0.03f, 1.5f, 0.10f, 42u},
        /* RH0  */ {0.03f, 2.0f, 0.12f, 42u},
        /* RH1  */ {0.03f, 2.0f, 0.12f, 42u},
        /* VIGV */ {0.05f, 0.25f, 0.08f, 70u},
        /* NOZ  */ {0.05f, 0.30f, 0.08f, 70u},
    };
    for (uint32_t i = 0u; i < (uint32_t)DECU_ACT_N; i++) {
        const act_cfg_t *c = &k_act[i];
        const decu_sig_t *pos = decu_hwsw_act_pos(m, (decu_act_t)i);
        if (a->fail[i] != (uint8_t)DECU_ACTF_NONE) {
            continue;
        }
        /* unpowered (engine below 50 % N2: no servo pressure), not in duty
         * (HP shut-off valve closed: no fuel scheduled) or no valid
         * feedback: not checked, the model restarts at the position */
        if (!pos->ok || !in_duty || !m->n2_rpm.ok || (m->n2_pct < 50.0f)) {
            a->primed[i] = false;
            a->frames[i] = 0u;
            continue;
        }
        if (!a->primed[i]) {
            a->x_ref[i] = pos->v;
            a->primed[i] = true;
        }
        const float step = c->v_max * DT_S;
        float dx = ((dem_frac[i] - a->x_ref[i]) * DT_S) / c->tau_s;
        dx = (dx > step) ? step : ((dx < -step) ? -step : dx);
        a->x_ref[i] += dx;
        if (absf(dem_frac[i] - pos->v) > (absf(dem_frac[i] - a->x_ref[i]) + c->tol)) {
            if (a->frames[i] == 0u) {
                a->pos0[i] = pos->v;
            }
            a->frames[i]++;
        } else {
            a->frames[i] = 0u;
        }
        if (a->frames[i] >= c->confirm) {
            const bool jam = absf(pos->v - a->pos0[i]) < 0.005f;
            a->fail[i] = jam ? (uint8_t)DECU_ACTF_JAM : (uint8_t)DECU_ACTF_SLOW;
            a->hold_frac[i] = pos->v;
            (void)decu_fault_record(
                f, (uint16_t)(DECU_FAULT_CLASS_ACT + (i * 8u) + (uint32_t)a->fail[i]), frame, ff);
            decu_log(DECU_LOG_WARN,
                     "monitor: actuator %s %s (position %.3f, model %.3f, demand %.3f), frame %u: "
                     "held",
                     k_names[i], jam ? "jammed" : "slow", (double)pos->v, (double)a->x_ref[i],
                     (double)dem_frac[i], frame);
        }
    }
    a->any_fail = false;
    for (uint32_t i = 0u; i < (uint32_t)DECU_ACT_N; i++) {
        a->any_fail = a->any_fail || (a->fail[i] != (uint8_t)DECU_ACTF_NONE);
    }
    a->rh_inhibit = (a->fail[DECU_ACT_NOZ] != (uint8_t)DECU_ACTF_NONE) ||
                    (a->fail[DECU_ACT_RH0] != (uint8_t)DECU_ACTF_NONE) ||
                    (a->fail[DECU_ACT_RH1] != (uint8_t)DECU_ACTF_NONE);
}
