/* DECU aircraft-bus interface (see decu_acft.h). */
#include "decu_acft.h"

#include <string.h>

#include "board_config.h"
#include "decu_log.h"
#include "decu_version.h"

#define ACFT_DRAIN_MAX (2u * BOARD_CAN_RX_QUEUE_LEN)

static void acft_send(decu_acft_t *ac, uint32_t id, uint8_t *buf, int len)
{
    if ((len <= 0) || (len > (int)HAL_CAN_MAX_DLC)) {
        ac->tx_failed++;
        return;
    }
    hal_can_frame_t f;
    (void)memset(&f, 0, sizeof f);
    f.id = id;
    f.dlc = (uint8_t)len;
    (void)memcpy(f.data, buf, (size_t)len);
    if (hal_can_send(ac->bus, &f) == HAL_OK) {
        ac->tx_frames++;
    } else {
        ac->tx_failed++;
    }
}

hal_status_t decu_acft_open(decu_acft_t *ac, const char *ifname, uint8_t engine_id)
{
    (void)memset(ac, 0, sizeof *ac);
    ac->engine_id = engine_id;
    const hal_can_filter_t *filters = NULL;
    uint32_t n_filters = 0u;
    if (engine_id == 1u) {
        ac->table = pssm_can_aircraft_decu1_msgs;
        ac->n_rows = PSSM_CAN_AIRCRAFT_DECU1_MSG_COUNT;
        filters = pssm_can_aircraft_decu1_filters;
        n_filters = PSSM_CAN_AIRCRAFT_DECU1_FILTER_COUNT;
        ac->id_cmd = PSSM_CAN_ACFT_ENG_CMD_E1_FRAME_ID;
        ac->id_status = PSSM_CAN_DECU1_STATUS_FRAME_ID;
        ac->id_version = PSSM_CAN_DECU1_VERSION_FRAME_ID;
    } else {
        ac->table = pssm_can_aircraft_decu2_msgs;
        ac->n_rows = PSSM_CAN_AIRCRAFT_DECU2_MSG_COUNT;
        filters = pssm_can_aircraft_decu2_filters;
        n_filters = PSSM_CAN_AIRCRAFT_DECU2_FILTER_COUNT;
        ac->id_cmd = PSSM_CAN_ACFT_ENG_CMD_E2_FRAME_ID;
        ac->id_status = PSSM_CAN_DECU2_STATUS_FRAME_ID;
        ac->id_version = PSSM_CAN_DECU2_VERSION_FRAME_ID;
    }
    if ((ac->n_rows > DECU_ACFT_MSG_MAX) ||
        (pssm_e2e_rx_init(&ac->rx, ac->table, ac->n_rows, ac->rx_msgs, DECU_ACFT_MSG_MAX) != 0)) {
        return HAL_E_INVAL;
    }
    hal_status_t st = hal_can_open(ifname, &ac->bus);
    if (st != HAL_OK) {
        return st;
    }
    ac->open = true;
    for (uint32_t i = 0u; (i < n_filters) && (st == HAL_OK); i++) {
        st = hal_can_add_filter(ac->bus, &filters[i]);
    }
    if (st == HAL_OK) {
        st = hal_can_start(ac->bus);
    }
    return st;
}

/* Engine 1 and engine 2 messages of the aircraft bus have identical layouts
 * (can_dbc/dbcgen.py rejects a DBC where the twins differ), so one codec
 * serves both boxes; only the identifier depends on the engine. */
static void on_eng_cmd(decu_acft_t *ac, const hal_can_frame_t *f)
{
    decu_acft_inputs_t *in = &ac->in;
    struct pssm_can_acft_eng_cmd_e1_t m;
    if (pssm_can_acft_eng_cmd_e1_unpack(&m, f->data, f->dlc) != 0) {
        ac->rx_rejected++;
        return;
    }
    in->pla_deg = pssm_can_acft_eng_cmd_e1_pla_deg_decode(m.pla_deg);
    in->master_on = m.master_on != 0u;
    in->start_sel = m.start_sel != 0u;
    in->relight_sel = m.relight_sel != 0u;
    in->reheat_enable = m.reheat_enable != 0u;
}

static void on_air_data(decu_acft_t *ac, const hal_can_frame_t *f)
{
    struct pssm_can_fcs_air_data_t m;
    if (pssm_can_fcs_air_data_unpack(&m, f->data, f->dlc) != 0) {
        ac->rx_rejected++;
        return;
    }
    ac->in.mach = pssm_can_fcs_air_data_mach_decode(m.mach);
    ac->in.alt_m = pssm_can_fcs_air_data_alt_m_decode(m.alt_m);
    ac->in.tt_k = pssm_can_fcs_air_data_tt_k_decode(m.tt_k);
    ac->in.wow = m.wow != 0u;
    ac->air_flag = m.air_data_valid != 0u;
}

void decu_acft_receive(decu_acft_t *ac)
{
    if (!ac->open) {
        return;
    }
    uint32_t polled = 0u;
    hal_status_t pst = hal_can_poll(ac->bus, &polled);
    if ((pst != HAL_OK) && (pst != HAL_E_OVERFLOW)) {
        return;
    }
    for (uint32_t i = 0u; i < ACFT_DRAIN_MAX; i++) {
        hal_can_frame_t f;
        hal_status_t st = hal_can_recv(ac->bus, &f);
        if (st != HAL_OK) {
            break;
        }
        ac->rx_frames++;
        if ((f.flags & HAL_CAN_FLAG_ERR) != 0u) {
            continue;
        }
        int row = -1;
        const pssm_e2e_status_t es = pssm_e2e_rx_frame(
            &ac->rx, f.id, (f.flags & HAL_CAN_FLAG_EXT) != 0u, f.data, f.dlc, &row);
        if ((es != PSSM_E2E_OK) && (es != PSSM_E2E_INITIAL)) {
            ac->rx_rejected++;
            continue;
        }
        if (f.id == ac->id_cmd) {
            on_eng_cmd(ac, &f);
        } else if (f.id == PSSM_CAN_FCS_AIR_DATA_FRAME_ID) {
            on_air_data(ac, &f);
        } else {
            /* not for this box: the filters let nothing else through */
        }
    }
    ac->in.pla_valid = pssm_e2e_rx_valid(&ac->rx, pssm_e2e_rx_find(&ac->rx, ac->id_cmd, false));
    ac->in.air_data_valid =
        ac->air_flag &&
        pssm_e2e_rx_valid(&ac->rx,
                          pssm_e2e_rx_find(&ac->rx, PSSM_CAN_FCS_AIR_DATA_FRAME_ID, false));
}

uint32_t decu_acft_e2e_faults(const decu_acft_t *ac)
{
    uint32_t n = ac->rx.unknown_id;
    for (uint32_t i = 0u; i < ac->n_rows; i++) {
        const pssm_e2e_rx_msg_t *m = &ac->rx_msgs[i];
        n += m->crc_errors + m->repeated + m->skip_events + m->bad_counter + m->wrong_length +
             m->stale_events;
    }
    return n;
}

void decu_acft_send_version(decu_acft_t *ac)
{
    uint8_t buf[8] = {0};
    if (!ac->open) {
        return;
    }
    struct pssm_can_decu1_version_t v; /* twin layout of DECU2_VERSION */
    (void)pssm_can_decu1_version_init(&v);
    v.ver_major = decu_version.major;
    v.ver_minor = decu_version.minor;
    v.ver_patch = decu_version.patch;
    v.build_dirty = decu_version.dirty;
    v.dbc_hash = decu_version.dbc_hash;
    acft_send(ac, ac->id_version, buf, pssm_can_decu1_version_pack(buf, &v, sizeof buf));
}

static uint8_t flag(bool b)
{
    return b ? (uint8_t)1u : (uint8_t)0u;
}

static void send_status(decu_acft_t *ac, const decu_acft_status_t *st)
{
    uint8_t buf[8] = {0};
    const uint32_t faults = st->e2e_faults_engine_bus + decu_acft_e2e_faults(ac);
    struct pssm_can_decu1_status_t s; /* twin layout of DECU2_STATUS */
    (void)pssm_can_decu1_status_init(&s);
    s.decu_mode = st->decu_mode;
    s.decu_health = st->decu_health;
    s.active_lane = flag(!st->lane_a_ok); /* 0 = lane A, 1 = lane B */
    s.lane_a_ok = flag(st->lane_a_ok);
    s.lane_b_ok = flag(st->lane_b_ok);
    s.thrust_avail =
        flag(st->engine_io_ok && (st->decu_mode == PSSM_CAN_DECU1_STATUS_DECU_MODE_NORMAL_CHOICE));
    s.engine_io_ok = flag(st->engine_io_ok);
    s.sync_ok = flag(st->sync_ok);
    s.pla_valid = flag(ac->in.pla_valid);
    s.air_data_used = flag(ac->in.air_data_valid);
    s.e2e_faults = (faults > 0xFFFFu) ? (uint16_t)0xFFFFu : (uint16_t)faults;
    s.status_seq = ac->status_seq;
    acft_send(ac, ac->id_status, buf, pssm_can_decu1_status_pack(buf, &s, sizeof buf));
    ac->status_seq++;
}

void decu_acft_transmit(decu_acft_t *ac, uint64_t k, const decu_acft_status_t *st)
{
    if (!ac->open) {
        return;
    }
    for (uint32_t i = 0u; i < ac->n_rows; i++) {
        const pssm_can_msg_info_t *m = &ac->table[i];
        if ((m->dir != (uint8_t)PSSM_CAN_DIR_TX) || (m->rate_div == 0u) ||
            ((k % m->rate_div) != m->phase)) {
            continue;
        }
        if ((m->id == PSSM_CAN_DECU1_STATUS_FRAME_ID) ||
            (m->id == PSSM_CAN_DECU2_STATUS_FRAME_ID)) {
            send_status(ac, st);
        } else if ((m->id == PSSM_CAN_DECU1_VERSION_FRAME_ID) ||
                   (m->id == PSSM_CAN_DECU2_VERSION_FRAME_ID)) {
            decu_acft_send_version(ac);
        } else {
            /* indications, performance and warnings come with the control laws */
        }
    }
    pssm_e2e_rx_tick(&ac->rx);
}

void decu_acft_close(decu_acft_t *ac)
{
    if (ac->open) {
        const hal_status_t st = hal_can_close(ac->bus);
        if (st != HAL_OK) {
            decu_log(DECU_LOG_WARN, "aircraft bus close: %s", hal_status_str(st));
        }
        ac->open = false;
    }
}
