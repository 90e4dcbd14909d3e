/* DECU application: one data structure for the whole image (cFE style), an
 * init with guarded steps, the const schedule table and ONE run loop over a
 * frame source (lockstep: one SIM_SYNC releases one minor frame; real time:
 * absolute deadlines from the tick count).
 *
 * Data flows one way through the modules, each owning one struct:
 *   decu_eio (engine-bus port) --decu_eio_in_t--> decu_inproc --decu_meas_t-->
 *   decu_logic (70 Hz) --decu_logic_t--> decu_ctl (70 Hz) --decu_demands_t-->
 *   decu_hwsw (140 Hz) --currents, discretes--> decu_eio;
 *   decu_acft (aircraft-bus port) --commands--> decu_logic/decu_ctl;
 *   decu_ind --cockpit words--> decu_acft.
 * Schedule (minor frame k, 140 Hz; 70 Hz tasks on even k), mode mask:
 *   eio_in   140 Hz  all modes     inputs of frame k, aircraft bus
 *   mon_sens 140 Hz  run, ffrz     sensor validation, accommodation
 *   inproc   140 Hz  run, ffrz     selected measurements
 *   mon_evt  140 Hz  run, ffrz     events, protections (requests on the commands)
 *   logic     70 Hz  run, ffrz     state machines
 *   ctl       70 Hz  run, ffrz     control laws
 *   mon_prot 140 Hz  run, ffrz     demands with the monitors' requests
 *   hwsw     140 Hz  run, ffrz     position loops, discretes
 *   mon_act  140 Hz  run, ffrz     actuator model check
 *   ind       20 Hz  run, ffrz     cockpit words
 *   emu       70 Hz  run, ffrz     engine monitoring (odd frames; life usage in run only)
 *   eio_out  140 Hz  all modes     engine-bus frames due in k
 *   acft_out 140 Hz  all modes     aircraft-bus frames due in k
 *   faultsvc 140 Hz  all modes     fault memory read/clear (engine bus)
 * Total freeze and reset hold every state (outputs re-sent unchanged). */
#ifndef DECU_APP_H
#define DECU_APP_H

#include <stdbool.h>
#include <stdint.h>

#include "decu_acft.h"
#include "decu_config.h"
#include "decu_ctl.h"
#include "decu_emu.h"
#include "decu_eio.h"
#include "decu_fault.h"
#include "decu_faultsvc.h"
#include "decu_hwsw.h"
#include "decu_ind.h"
#include "decu_inproc.h"
#include "decu_logic.h"
#include "decu_mon_act.h"
#include "decu_mon_comms.h"
#include "decu_mon_evt.h"
#include "decu_mon_prot.h"
#include "decu_mon_sens.h"
#include "decu_sched.h"
#include "hal_frame.h"

/* Mode bits of the schedule table (hal_frame mode mask). */
#define DECU_MODE_RUN       0x1u
#define DECU_MODE_FFRZ      0x2u /* flight freeze */
#define DECU_MODE_TFRZ      0x4u /* total freeze */
#define DECU_MODE_RESET     0x8u /* reset: held at power-on */
#define DECU_MODES_ALL      (DECU_MODE_RUN | DECU_MODE_FFRZ | DECU_MODE_TFRZ | DECU_MODE_RESET)
#define DECU_MODES_RUN_FFRZ (DECU_MODE_RUN | DECU_MODE_FFRZ) /* held in total freeze and reset */

typedef struct {
    uint64_t sync_timeouts; /* lockstep waits that saw no SIM_SYNC in time */
    uint64_t sync_losses;   /* periods without SYNC (one per outage) */
    uint64_t resets;        /* reset commands applied */
    uint64_t quickstarts;   /* quick starts applied */
} decu_app_counters_t;

typedef struct {
    decu_config_t cfg;
    decu_params_t par;
    hal_frame_t exec;
    decu_eio_t eio;
    decu_acft_t acft;
    decu_inproc_t ip;
    decu_logic_t lg;
    decu_ctl_t ctl;
    decu_hwsw_t hw;
    decu_ind_t ind;
    decu_emu_t emu; /* life usage survives a reset (docs/emu.md) */
    decu_cmd_t cmd;
    decu_app_counters_t cnt;
    /* monitoring (docs/monitoring.md) */
    decu_mon_cfg_t mon_cfg;             /* monitor thresholds (generated) */
    decu_mon_comms_cfg_t mon_comms_cfg; /* comms thresholds (generated) */
    decu_mon_sens_params_t mon_par;
    decu_mon_sens_t sens;     /* sensor validation: eio.in -> sens.out -> inproc */
    decu_fault_t fault;       /* fault memory: NOT reset by decu_app_power_on */
    decu_faultsvc_t faultsvc; /* its read/clear service on the engine bus */
    decu_fault_freeze_t ff;   /* freeze-frame of this frame (last frame's values) */
    decu_mon_evt_params_t evt_par;
    decu_mon_evt_t evt;     /* events and protections: requests */
    decu_mon_act_t act;     /* actuator model check */
    decu_mon_comms_t comms; /* bus loss, E2E, bus-off */
    decu_mon_prot_t prot;   /* ctl demands + requests -> hwsw */
    /* frame source */
    uint32_t clock;        /* frames run since start (the ports' frame clock) */
    uint32_t mode_bit;     /* DECU_MODE_* of the frame being run */
    bool sync_ok;          /* lockstep: SYNC arriving (false after a timeout) */
    bool sync_lost;        /* an outage is in progress */
    uint64_t sync_lost_ns; /* when it started */
    uint64_t last_sync_ns; /* lockstep: last SYNC (or timeout) seen */
    uint32_t qs_frames;    /* frames left reporting QUICKSTART mode */
    uint32_t last_exec_us;
    hal_frame_timing_t window; /* between DECU_EXEC_STATS frames */
    uint64_t window_jitter_max_ns;
    volatile int stop; /* set by a signal handler: leave the loop */
} decu_app_t;

typedef enum {
    DECU_APP_OK = 0,
    DECU_APP_E_CONFIG = -1, /* bad configuration */
    DECU_APP_E_BUS = -2,    /* a bus could not be opened/started */
    DECU_APP_E_EXEC = -3,   /* schedule table rejected */
    DECU_APP_E_WDG = -4,    /* watchdog could not be armed */
    DECU_APP_E_PARAMS = -5  /* generated schedule tables unusable */
} decu_app_status_t;

/* Guarded init: config check, parameters, executive, ports, watchdog,
 * version record sent.  Nothing is allocated. */
decu_app_status_t decu_app_init(decu_app_t *app, const decu_config_t *cfg);

/* Lockstep: wait up to timeout_ns for SIM_SYNC, run its frame, send the
 * answer.  Returns 1 when a frame ran, 0 when none (timeout or other
 * traffic), -1 on a bus error or when app->stop was set while it waited
 * (checked every 20 ms of the wait). */
int decu_app_lockstep_frame(decu_app_t *app, uint64_t timeout_ns);

/* Run until cfg.max_frames frames ran or app->stop is set; 0 on a clean stop. */
int decu_app_run(decu_app_t *app);

/* Print the statistics report (stderr): every counter. */
void decu_app_report(const decu_app_t *app);
void decu_app_shutdown(decu_app_t *app);

/* Back to the power-on state of every module (SIM_SYNC RESET). */
void decu_app_power_on(decu_app_t *app);

#endif /* DECU_APP_H */
