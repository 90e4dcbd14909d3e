/* DECU event detection and protection (140 Hz, after input processing):
 * surge / flame-out from the dP3/dt signature, locked stall, reheat buzz and
 * screech, reheat extinction, hot and hung start on the ground, N1/N2
 * overspeed, over-temperature.  Data flows one way: measurements, logic
 * state and the pilot's commands in; requests out (decu_mon_evt_t), which
 * the application applies to the commands the logic sees and to the demands
 * the HW/SW interface sees (decu_mon_prot_t, decu_mon_prot.c).
 *
 * Surge / flame-out (engine running, P3 valid and measured):
 *   trigger   P3 below 88 % of its maximum over the last 0.1 s (16 frames)
 *             with WF/P3 (the laws' demand) up against 16 frames ago (P3
 *             fell under the fuel: cause, not reaction), and no cut of the
 *             fuel demand that came first (10 % below its 16-frame maximum
 *             with WF/P3 down) in the last 0.5 s (a deceleration, a limiter
 *             or a reheat cut is no event); or with TBT 30 K up against 16
 *             frames ago (a surge heats the turbine even when the laws cut
 *             the fuel at once: a fan surge unloads the fan, the N1 loop
 *             acts before the P3 sensor shows the drop)
 *   window    0.3 s from the trigger, P3 minimum tracked:
 *             rebound (P3 up from its minimum by 10 % of the drop and 3 %)
 *               = SURGE: fuel dip to 70 % for 0.5 s, ramp back in 0.5 s,
 *                 nozzle +0.10 open for 1 s, warn_surge for 3 s;
 *             TBT 150 K below its value before the drop, or no rebound in the
 *               window = FLAME-OUT: igniters A+B on for 5 s (auto-relight)
 *                 inside the relight envelope (below 9 km, and Mach >= 0.2
 *                 or N2 >= 50 %), warn_flameout until relit.
 *   locked stall: 3 surges within 5 s, or 1.5 s after a surge P3 still
 *             below 80 % of the pre-surge value or below 90 % of what the
 *             speed reached implies (pre-surge P3 x exp(0.07 dN2c), the
 *             stalled compressor unloads and N2 rises); or, without a surge
 *             seen, P3 below 85 % of P3 1 s ago x exp(0.07 dN2c) with TBT
 *             50 K up, fuel not cut, for 0.3 s: fuel to 55 % for 2 s
 *             (below the plant's 70 % unlock), then the ramp back.
 * Reheat buzz / screech (reheat lit): roughness (mean |second difference|
 *   of the 70 Hz samples, 0.1 s filter: an oscillation, not a step) of the
 *   flame detector above 0.12 or of the jet-pipe pressure above 0.4 % of
 *   its value for 0.1 s, the flame still seen (above 0.3: a buzz
 *   flickers, an extinction puts it out): reheat cancelled
 *   (the logic sees reheat deselected) until the pilot deselects it.
 * Reheat extinction (the logic's EXTINGUISHED from LIT): recorded (a
 *   light-up that failed is recorded as its own code); reheat fuel is
 *   already zero and it relights only through a new arming (paper Fig. 7).
 * Flight-condition changes: the trigger needs P3/P1 to drop as well (an
 *   altitude or Mach step moves P1 with P3); a flame-out needs TBT falling
 *   with the laws' WF/P3 held (a fuel cut by the laws cools the turbine
 *   too); no rebound with TBT and N2 held is no event.
 * Ground start (weight on wheels, CRANKING / LIGHTOFF / ACCEL_IDLE): hot
 *   start = TBT above the start limit for 2 frames, or above the start limit
 *   - 150 K with TBT 50 ms ahead above the start limit + 50 K (impending);
 *   hung start = N2 up by less than 1 % in 8 s: start aborted (fuel and
 *   ignition off: the logic sees master off until the pilot's master off),
 *   then 30 s dry motoring (start valve held open on the bus).
 * Overspeed: N1 or N2 above its limit + 4 % for 3 frames: fuel dip to 60 %
 *   and warning; above the limit + 7.5 % for 3 frames (measured speeds
 *   only): the HP shut-off valve closed on the bus and master off for the
 *   logic, latched until master off (no auto-relight).
 * Over-temperature (engine running): TBT above the limit + 30 K for 0.5 s:
 *   reheat cancelled and the main fuel limited to 85 % of the laws' demand
 *   (until PLA idle or master off); above the limit + 100 K for 1 s: on the
 *   ground a shut-down, in flight a warning (docs/monitoring.md). */
#ifndef DECU_MON_EVT_H
#define DECU_MON_EVT_H

#include <stdbool.h>
#include <stdint.h>

#include "decu_fault.h"
#include "decu_inproc.h"
#include "decu_logic.h"

#define DECU_MON_P3_HIST 16u
#define DECU_MON_SL_HIST 70u /* 1 s of 70 Hz samples (locked stall) */

typedef struct {
    float n1_max_pct;
    float n2_max_pct;
    float tbt_max_k;
    float tbt_start_max_k;
    float pla_min_rh_deg;
    float pla_idle_deg;
} decu_mon_evt_params_t;

typedef enum {
    DECU_SURGE_NONE = 0,
    DECU_SURGE_WINDOW, /* drop seen, classifying */
    DECU_SURGE_DIP,    /* surge: fuel dip */
    DECU_SURGE_LOCKED, /* locked stall: deep cut */
    DECU_SURGE_HOLD    /* after a flame-out: no new trigger for 1 s */
} decu_surge_state_t;

typedef struct {
    /* requests (applied by the application) */
    float wf_factor;     /* main fuel demand multiplier, 1 = none */
    float noz_open_frac; /* added to the nozzle demand */
    bool ign_on;         /* auto-relight igniters */
    bool rh_cancel;      /* reheat deselected for the logic */
    bool rh_off;         /* reheat deselected for the logic (rh_cancel or over-temperature) */
    bool fuel_cut;       /* master off for the logic (abort / overspeed / shut-down) */
    bool hpsov_shut;     /* HP shut-off valve closed on the bus whatever the logic says
                            (overspeed protection, ground over-temperature shut-down) */
    bool motor_on;       /* dry motoring: starter valve open after a ground start abort */
    float wf_cap_kgps;   /* over-temperature reduced fuel limit, 0 = none */
    /* warnings */
    bool warn_surge;
    bool warn_flameout;
    bool warn_hot_start;
    bool warn_hung_start;
    bool warn_n1_os;
    bool warn_n2_os;
    bool warn_overtemp;
    bool ot_reduced; /* over-temperature stage 1: reduced-limit reversion */
    bool ot_severe;  /* stage 2 */
    bool caut_rh_fail;
    /* state */
    decu_surge_state_t surge;
    float p3_hist[DECU_MON_P3_HIST];
    float tbt_hist[DECU_MON_P3_HIST];
    float wf_hist[DECU_MON_P3_HIST]; /* the laws' main fuel demand */
    float pr_hist[DECU_MON_P3_HIST]; /* P3 / P1 */
    float wfp3_0;                    /* the laws' WF/P3 at the trigger */
    float n2_trig;                   /* N2 % at the trigger */
    uint32_t p3_steps;               /* P3 drops classified as no event */
    uint32_t quiet_frames;           /* after a fuel cut by the laws */
    uint32_t p3_n;
    float p3_ref; /* at the trigger */
    float p3_min;
    float tbt0;
    float n2c0;                    /* N2c at the trigger */
    float sl_p3[DECU_MON_SL_HIST]; /* locked stall: 1 s of P3, N2c, TBT */
    float sl_n2c[DECU_MON_SL_HIST];
    float sl_tbt[DECU_MON_SL_HIST];
    uint32_t sl_n;
    uint32_t sl_low;
    uint32_t t_frames;        /* in the surge state */
    uint32_t surge_frames[3]; /* frame counts of the last surges */
    uint32_t n_surges;
    uint32_t warn_surge_frames;
    uint32_t ign_frames;
    float rough_flame;
    float rough_pjp; /* mean |second difference| of pjp, Pa */
    float last_flame;
    float last_pjp;
    float prev_flame;
    float prev_pjp;
    uint32_t rh_n;
    uint32_t buzz_frames;
    uint32_t ot_frames;
    uint32_t ot2_frames;
    bool ot_shutdown;
    uint32_t os1_frames;
    uint32_t os2_frames;
    uint32_t cut1_frames;
    uint32_t cut2_frames;
    bool os_dip;
    bool os_shutoff;   /* overspeed stage 2 latched (until master off) */
    uint32_t os_spool; /* 1 or 2: the spool that tripped it */
    uint32_t hot_frames;
    float hs_tbt1; /* TBT 1 and 2 frames ago (hot-start slope) */
    float hs_tbt2;
    uint32_t hs_n;
    float hot_tbt_k; /* TBT at the hot-start detection */
    uint32_t motor_frames;
    uint32_t start_frames;
    float start_n2;
    decu_rh_state_t rh_prev;
    uint32_t frames;
    /* counts */
    uint32_t surges;
    uint32_t flameouts;
    uint32_t locked_stalls;
    uint32_t buzzes;
    uint32_t extinctions;
} decu_mon_evt_t;

/* Which inputs are the sensors' own (not synthesised by a reversion): the
 * surge classifier needs a measured P3, the overspeed protection runs on
 * measured speeds only (a speed synthesised from the other spool cannot
 * show that spool's runaway). */
typedef struct {
    bool p3;
    bool n1;
    bool n2;
} decu_mon_evt_measured_t;

void decu_mon_evt_init(decu_mon_evt_t *e);
/* One 140 Hz step.  MEAS: the measured inputs; WF_DEM_KGPS: the laws' main
 * fuel demand. */
void decu_mon_evt_step(decu_mon_evt_t *e, const decu_mon_evt_params_t *p, const decu_meas_t *m,
                       const decu_mon_evt_measured_t *meas, float wf_dem_kgps,
                       const decu_logic_t *lg, const decu_cmd_t *c, float alt_m, decu_fault_t *f,
                       uint32_t frame, const decu_fault_freeze_t *ff);

#endif /* DECU_MON_EVT_H */
