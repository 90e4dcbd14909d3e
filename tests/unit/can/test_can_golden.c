/* Byte-exact golden vectors, computed by hand from the DBC bit layout (the
 * working is in the comments), for Intel and Motorola byte order, signed
 * signals, scale and offset; product messages and a fixture DBC. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "pssm_can_engine_io.h"
#include "pssm_can_golden.h"

#define ASSERT_BYTES(got, ...)                                                                     \
    do {                                                                                           \
        const uint8_t want_[] = {__VA_ARGS__};                                                     \
        assert_memory_equal((got), want_, sizeof(want_));                                          \
    } while (0)

static void test_sim_sync(void **state)
{
    (void)state;
    /* frame_number 0x12345678 -> bytes 0..3 little endian 78 56 34 12;
     * sim_mode 2 at bits 32..34 = 010b, clock_mode 1 at bit 35:
     * byte 4 = 1010b = 0x0A. */
    struct pssm_can_sim_sync_t m = {0};
    uint8_t f[8];
    m.frame_number = 0x12345678u;
    m.sim_mode = PSSM_CAN_SIM_SYNC_SIM_MODE_TOTAL_FREEZE_CHOICE;
    m.clock_mode = PSSM_CAN_SIM_SYNC_CLOCK_MODE_LOCKSTEP_CHOICE;
    assert_int_equal(pssm_can_sim_sync_pack(f, &m, sizeof(f)), 5);
    ASSERT_BYTES(f, 0x78, 0x56, 0x34, 0x12, 0x0A);
    struct pssm_can_sim_sync_t b;
    assert_int_equal(pssm_can_sim_sync_unpack(&b, f, 5), 0);
    assert_int_equal(b.frame_number, 0x12345678u);
    assert_int_equal(b.sim_mode, 2);
    assert_int_equal(b.clock_mode, 1);
}

static void test_tm_currents_signed(void **state)
{
    (void)state;
    /* mfmu +12.5 mA / 0.01 = 1250 = 0x4E2 at bits 16..27:
     *   byte 2 = E2, byte 3 low nibble = 4;
     * abfcu_z0 -0.01 mA = -1 = 0xFFF (12 bits) at 28..39:
     *   byte 3 high nibble = F, byte 4 = FF;
     * vacu -20 mA = -2000 = 4096 - 2000 = 2096 = 0x830 at 40..51:
     *   byte 5 = 30, byte 6 low nibble = 8;
     * nacu +20 mA = 2000 = 0x7D0 at 52..63:
     *   byte 6 high nibble = 0, byte 7 = 7D;
     * e2e_crc raw 0xAB in byte 0, e2e_counter 5 in byte 1 low nibble. */
    struct pssm_can_decu_tm_currents_t m = {0};
    uint8_t f[8];
    m.e2e_crc = 0xAB;
    m.e2e_counter = 5;
    m.mfmu_ma = pssm_can_decu_tm_currents_mfmu_ma_encode(12.5);
    m.abfcu_z0_ma = pssm_can_decu_tm_currents_abfcu_z0_ma_encode(-0.01);
    m.vacu_ma = pssm_can_decu_tm_currents_vacu_ma_encode(-20.0);
    m.nacu_ma = pssm_can_decu_tm_currents_nacu_ma_encode(20.0);
    assert_int_equal(m.mfmu_ma, 1250);
    assert_int_equal(m.abfcu_z0_ma, -1);
    assert_int_equal(m.vacu_ma, -2000);
    assert_int_equal(m.nacu_ma, 2000);
    assert_int_equal(pssm_can_decu_tm_currents_pack(f, &m, sizeof(f)), 8);
    ASSERT_BYTES(f, 0xAB, 0x05, 0xE2, 0xF4, 0xFF, 0x30, 0x08, 0x7D);
    struct pssm_can_decu_tm_currents_t b;
    assert_int_equal(pssm_can_decu_tm_currents_unpack(&b, f, 8), 0);
    assert_int_equal(b.abfcu_z0_ma, -1);
    assert_int_equal(b.vacu_ma, -2000);
    assert_true(pssm_can_decu_tm_currents_vacu_ma_decode(b.vacu_ma) == -20.0);
}

static void test_eng_speeds(void **state)
{
    (void)state;
    /* n1 10000 rpm / 0.25 = 40000 = 0x9C40 -> bytes 2,3 = 40 9C;
     * n2 15000.5 rpm / 0.5 = 30001 = 0x7531 -> bytes 4,5 = 31 75;
     * ats 300 rpm = 0x012C -> bytes 6,7 = 2C 01. */
    struct pssm_can_eng_speeds_t m = {0};
    uint8_t f[8];
    m.n1a_rpm = pssm_can_eng_speeds_n1a_rpm_encode(10000.0);
    m.n2a_rpm = pssm_can_eng_speeds_n2a_rpm_encode(15000.5);
    m.ats_rpm = pssm_can_eng_speeds_ats_rpm_encode(300.0);
    assert_int_equal(pssm_can_eng_speeds_pack(f, &m, sizeof(f)), 8);
    ASSERT_BYTES(f, 0x00, 0x00, 0x40, 0x9C, 0x31, 0x75, 0x2C, 0x01);
}

static void test_motorola(void **state)
{
    (void)state;
    /* a 0xA5 at 7|8@0: byte 0.
     * b -2 at 11|12@0-: 0xFFE; MSB at byte 1 bit 3, so byte 1 bits 3..0 =
     *   F (top 4 bits), byte 2 = FE (low 8 bits).
     * c 0x1234 at 39|16@0+: byte 4 = 12, byte 5 = 34.
     * d 5 at 50|3@0+: byte 6 bits 2..0 = 101b.
     * e -3 at 55|4@0-: 4-bit 1101b at byte 6 bits 7..4 -> byte 6 = D5.
     * f 0x5A at 56|8@1+ (Intel): byte 7.  Byte 3 unused: 00. */
    struct pssm_can_gold_moto_t m = {0};
    uint8_t f[8];
    m.a = 0xA5;
    m.b = -2;
    m.c = 0x1234;
    m.d = 5;
    m.e = -3;
    m.f = 0x5A;
    assert_int_equal(pssm_can_gold_moto_pack(f, &m, sizeof(f)), 8);
    ASSERT_BYTES(f, 0xA5, 0x0F, 0xFE, 0x00, 0x12, 0x34, 0xD5, 0x5A);
    struct pssm_can_gold_moto_t b;
    assert_int_equal(pssm_can_gold_moto_unpack(&b, f, 8), 0);
    assert_int_equal(b.b, -2);
    assert_int_equal(b.e, -3);
    assert_int_equal(b.c, 0x1234);
}

static void test_motorola_three_bytes(void **state)
{
    (void)state;
    /* h 9 at 3|4@0+: byte 0 bits 3..0 -> 09.
     * g 0xABCDE at 23|20@0+: MSB byte 2 bit 7: byte 2 = AB, byte 3 = CD,
     *   byte 4 bits 7..4 = E -> E0.
     * i -1000 at 44|12@1- (Intel): 4096 - 1000 = 3096 = 0xC18; bits 44..47
     *   = byte 5 bits 4..7 = 8 -> 80; bits 48..55 = byte 6 = C1. */
    struct pssm_can_gold_moto2_t m = {0};
    uint8_t f[8];
    m.h = 9;
    m.g = 0xABCDEu;
    m.i = -1000;
    assert_int_equal(pssm_can_gold_moto2_pack(f, &m, sizeof(f)), 7);
    ASSERT_BYTES(f, 0x09, 0x00, 0xAB, 0xCD, 0xE0, 0x80, 0xC1);
    struct pssm_can_gold_moto2_t b;
    assert_int_equal(pssm_can_gold_moto2_unpack(&b, f, 7), 0);
    assert_int_equal(b.g, 0xABCDE);
    assert_int_equal(b.i, -1000);
    assert_int_equal(b.h, 9);
}

static void test_scaled(void **state)
{
    (void)state;
    /* temp 25 degC: (25 - (-40)) / 0.5 = 130 = 0x082 at 0|10: byte 0 = 82,
     *   byte 1 bits 0..1 = 0.
     * s -1.5 V / 0.1 = -15 -> 6-bit 64 - 15 = 49 = 110001b at bits 10..15:
     *   byte 1 = 110001 00b = C4. */
    struct pssm_can_gold_scaled_t m = {0};
    uint8_t f[8];
    m.temp_degc = pssm_can_gold_scaled_temp_degc_encode(25.0);
    m.s_v = pssm_can_gold_scaled_s_v_encode(-1.5);
    assert_int_equal(m.temp_degc, 130);
    assert_int_equal(m.s_v, -15);
    assert_int_equal(pssm_can_gold_scaled_pack(f, &m, sizeof(f)), 2);
    ASSERT_BYTES(f, 0x82, 0xC4);
    assert_true(pssm_can_gold_scaled_temp_degc_decode(130) == 25.0);
    assert_true(pssm_can_gold_scaled_temp_degc_is_in_range(1023));
    assert_false(pssm_can_gold_scaled_s_v_is_in_range(-33 + 1 - 1));
    assert_true(pssm_can_gold_scaled_s_v_is_in_range(-32));
    assert_false(pssm_can_gold_scaled_s_v_is_in_range(32));
    assert_true(pssm_can_gold_scaled_s_v_is_in_range(31));
}

static void test_extended_id(void **state)
{
    (void)state;
    /* w -2 = 0xFFFE little endian: FE FF; x 0x81. */
    struct pssm_can_gold_ext_t m = {0};
    uint8_t f[8];
    m.w = -2;
    m.x = 0x81;
    assert_int_equal(PSSM_CAN_GOLD_EXT_FRAME_ID, 0x18FF0001u);
    assert_int_equal(PSSM_CAN_GOLD_EXT_IS_EXTENDED, 1);
    assert_int_equal(pssm_can_gold_ext_pack(f, &m, sizeof(f)), 3);
    ASSERT_BYTES(f, 0xFE, 0xFF, 0x81);
    /* A field at its C type's limits: every value is in range. */
    assert_true(pssm_can_gold_ext_w_is_in_range(INT16_MIN));
    assert_true(pssm_can_gold_ext_w_is_in_range(INT16_MAX));
    /* The receiver's filter is an extended one. */
    assert_int_equal(PSSM_CAN_GOLDEN_RX_FILTER_COUNT, 4);
    const hal_can_filter_t *flt = &pssm_can_golden_rx_filters[3];
    assert_int_equal(flt->id, 0x18FF0001u);
    assert_int_equal(flt->mask, HAL_CAN_EXT_ID_MASK);
    assert_int_equal(flt->flags, HAL_CAN_FLAG_EXT);
    assert_int_equal(pssm_can_golden_rx_msgs[PSSM_CAN_GOLDEN_RX_ROW_GOLD_EXT].extended, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sim_sync),
        cmocka_unit_test(test_tm_currents_signed),
        cmocka_unit_test(test_eng_speeds),
        cmocka_unit_test(test_motorola),
        cmocka_unit_test(test_motorola_three_bytes),
        cmocka_unit_test(test_scaled),
        cmocka_unit_test(test_extended_id),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
