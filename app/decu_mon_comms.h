/* DECU comms monitor (140 Hz, in the input task): loss of the engine I/O
 * bus and of the aircraft bus, E2E faults per message, bus-off.
 *
 * Engine bus, frame clock (real time, or lockstep with SYNC but no sensor
 * frames): lost when ENG_SPEEDS (every frame) is older than 3 frames; the
 * demands are then fail-fixed (held as in the last good frame; the loops
 * have no valid feedback: null currents, the actuators hold: fuel held).
 * Engine bus, lockstep without SIM_SYNC: no frame runs, so detection is the
 * sync-timeout path of the frame source (decu_mon_comms_sync_timeout, after
 * --sync-timeout ms; 3 frames = 21.4 ms when set so); the outputs stay as
 * they were (fail-fixed by construction).  Recovery: the first frame with
 * fresh sensor frames again; counted in frames from the first SYNC back.
 * Aircraft bus: ACFT_ENG_CMD_En (every 2 frames) older than 4 frames, i.e.
 * 3 frames after the first missing message was due: lost.  The last valid
 * command is held (fail-fixed); after 1 s without it the safe state: PLA
 * limited to max dry, reheat cancelled, master and start switches held.
 * Recovery: the first valid command (the port re-synchronises E2E).
 * E2E: every received engine-bus message's E2E rejects; 5 within 1 s on one
 * message (a leaky count, -1 per 14 frames) is a fault (record, caution).
 * Bus-off (HAL state): recorded, the bus restarted (hal_can_start) at most
 * every 0.5 s. */
#ifndef DECU_MON_COMMS_H
#define DECU_MON_COMMS_H

#include <stdbool.h>
#include <stdint.h>

#include "decu_fault.h"
#include "pssm_can_common.h"

#define DECU_MON_E2E_ROWS 32u

/* Thresholds (generated, group `monitor.comms` of the schedule file:
 * decu_mon_comms_cfg_load). */
typedef struct {
    uint32_t eng_lost_frames;
    uint32_t acft_lost_frames;
    uint32_t acft_safe_frames;
    uint32_t e2e_limit;
    uint32_t e2e_leak_frames;
    uint32_t bus_off_check_frames;
    uint32_t acft_bus_off_recovery_frames;
} decu_mon_comms_cfg_t;

typedef struct {
    decu_mon_comms_cfg_t cfg;
    /* engine bus */
    bool eng_lost;             /* frame-clock detection */
    bool sync_lost;            /* lockstep: SYNC timeout path */
    uint32_t eng_lost_frames;  /* frames lost so far */
    uint32_t sync_back_frames; /* frames since SYNC came back, until fresh */
    bool recovering;
    /* aircraft bus */
    bool acft_lost;
    bool acft_safe; /* safe state (after 1 s) */
    uint32_t acft_lost_frames;
    /* E2E */
    uint32_t e2e_seen[DECU_MON_E2E_ROWS];
    uint32_t e2e_leak[DECU_MON_E2E_ROWS];
    bool e2e_fault;
    uint32_t e2e_faults; /* E2E rejects seen, engine bus */
    /* bus-off */
    uint32_t bus_offs;
    uint32_t bus_off_wait;
    /* aircraft-bus bus-off (the port's state): an outage from the first
     * bus-off to the first valid command after the last recovery */
    bool acft_off;          /* bus-off this frame */
    bool acft_off_outage;   /* an outage in progress (record written) */
    uint32_t acft_bus_offs; /* bus-offs seen (the port's count) */
    uint32_t acft_recoveries;
    uint32_t acft_off_frames; /* frames of the outage so far */
    uint32_t acft_off_outages;
    /* counts */
    uint32_t eng_losses;
    uint32_t acft_losses;
    uint32_t frames;
} decu_mon_comms_t;

void decu_mon_comms_init(decu_mon_comms_t *c, const decu_mon_comms_cfg_t *cfg);
/* Fill C from the generated tables; false: unusable values. */
bool decu_mon_comms_cfg_load(decu_mon_comms_cfg_t *c);
/* One frame: ENG the engine-bus receive status of rows 0..N_ROWS-1 (NULL
 * for TX rows), SPEEDS_ROW the ENG_SPEEDS row, CMD the aircraft command's
 * status (NULL: no aircraft bus), NOW the port frame clock. */
void decu_mon_comms_step(decu_mon_comms_t *c, const pssm_can_rx_status_t *const eng[],
                         uint32_t n_rows, uint32_t speeds_row, const pssm_can_rx_status_t *cmd,
                         uint32_t now, decu_fault_t *f, uint32_t frame,
                         const decu_fault_freeze_t *ff);
/* The aircraft-bus port's bus-off state of this frame (OFF) and its counts;
 * called before decu_mon_comms_step: while bus-off the aircraft bus counts
 * as lost at once (the last valid command held, the safe state after
 * acft_safe_frames), one record 0x0506 per outage. */
void decu_mon_comms_acft_bus_off(decu_mon_comms_t *c, bool off, uint32_t bus_offs,
                                 uint32_t recoveries, decu_fault_t *f, uint32_t frame,
                                 const decu_fault_freeze_t *ff);
/* Lockstep: a wait ended without SYNC (after the first SYNC). */
void decu_mon_comms_sync_timeout(decu_mon_comms_t *c, decu_fault_t *f, uint32_t last_frame,
                                 uint32_t timeout_ms);
/* Bus state check (the application calls it every 70 frames): true when
 * the bus is to be restarted now. */
bool decu_mon_comms_bus_off(decu_mon_comms_t *c, bool bus_off, decu_fault_t *f, uint32_t frame,
                            const decu_fault_freeze_t *ff);

#endif /* DECU_MON_COMMS_H */
