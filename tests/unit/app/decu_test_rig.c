/* In-process test rig (see decu_test_rig.h). */
#include "decu_test_rig.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

void decu_test_config(decu_config_t *cfg, const char *ifname)
{
    memset(cfg, 0, sizeof *cfg);
    strcpy(cfg->engine_if, ifname);
    cfg->engine_id = 1u;
    cfg->clock_mode = DECU_CLOCK_LOCKSTEP;
    cfg->log_level = DECU_LOG_ERROR;
    cfg->sync_timeout_ms = 10u;
}

void test_rig_open(test_rig_t *r, const char *ifname)
{
    memset(r, 0, sizeof *r);
    assert_int_equal(hal_can_open(ifname, &r->bus), HAL_OK);
    assert_int_equal(hal_can_start(r->bus), HAL_OK);
    pssm_e2e_tx_init(&r->speeds_tx);
}

void test_rig_close(test_rig_t *r)
{
    assert_int_equal(hal_can_close(r->bus), HAL_OK);
}

static void send(test_rig_t *r, uint32_t id, const uint8_t *buf, int len)
{
    assert_true(len > 0);
    hal_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.dlc = (uint8_t)len;
    memcpy(f.data, buf, (size_t)len);
    assert_int_equal(hal_can_send(r->bus, &f), HAL_OK);
}

void test_rig_send_speeds(test_rig_t *r, float n2_rpm, bool corrupt_crc)
{
    uint8_t buf[8] = {0};
    struct pssm_can_eng_speeds_t s;
    (void)pssm_can_eng_speeds_init(&s);
    s.n1a_rpm = pssm_can_eng_speeds_n1a_rpm_encode(0.62f * n2_rpm);
    s.n2a_rpm = pssm_can_eng_speeds_n2a_rpm_encode(n2_rpm);
    const int len = pssm_can_eng_speeds_pack(buf, &s, sizeof buf);
    assert_int_equal(
        pssm_e2e_protect(&r->speeds_tx, PSSM_CAN_ENG_SPEEDS_E2E_DATA_ID, buf, (size_t)len), 0);
    if (corrupt_crc) {
        buf[0] ^= 0x5Au;
    }
    send(r, PSSM_CAN_ENG_SPEEDS_FRAME_ID, buf, len);
}

void test_rig_send_sync(test_rig_t *r, uint32_t frame, uint8_t sim_mode)
{
    uint8_t buf[8] = {0};
    struct pssm_can_sim_sync_t y;
    (void)pssm_can_sim_sync_init(&y);
    y.frame_number = frame;
    y.sim_mode = sim_mode;
    y.clock_mode = PSSM_CAN_SIM_SYNC_CLOCK_MODE_LOCKSTEP_CHOICE;
    send(r, PSSM_CAN_SIM_SYNC_FRAME_ID, buf, pssm_can_sim_sync_pack(buf, &y, sizeof buf));
}

void test_rig_drain(test_rig_t *r)
{
    r->ack_seen = false;
    r->tm_seen = false;
    uint32_t n = 0u;
    hal_status_t st = hal_can_poll(r->bus, &n);
    assert_true((st == HAL_OK) || (st == HAL_E_OVERFLOW));
    hal_can_frame_t f;
    while (hal_can_recv(r->bus, &f) == HAL_OK) {
        r->frames_rx++;
        if (f.id == PSSM_CAN_DECU_SYNC_ACK_FRAME_ID) {
            struct pssm_can_decu_sync_ack_t a;
            assert_int_equal(pssm_can_decu_sync_ack_unpack(&a, f.data, f.dlc), 0);
            r->ack_seen = true;
            r->ack_frame = a.frame_number;
            r->ack_mode = a.sim_mode_echo;
        } else if (f.id == PSSM_CAN_DECU_TM_CURRENTS_FRAME_ID) {
            struct pssm_can_decu_tm_currents_t m;
            assert_int_equal(pssm_can_decu_tm_currents_unpack(&m, f.data, f.dlc), 0);
            r->tm_seen = true;
            r->mfmu_ma = pssm_can_decu_tm_currents_mfmu_ma_decode(m.mfmu_ma);
        } else if (f.id == PSSM_CAN_DECU_VERSION_FRAME_ID) {
            r->version_frames++;
        } else if (f.id == PSSM_CAN_DECU_EXEC_STATS_FRAME_ID) {
            r->stats_frames++;
        }
        if (n == 0u) {
            st = hal_can_poll(r->bus, &n);
            assert_true((st == HAL_OK) || (st == HAL_E_OVERFLOW));
        }
    }
}
