/* rig_eio: the rig's side of one engine I/O bus (can_dbc/pssm_engine_io.dbc,
 * node RIG), on the generated bus port: sensor frames out at their DBC rate
 * and phase (E2E by the port), SIM_SYNC / SIM_QUICKSTART / SIM_CONTROL out,
 * DECU outputs in (E2E, DLC, range checked by the port, foreign ids counted),
 * decoded into the plant's command (sample and hold). */
#ifndef RIG_EIO_H
#define RIG_EIO_H

#include <stdbool.h>
#include <stdint.h>

#include "pssm_can_engine_io.h"
#include "rig_bus.h"
#include "rig_plant.h"

typedef struct {
    rig_bus_t bus;
    pssm_can_engine_io_rig_port_t port;
    /* lockstep answer of the current frame */
    bool lockstep; /* real time: answers of older frames count too (sample and hold) */
    bool ack_seen;
    uint32_t ack_expect;
    uint32_t ack_last;
    bool have_ack_last;
    /* counters */
    uint64_t acks;         /* ACK(k) received for the frame waited for */
    uint64_t late;         /* ACKs that came after the late threshold (waited for) */
    uint64_t duplicate;    /* a second ACK for a frame already answered */
    uint64_t wrong_frame;  /* ACK for a frame never sent or far off */
    uint64_t stale_frames; /* frames whose DECU currents were not renewed since the last frame */
    uint64_t timed_out_frames; /* frames with no valid DECU currents within the DBC timeout */
    uint64_t tx_range;         /* sensor frames built with a value outside its DBC range */
    uint64_t tx_fail;
    uint64_t silence_events; /* reported DECU silences */
    uint64_t wait_ns_sum, wait_ns_max;
    uint32_t last_cur_frame; /* mailbox stamp of the currents used last */
    bool have_cmd;           /* a valid DECU output has been applied */
    /* real time after SIM_QUICKSTART: the DECU's outputs are used only from
     * its first DECU_CTL reporting decu_mode QUICKSTART (received after the
     * quick start was sent); until then the quick-start commands hold (a box
     * running on its own clock sent power-on outputs before it got it) */
    bool qs_hold;          /* set by rig_init for a quick-started engine in real time */
    bool qs_sent;          /* SIM_QUICKSTART has gone out */
    uint32_t qs_ctl_rx_ok; /* DECU_CTL rx_ok when SIM_QUICKSTART went out */
    uint32_t dbc_hash_seen;
    bool send_all;      /* this frame: every cyclic frame, whatever its phase (SSF quick start) */
    uint64_t mute_rows; /* malfunction (rig_malf): tx rows (1 << ROW) not sent */
    bool version_seen;
    uint64_t last_rx_mono_ns;
} rig_eio_t;

int rig_eio_open(rig_eio_t *e, const char *ifname, rig_canlog_t *log);
void rig_eio_close(rig_eio_t *e);
/* Receive everything waiting; ACK(expect) sets ack_seen.  0 or -1 (bus error). */
int rig_eio_drain(rig_eio_t *e, uint32_t now_frame);
/* rig_eio_drain of the frames already received (the HAL's queue), without
 * looking at the OS: lockstep, after every ACK(k-1) was seen. */
int rig_eio_drain_queued(rig_eio_t *e, uint32_t now_frame);
/* The plant command from the mailboxes (sample and hold); *cmd keeps its
 * value where no valid data has arrived yet. */
void rig_eio_cmd(rig_eio_t *e, uint32_t now_frame, rig_plant_cmd_t *cmd);
/* Every cyclic sensor / control frame due in frame K. */
int rig_eio_send_due(rig_eio_t *e, uint32_t k, const rig_plant_t *p, const rig_plant_cmd_t *cmd,
                     const pssm_can_sim_control_phys_t *ctl);
int rig_eio_send_quickstart(rig_eio_t *e, const rig_plant_qs_t *qs);
int rig_eio_send_sync(rig_eio_t *e, uint32_t k, uint8_t sim_mode, bool lockstep, bool plant_steady);

#endif /* RIG_EIO_H */
