/* DECU engine-bus port (can_dbc/pssm_engine_io.dbc, node DECU): the
 * generated bus port does every receive check (RTR, error frames, foreign
 * ids, DLC, E2E with re-synchronisation after a silence, signal ranges) and
 * keeps one decoded mailbox per message; this module owns the bus handle and
 * the port, releases lockstep frames (one SIM_SYNC = one minor frame), hands
 * input processing the per-lane values with their freshness
 * (decu_eio_in_t), and sends the DECU's frames with the generated builders.
 *
 * Frame attribution (lockstep): every frame received before SIM_SYNC(k)
 * belongs to frame k; the drain stops right after a SYNC, so later frames
 * (and later SYNCs) stay queued for the next frame. */
#ifndef DECU_EIO_H
#define DECU_EIO_H

#include <stdbool.h>
#include <stdint.h>

#include "decu_eio_types.h"
#include "hal_can.h"
#include "pssm_can_engine_io.h"

/* What the DECU puts on the engine bus (physical units). */
typedef struct {
    float cur_ma[5]; /* MMV, RH0, RH1, VIGV, NOZ (decu_act_t order) */
    bool hpsov_open;
    bool start_valve_open;
    bool ign_a_on;
    bool ign_b_on;
    bool ign_rh_on;
    bool rh_pump_on;
    bool rh_sov_open;
    bool lp_pump_on;
    float dem_frac[5]; /* position demands, same order */
    float wf_dem_kgps;
    float wfr_dem_kgps;
    float n1_dem_rpm;
    uint8_t limiter; /* DBC enums */
    uint8_t eng_state;
    uint8_t rh_state;
    uint8_t decu_mode;
    uint32_t exec_min_us;
    uint32_t exec_mean_us;
    uint32_t exec_max_us;
    uint32_t jitter_max_us;
    uint32_t overruns;
} decu_eio_out_t;

typedef struct {
    uint64_t rx_frames;     /* frames drained */
    uint64_t rx_rejected;   /* refused by the port (any reason) */
    uint64_t sync_frames;   /* SIM_SYNC accepted */
    uint64_t sync_gaps;     /* frame numbers skipped between accepted SYNCs */
    uint64_t sync_restarts; /* SYNC numbering went back (a restarted rig) */
    uint64_t quickstarts;
    uint64_t tx_frames;
    uint64_t tx_failed;
} decu_eio_counters_t;

typedef struct {
    hal_can_bus_t bus;
    bool open;
    bool tx_batched; /* the backend batches sends: decu_eio_flush sends them */
    pssm_can_engine_io_decu_port_t port;
    decu_eio_in_t in;  /* inputs for frame now_frame (decu_eio_inputs) */
    uint32_t rx_frame; /* frame number received frames are attributed to */
    /* lockstep */
    bool sync_pending;   /* a SIM_SYNC was drained and its frame not yet run */
    bool have_sync;      /* a SIM_SYNC was served since start */
    uint32_t sync_frame; /* frame number of the pending / last SYNC */
    decu_sim_mode_t sim_mode;
    bool plant_steady; /* SIM_SYNC: the rig's steady-state mode drives the plant */
    decu_quickstart_t qs;
    bool malf_decu_fail;
    bool malf_lane_a_fail;
    bool malf_lane_b_fail;
    bool malf_acft_bus_off; /* the aircraft-bus controller cannot stay on the bus */
    decu_eio_counters_t cnt;
} decu_eio_t;

void decu_eio_init(decu_eio_t *e);
/* Open IFNAME with the node's filters and start it. */
hal_status_t decu_eio_open(decu_eio_t *e, const char *ifname);
/* Drain the bus (bounded by two receive queues).  With stop_at_sync, return
 * right after a SIM_SYNC (its frame is then pending).  0, or -1 on a bus
 * error. */
int decu_eio_drain(decu_eio_t *e, bool stop_at_sync);
/* Lockstep: no SYNC in a wait (counts toward the E2E silence that
 * re-synchronises a restarted rig). */
void decu_eio_idle(decu_eio_t *e);
/* Frame k: age the receive states and fill e->in from the mailboxes. */
void decu_eio_inputs(decu_eio_t *e, uint32_t k);
/* Send every cyclic message due in frame k. */
void decu_eio_send_due(decu_eio_t *e, uint32_t k, const decu_eio_out_t *o);
void decu_eio_send_sync_ack(decu_eio_t *e, uint32_t k, uint32_t exec_us, uint32_t overruns);
void decu_eio_send_version(decu_eio_t *e);
/* HAL counters of the bus (zeroed when not open). */
void decu_eio_hal_counters(const decu_eio_t *e, hal_can_counters_t *c, hal_can_state_t *st);
/* Send what the frame queued (transmit batching); nothing queued: no call. */
void decu_eio_flush(decu_eio_t *e);
void decu_eio_close(decu_eio_t *e);

#endif /* DECU_EIO_H */
