/* rig_eio: one engine I/O bus, rig side (see rig_eio.h). */
#include "rig_eio.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hal_time.h"

#define ROW(m) PSSM_CAN_ENGINE_IO_RIG_ROW_##m

int rig_eio_open(rig_eio_t *e, const char *ifname, rig_canlog_t *log)
{
    memset(e, 0, sizeof *e);
    if (pssm_can_engine_io_rig_port_init(&e->port) != 0) {
        fprintf(stderr, "rig: engine bus port init failed\n");
        return -1;
    }
    return rig_bus_open(&e->bus, ifname, log);
}

void rig_eio_close(rig_eio_t *e)
{
    rig_bus_close(&e->bus);
}

static void on_ack(rig_eio_t *e)
{
    const uint32_t n = e->port.mb.decu_sync_ack.v.frame_number;
    if (e->have_ack_last && n == e->ack_last) {
        e->duplicate++; /* a second answer to a frame already answered: not an answer */
        return;
    }
    const bool newer = !e->have_ack_last || ((int32_t)(n - e->ack_last) > 0);
    const bool not_future = (int32_t)(e->ack_expect - n) >= 0;
    if (n == e->ack_expect || (!e->lockstep && newer && not_future)) {
        if (n == e->ack_expect) {
            e->ack_seen = true;
        }
        e->acks++;
        e->ack_last = n;
        e->have_ack_last = true;
    } else {
        e->wrong_frame++;
    }
}

static int drain(rig_eio_t *e, uint32_t now_frame, bool queued_only)
{
    for (int i = 0; i < 4096; i++) {
        hal_can_frame_t f;
        const int r = queued_only ? rig_bus_recv_queued(&e->bus, &f) : rig_bus_recv(&e->bus, &f);
        if (r < 0) {
            return -1;
        }
        if (r == 0) {
            return 0;
        }
        e->last_rx_mono_ns = hal_time_mono_ns();
        const int row = pssm_can_engine_io_rig_rx(&e->port, &f, now_frame);
        if (row == (int)ROW(DECU_SYNC_ACK)) {
            const bool had = e->ack_seen;
            on_ack(e);
            if (e->lockstep && !had && e->ack_seen) {
                /* lockstep: the ACK is the DECU's last frame of the frame;
                 * anything after it stays queued for the next drain (no
                 * extra look at the socket per frame) */
                return 0;
            }
        } else if (row == (int)ROW(DECU_VERSION)) {
            e->version_seen = true;
            e->dbc_hash_seen = e->port.mb.decu_version.v.dbc_hash;
        }
    }
    return 0;
}

int rig_eio_drain(rig_eio_t *e, uint32_t now_frame)
{
    return drain(e, now_frame, false);
}

int rig_eio_drain_queued(rig_eio_t *e, uint32_t now_frame)
{
    return drain(e, now_frame, true);
}

void rig_eio_cmd(rig_eio_t *e, uint32_t now_frame, rig_plant_cmd_t *cmd)
{
    pssm_can_engine_io_rig_tick(&e->port, now_frame);
    const pssm_can_decu_tm_currents_mb_t *c = &e->port.mb.decu_tm_currents;
    /* Each message is used while it is fresh (valid, within its DBC
     * timeout); otherwise its last values are held (sample and hold). */
    const bool cur_fresh = pssm_can_engine_io_rig_fresh(&e->port, ROW(DECU_TM_CURRENTS), now_frame);
    if (e->qs_hold) {
        const pssm_can_decu_ctl_mb_t *m = &e->port.mb.decu_ctl;
        if (!e->qs_sent || (m->st.rx_ok == e->qs_ctl_rx_ok) || (m->st.valid == 0u) ||
            (m->v.decu_mode != PSSM_CAN_DECU_CTL_DECU_MODE_QUICKSTART_CHOICE)) {
            e->last_cur_frame = c->st.last_frame;
            return; /* the DECU has not applied the quick start yet */
        }
        e->qs_hold = false; /* its currents and discretes of that frame came first */
    }
    if (c->st.received != 0u) {
        if (c->st.last_frame == e->last_cur_frame && e->have_cmd) {
            e->stale_frames++; /* not renewed since the last frame: held */
        }
        e->last_cur_frame = c->st.last_frame;
    }
    if (!cur_fresh && e->have_cmd) {
        e->timed_out_frames++;
    }
    if (cur_fresh) {
        e->have_cmd = true;
        cmd->i_mmv_ma = c->v.mfmu_ma;
        cmd->i_rh_ma[0] = c->v.abfcu_z0_ma;
        cmd->i_vigv_ma = c->v.vacu_ma;
        cmd->i_noz_ma = c->v.nacu_ma;
    }
    if (pssm_can_engine_io_rig_fresh(&e->port, ROW(DECU_TM_CURRENTS_RH), now_frame)) {
        cmd->i_rh_ma[1] = e->port.mb.decu_tm_currents_rh.v.abfcu_z1_ma;
    }
    if (pssm_can_engine_io_rig_fresh(&e->port, ROW(DECU_DISCRETES), now_frame)) {
        const pssm_can_decu_discretes_phys_t *d = &e->port.mb.decu_discretes.v;
        cmd->hpsov_open = d->hpsov_open != 0u;
        cmd->start_valve_open = d->start_valve_open != 0u;
        cmd->ign_a_on = d->ign_main_a_on != 0u;
        cmd->ign_b_on = d->ign_main_b_on != 0u;
        cmd->ign_rh_on = d->ign_rh_on != 0u;
        cmd->rh_pump_on = d->rh_pump_on != 0u;
        cmd->rh_sov_open = d->rh_sov_open != 0u;
        cmd->lp_pump_on = d->lp_pump_on != 0u;
    }
}

static int send(rig_eio_t *e, int rc, const hal_can_frame_t *f)
{
    if (rc == -PSSM_CAN_ERANGE) {
        e->tx_range++; /* built saturated: an out-of-range reading (failed sensor) */
    } else if (rc != 0) {
        e->tx_fail++;
        return -1;
    }
    if (rig_bus_send(&e->bus, f) != 0) {
        e->tx_fail++;
        return -1;
    }
    return 0;
}

static uint16_t u16_rpm(double v)
{
    if (!(v > 0.0)) {
        return 0u;
    }
    return (v > 65000.0) ? 65000u : (uint16_t)lround(v);
}

int rig_eio_send_due(rig_eio_t *e, uint32_t k, const rig_plant_t *p, const rig_plant_cmd_t *cmd,
                     const pssm_can_sim_control_phys_t *ctl)
{
    /* after an instructor's quick start every frame goes out at once (as in
     * frame 0); a malfunction's muted rows never */
    const uint64_t due = (e->send_all ? ~0ull : pssm_can_engine_io_rig_tx_due(k)) & ~e->mute_rows;
    e->send_all = false;
    const double *r = p->sens_o.reading;
    pssm_can_engine_io_rig_port_t *pt = &e->port;
    hal_can_frame_t f;
    int rc = 0;
    if ((due & (1ull << ROW(ENG_SPEEDS))) != 0u) {
        const pssm_can_eng_speeds_phys_t v = {.n1a_rpm = r[MDL_SENS_N1_A],
                                              .n2a_rpm = r[MDL_SENS_N2_A],
                                              .ats_rpm = u16_rpm(p->ats_rpm)};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_speeds(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_SPEEDS_B))) != 0u) {
        const pssm_can_eng_speeds_b_phys_t v = {.n1b_rpm = r[MDL_SENS_N1_B],
                                                .n2b_rpm = r[MDL_SENS_N2_B]};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_speeds_b(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_ACT_POS))) != 0u) {
        const pssm_can_eng_act_pos_phys_t v = {.mmv_pos_frac = r[MDL_SENS_LVDT_MMV],
                                               .vigv_pos_frac = r[MDL_SENS_LVDT_VIGV],
                                               .noz_pos_frac = r[MDL_SENS_LVDT_NOZ]};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_act_pos(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_RH_POS))) != 0u) {
        const pssm_can_eng_rh_pos_phys_t v = {.rh0_pos_frac = r[MDL_SENS_LVDT_RH0],
                                              .rh1_pos_frac = r[MDL_SENS_LVDT_RH1]};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_rh_pos(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_PRESS))) != 0u) {
        const pssm_can_eng_press_phys_t v = {
            .p1_pa = r[MDL_SENS_P1], .p3_pa = r[MDL_SENS_P3], .pjp_pa = r[MDL_SENS_PJP]};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_press(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_TEMPS))) != 0u) {
        const pssm_can_eng_temps_phys_t v = {
            .t1_k = r[MDL_SENS_T1], .tbt_a_k = r[MDL_SENS_TBT_A], .tbt_b_k = r[MDL_SENS_TBT_B]};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_temps(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_FUEL))) != 0u) {
        const pssm_can_eng_fuel_phys_t v = {.pfuel_pa = r[MDL_SENS_PFUEL],
                                            .pmeter_dp_pa = p->mfmu_o.dp_meter_pa,
                                            .phyd_pa = rig_plant_hyd_press_pa(p)};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_fuel(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_OIL_MISC))) != 0u) {
        const pssm_can_eng_oil_misc_phys_t v = {.poil_pa = r[MDL_SENS_POIL],
                                                .toil_k = r[MDL_SENS_TOIL],
                                                .vib_mmps = r[MDL_SENS_VIB],
                                                .flame_frac = r[MDL_SENS_FLAME]};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_oil_misc(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_VIB_TRK))) != 0u) {
        /* the model's tracked lines (model/sens has no lanes for them) */
        const pssm_can_eng_vib_trk_phys_t v = {.vib_lp_1x_mmps = p->vib_o.once_mmps[MDL_VIB_LP],
                                               .vib_hp_1x_mmps = p->vib_o.once_mmps[MDL_VIB_HP]};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_vib_trk(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(ENG_STATUS))) != 0u) {
        const pssm_can_eng_status_phys_t v = {.ign_a_fb = cmd->ign_a_on ? 1u : 0u,
                                              .ign_b_fb = cmd->ign_b_on ? 1u : 0u,
                                              .ign_rh_fb = cmd->ign_rh_on ? 1u : 0u,
                                              .hpsov_fb = (p->mfmu_o.hpsov_pos > 0.5) ? 1u : 0u,
                                              .start_valve_fb =
                                                  (p->start_valve_pos > 0.5) ? 1u : 0u,
                                              .rh_sov_fb = (p->abfcu_o.sov_pos > 0.5) ? 1u : 0u,
                                              .ats_engaged = p->tout.starter_engaged ? 1u : 0u};
        rc |= send(e, pssm_can_engine_io_rig_tx_eng_status(pt, &v, &f), &f);
    }
    if ((due & (1ull << ROW(SIM_CONTROL))) != 0u) {
        rc |= send(e, pssm_can_engine_io_rig_tx_sim_control(pt, ctl, &f), &f);
    }
    return (rc != 0) ? -1 : 0;
}

int rig_eio_send_quickstart(rig_eio_t *e, const rig_plant_qs_t *qs)
{
    const pssm_can_sim_quickstart_phys_t v = {.qs_engine_state = (uint8_t)qs->engine_state,
                                              .qs_reheat_lit = qs->reheat_lit ? 1u : 0u,
                                              .qs_wf_kgps = qs->wf_kgps,
                                              .qs_noz_frac = qs->noz_frac,
                                              .qs_vigv_frac = qs->vigv_frac,
                                              .qs_wfr_kgps = qs->wfr_kgps};
    hal_can_frame_t f;
    e->qs_sent = true;
    e->qs_ctl_rx_ok = e->port.mb.decu_ctl.st.rx_ok;
    return send(e, pssm_can_engine_io_rig_tx_sim_quickstart(&e->port, &v, &f), &f);
}

int rig_eio_send_sync(rig_eio_t *e, uint32_t k, uint8_t sim_mode, bool lockstep, bool plant_steady)
{
    const pssm_can_sim_sync_phys_t v = {
        .frame_number = k,
        .sim_mode = sim_mode,
        .plant_steady = plant_steady ? 1u : 0u,
        .clock_mode = lockstep ? PSSM_CAN_SIM_SYNC_CLOCK_MODE_LOCKSTEP_CHOICE
                               : PSSM_CAN_SIM_SYNC_CLOCK_MODE_REALTIME_CHOICE};
    hal_can_frame_t f;
    e->ack_seen = false;
    e->ack_expect = k;
    return send(e, pssm_can_engine_io_rig_tx_sim_sync(&e->port, &v, &f), &f);
}
