/* E2E protection: CRC-8 SAE J1850 with data id, alive counter, and every
 * receiver fault class (CRC, repeated, skipped, bad counter, wrong length,
 * unknown id, stale), on the generated node tables of the engine I/O bus. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "pssm_can_engine_io.h"
#include "pssm_e2e.h"

/* Independent reference: table-driven MSB-first CRC-8, table built here from
 * the polynomial, init 0xFF, xorout 0xFF. */
static uint8_t ref_table[256];

static void ref_init(void)
{
    for (unsigned i = 0; i < 256; i++) {
        unsigned c = i;
        for (int b = 0; b < 8; b++) {
            c = (c & 0x80u) ? ((c << 1) ^ 0x1Du) : (c << 1);
        }
        ref_table[i] = (uint8_t)c;
    }
}

static uint8_t ref_e2e_crc(const uint8_t *frame, size_t len, uint16_t data_id)
{
    uint8_t buf[10];
    size_t n = 0;
    buf[n++] = (uint8_t)(data_id & 0xFFu);
    buf[n++] = (uint8_t)(data_id >> 8);
    for (size_t i = 1; i < len; i++) {
        buf[n++] = frame[i];
    }
    uint8_t crc = 0xFFu;
    for (size_t i = 0; i < n; i++) {
        crc = ref_table[crc ^ buf[i]];
    }
    return (uint8_t)(crc ^ 0xFFu);
}

/* The table-driven CRC equals the bitwise definition (poly 0x1D, init and
 * xorout 0xFF) on every 1- and 2-byte input and on pseudo-random frames of
 * 3..8 bytes. */
static uint8_t crc8_bitwise(const uint8_t *d, size_t n)
{
    uint8_t c = 0xFFu;
    for (size_t i = 0u; i < n; i++) {
        c = (uint8_t)(c ^ d[i]);
        for (unsigned b = 0u; b < 8u; b++) {
            c = ((c & 0x80u) != 0u) ? (uint8_t)((uint8_t)(c << 1u) ^ 0x1Du) : (uint8_t)(c << 1u);
        }
    }
    return (uint8_t)(c ^ 0xFFu);
}

static void test_crc8_table_matches_bitwise(void **state)
{
    (void)state;
    uint8_t d[8];
    for (unsigned a = 0u; a < 256u; a++) {
        d[0] = (uint8_t)a;
        assert_int_equal(pssm_e2e_crc8_j1850(d, 1u), crc8_bitwise(d, 1u));
        for (unsigned b = 0u; b < 256u; b++) {
            d[1] = (uint8_t)b;
            assert_int_equal(pssm_e2e_crc8_j1850(d, 2u), crc8_bitwise(d, 2u));
        }
    }
    uint32_t x = 12345u;
    for (unsigned k = 0u; k < 20000u; k++) {
        const size_t n = 3u + (k % 6u);
        for (size_t i = 0u; i < n; i++) {
            x = x * 1103515245u + 12345u;
            d[i] = (uint8_t)(x >> 16);
        }
        assert_int_equal(pssm_e2e_crc8_j1850(d, n), crc8_bitwise(d, n));
    }
}

static void test_crc8_check_value(void **state)
{
    (void)state;
    /* CRC-8/SAE-J1850 catalogue check value (Greg Cook's CRC catalogue). */
    const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    assert_int_equal(pssm_e2e_crc8_j1850(check, sizeof(check)), 0x4B);
    /* Hand-computed: one zero byte.  0xFF -> shift 8 times with poly 0x1D:
     * 0xFF<<1^1D=E3, C6^1D=DB, B6^1D=AB, 56^1D=4B, 96, 2C^1D=31, 62, C4; ^FF = 3B. */
    const uint8_t zero = 0;
    assert_int_equal(pssm_e2e_crc8_j1850(&zero, 1), 0x3B);
}

static void test_crc_matches_reference(void **state)
{
    (void)state;
    ref_init();
    uint32_t x = 12345u;
    for (int k = 0; k < 2000; k++) {
        uint8_t f[8];
        for (int i = 0; i < 8; i++) {
            x = x * 1103515245u + 12345u;
            f[i] = (uint8_t)(x >> 16);
        }
        uint16_t id = (uint16_t)(x >> 5);
        size_t len = 2u + (size_t)(k % 7);
        assert_int_equal(pssm_e2e_crc(f, len, id), ref_e2e_crc(f, len, id));
    }
    /* The data id matters: same bytes, different id, different CRC. */
    uint8_t f[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    assert_int_not_equal(pssm_e2e_crc(f, 8, 0x100), pssm_e2e_crc(f, 8, 0x080));
    /* Byte 0 (the CRC itself) is not covered. */
    uint8_t g[8] = {0xAA, 1, 2, 3, 4, 5, 6, 7};
    assert_int_equal(pssm_e2e_crc(f, 8, 0x100), pssm_e2e_crc(g, 8, 0x100));
}

static void test_protect_counter_sequence(void **state)
{
    (void)state;
    pssm_e2e_tx_t tx;
    pssm_e2e_tx_init(&tx);
    for (unsigned k = 0; k < 40; k++) {
        uint8_t f[8] = {0, 0xA0, 3, 4, 5, 6, 7, 8};
        assert_int_equal(pssm_e2e_protect(&tx, 256, f, 8), 0);
        assert_int_equal(f[1] & 0x0Fu, k % 15u);
        assert_int_equal(f[1] & 0xF0u, 0xA0u); /* upper nibble kept */
        assert_int_equal(f[0], ref_e2e_crc(f, 8, 256));
    }
    uint8_t f[8] = {0};
    assert_int_equal(pssm_e2e_protect(NULL, 1, f, 8), -PSSM_CAN_EINVAL);
    assert_int_equal(pssm_e2e_protect(&tx, 1, NULL, 8), -PSSM_CAN_EINVAL);
    assert_int_equal(pssm_e2e_protect(&tx, 1, f, 1), -PSSM_CAN_EINVAL);
    assert_int_equal(pssm_e2e_protect(&tx, 1, f, 9), -PSSM_CAN_EINVAL);
}

/* A DECU-side receiver on the generated table. */
static pssm_e2e_rx_t rx;
static pssm_e2e_rx_msg_t rx_msgs[PSSM_CAN_ENGINE_IO_DECU_MSG_COUNT];
static int speeds_row;
static int sync_row;

static int setup_decu(void **state)
{
    (void)state;
    ref_init();
    assert_int_equal(pssm_e2e_rx_init(&rx, pssm_can_engine_io_decu_msgs,
                                      PSSM_CAN_ENGINE_IO_DECU_MSG_COUNT, rx_msgs,
                                      PSSM_CAN_ENGINE_IO_DECU_MSG_COUNT),
                     0);
    speeds_row = pssm_e2e_rx_find(&rx, PSSM_CAN_ENG_SPEEDS_FRAME_ID, false);
    sync_row = pssm_e2e_rx_find(&rx, PSSM_CAN_SIM_SYNC_FRAME_ID, false);
    assert_true(speeds_row >= 0);
    assert_true(sync_row >= 0);
    return 0;
}

/* ENG_SPEEDS frame with counter CTR and a correct CRC. */
static void speeds_frame(uint8_t *f, uint8_t ctr, double n2_rpm)
{
    struct pssm_can_eng_speeds_t m;
    pssm_can_eng_speeds_init(&m);
    m.n1a_rpm = pssm_can_eng_speeds_n1a_rpm_encode(8000.0);
    m.n2a_rpm = pssm_can_eng_speeds_n2a_rpm_encode(n2_rpm);
    m.e2e_counter = ctr;
    assert_int_equal(pssm_can_eng_speeds_pack(f, &m, 8), 8);
    f[0] = ref_e2e_crc(f, 8, PSSM_CAN_ENG_SPEEDS_E2E_DATA_ID);
}

static pssm_e2e_status_t feed(uint8_t ctr)
{
    uint8_t f[8];
    speeds_frame(f, ctr, 12000.0);
    int row = -2;
    pssm_e2e_status_t st = pssm_e2e_rx_frame(&rx, PSSM_CAN_ENG_SPEEDS_FRAME_ID, false, f, 8, &row);
    assert_int_equal(row, speeds_row);
    return st;
}

static const pssm_e2e_rx_msg_t *speeds(void)
{
    return pssm_e2e_rx_state(&rx, speeds_row);
}

static void test_rx_in_sequence(void **state)
{
    (void)state;
    assert_false(pssm_e2e_rx_valid(&rx, speeds_row));
    assert_int_equal(speeds()->status, PSSM_E2E_NO_DATA);
    assert_int_equal(feed(7), PSSM_E2E_INITIAL);
    assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
    for (unsigned k = 8; k < 8 + 30; k++) { /* wraps 14 -> 0 */
        pssm_e2e_rx_tick(&rx);
        assert_int_equal(feed((uint8_t)(k % 15u)), PSSM_E2E_OK);
        assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
    }
    assert_int_equal(speeds()->ok, 31);
    assert_int_equal(speeds()->crc_errors + speeds()->repeated + speeds()->skip_events, 0);
}

static void test_rx_crc_error(void **state)
{
    (void)state;
    assert_int_equal(feed(0), PSSM_E2E_INITIAL);
    for (int bit = 8; bit < 64; bit++) { /* every covered bit */
        uint8_t f[8];
        speeds_frame(f, 1, 12000.0);
        f[bit / 8] ^= (uint8_t)(1u << (bit % 8));
        assert_int_equal(pssm_e2e_rx_frame(&rx, PSSM_CAN_ENG_SPEEDS_FRAME_ID, false, f, 8, NULL),
                         PSSM_E2E_ERR_CRC);
        assert_false(pssm_e2e_rx_valid(&rx, speeds_row));
    }
    assert_int_equal(speeds()->crc_errors, 56);
    /* The correct frame 1 still follows 0. */
    assert_int_equal(feed(1), PSSM_E2E_OK);
    assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
}

static void test_rx_repeated(void **state)
{
    (void)state;
    assert_int_equal(feed(3), PSSM_E2E_INITIAL);
    assert_int_equal(feed(3), PSSM_E2E_ERR_REPEATED);
    assert_false(pssm_e2e_rx_valid(&rx, speeds_row));
    assert_int_equal(feed(3), PSSM_E2E_ERR_REPEATED);
    assert_int_equal(speeds()->repeated, 2);
    assert_int_equal(feed(4), PSSM_E2E_OK);
    assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
}

static void test_rx_skipped(void **state)
{
    (void)state;
    assert_int_equal(feed(13), PSSM_E2E_INITIAL);
    assert_int_equal(feed(2), PSSM_E2E_ERR_SKIPPED); /* 14, 0, 1 lost */
    assert_false(pssm_e2e_rx_valid(&rx, speeds_row));
    assert_int_equal(speeds()->skip_events, 1);
    assert_int_equal(speeds()->lost_frames, 3);
    assert_int_equal(feed(3), PSSM_E2E_OK); /* resynchronised */
    assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
}

static void test_rx_bad_counter(void **state)
{
    (void)state;
    assert_int_equal(feed(5), PSSM_E2E_INITIAL);
    assert_int_equal(feed(15), PSSM_E2E_ERR_COUNTER);
    assert_false(pssm_e2e_rx_valid(&rx, speeds_row));
    assert_int_equal(speeds()->bad_counter, 1);
    assert_int_equal(feed(6), PSSM_E2E_OK);
}

static void test_rx_wrong_length(void **state)
{
    (void)state;
    uint8_t f[8];
    assert_int_equal(feed(0), PSSM_E2E_INITIAL);
    speeds_frame(f, 1, 12000.0);
    assert_int_equal(pssm_e2e_rx_frame(&rx, PSSM_CAN_ENG_SPEEDS_FRAME_ID, false, f, 7, NULL),
                     PSSM_E2E_ERR_LENGTH);
    assert_false(pssm_e2e_rx_valid(&rx, speeds_row));
    /* Unprotected message: length is still checked. */
    uint8_t s[8] = {0};
    assert_int_equal(pssm_e2e_rx_frame(&rx, PSSM_CAN_SIM_SYNC_FRAME_ID, false, s, 8, NULL),
                     PSSM_E2E_ERR_LENGTH);
    assert_int_equal(pssm_e2e_rx_frame(&rx, PSSM_CAN_SIM_SYNC_FRAME_ID, false, s,
                                       PSSM_CAN_SIM_SYNC_LENGTH, NULL),
                     PSSM_E2E_OK);
    assert_true(pssm_e2e_rx_valid(&rx, sync_row));
    assert_int_equal(speeds()->wrong_length, 1);
    assert_int_equal(pssm_e2e_rx_state(&rx, sync_row)->wrong_length, 1);
}

static void test_rx_unknown_id(void **state)
{
    (void)state;
    uint8_t f[8] = {0};
    int row = 0;
    assert_int_equal(pssm_e2e_rx_frame(&rx, 0x555u, false, f, 8, &row), PSSM_E2E_ERR_UNKNOWN_ID);
    assert_int_equal(row, -1);
    /* A message this node sends is not one it receives. */
    assert_int_equal(pssm_e2e_rx_frame(&rx, PSSM_CAN_DECU_TM_CURRENTS_FRAME_ID, false, f, 8, &row),
                     PSSM_E2E_ERR_UNKNOWN_ID);
    /* Same number as a known id, but extended. */
    assert_int_equal(pssm_e2e_rx_frame(&rx, PSSM_CAN_ENG_SPEEDS_FRAME_ID, true, f, 8, &row),
                     PSSM_E2E_ERR_UNKNOWN_ID);
    assert_int_equal(rx.unknown_id, 3);
    assert_false(pssm_e2e_rx_valid(&rx, -1));
}

static void test_rx_stale(void **state)
{
    (void)state;
    const unsigned timeout = PSSM_CAN_ENG_SPEEDS_RX_TIMEOUT_FRAMES;
    assert_true(timeout >= 1);
    /* Never received: stale after the timeout too. */
    for (unsigned k = 0; k < timeout; k++) {
        pssm_e2e_rx_tick(&rx);
    }
    assert_int_equal(speeds()->stale_events, 0);
    pssm_e2e_rx_tick(&rx);
    assert_int_equal(speeds()->stale_events, 1);
    assert_int_equal(speeds()->status, PSSM_E2E_ERR_STALE);

    assert_int_equal(feed(9), PSSM_E2E_INITIAL);
    assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
    for (unsigned k = 0; k < timeout; k++) {
        pssm_e2e_rx_tick(&rx);
        assert_true(pssm_e2e_rx_valid(&rx, speeds_row)); /* held, not yet stale */
    }
    pssm_e2e_rx_tick(&rx);
    assert_false(pssm_e2e_rx_valid(&rx, speeds_row));
    assert_int_equal(speeds()->status, PSSM_E2E_ERR_STALE);
    for (int k = 0; k < 100; k++) {
        pssm_e2e_rx_tick(&rx);
    }
    assert_int_equal(speeds()->stale_events, 2); /* counted once per outage */
    /* After an outage any counter is accepted as the new reference. */
    assert_int_equal(feed(2), PSSM_E2E_INITIAL);
    assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
    assert_int_equal(speeds()->age_frames, 0);
}

static void test_rx_repeat_does_not_refresh(void **state)
{
    (void)state;
    /* A sender stuck on one frame goes stale: repeats do not reset the age. */
    const unsigned timeout = PSSM_CAN_ENG_SPEEDS_RX_TIMEOUT_FRAMES;
    assert_int_equal(feed(4), PSSM_E2E_INITIAL);
    for (unsigned k = 0; k <= timeout; k++) {
        pssm_e2e_rx_tick(&rx);
        assert_int_equal(feed(4), PSSM_E2E_ERR_REPEATED);
    }
    assert_int_equal(speeds()->stale_events, 1);
}

static pssm_e2e_status_t feed_quickstart(uint8_t ctr)
{
    uint8_t f[8];
    struct pssm_can_sim_quickstart_t m;
    pssm_can_sim_quickstart_init(&m);
    m.qs_wf_kgps = pssm_can_sim_quickstart_qs_wf_kgps_encode(0.35);
    m.e2e_counter = ctr;
    assert_int_equal(pssm_can_sim_quickstart_pack(f, &m, 8), 8);
    f[0] = ref_e2e_crc(f, 8, PSSM_CAN_SIM_QUICKSTART_E2E_DATA_ID);
    return pssm_e2e_rx_frame(&rx, PSSM_CAN_SIM_QUICKSTART_FRAME_ID, false, f, 8, NULL);
}

static void test_rx_event_message(void **state)
{
    (void)state;
    /* SIM_QUICKSTART is an event message: no timeout, and a command after a
     * lost one still acts (counted); a repeat is still dropped. */
    const int row = PSSM_CAN_ENGINE_IO_DECU_ROW_SIM_QUICKSTART;
    const pssm_e2e_rx_msg_t *qs = pssm_e2e_rx_state(&rx, row);
    assert_int_equal(feed_quickstart(0), PSSM_E2E_INITIAL);
    for (int k = 0; k < 5000; k++) {
        pssm_e2e_rx_tick(&rx);
    }
    assert_int_equal(qs->stale_events, 0);
    assert_true(pssm_e2e_rx_valid(&rx, row));
    assert_int_equal(feed_quickstart(1), PSSM_E2E_OK);
    assert_int_equal(feed_quickstart(4), PSSM_E2E_OK_SOME_LOST);
    assert_true(pssm_e2e_status_usable(PSSM_E2E_OK_SOME_LOST));
    assert_true(pssm_e2e_rx_valid(&rx, row));
    assert_int_equal(qs->lost_frames, 2);
    assert_int_equal(qs->skip_events, 1);
    assert_int_equal(feed_quickstart(4), PSSM_E2E_ERR_REPEATED);
    assert_false(pssm_e2e_rx_valid(&rx, row));
    assert_false(pssm_e2e_status_usable(PSSM_E2E_ERR_REPEATED));
    assert_false(pssm_e2e_status_usable(PSSM_E2E_ERR_SKIPPED));
    assert_true(pssm_e2e_status_usable(PSSM_E2E_INITIAL));
}

static void test_rx_data_id_folded(void **state)
{
    (void)state;
    /* The rig receives DECU_TM_CURRENTS (data id 128).  A frame protected
     * with another message's data id is a CRC error. */
    static pssm_e2e_rx_t rig;
    static pssm_e2e_rx_msg_t rig_msgs[PSSM_CAN_ENGINE_IO_RIG_MSG_COUNT];
    assert_int_equal(pssm_e2e_rx_init(&rig, pssm_can_engine_io_rig_msgs,
                                      PSSM_CAN_ENGINE_IO_RIG_MSG_COUNT, rig_msgs,
                                      PSSM_CAN_ENGINE_IO_RIG_MSG_COUNT),
                     0);
    pssm_e2e_tx_t tx;
    pssm_e2e_tx_init(&tx);
    uint8_t f[8];
    struct pssm_can_decu_tm_currents_t m;
    pssm_can_decu_tm_currents_init(&m);
    m.mfmu_ma = pssm_can_decu_tm_currents_mfmu_ma_encode(-12.5);
    assert_int_equal(pssm_can_decu_tm_currents_pack(f, &m, sizeof(f)), 8);
    assert_int_equal(pssm_e2e_protect(&tx, PSSM_CAN_ENG_SPEEDS_E2E_DATA_ID, f, 8), 0);
    assert_int_equal(pssm_e2e_rx_frame(&rig, PSSM_CAN_DECU_TM_CURRENTS_FRAME_ID, false, f, 8, NULL),
                     PSSM_E2E_ERR_CRC);
    assert_int_equal(pssm_e2e_protect(&tx, PSSM_CAN_DECU_TM_CURRENTS_E2E_DATA_ID, f, 8), 0);
    int row = -1;
    assert_int_equal(pssm_e2e_rx_frame(&rig, PSSM_CAN_DECU_TM_CURRENTS_FRAME_ID, false, f, 8, &row),
                     PSSM_E2E_INITIAL);
    assert_true(pssm_e2e_rx_valid(&rig, row));
    struct pssm_can_decu_tm_currents_t back;
    assert_int_equal(pssm_can_decu_tm_currents_unpack(&back, f, 8), 0);
    assert_true(pssm_can_decu_tm_currents_mfmu_ma_decode(back.mfmu_ma) == -12.5);
}

static void test_rx_bad_arguments(void **state)
{
    (void)state;
    pssm_e2e_rx_t r;
    pssm_e2e_rx_msg_t st[1];
    assert_int_equal(pssm_e2e_rx_init(NULL, pssm_can_engine_io_decu_msgs, 1, st, 1),
                     -PSSM_CAN_EINVAL);
    assert_int_equal(pssm_e2e_rx_init(&r, NULL, 1, st, 1), -PSSM_CAN_EINVAL);
    assert_int_equal(pssm_e2e_rx_init(&r, pssm_can_engine_io_decu_msgs, 2, st, 1),
                     -PSSM_CAN_EINVAL);
    assert_int_equal(pssm_e2e_rx_frame(NULL, 1, false, NULL, 0, NULL), PSSM_E2E_ERR_UNKNOWN_ID);
    assert_null(pssm_e2e_rx_state(&rx, 1000));
    pssm_e2e_rx_tick(NULL);
    assert_string_equal(pssm_e2e_status_name(PSSM_E2E_ERR_STALE), "stale");
}

/* Issue 11 item 3 (a restarted rig was rejected): after resync_checks
 * checks without a valid frame (idle checks outside the frame clock, or
 * rejected frames) the next frame with a new counter is INITIAL whatever
 * the jump, as AUTOSAR E2E's state machine re-synchronises. */
static void test_rx_resync_after_silence(void **state)
{
    (void)state;
    assert_int_equal(rx.resync_checks, PSSM_E2E_RESYNC_CHECKS_DEFAULT);
    for (uint8_t c = 0; c < 9; c++) {
        assert_true(pssm_e2e_status_usable(feed(c)));
    }
    /* Silence shorter than the limit: a jump is still a jump. */
    for (unsigned i = 0; i + 1u < PSSM_E2E_RESYNC_CHECKS_DEFAULT; i++) {
        pssm_e2e_rx_idle(&rx);
    }
    assert_int_equal(speeds()->silent_checks, PSSM_E2E_RESYNC_CHECKS_DEFAULT - 1u);
    assert_int_equal(feed(0), PSSM_E2E_ERR_SKIPPED); /* the restarted sender's first frame */
    assert_int_equal(feed(1), PSSM_E2E_OK);
    assert_int_equal(speeds()->silent_checks, 0u);
    /* A full silence: the restarted sender is taken at once. */
    for (unsigned i = 0; i < PSSM_E2E_RESYNC_CHECKS_DEFAULT; i++) {
        pssm_e2e_rx_idle(&rx);
    }
    assert_int_equal(feed(9), PSSM_E2E_INITIAL);
    assert_true(pssm_e2e_rx_valid(&rx, speeds_row));
    assert_int_equal(speeds()->resyncs, 1u);
    assert_int_equal(feed(10), PSSM_E2E_OK);
    /* Rejected frames are checks without a valid frame too: 3 CRC errors,
     * then a good frame after the lost ones. */
    for (unsigned i = 0; i < PSSM_E2E_RESYNC_CHECKS_DEFAULT; i++) {
        uint8_t f[8];
        speeds_frame(f, 11, 12000.0);
        f[0] ^= 1u;
        assert_int_equal(pssm_e2e_rx_frame(&rx, PSSM_CAN_ENG_SPEEDS_FRAME_ID, false, f, 8, NULL),
                         PSSM_E2E_ERR_CRC);
    }
    assert_int_equal(feed(14), PSSM_E2E_INITIAL);
    /* A repeated counter is never re-synchronised on (a stuck sender). */
    for (unsigned i = 0; i < 20u; i++) {
        pssm_e2e_rx_idle(&rx);
    }
    assert_int_equal(feed(14), PSSM_E2E_ERR_REPEATED);
    /* Idle checks do not age the frame clock. */
    assert_int_equal(speeds()->stale, 0u);
    /* 0 switches it off; TX rows and NULL are ignored. */
    assert_int_equal(pssm_e2e_rx_set_resync(&rx, 0u), 0);
    assert_int_equal(pssm_e2e_rx_set_resync(NULL, 1u), -PSSM_CAN_EINVAL);
    pssm_e2e_rx_idle(NULL);
    for (unsigned i = 0; i < 20u; i++) {
        pssm_e2e_rx_idle(&rx);
    }
    assert_int_equal(feed(3), PSSM_E2E_ERR_SKIPPED);
    assert_int_equal(
        pssm_e2e_rx_state(&rx, (int)PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_SYNC_ACK)->silent_checks, 0u);
    /* The row entry point rejects bad and TX rows as unknown ids. */
    uint8_t f[8];
    speeds_frame(f, 4, 12000.0);
    const uint32_t unknown = rx.unknown_id;
    assert_int_equal(pssm_e2e_rx_frame_row(&rx, -1, f, 8), PSSM_E2E_ERR_UNKNOWN_ID);
    assert_int_equal(
        pssm_e2e_rx_frame_row(&rx, (int)PSSM_CAN_ENGINE_IO_DECU_ROW_DECU_SYNC_ACK, f, 8),
        PSSM_E2E_ERR_UNKNOWN_ID);
    assert_int_equal(pssm_e2e_rx_frame_row(&rx, 1000, f, 8), PSSM_E2E_ERR_UNKNOWN_ID);
    assert_int_equal(rx.unknown_id, unknown + 3u);
    assert_int_equal(pssm_e2e_rx_frame_row(&rx, speeds_row, f, 8), PSSM_E2E_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc8_check_value),
        cmocka_unit_test(test_crc8_table_matches_bitwise),
        cmocka_unit_test(test_crc_matches_reference),
        cmocka_unit_test(test_protect_counter_sequence),
        cmocka_unit_test_setup(test_rx_in_sequence, setup_decu),
        cmocka_unit_test_setup(test_rx_crc_error, setup_decu),
        cmocka_unit_test_setup(test_rx_repeated, setup_decu),
        cmocka_unit_test_setup(test_rx_skipped, setup_decu),
        cmocka_unit_test_setup(test_rx_bad_counter, setup_decu),
        cmocka_unit_test_setup(test_rx_wrong_length, setup_decu),
        cmocka_unit_test_setup(test_rx_unknown_id, setup_decu),
        cmocka_unit_test_setup(test_rx_stale, setup_decu),
        cmocka_unit_test_setup(test_rx_repeat_does_not_refresh, setup_decu),
        cmocka_unit_test_setup(test_rx_event_message, setup_decu),
        cmocka_unit_test(test_rx_data_id_folded),
        cmocka_unit_test_setup(test_rx_bad_arguments, setup_decu),
        cmocka_unit_test_setup(test_rx_resync_after_silence, setup_decu),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
