/* In-process test rig for DECU unit tests: the DECU application and this
 * rig share a loopback CAN bus; the rig packs inputs with the generated
 * codecs and reads the DECU's answers. */
#ifndef DECU_TEST_RIG_H
#define DECU_TEST_RIG_H

#include <stdbool.h>
#include <stdint.h>

#include "decu_app.h"

typedef struct {
    hal_can_bus_t bus;
    pssm_e2e_tx_t speeds_tx;
    /* last answers seen */
    bool ack_seen;
    uint32_t ack_frame;
    uint8_t ack_mode;
    bool tm_seen;
    float mfmu_ma;
    uint32_t version_frames;
    uint32_t stats_frames;
    uint32_t frames_rx;
} test_rig_t;

void test_rig_open(test_rig_t *r, const char *ifname);
void test_rig_close(test_rig_t *r);
/* Send ENG_SPEEDS (N2; N1 = 0.62 N2).  corrupt_crc flips the CRC byte. */
void test_rig_send_speeds(test_rig_t *r, float n2_rpm, bool corrupt_crc);
void test_rig_send_sync(test_rig_t *r, uint32_t frame, uint8_t sim_mode);
/* Drain every frame the DECU sent; updates the "last answers" fields. */
void test_rig_drain(test_rig_t *r);
void decu_test_config(decu_config_t *cfg, const char *ifname);

#endif
