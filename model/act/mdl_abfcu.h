/* ABFCU, afterburner (reheat) fuel control unit.
 *
 * The chain of the MFMU for reheat fuel, per metering zone z (MDL_ABFCU_NZONE
 * zones, each with its own torque motor, servo valve and metering valve):
 *   i_ma[z] --> torque motor + servo valve (lag, q ~ u * sqrt(dP_servo))
 *           --> metering valve piston (x = integral q / A, end stops)
 *           --> W_z = table_z(x_z, dP_meter)
 * A pressure-drop regulator holds dP_meter at dp_set_pa while the reheat pump
 * can deliver it; the reheat pump (gearbox-driven, clutched in by pump_on,
 * engagement lag tau_pump_s) delivers at most w_pump_ref_kgps * N2/n2_ref_rpm;
 * the reheat shut-off valve (sov_open) is in series with all zones.
 * Servo supply: HP fuel (p_supply_pa - p_return_pa), from the MFMU.
 * Hydraulic loop: servo-valve lag 0.5 ms and valve gain 0.2 m/s at full
 * opening; closed by the DECU's proportional law with Kp = 8 mA/mm the loop
 * is tau s^2 + s + K = 0 with K = 160 1/s and characteristic frequency
 * sqrt(K/tau)/(2 pi) = 90 Hz, the "around 100 Hz" of the paper.  Sampled at
 * 70 Hz it is unstable, at 140 Hz stable (docs/actuators.md, Fig. 3). */
#ifndef MDL_ABFCU_H
#define MDL_ABFCU_H

#include "mdl_act_common.h"

#define MDL_ABFCU_NZONE 2 /* zone 0: core (primary) gutter, zone 1: bypass (outer) */
#define MDL_ABFCU_NX    6
#define MDL_ABFCU_NDP   5

typedef struct {
    mdl_act_ram_params_t valve[MDL_ABFCU_NZONE];
    double tab_x_m[MDL_ABFCU_NX]; /* shared grid, fraction of each zone's stroke times stroke */
    double tab_dp_pa[MDL_ABFCU_NDP];
    double tab_wf_kgps[MDL_ABFCU_NZONE][MDL_ABFCU_NX * MDL_ABFCU_NDP];
    double dp_set_pa;
    double tau_dpreg_s;
    double rho_kgpm3;
    double w_pump_ref_kgps; /* reheat pump delivery at n2_ref_rpm */
    double n2_ref_rpm;
    double tau_pump_s; /* clutch engagement / spool-up lag */
    double pump_eff;
    double pump_churn_w;      /* drag power when engaged, at n2_ref */
    double k_nozzle_papkgps2; /* spray bars: dp = k * W^2 (total flow) */
    double tau_sov_s;         /* reheat shut-off valve travel lag */
} mdl_abfcu_params_t;

typedef struct {
    double i_ma[MDL_ABFCU_NZONE]; /* zone metering torque-motor currents, mA */
    int pump_on;                  /* reheat pump engage */
    int sov_open;                 /* reheat shut-off valve open */
    double n2_rpm;
    double p_supply_pa; /* servo supply (HP fuel) */
    double p_return_pa; /* servo return and pump inlet (LP) */
    double p_jp_pa;     /* jet-pipe pressure at the spray bars */
} mdl_abfcu_in_t;

typedef struct {
    double x_m[MDL_ABFCU_NZONE];
    double x_frac[MDL_ABFCU_NZONE];
    double wf_zone_kgps[MDL_ABFCU_NZONE];
    double wf_total_kgps;
    double wf_avail_kgps;
    double dp_meter_pa;
    double p_pump_pa;
    double pump_power_w;
    double pump_eng; /* 0..1 */
    double sov_pos;  /* 0..1 */
    int pump_limited;
} mdl_abfcu_out_t;

typedef struct {
    mdl_act_ram_state_t valve[MDL_ABFCU_NZONE];
    double dp_meter_pa;
    double pump_eng;
    double sov_pos;
    double a_sub[MDL_ABFCU_NZONE];
    double a_dp, a_pump, a_sov;
} mdl_abfcu_state_t;

void mdl_abfcu_params_default(mdl_abfcu_params_t *p);
const char *mdl_abfcu_params_bad(const mdl_abfcu_params_t *p);
/* Valves at their zero stop, pump out, shut-off valve shut. */
int mdl_abfcu_init(mdl_abfcu_state_t *s, const mdl_abfcu_params_t *p);
int mdl_abfcu_step(mdl_abfcu_state_t *s, const mdl_abfcu_params_t *p, const mdl_abfcu_in_t *in,
                   mdl_abfcu_out_t *out, double dt_s);
double mdl_abfcu_table_wf(const mdl_abfcu_params_t *p, int zone, double x_m, double dp_pa);

#endif
