/* DECU fault memory: a static ring of fault records (code, time, frame,
 * freeze-frame of key inputs).  It is owned by the application but is NOT
 * part of the power-on state: a SIM_SYNC RESET (decu_app_power_on) leaves it
 * alone, so the records of a run survive a DECU reset (the simulator's
 * stand-in for the box's non-volatile memory; a new process starts empty).
 * Read and clear over the engine bus: DECU_FAULT_REQ / DECU_FAULT_RSP +
 * DECU_FAULT_FF (docs/can.md, docs/monitoring.md).
 *
 * Recording (any module, e.g. the EMU lane): decu_fault_record() with a code
 * from the table below; the same code is recorded again only after it was
 * cleared from the active set (decu_fault_set_inactive) or the memory was
 * cleared, so a latched fault gives one record, not one per frame.  The ring
 * keeps the newest DECU_FAULT_N records; older ones are overwritten and
 * counted. */
#ifndef DECU_FAULT_H
#define DECU_FAULT_H

#include <stdbool.h>
#include <stdint.h>

#define DECU_FAULT_N 32u /* records kept (DBC rec_index 0..31) */

/* Fault codes: 0xCCSS, CC = class, SS = item. */
#define DECU_FAULT_CLASS_SENSOR 0x0100u /* + decu_mon_sig_t * 8 + decu_mon_fail_t */
#define DECU_FAULT_CLASS_REV    0x0200u /* reversionary modes */
#define DECU_FAULT_CLASS_EVENT  0x0300u /* engine events and protections */
#define DECU_FAULT_CLASS_ACT    0x0400u /* + actuator * 8 + kind */
#define DECU_FAULT_CLASS_COMMS  0x0500u /* buses */
#define DECU_FAULT_CLASS_EMU    0x0600u /* engine monitoring (EMU lane): 0x0600..0x06FF */

#define DECU_FAULT_REV_TBT_DUAL     0x0201u /* both TBT lanes lost: Fig. 8 reversion */
#define DECU_FAULT_REV_N1_SYNTH     0x0202u /* both N1 lanes lost: N1 from N2 */
#define DECU_FAULT_REV_N2_SYNTH     0x0203u /* both N2 lanes lost: N2 from N1 */
#define DECU_FAULT_REV_P3_SYNTH     0x0204u /* P3 lost: accel limiter on synthesised P3 */
#define DECU_FAULT_REV_T1_AIRDATA   0x0205u /* T1 lost: FCS total temperature */
#define DECU_FAULT_REV_P1_AIRDATA   0x0206u /* P1 lost: from FCS altitude and Mach */
#define DECU_FAULT_REV_PJP_SCHED    0x0207u /* jet-pipe pressure lost: scheduled, nozzle loop held */
#define DECU_FAULT_EVT_SURGE        0x0301u
#define DECU_FAULT_EVT_FLAMEOUT     0x0302u
#define DECU_FAULT_EVT_LOCKED_STALL 0x0303u
#define DECU_FAULT_EVT_RH_BUZZ      0x0304u
#define DECU_FAULT_EVT_RH_EXTINCT   0x0305u
#define DECU_FAULT_EVT_HUNG_START   0x0306u
#define DECU_FAULT_EVT_HOT_START    0x0307u
#define DECU_FAULT_EVT_N1_OVERSPEED 0x0308u
#define DECU_FAULT_EVT_N2_OVERSPEED 0x0309u
#define DECU_FAULT_EVT_OVERTEMP     0x030Au
#define DECU_FAULT_EVT_RELIGHT      0x030Bu /* auto-relight started */
#define DECU_FAULT_EVT_RH_NO_LIGHT  0x030Cu /* reheat light-up failed */
#define DECU_FAULT_EVT_OS_SHUTOFF   0x030Du /* overspeed protection: HP shut-off valve closed */
#define DECU_FAULT_EVT_OT_SEVERE    0x030Eu /* over-temperature stage 2 (ground: shut-down) */
#define DECU_FAULT_EVT_DRY_MOTOR    0x030Fu /* ground start aborted: dry motoring */
#define DECU_FAULT_COMMS_ENGINE_BUS 0x0501u /* no SIM_SYNC / sensor frames */
#define DECU_FAULT_COMMS_ACFT_BUS   0x0502u /* no cockpit command */
#define DECU_FAULT_COMMS_E2E        0x0503u /* E2E faults on one message over the limit */
#define DECU_FAULT_COMMS_BUS_OFF    0x0504u
#define DECU_FAULT_COMMS_AIR_DATA   0x0505u
#define DECU_FAULT_COMMS_ACFT_BOFF  0x0506u /* aircraft-bus controller bus-off */

/* Freeze-frame: the key inputs when the fault was recorded. */
typedef struct {
    float n1_pct;
    float n2_pct;
    float tbt_k;
    float p3_pa;
    float pla_deg;
    uint8_t eng_state; /* DBC enum DECU_CTL.eng_state */
    uint8_t rh_state;  /* DBC enum DECU_CTL.rh_state */
} decu_fault_freeze_t;

typedef struct {
    uint16_t code;
    uint32_t frame;   /* SIM_SYNC frame number (lockstep) or frame count (real time) */
    uint32_t time_ms; /* box time: frames run since the process started * 1000/140 */
    decu_fault_freeze_t ff;
} decu_fault_rec_t;

#define DECU_FAULT_ACTIVE_N 64u /* codes remembered as active (one record each) */

typedef struct {
    decu_fault_rec_t rec[DECU_FAULT_N];
    uint32_t head;        /* next slot written */
    uint32_t n;           /* records held, <= DECU_FAULT_N */
    uint32_t total;       /* records since the last clear */
    uint32_t overwritten; /* records lost to the ring */
    uint32_t clears;      /* clear requests served */
    uint32_t time_ms;     /* box time (decu_fault_tick) */
    uint16_t active[DECU_FAULT_ACTIVE_N];
    uint32_t n_active;
} decu_fault_t;

/* Empty memory (process start only: not called on a DECU reset). */
void decu_fault_init(decu_fault_t *f);
/* Box time for the next records. */
void decu_fault_tick(decu_fault_t *f, uint32_t time_ms);
/* Record CODE (if not already active): true when a record was written.  A
 * NULL freeze-frame records zeros. */
bool decu_fault_record(decu_fault_t *f, uint16_t code, uint32_t frame,
                       const decu_fault_freeze_t *ff);
/* CODE no longer active: its next occurrence is recorded again. */
void decu_fault_set_inactive(decu_fault_t *f, uint16_t code);
bool decu_fault_is_active(const decu_fault_t *f, uint16_t code);
/* Records held, and record I (0 = oldest), NULL when out of range. */
uint32_t decu_fault_count(const decu_fault_t *f);
const decu_fault_rec_t *decu_fault_get(const decu_fault_t *f, uint32_t i);
/* Clear the records (and the active set: still-present faults are
 * recorded again). */
void decu_fault_clear(decu_fault_t *f);

#endif /* DECU_FAULT_H */
