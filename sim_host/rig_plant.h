/* rig_plant: the plant of one engine as the rig runs it (docs/rig.md).
 *
 * One rig_plant_t per engine, fully independent (two instances in the rig):
 *   DECU torque-motor currents and discretes (rig_plant_cmd_t)
 *     -> actuators MFMU, ABFCU, VACU, NACU (140 Hz, every minor frame)
 *     -> metered main fuel, reheat fuel (through the plant's reheat light /
 *        extinction logic), guide-vane angle, nozzle area, pump power
 *     -> transient engine model (70 Hz, even minor frames, mean of the two
 *        minor frames' actuator outputs)
 *     -> subsystems (140 Hz, model/sub): oil system, hydraulic supply,
 *        vibration, driven by the engine and fuel system
 *     -> sensor lanes (140 Hz) and feedback discretes -> rig_eio packs them.
 * Pure computation after init: no I/O, no clock, no allocation in
 * rig_plant_step (tested). The engine model allocates its solver memory in
 * rig_plant_init. */
#ifndef RIG_PLANT_H
#define RIG_PLANT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "mdl_abfcu.h"
#include "mdl_engine.h"
#include "mdl_hyd.h"
#include "mdl_mfmu.h"
#include "mdl_nacu.h"
#include "mdl_oil.h"
#include "mdl_sens.h"
#include "mdl_vacu.h"
#include "mdl_vib.h"

#define RIG_PLANT_MINOR_HZ   140
#define RIG_PLANT_DT_MINOR_S (1.0 / 140.0)
#define RIG_PLANT_DT_MAJOR_S (1.0 / 70.0)

/* What the DECU drives (decoded from DECU_TM_CURRENTS(_RH), DECU_DISCRETES). */
typedef struct {
    double i_mmv_ma, i_rh_ma[2], i_vigv_ma, i_noz_ma;
    bool hpsov_open, start_valve_open, ign_a_on, ign_b_on, ign_rh_on, rh_pump_on, rh_sov_open,
        lp_pump_on;
} rig_plant_cmd_t;

/* Flight condition and aircraft demands (from the scenario). */
typedef struct {
    double alt_m, mach, disa_k;
    double pw_accessory_w; /* aircraft accessory power from the HP gearbox */
} rig_plant_env_t;

/* Plant data beyond the model defaults (rig_plant_params_default). */
typedef struct {
    double p_lp_on_pa;        /* LP (boost) pump delivery, absolute */
    double p_lp_off_pa;       /* LP pump off: tank head */
    double tau_start_valve_s; /* air-starter valve travel */
    double ats_gear_ratio;    /* starter turbine rpm per N2 rpm while engaged */
    double tau_ats_rundown_s;
    double rh_far_light;      /* reheat lights (igniter on, main flame) at this jet-pipe FAR */
    double rh_far_lean;       /* and goes out below this one */
    double rh_far_full;       /* flame detector full scale */
    double rh_spread_s;       /* light-up: the flame front crosses the gutters in this time */
    double q_hyd_demand_m3ps; /* aircraft hydraulic users' demand (default 5 l/min) */
    double pjp_xdcr_fc_hz;    /* jet-pipe pressure transducer bandwidth (buzz / screech) */
    double flame_det_fc_hz;   /* reheat flame detector bandwidth (flicker) */
    uint32_t seed;            /* sensor noise seed */
} rig_plant_params_t;

/* Engine state for SIM_QUICKSTART (values of the DBC enum). */
enum {
    RIG_QS_SHUTDOWN = 0,
    RIG_QS_WINDMILL = 1,
    RIG_QS_IDLE = 2,
    RIG_QS_RUNNING = 3,
    RIG_QS_REHEAT = 4,
};

typedef struct {
    int engine_state;
    bool reheat_lit;
    double wf_kgps, noz_frac, vigv_frac, wfr_kgps;
} rig_plant_qs_t;

/* Malfunctions the scenario may insert (sensor failures: rig_plant_set_sensor_fail). */
typedef struct {
    mdl_malf_t engine; /* engine hooks (starter, flame-out, HPC, surge, stall, fan surge,
                          cooling); the one-shots are consumed by the next engine step */
    bool vigv_jam, noz_jam, mmv_jam;
    double vigv_slow, noz_slow, mmv_slow; /* slow actuator: 0 nominal, else rate factor */
    bool rh_no_light;                     /* reheat igniter ineffective */
    bool rh_extinguish; /* one-shot: the reheat flame goes out; no relight until the
                           reheat igniter has been off and comes on again */
    /* reheat combustion instabilities while the reheat burns: jet-pipe
     * pressure oscillation (amplitude / mean Pt6) at the frequency, flame
     * detector flicker */
    double rh_buzz_amp, rh_buzz_hz;
    double rh_screech_amp, rh_screech_hz;
    double start_fuel_factor; /* start-fuel orifice flow factor (0 nominal): rich start */
    bool start_valve_fail;    /* air-starter valve stuck shut: no starter air */
    double mmv_runaway_ma;    /* metering-valve driver failed: this torque-motor current
                                 (mA, > 0 opening) instead of the DECU's (0 nominal) */
    mdl_oil_malf_t oil;
    bool hyd_pump_fail;
    mdl_vib_malf_t vib;
} rig_plant_malf_t;

typedef struct {
    long engine_steps, budget_hits, rh_lights, rh_extinctions;
    long rh_malf_extinctions; /* of those, by the rh_extinguish malfunction */
} rig_plant_stats_t;

typedef struct {
    /* data */
    rig_plant_params_t prm;
    mdl_mfmu_params_t mfmu_p;
    double start_fn_nom; /* start-fuel orifice of the healthy plant (mfmu_p scales it) */
    mdl_abfcu_params_t abfcu_p;
    mdl_vacu_params_t vacu_p;
    mdl_nacu_params_t nacu_p;
    mdl_sens_params_t sens_p;
    mdl_oil_params_t oil_p;
    mdl_hyd_params_t hyd_p;
    mdl_vib_params_t vib_p;
    /* state */
    mdl_engine_t eng;
    bool eng_open;
    mdl_trans_in_t tin;
    mdl_trans_out_t tout;
    mdl_solve_status_t st;
    mdl_mfmu_state_t mfmu;
    mdl_abfcu_state_t abfcu;
    mdl_vacu_state_t vacu;
    mdl_nacu_state_t nacu;
    mdl_sens_state_t sens;
    mdl_oil_state_t oil;
    mdl_hyd_state_t hyd;
    mdl_vib_state_t vib;
    mdl_oil_out_t oil_o;
    mdl_hyd_out_t hyd_o;
    mdl_vib_out_t vib_o;
    mdl_mfmu_out_t mfmu_o;
    mdl_abfcu_out_t abfcu_o;
    mdl_vacu_out_t vacu_o;
    mdl_nacu_out_t nacu_o;
    mdl_sens_out_t sens_o;
    rig_plant_env_t env;
    rig_plant_malf_t malf;
    double p_hp_prev_pa;
    double start_valve_pos; /* 0..1 */
    double ats_rpm;
    bool rh_lit;
    bool rh_lockout;            /* extinguished by the malfunction: waits for a new light-up */
    bool ign_rh_prev;           /* reheat igniter command of the last engine step */
    double wfr_engine_kgps;     /* reheat fuel burnt (0 unless lit) */
    double rh_burn_frac;        /* share of the reheat fuel the flame front has reached, 0..1 */
    double pjp_ac_pa, flame_ac; /* buzz / screech: what the sensors get this frame */
    /* actuator outputs of the odd minor frame, averaged into the engine step */
    double acc_wf, acc_wfr, acc_vigv_deg, acc_a8_m2, acc_pw_w;
    bool have_acc;
    uint64_t frames;
    rig_plant_stats_t stats;
} rig_plant_t;

void rig_plant_params_default(rig_plant_params_t *p);
/* Initialise engine (from D, copied), actuators and sensors; the plant is at
 * rest until one of the start functions runs.  0 ok, -1 with ERR filled. */
int rig_plant_init(rig_plant_t *p, const mdl_engine_data_t *d, const rig_plant_params_t *prm,
                   char *err, size_t err_len);
void rig_plant_free(rig_plant_t *p);
/* Initial states. ENV gives the flight condition.  0 ok, -1 with ERR filled. */
int rig_plant_start_windmill(rig_plant_t *p, const rig_plant_env_t *env, char *err, size_t err_len);
/* Running at PLA: steady-state solve in PLA mode, transient initialised there,
 * actuators placed at the positions the solution needs; *QS gets what the
 * DECU needs to start in step (SIM_QUICKSTART). */
int rig_plant_start_running(rig_plant_t *p, const rig_plant_env_t *env, double pla_deg,
                            rig_plant_qs_t *qs, char *err, size_t err_len);
/* Flight condition of the next frames (scenario ramps). */
void rig_plant_set_env(rig_plant_t *p, const rig_plant_env_t *env);
/* One minor frame K (even K also steps the engine).  0 ok, -1 model input
 * error (ERR says which model and why). */
int rig_plant_step(rig_plant_t *p, uint64_t k, const rig_plant_cmd_t *cmd, char *err,
                   size_t err_len);
/* SSF steady-state mode: step subsystems and sensors on the engine output
 * the caller has set (no actuator or engine step).  0 ok, -1 with ERR. */
int rig_plant_step_held(rig_plant_t *p, char *err, size_t err_len);
/* Sensor lane failure (mdl_sens modes); 0 ok, -1 bad lane or mode. */
int rig_plant_set_sensor_fail(rig_plant_t *p, int chan, mdl_sens_fail_t mode, double param);

/* Hydraulic pressure for ENG_FUEL (model/sens has no lane for it: model value). */
double rig_plant_hyd_press_pa(const rig_plant_t *p);
/* VIGV angle (deg, + closed) <-> VACU stroke fraction; A8 <-> NACU fraction. */
double rig_plant_vigv_frac(const rig_plant_t *p, double vigv_deg_closed);
double rig_plant_noz_frac(const rig_plant_t *p, double a8_m2);

#endif /* RIG_PLANT_H */
