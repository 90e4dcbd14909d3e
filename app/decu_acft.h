/* DECU aircraft-bus interface (can_dbc/pssm_aircraft.dbc): cockpit engine
 * command and FCS air data in, DECU status and version record out.
 *
 * The aircraft bus carries both engines' traffic: engine 1's box uses the
 * DECU1 node table (ACFT_ENG_CMD_E1, DECU1_*), engine 2's the DECU2 table.
 * Every received frame goes through the E2E receiver of that table; data is
 * used only while its message is valid (CRC, counter, length, fresh). */
#ifndef DECU_ACFT_H
#define DECU_ACFT_H

#include <stdbool.h>
#include <stdint.h>

#include "hal_can.h"
#include "pssm_can_aircraft.h"
#include "pssm_e2e.h"

#define DECU_ACFT_MSG_MAX 8u

/* Cockpit and FCS inputs as last validated. */
typedef struct {
    float pla_deg;
    bool master_on;
    bool start_sel;
    bool relight_sel;
    bool reheat_enable;
    bool pla_valid; /* ACFT_ENG_CMD_En valid and fresh */
    float mach;
    float alt_m;
    float tt_k;
    bool wow;
    bool air_data_valid; /* FCS_AIR_DATA valid, fresh and flagged valid by the FCS */
} decu_acft_inputs_t;

/* What the status word reports, filled by the application each frame. */
typedef struct {
    uint8_t decu_mode;   /* PSSM_CAN_DECU1_STATUS_DECU_MODE_*_CHOICE */
    uint8_t decu_health; /* PSSM_CAN_DECU1_STATUS_DECU_HEALTH_*_CHOICE */
    bool lane_a_ok;
    bool lane_b_ok;
    bool engine_io_ok;
    bool sync_ok;
    uint32_t e2e_faults_engine_bus; /* detections on the engine I/O bus */
} decu_acft_status_t;

typedef struct {
    bool open;
    uint8_t engine_id; /* 1 or 2 */
    hal_can_bus_t bus;
    uint32_t id_cmd;     /* ACFT_ENG_CMD_En */
    uint32_t id_status;  /* DECUn_STATUS */
    uint32_t id_version; /* DECUn_VERSION */
    const pssm_can_msg_info_t *table;
    uint32_t n_rows;
    pssm_e2e_rx_t rx;
    pssm_e2e_rx_msg_t rx_msgs[DECU_ACFT_MSG_MAX];
    decu_acft_inputs_t in;
    bool air_flag; /* the FCS's own validity flag in its last frame */
    uint8_t status_seq;
    uint64_t rx_frames;
    uint64_t rx_rejected;
    uint64_t tx_frames;
    uint64_t tx_failed;
} decu_acft_t;

/* Open IFNAME for engine ENGINE_ID (filters from the node table, start).
 * Returns HAL_OK or the HAL status of the failing step. */
hal_status_t decu_acft_open(decu_acft_t *ac, const char *ifname, uint8_t engine_id);
/* Drain the bus (bounded), check and decode; refresh validity. */
void decu_acft_receive(decu_acft_t *ac);
/* Send every TX message of the node table due in frame k; ages the E2E
 * receive states for the next frame. */
void decu_acft_transmit(decu_acft_t *ac, uint64_t k, const decu_acft_status_t *st);
/* Send the version record now (start-up). */
void decu_acft_send_version(decu_acft_t *ac);
/* E2E and timeout detections on the aircraft bus since start. */
uint32_t decu_acft_e2e_faults(const decu_acft_t *ac);
void decu_acft_close(decu_acft_t *ac);

#endif /* DECU_ACFT_H */
