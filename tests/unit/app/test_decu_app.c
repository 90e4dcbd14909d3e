/* DECU application over the loopback bus: lockstep frames and answers, the
 * 70/140 Hz data path, E2E rejection and staleness, freeze and reset, the
 * version record, configuration errors. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "decu_test_rig.h"

static decu_app_t g_app;

/* One lockstep frame: inputs, SYNC, the DECU runs, the rig reads answers. */
static void frame(test_rig_t *rig, uint32_t k, float n2_rpm, bool corrupt, uint8_t mode)
{
    test_rig_send_speeds(rig, n2_rpm, corrupt);
    test_rig_send_sync(rig, k, mode);
    assert_int_equal(decu_app_lockstep_frame(&g_app, 1000000u), 1);
    test_rig_drain(rig);
    assert_true(rig->ack_seen);
    assert_int_equal(rig->ack_frame, k);
    assert_true(rig->tm_seen);
}

static float law(float n2)
{
    return decu_foundation_mfmu_ma(DECU_FOUNDATION_N2_REF - n2);
}

static void test_lockstep_data_path(void **state)
{
    (void)state;
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_app1");
    test_rig_t rig;
    test_rig_open(&rig, "lo_app1");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);
    test_rig_drain(&rig);
    assert_int_equal(rig.version_frames, 1); /* announced at start-up */

    /* Even frame: the 70 Hz law takes this frame's N2. */
    frame(&rig, 0u, 12000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_float_equal(rig.mfmu_ma, law(12000.0f), 0.011);
    assert_float_equal(rig.mfmu_ma, 6.0, 0.011);
    /* Odd frame: the 70 Hz law does not run, the current holds. */
    frame(&rig, 1u, 14000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_float_equal(rig.mfmu_ma, 6.0, 0.011);
    frame(&rig, 2u, 14000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_float_equal(rig.mfmu_ma, 2.0, 0.011);
    /* Saturation at +/-20 mA. */
    frame(&rig, 3u, 0.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    frame(&rig, 4u, 0.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_float_equal(rig.mfmu_ma, 20.0, 0.011); /* saturated */
    frame(&rig, 5u, 24000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    frame(&rig, 6u, 24000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_float_equal(rig.mfmu_ma, -18.0, 0.011);
    assert_int_equal(g_app.cnt.sync_gaps, 0);
    assert_int_equal(g_app.cnt.rx_rejected, 0);
    assert_int_equal(g_app.exec.frames_run, 7);
    assert_int_equal(g_app.exec.task_time[1].n, 4); /* control ran in frames 0,2,4,6 */

    /* A skipped SYNC number is counted, the frame still runs. */
    frame(&rig, 9u, 24000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_int_equal(g_app.cnt.sync_gaps, 1);
    decu_app_shutdown(&g_app);
    test_rig_close(&rig);
}

static void test_e2e_rejection_and_stale(void **state)
{
    (void)state;
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_app2");
    test_rig_t rig;
    test_rig_open(&rig, "lo_app2");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);
    uint32_t k = 0u;
    for (; k < 4u; k++) {
        frame(&rig, k, 12000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    }
    assert_float_equal(rig.mfmu_ma, 6.0, 0.011);
    /* Corrupted CRCs: every frame rejected; the last good value is held
     * until the message goes stale, then the current goes to null. */
    uint32_t zero_at = 0u;
    for (uint32_t i = 0u; i < 20u; i++, k++) {
        frame(&rig, k, 2000.0f, true, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
        assert_true((rig.mfmu_ma == 0.0f) || (rig.mfmu_ma > 5.9f)); /* never the corrupt value */
        if ((rig.mfmu_ma == 0.0f) && (zero_at == 0u)) {
            zero_at = i + 1u;
        }
    }
    assert_int_equal(g_app.cnt.rx_rejected, 20);
    assert_true(zero_at >= 1u);
    assert_true(zero_at <= PSSM_CAN_ENG_SPEEDS_RX_TIMEOUT_FRAMES + 2u);
    /* Good frames again: the data path recovers. */
    for (uint32_t i = 0u; i < 4u; i++, k++) {
        frame(&rig, k, 10000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    }
    assert_float_equal(rig.mfmu_ma, 10.0, 0.011);
    decu_app_shutdown(&g_app);
    test_rig_close(&rig);
}

static void test_freeze_and_reset(void **state)
{
    (void)state;
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_app3");
    test_rig_t rig;
    test_rig_open(&rig, "lo_app3");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);
    frame(&rig, 0u, 12000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    frame(&rig, 1u, 12000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_float_equal(rig.mfmu_ma, 6.0, 0.011);
    /* Total freeze: inputs change, internal states hold. */
    frame(&rig, 2u, 5000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_TOTAL_FREEZE_CHOICE);
    assert_int_equal(rig.ack_mode, PSSM_CAN_SIM_SYNC_SIM_MODE_TOTAL_FREEZE_CHOICE);
    frame(&rig, 3u, 5000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_TOTAL_FREEZE_CHOICE);
    frame(&rig, 4u, 5000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_TOTAL_FREEZE_CHOICE);
    assert_float_equal(rig.mfmu_ma, 6.0, 0.011);
    /* Run again: the law takes the new input. */
    frame(&rig, 5u, 5000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    frame(&rig, 6u, 5000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
    assert_float_equal(rig.mfmu_ma, 20.0, 0.011);
    /* Reset clears internal state once per reset command. */
    frame(&rig, 7u, 5000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RESET_CHOICE);
    frame(&rig, 8u, 5000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RESET_CHOICE);
    assert_int_equal(g_app.cnt.resets, 1);
    decu_app_shutdown(&g_app);
    test_rig_close(&rig);
}

static void test_periodic_frames(void **state)
{
    (void)state;
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_app4");
    test_rig_t rig;
    test_rig_open(&rig, "lo_app4");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);
    test_rig_drain(&rig);
    const uint32_t v0 = rig.version_frames;
    uint32_t stats = 0u;
    uint32_t versions = 0u;
    for (uint32_t k = 0u; k < 280u; k++) {
        frame(&rig, k, 12000.0f, false, PSSM_CAN_SIM_SYNC_SIM_MODE_RUN_CHOICE);
        stats = rig.stats_frames;
        versions = rig.version_frames;
    }
    /* 10 Hz statistics and 1 Hz version record over 2 s. */
    assert_int_equal(stats, 280u / PSSM_CAN_DECU_EXEC_STATS_RATE_DIV);
    assert_int_equal(versions - v0, 280u / PSSM_CAN_DECU_VERSION_RATE_DIV);
    decu_app_shutdown(&g_app);
    test_rig_close(&rig);
}

static void test_timeout_and_bad_config(void **state)
{
    (void)state;
    decu_config_t cfg;
    decu_test_config(&cfg, "lo_app5");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_OK);
    /* No rig: the wait times out, is counted, the box announces itself. */
    assert_int_equal(decu_app_lockstep_frame(&g_app, 2000000u), 0);
    assert_int_equal(g_app.cnt.sync_timeouts, 1);
    decu_app_shutdown(&g_app);

    decu_test_config(&cfg, "lo_app6");
    cfg.engine_id = 3u;
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_E_CONFIG);
    decu_test_config(&cfg, "");
    assert_int_equal(decu_app_init(&g_app, &cfg), DECU_APP_E_CONFIG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lockstep_data_path),
        cmocka_unit_test(test_e2e_rejection_and_stale),
        cmocka_unit_test(test_freeze_and_reset),
        cmocka_unit_test(test_periodic_frames),
        cmocka_unit_test(test_timeout_and_bad_config),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
