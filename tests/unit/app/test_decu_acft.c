/* DECU on the aircraft bus (loopback): engine 2's box takes its own cockpit
 * command and the FCS air data through E2E checks, ignores engine 1's
 * command, and reports DECU2_STATUS (mode, health, validity flags, E2E fault
 * count, sequence) and DECU2_VERSION. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "decu_test_rig.h"
#include "decu_version.h"

static decu_app_t g_app;

typedef struct {
    hal_can_bus_t bus;
    pssm_e2e_tx_t cmd1_tx, cmd2_tx, air_tx;
    struct pssm_can_decu2_status_t status;
    unsigned status_frames;
    unsigned version_frames;
    uint32_t version_hash;
    unsigned foreign_frames; /* frames with an engine-1 DECU id */
} cockpit_t;

static void ck_send(cockpit_t *c, uint32_t id, uint8_t *buf, int len, pssm_e2e_tx_t *tx,
                    uint16_t data_id, bool corrupt)
{
    assert_true(len > 0);
    assert_int_equal(pssm_e2e_protect(tx, data_id, buf, (size_t)len), 0);
    if (corrupt) {
        buf[0] ^= 0xA5u;
    }
    hal_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.dlc = (uint8_t)len;
    memcpy(f.data, buf, (size_t)len);
    assert_int_equal(hal_can_send(c->bus, &f), HAL_OK);
}

static void ck_send_inputs(cockpit_t *c, float pla2, bool corrupt_cmd2)
{
    uint8_t buf[8] = {0};
    struct pssm_can_acft_eng_cmd_e2_t m2;
    (void)pssm_can_acft_eng_cmd_e2_init(&m2);
    m2.pla_deg = pssm_can_acft_eng_cmd_e2_pla_deg_encode(pla2);
    m2.master_on = 1u;
    ck_send(c, PSSM_CAN_ACFT_ENG_CMD_E2_FRAME_ID, buf,
            pssm_can_acft_eng_cmd_e2_pack(buf, &m2, sizeof buf), &c->cmd2_tx,
            PSSM_CAN_ACFT_ENG_CMD_E2_E2E_DATA_ID, corrupt_cmd2);
    struct pssm_can_acft_eng_cmd_e1_t m1;
    (void)pssm_can_acft_eng_cmd_e1_init(&m1);
    m1.pla_deg = pssm_can_acft_eng_cmd_e1_pla_deg_encode(111.0f);
    ck_send(c, PSSM_CAN_ACFT_ENG_CMD_E1_FRAME_ID, buf,
            pssm_can_acft_eng_cmd_e1_pack(buf, &m1, sizeof buf), &c->cmd1_tx,
            PSSM_CAN_ACFT_ENG_CMD_E1_E2E_DATA_ID, false);
    struct pssm_can_fcs_air_data_t a;
    (void)pssm_can_fcs_air_data_init(&a);
    a.mach = pssm_can_fcs_air_data_mach_encode(0.9f);
    a.alt_m = pssm_can_fcs_air_data_alt_m_encode(3048.0f);
    a.tt_k = pssm_can_fcs_air_data_tt_k_encode(300.0f);
    a.air_data_valid = 1u;
    ck_send(c, PSSM_CAN_FCS_AIR_DATA_FRAME_ID, buf, pssm_can_fcs_air_data_pack(buf, &a, sizeof buf),
            &c->air_tx, PSSM_CAN_FCS_AIR_DATA_E2E_DATA_ID, false);
}

static void ck_drain(cockpit_t *c)
{
    uint32_t n = 0u;
    hal_status_t st = hal_can_poll(c->bus, &n);
    assert_true((st == HAL_OK) || (st == HAL_E_OVERFLOW));
    hal_can_frame_t f;
    while (hal_can_recv(c->bus, &f) == HAL_OK) {
        if (f.id == PSSM_CAN_DECU2_STATUS_FRAME_ID) {
            assert_int_equal(pssm_can_decu2_status_unpack(&c->status, f.data, f.dlc), 0);
            c->status_frames++;
        } else if (f.id == PSSM_CAN_DECU2_VERSION_FRAME_ID) {
            struct pssm_can_decu2_version_t v;
            assert_int_equal(pssm_can_decu2_version_unpack(&v, f.data, f.dlc), 0);
            c->version_hash = v.dbc_hash;
            c->version_frames++;
        } else if ((f.id == PSSM_CAN_DECU1_STATUS_FRAME_ID) ||
                   (f.id == PSSM_CAN_DECU1_VERSION_FRAME_ID)) {
            c->foreign_frames++;
        }
    }
}

static void run_frames(test_rig_t *rig, cockpit_t *ck, uint32_t *k, uint32_t n, bool corrupt)
{
    for (uint32_t i = 0u; i < n; i++, (*k)++) {
        ck_send_inputs(ck, 42.0f, corrupt);
        test_rig_send_speeds(rig, 12000.0f, false);
        test_rig_send_sync(rig, *k, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
        assert_int_equal(decu_app_lockstep_frame(&g_app, 1000000u), 1);
        test_rig_drain(rig);
        ck_drain(ck);
    }
}

static void send_sim_control(test_rig_t *rig, pssm_e2e_tx_t *tx, bool lane_a_fail)
{
    uint8_t buf[8] = {0};
    struct pssm_can_sim_control_t c;
    (void)pssm_can_sim_control_init(&c);
    c.malf_lane_a_fail = lane_a_fail ? 1u : 0u;
    const int len = pssm_can_sim_control_pack(buf, &c, sizeof buf);
    assert_int_equal(pssm_e2e_protect(tx, PSSM_CAN_SIM_CONTROL_E2E_DATA_ID, buf, (size_t)len), 0);
    hal_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = PSSM_CAN_SIM_CONTROL_FRAME_ID;
    f.dlc = (uint8_t)len;
    memcpy(f.data, buf, (size_t)len);
    assert_int_equal(hal_can_send(rig->bus, &f), HAL_OK);
}

static void test_aircraft_bus_engine2(void **state)
{
    (void)state;
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_eng2");
    strcpy(cfg.aircraft_if, "lo_acft");
    cfg.engine_id = 2u;
    test_rig_t rig;
    test_rig_open(&rig, "lo_eng2");
    cockpit_t ck;
    memset(&ck, 0, sizeof ck);
    assert_int_equal(hal_can_open("lo_acft", &ck.bus), HAL_OK);
    assert_int_equal(hal_can_start(ck.bus), HAL_OK);
    pssm_e2e_tx_init(&ck.cmd1_tx);
    pssm_e2e_tx_init(&ck.cmd2_tx);
    pssm_e2e_tx_init(&ck.air_tx);

    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);
    ck_drain(&ck);
    assert_int_equal(ck.version_frames, 1); /* announced on the aircraft bus too */
    assert_int_equal(ck.version_hash, decu_version.dbc_hash);

    uint32_t k = 0u;
    run_frames(&rig, &ck, &k, 28u, false);
    assert_int_equal(ck.status_frames, 28u / PSSM_CAN_DECU2_STATUS_RATE_DIV);
    assert_int_equal(ck.foreign_frames, 0);
    assert_int_equal(ck.status.decu_mode, PSSM_CAN_DECU2_STATUS_DECU_MODE_NORMAL_CHOICE);
    assert_int_equal(ck.status.decu_health, PSSM_CAN_DECU2_STATUS_DECU_HEALTH_OK_CHOICE);
    assert_int_equal(ck.status.pla_valid, 1);
    assert_int_equal(ck.status.air_data_used, 1);
    assert_int_equal(ck.status.engine_io_ok, 1);
    assert_int_equal(ck.status.sync_ok, 1);
    assert_int_equal(ck.status.thrust_avail, 1);
    assert_int_equal(ck.status.e2e_faults, 0);
    assert_int_equal(ck.status.status_seq, (28u / PSSM_CAN_DECU2_STATUS_RATE_DIV) - 1u);
    /* Engine 2's box took its own lever, not engine 1's. */
    assert_true(g_app.acft.in.pla_valid);
    assert_float_equal(g_app.acft.in.pla_deg, 42.0, 0.05);
    assert_float_equal(g_app.acft.in.mach, 0.9, 0.0002);

    /* Corrupted cockpit command: rejected, counted, PLA invalid once stale. */
    run_frames(&rig, &ck, &k, 28u, true);
    assert_int_equal(ck.status.pla_valid, 0);
    assert_true(ck.status.e2e_faults >= 28u);
    assert_int_equal(ck.status.air_data_used, 1);
    assert_true(g_app.acft.rx_rejected >= 28u);

    /* Simulator malfunction: lane A fails -> degraded, lane B active. */
    pssm_e2e_tx_t simctl_tx;
    pssm_e2e_tx_init(&simctl_tx);
    send_sim_control(&rig, &simctl_tx, true);
    run_frames(&rig, &ck, &k, 14u, false);
    assert_int_equal(ck.status.decu_health, PSSM_CAN_DECU2_STATUS_DECU_HEALTH_DEGRADED_CHOICE);
    assert_int_equal(ck.status.lane_a_ok, 0);
    assert_int_equal(ck.status.lane_b_ok, 1);
    assert_int_equal(ck.status.active_lane, PSSM_CAN_DECU2_STATUS_ACTIVE_LANE_LANE_B_CHOICE);
    assert_int_equal(ck.status.pla_valid, 1); /* good commands again */

    decu_app_shutdown(&g_app);
    test_rig_close(&rig);
    assert_int_equal(hal_can_close(ck.bus), HAL_OK);
}

static void test_aircraft_bus_before_sync(void **state)
{
    (void)state;
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_eng1b");
    strcpy(cfg.aircraft_if, "lo_acft_b");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);
    assert_true(g_app.acft.open);
    assert_int_equal(g_app.acft.engine_id, 1);
    decu_app_shutdown(&g_app);
    assert_false(g_app.acft.open);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_aircraft_bus_engine2),
        cmocka_unit_test(test_aircraft_bus_before_sync),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
