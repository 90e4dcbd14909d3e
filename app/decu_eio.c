/* DECU engine-bus port (see decu_eio.h). */
#include "decu_eio.h"

#include <string.h>

#include "board_config.h"
#include "decu_version.h"

#define DECU_EIO_DRAIN_MAX (2u * BOARD_CAN_RX_QUEUE_LEN)

typedef pssm_can_engine_io_decu_port_t port_t;

void decu_eio_init(decu_eio_t *e)
{
    (void)memset(e, 0, sizeof *e);
    (void)pssm_can_engine_io_decu_port_init(&e->port);
    e->sim_mode = DECU_SIM_RUN;
}

hal_status_t decu_eio_open(decu_eio_t *e, const char *ifname)
{
    hal_status_t st = hal_can_open(ifname, &e->bus);
    if (st != HAL_OK) {
        return st;
    }
    e->open = true;
    for (uint32_t i = 0u; i < PSSM_CAN_ENGINE_IO_DECU_FILTER_COUNT; i++) {
        st = hal_can_add_filter(e->bus, &pssm_can_engine_io_decu_filters[i]);
        if (st != HAL_OK) {
            return st;
        }
    }
    st = hal_can_start(e->bus);
    if (st == HAL_OK) {
        /* Transmit batching where the backend has it (uxbus; others send at
         * once and say HAL_E_NOTSUP): a frame's sends go out in one system
         * call per peer at decu_eio_flush (docs/hal.md). */
        e->tx_batched = hal_can_set_tx_batch(e->bus, 1u) == HAL_OK;
    }
    return st;
}

void decu_eio_flush(decu_eio_t *e)
{
    if (e->open && e->tx_batched && (hal_can_flush(e->bus) != HAL_OK)) {
        e->cnt.tx_failed++;
    }
}

static void on_sync(decu_eio_t *e)
{
    const pssm_can_sim_sync_phys_t *s = &e->port.mb.sim_sync.v;
    if (e->have_sync || e->sync_pending) {
        const uint32_t expect = e->sync_frame + 1u;
        if (s->frame_number > expect) {
            e->cnt.sync_gaps += (uint64_t)(s->frame_number - expect);
        } else if (s->frame_number < expect) {
            e->cnt.sync_restarts++;
        } else {
            /* in order */
        }
    }
    e->cnt.sync_frames++;
    e->sync_frame = s->frame_number;
    e->sync_pending = true;
    e->sim_mode = (decu_sim_mode_t)s->sim_mode;
    e->plant_steady = s->plant_steady != 0u;
}

static void on_quickstart(decu_eio_t *e)
{
    const pssm_can_sim_quickstart_phys_t *q = &e->port.mb.sim_quickstart.v;
    e->qs.pending = true;
    e->qs.state = (decu_qs_state_t)q->qs_engine_state;
    e->qs.reheat_lit = q->qs_reheat_lit != 0u;
    e->qs.wf_kgps = q->qs_wf_kgps;
    e->qs.noz_frac = q->qs_noz_frac;
    e->qs.vigv_frac = q->qs_vigv_frac;
    e->qs.wfr_kgps = q->qs_wfr_kgps;
    e->cnt.quickstarts++;
}

static void on_control(decu_eio_t *e)
{
    const pssm_can_sim_control_phys_t *c = &e->port.mb.sim_control.v;
    e->malf_decu_fail = c->malf_decu_fail != 0u;
    e->malf_lane_a_fail = c->malf_lane_a_fail != 0u;
    e->malf_lane_b_fail = c->malf_lane_b_fail != 0u;
    e->malf_acft_bus_off = c->malf_acft_bus_off != 0u;
}

static void dispatch(decu_eio_t *e, const hal_can_frame_t *f)
{
    e->cnt.rx_frames++;
    const int row = pssm_can_engine_io_decu_rx(&e->port, f, e->rx_frame);
    if (row < 0) {
        e->cnt.rx_rejected++;
        return;
    }
    switch ((uint32_t)row) {
    case PSSM_CAN_ENGINE_IO_DECU_ROW_SIM_SYNC:
        on_sync(e);
        break;
    case PSSM_CAN_ENGINE_IO_DECU_ROW_SIM_QUICKSTART:
        on_quickstart(e);
        break;
    case PSSM_CAN_ENGINE_IO_DECU_ROW_SIM_CONTROL:
        on_control(e);
        break;
    default:
        break; /* sensor messages: in their mailboxes */
    }
}

int decu_eio_drain(decu_eio_t *e, bool stop_at_sync)
{
    for (uint32_t i = 0u; i < DECU_EIO_DRAIN_MAX; i++) {
        hal_can_frame_t f;
        hal_status_t st = hal_can_recv(e->bus, &f);
        if (st == HAL_E_AGAIN) {
            uint32_t n = 0u;
            st = hal_can_poll(e->bus, &n);
            if ((st != HAL_OK) && (st != HAL_E_OVERFLOW)) {
                return -1;
            }
            if (n == 0u) {
                return 0;
            }
            continue;
        }
        if (st != HAL_OK) {
            return -1;
        }
        dispatch(e, &f);
        if (stop_at_sync && e->sync_pending) {
            return 0;
        }
    }
    return 0;
}

void decu_eio_idle(decu_eio_t *e)
{
    pssm_can_engine_io_decu_idle(&e->port);
}

static bool fresh(const decu_eio_t *e, uint32_t row, uint32_t k)
{
    return pssm_can_engine_io_decu_fresh(&e->port, row, k);
}

void decu_eio_inputs(decu_eio_t *e, uint32_t k)
{
    pssm_can_engine_io_decu_tick(&e->port, k);
    const port_t *p = &e->port;
    decu_eio_in_t *in = &e->in;
    in->n1_rpm[0] = p->mb.eng_speeds.v.n1a_rpm;
    in->n2_rpm[0] = p->mb.eng_speeds.v.n2a_rpm;
    in->ats_rpm = p->mb.eng_speeds.v.ats_rpm;
    in->spd_fresh[0] = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_SPEEDS, k);
    in->n1_rpm[1] = p->mb.eng_speeds_b.v.n1b_rpm;
    in->n2_rpm[1] = p->mb.eng_speeds_b.v.n2b_rpm;
    in->spd_fresh[1] = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_SPEEDS_B, k);
    in->mmv_frac = p->mb.eng_act_pos.v.mmv_pos_frac;
    in->vigv_frac = p->mb.eng_act_pos.v.vigv_pos_frac;
    in->noz_frac = p->mb.eng_act_pos.v.noz_pos_frac;
    in->pos_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_ACT_POS, k);
    in->rh_frac[0] = p->mb.eng_rh_pos.v.rh0_pos_frac;
    in->rh_frac[1] = p->mb.eng_rh_pos.v.rh1_pos_frac;
    in->rh_pos_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_RH_POS, k);
    in->p1_pa = p->mb.eng_press.v.p1_pa;
    in->p3_pa = p->mb.eng_press.v.p3_pa;
    in->pjp_pa = p->mb.eng_press.v.pjp_pa;
    in->press_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_PRESS, k);
    in->t1_k = p->mb.eng_temps.v.t1_k;
    in->tbt_k[0] = p->mb.eng_temps.v.tbt_a_k;
    in->tbt_k[1] = p->mb.eng_temps.v.tbt_b_k;
    in->temps_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_TEMPS, k);
    in->pfuel_pa = p->mb.eng_fuel.v.pfuel_pa;
    in->pmeter_dp_pa = p->mb.eng_fuel.v.pmeter_dp_pa;
    in->phyd_pa = p->mb.eng_fuel.v.phyd_pa;
    in->fuel_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_FUEL, k);
    in->poil_pa = p->mb.eng_oil_misc.v.poil_pa;
    in->toil_k = p->mb.eng_oil_misc.v.toil_k;
    in->vib_mmps = p->mb.eng_oil_misc.v.vib_mmps;
    in->flame_frac = p->mb.eng_oil_misc.v.flame_frac;
    in->oil_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_OIL_MISC, k);
    in->vib_1x_mmps[0] = p->mb.eng_vib_trk.v.vib_lp_1x_mmps;
    in->vib_1x_mmps[1] = p->mb.eng_vib_trk.v.vib_hp_1x_mmps;
    in->vib_trk_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_VIB_TRK, k);
    const pssm_can_eng_status_phys_t *s = &p->mb.eng_status.v;
    uint8_t fb = 0u;
    fb |= (s->ign_a_fb != 0u) ? DECU_FB_IGN_A : 0u;
    fb |= (s->ign_b_fb != 0u) ? DECU_FB_IGN_B : 0u;
    fb |= (s->ign_rh_fb != 0u) ? DECU_FB_IGN_RH : 0u;
    fb |= (s->hpsov_fb != 0u) ? DECU_FB_HPSOV : 0u;
    fb |= (s->start_valve_fb != 0u) ? DECU_FB_START_VALVE : 0u;
    fb |= (s->rh_sov_fb != 0u) ? DECU_FB_RH_SOV : 0u;
    fb |= (s->ats_engaged != 0u) ? DECU_FB_ATS_ENGAGED : 0u;
    in->fb = fb;
    in->status_fresh = fresh(e, PSSM_CAN_ENGINE_IO_DECU_ROW_ENG_STATUS, k);
}

static void send(decu_eio_t *e, int built, const hal_can_frame_t *f)
{
    /* a value outside its DBC range is sent saturated (and counted by the port) */
    if ((built != 0) && (built != -PSSM_CAN_ERANGE)) {
        e->cnt.tx_failed++;
        return;
    }
    if (hal_can_send(e->bus, f) == HAL_OK) {
        e->cnt.tx_frames++;
    } else {
        e->cnt.tx_failed++;
    }
}

static uint8_t b8(bool b)
{
    return b ? 1u : 0u;
}

static uint16_t sat16(uint32_t v, uint32_t max)
{
    return (uint16_t)((v > max) ? max : v);
}

void decu_eio_send_version(decu_eio_t *e)
{
    hal_can_frame_t f;
    pssm_can_decu_version_phys_t v;
    (void)memset(&v, 0, sizeof v);
    v.ver_major = decu_version.major;
    v.ver_minor = decu_version.minor;
    v.ver_patch = decu_version.patch;
    v.build_dirty = decu_version.dirty;
    v.dbc_hash = decu_version.dbc_hash;
    send(e, pssm_can_engine_io_decu_tx_decu_version(&e->port, &v, &f), &f);
    pssm_can_decu_version_rev_phys_t r;
    r.git_rev = decu_version.git_rev;
    send(e, pssm_can_engine_io_decu_tx_decu_version_rev(&e->port, &r, &f), &f);
}

void decu_eio_send_sync_ack(decu_eio_t *e, uint32_t k, uint32_t exec_us, uint32_t overruns)
{
    hal_can_frame_t f;
    pssm_can_decu_sync_ack_phys_t a;
    a.frame_number = k;
    a.exec_us = sat16(exec_us, 0xFFFFu);
    a.overruns = (uint8_t)((overruns > 255u) ? 255u : overruns);
    a.sim_mode_echo = (uint8_t)e->sim_mode;
    send(e, pssm_can_engine_io_decu_tx_decu_sync_ack(&e->port, &a, &f), &f);
}

static void send_row(decu_eio_t *e, uint32_t row, const decu_eio_out_t *o)
{
    hal_can_frame_t f;
    switch (row) {
    case PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_TM_CURRENTS: {
        pssm_can_decu_tm_currents_phys_t v;
        v.mfmu_ma = o->cur_ma[0];
        v.abfcu_z0_ma = o->cur_ma[1];
        v.vacu_ma = o->cur_ma[3];
        v.nacu_ma = o->cur_ma[4];
        send(e, pssm_can_engine_io_decu_tx_decu_tm_currents(&e->port, &v, &f), &f);
        break;
    }
    case PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_TM_CURRENTS_RH: {
        pssm_can_decu_tm_currents_rh_phys_t v;
        v.abfcu_z1_ma = o->cur_ma[2];
        send(e, pssm_can_engine_io_decu_tx_decu_tm_currents_rh(&e->port, &v, &f), &f);
        break;
    }
    case PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_DISCRETES: {
        pssm_can_decu_discretes_phys_t v;
        v.hpsov_open = b8(o->hpsov_open);
        v.start_valve_open = b8(o->start_valve_open);
        v.ign_main_a_on = b8(o->ign_a_on);
        v.ign_main_b_on = b8(o->ign_b_on);
        v.ign_rh_on = b8(o->ign_rh_on);
        v.rh_pump_on = b8(o->rh_pump_on);
        v.rh_sov_open = b8(o->rh_sov_open);
        v.lp_pump_on = b8(o->lp_pump_on);
        send(e, pssm_can_engine_io_decu_tx_decu_discretes(&e->port, &v, &f), &f);
        break;
    }
    case PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_DEMANDS: {
        pssm_can_decu_demands_phys_t v;
        v.mmv_dem_frac = o->dem_frac[0];
        v.rh0_dem_frac = o->dem_frac[1];
        v.rh1_dem_frac = o->dem_frac[2];
        v.vigv_dem_frac = o->dem_frac[3];
        v.noz_dem_frac = o->dem_frac[4];
        send(e, pssm_can_engine_io_decu_tx_decu_demands(&e->port, &v, &f), &f);
        break;
    }
    case PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_CTL: {
        pssm_can_decu_ctl_phys_t v;
        v.wf_dem_kgps = o->wf_dem_kgps;
        v.wfr_dem_kgps = o->wfr_dem_kgps;
        v.n1_dem_rpm = o->n1_dem_rpm;
        v.limiter = o->limiter;
        v.eng_state = o->eng_state;
        v.rh_state = o->rh_state;
        v.decu_mode = o->decu_mode;
        send(e, pssm_can_engine_io_decu_tx_decu_ctl(&e->port, &v, &f), &f);
        break;
    }
    case PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_EXEC_STATS: {
        pssm_can_decu_exec_stats_phys_t v;
        v.exec_min_us = sat16(o->exec_min_us, 8191u);
        v.exec_mean_us = sat16(o->exec_mean_us, 8191u);
        v.exec_max_us = sat16(o->exec_max_us, 8191u);
        v.jitter_max_us = sat16(o->jitter_max_us, 8191u);
        v.overruns = sat16(o->overruns, 4095u);
        send(e, pssm_can_engine_io_decu_tx_decu_exec_stats(&e->port, &v, &f), &f);
        break;
    }
    case PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_VERSION:
        decu_eio_send_version(e); /* with DECU_VERSION_REV */
        break;
    default:
        break; /* SYNC_ACK: after the frame; VERSION_REV: with VERSION */
    }
}

void decu_eio_send_due(decu_eio_t *e, uint32_t k, const decu_eio_out_t *o)
{
    const uint64_t due = pssm_can_engine_io_decu_tx_due(k);
    for (uint32_t row = 0u; row < PSSM_CAN_ENGINE_IO_DECU_MSG_COUNT; row++) {
        if (((due >> row) & 1u) != 0u) {
            send_row(e, row, o);
        }
    }
}

void decu_eio_hal_counters(const decu_eio_t *e, hal_can_counters_t *c, hal_can_state_t *st)
{
    (void)memset(c, 0, sizeof *c);
    *st = HAL_CAN_STATE_STOPPED;
    if (e->open && (hal_can_get_state(e->bus, st, c) != HAL_OK)) {
        *st = HAL_CAN_STATE_STOPPED;
    }
}

void decu_eio_close(decu_eio_t *e)
{
    if (e->open) {
        if (hal_can_close(e->bus) != HAL_OK) {
            e->cnt.tx_failed++; /* nothing else to do at shutdown */
        }
        e->open = false;
    }
}
