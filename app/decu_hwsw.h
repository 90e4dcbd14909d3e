/* DECU HW/SW interface (140 Hz, the minor frame: docs/actuators.md, Fig. 3).
 *
 * From the 70 Hz demands to the wire: fuel flows to valve positions through
 * the calibration tables (main metering valve: metered flow at the MFMU's
 * regulated drop; reheat zones: zone flow at the ABFCU's drop), then one
 * position loop per actuator, torque-motor current
 *   i = kp (x_dem - x) + integral(ki (x_dem - x)),  saturated at +/-tm_max_ma,
 * from the LVDT feedback; a stale or invalid feedback gives null current
 * (the servo holds) and is counted.  Discretes pass through from the logic. */
#ifndef DECU_HWSW_H
#define DECU_HWSW_H

#include <stdbool.h>
#include <stdint.h>

#include "decu_ctl.h"
#include "decu_inproc.h"
#include "decu_logic.h"
#include "decu_tab.h"

typedef enum {
    DECU_ACT_MMV = 0,
    DECU_ACT_RH0,
    DECU_ACT_RH1,
    DECU_ACT_VIGV,
    DECU_ACT_NOZ,
    DECU_ACT_N
} decu_act_t;

typedef struct {
    float kp_ma;   /* mA per unit stroke fraction of error */
    float ki_ma_s; /* mA per unit error per s (0: proportional only) */
} decu_loop_gain_t;

typedef struct {
    decu_loop_gain_t loop[DECU_ACT_N];
    float tm_max_ma;      /* current saturation (the DBC range of the currents) */
    float int_max_ma;     /* integral part limit */
    decu_tab_t mmv_cal;   /* stroke fraction -> metered flow kg/s (ascending) */
    decu_tab_t rh_cal[2]; /* per zone: stroke fraction -> zone flow kg/s */
} decu_hwsw_params_t;

typedef struct {
    float dem_frac[DECU_ACT_N]; /* position demands */
    float cur_ma[DECU_ACT_N];   /* torque-motor currents */
    float integ_ma[DECU_ACT_N];
    /* discretes on the wire */
    bool hpsov_open;
    bool lp_pump_on;
    bool start_valve_open;
    bool ign_a_on;
    bool ign_b_on;
    bool ign_rh_on;
    bool rh_pump_on;
    bool rh_sov_open;
    uint32_t fb_invalid[DECU_ACT_N]; /* frames with no valid feedback */
} decu_hwsw_t;

void decu_hwsw_init(decu_hwsw_t *h);
/* One 140 Hz step (dt_s = 1/140). */
void decu_hwsw_step(decu_hwsw_t *h, const decu_hwsw_params_t *p, const decu_demands_t *d,
                    const decu_logic_t *lg, const decu_meas_t *m, float dt_s);
/* One position loop (exposed for the tests): current for demand and
 * feedback; *integ is the integral state. */
float decu_hwsw_loop(const decu_loop_gain_t *g, float tm_max_ma, float int_max_ma, float dem,
                     float pos, bool pos_ok, float *integ, float dt_s);
/* The LVDT feedback position of actuator A in the measurements (stroke
 * fraction 0..1 and its validity): the one mapping from decu_act_t to the
 * ENG_ACT_POS / ENG_RH_POS signals, used by the position loops here and by
 * the actuator check (decu_mon_act.c).  DECU_ACT_N gives the MMV's. */
const decu_sig_t *decu_hwsw_act_pos(const decu_meas_t *m, decu_act_t a);
/* Main fuel demand to metering valve position via the calibration table. */
float decu_hwsw_mmv_frac(const decu_hwsw_params_t *p, float wf_kgps);

#endif /* DECU_HWSW_H */
