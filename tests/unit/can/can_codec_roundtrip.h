/* Round trip of every signal of every message of every product DBC, through
 * the generated codecs, checked bit by bit against an independent reference
 * packer written here from the DBC definition of bit positions (not from the
 * generator).  Values: field minimum and maximum of the DBC range, zero,
 * seeded random values; the other signals of the message hold random
 * background values, so cross-talk between signals is caught.
 *
 * The whole test program, included once by each of two translation units:
 * test_can_codec.c (double, rig library) and test_can_codec_fw.c (float,
 * firmware library: it defines PSSM_CAN_REAL_FLOAT first).  Not a normal
 * header: it defines the test functions and main(). */
#ifndef CAN_CODEC_ROUNDTRIP_H
#define CAN_CODEC_ROUNDTRIP_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "pssm_can_common.h"
#include "pssm_can_testtab.h"

#define N_RANDOM 64

typedef struct {
    const pssm_can_test_msg_t *msgs;
    size_t n;
    const char *bus;
} bus_t;

static bus_t buses(size_t i);
static size_t n_buses(void);

static uint64_t rng_state = 0x9E3779B97F4A7C15u;

static uint64_t rng_next(void)
{
    uint64_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    rng_state = x;
    return x;
}

static int64_t rng_range(int64_t lo, int64_t hi)
{
    /* Unsigned arithmetic: hi - lo overflows int64_t for wide signed signals. */
    uint64_t span_m1 = (uint64_t)hi - (uint64_t)lo;
    if (span_m1 == UINT64_MAX) {
        return (int64_t)rng_next(); /* the whole int64 range */
    }
    return (int64_t)((uint64_t)lo + (rng_next() % (span_m1 + 1u)));
}

/* Reference packer: DBC bit numbering.  Intel: bit i of the value at frame
 * bit start+i (byte = bit/8, bit-in-byte = bit%8).  Motorola: the MSB at
 * start, then down inside a byte and on to bit 7 of the next byte. */
static void ref_put(uint8_t *buf, const pssm_can_test_sig_t *s, int64_t raw)
{
    uint64_t u = (uint64_t)raw;
    if (s->little_endian) {
        for (unsigned i = 0; i < s->length; i++) {
            unsigned pos = s->start + i;
            if ((u >> i) & 1u) {
                buf[pos / 8] |= (uint8_t)(1u << (pos % 8));
            }
        }
    } else {
        unsigned pos = s->start;
        for (int i = (int)s->length - 1; i >= 0; i--) {
            if ((u >> i) & 1u) {
                buf[pos / 8] |= (uint8_t)(1u << (pos % 8));
            }
            pos = (pos % 8 == 0) ? pos + 15 : pos - 1;
        }
    }
}

static int64_t field_min(const pssm_can_test_sig_t *s)
{
    return s->is_signed ? -((int64_t)1 << (s->length - 1)) : 0;
}

static int64_t field_max(const pssm_can_test_sig_t *s)
{
    return s->is_signed ? ((int64_t)1 << (s->length - 1)) - 1
                        : (int64_t)(((uint64_t)1 << s->length) - 1u);
}

/* Pack MSG with RAWS, compare against the reference, unpack, compare raws. */
static void check_frame(const pssm_can_test_msg_t *m, const int64_t *raws)
{
    _Alignas(8) uint8_t obj[256];
    _Alignas(8) uint8_t back[256];
    uint8_t buf[8] = {0};
    uint8_t ref[8] = {0};
    assert_true(m->struct_size <= sizeof(obj));
    assert_int_equal(m->init(obj), 0);
    for (size_t k = 0; k < m->n_sigs; k++) {
        m->sigs[k].set(obj, raws[k]);
        ref_put(ref, &m->sigs[k], raws[k]);
    }
    memset(buf, 0xEE, sizeof(buf));
    assert_int_equal(m->pack(buf, obj, m->length), (int)m->length);
    if (memcmp(buf, ref, m->length) != 0) {
        print_error("%s: packed", m->name);
        for (unsigned i = 0; i < m->length; i++) {
            print_error(" %02X/%02X", buf[i], ref[i]);
        }
        print_error(" (got/ref)\n");
        fail();
    }
    memset(back, 0x55, sizeof(back));
    assert_int_equal(m->unpack(back, buf, m->length), 0);
    for (size_t k = 0; k < m->n_sigs; k++) {
        if (m->sigs[k].get(back) != raws[k]) {
            print_error("%s.%s: raw %lld came back %lld\n", m->name, m->sigs[k].name,
                        (long long)raws[k], (long long)m->sigs[k].get(back));
            fail();
        }
    }
}

static void random_background(const pssm_can_test_msg_t *m, int64_t *raws)
{
    for (size_t k = 0; k < m->n_sigs; k++) {
        raws[k] = rng_range(m->sigs[k].raw_min, m->sigs[k].raw_max);
    }
}

static void test_round_trip_every_signal(void **state)
{
    (void)state;
    size_t n_checked = 0;
    for (size_t b = 0; b < n_buses(); b++) {
        bus_t bus = buses(b);
        assert_true(bus.n > 0);
        for (size_t i = 0; i < bus.n; i++) {
            const pssm_can_test_msg_t *m = &bus.msgs[i];
            int64_t raws[64];
            assert_true(m->n_sigs <= 64);
            /* All zero and all at the extremes. */
            for (size_t k = 0; k < m->n_sigs; k++) {
                raws[k] = 0;
            }
            check_frame(m, raws);
            for (size_t k = 0; k < m->n_sigs; k++) {
                raws[k] = m->sigs[k].raw_max;
            }
            check_frame(m, raws);
            for (size_t k = 0; k < m->n_sigs; k++) {
                raws[k] = m->sigs[k].raw_min;
            }
            check_frame(m, raws);
            for (size_t k = 0; k < m->n_sigs; k++) {
                const pssm_can_test_sig_t *s = &m->sigs[k];
                int64_t vals[3 + N_RANDOM];
                size_t nv = 0;
                vals[nv++] = s->raw_min;
                vals[nv++] = s->raw_max;
                if (s->raw_min <= 0 && s->raw_max >= 0) {
                    vals[nv++] = 0;
                }
                for (int r = 0; r < N_RANDOM; r++) {
                    vals[nv++] = rng_range(s->raw_min, s->raw_max);
                }
                for (size_t v = 0; v < nv; v++) {
                    random_background(m, raws);
                    raws[k] = vals[v];
                    check_frame(m, raws);
                    n_checked++;
                }
                /* The whole field round-trips too (out of range but representable). */
                random_background(m, raws);
                raws[k] = field_min(s);
                check_frame(m, raws);
                raws[k] = field_max(s);
                check_frame(m, raws);
            }
        }
    }
    print_message("checked %zu signal values\n", n_checked);
}

static void test_physical_every_signal(void **state)
{
    (void)state;
#ifdef PSSM_CAN_REAL_FLOAT
    const double rel = 2.0 * 1.1920929e-7; /* float: 2 ulp */
#else
    const double rel = 4.0 * 2.220446e-16;
#endif
    for (size_t b = 0; b < n_buses(); b++) {
        bus_t bus = buses(b);
        for (size_t i = 0; i < bus.n; i++) {
            const pssm_can_test_msg_t *m = &bus.msgs[i];
            for (size_t k = 0; k < m->n_sigs; k++) {
                const pssm_can_test_sig_t *s = &m->sigs[k];
                /* The DBC minimum and maximum encode to the range ends. */
                int64_t emin = s->encode(s->min);
                int64_t emax = s->encode(s->max);
                double tol_raw = rel * fmax(fabs((double)s->raw_min), fabs((double)s->raw_max));
                assert_true(llabs(emin - s->raw_min) <= (int64_t)tol_raw + 0);
                assert_true(llabs(emax - s->raw_max) <= (int64_t)tol_raw + 0);
                assert_true(s->is_in_range(s->raw_min));
                assert_true(s->is_in_range(s->raw_max));
                if (s->raw_max < field_max(s)) {
                    assert_false(s->is_in_range(s->raw_max + 1));
                }
                if (s->raw_min > field_min(s)) {
                    assert_false(s->is_in_range(s->raw_min - 1));
                }
                for (int r = 0; r < N_RANDOM + 2; r++) {
                    int64_t raw = (r == 0)   ? s->raw_min
                                  : (r == 1) ? s->raw_max
                                             : rng_range(s->raw_min, s->raw_max);
                    double phys = s->decode(raw);
                    double want = (double)raw * s->factor + s->offset;
                    double scale = fmax(1.0, fmax(fabs(want), fabs(s->offset)));
                    if (fabs(phys - want) > rel * scale * 4.0 + 1e-12) {
                        print_error("%s.%s: decode(%lld) = %.17g, want %.17g\n", m->name, s->name,
                                    (long long)raw, phys, want);
                        fail();
                    }
                    assert_true(phys >= s->min - fabs(s->factor) &&
                                phys <= s->max + fabs(s->factor));
                    int64_t back = s->encode(phys);
                    if (llabs(back - raw) > (int64_t)tol_raw) {
                        print_error("%s.%s: encode(decode(%lld)) = %lld\n", m->name, s->name,
                                    (long long)raw, (long long)back);
                        fail();
                    }
                    /* Rounding to nearest: a third of a step either way stays. */
                    if (tol_raw < 1.0) {
                        assert_int_equal(s->encode(phys + s->factor / 3.0), raw);
                        assert_int_equal(s->encode(phys - s->factor / 3.0), raw);
                    }
                }
                /* Saturation, never undefined behaviour. */
                assert_int_equal(s->encode(1e30), field_max(s));
                assert_int_equal(s->encode(-1e30), field_min(s));
                assert_int_equal(s->encode(NAN), field_min(s));
            }
        }
    }
}

static void test_bad_arguments(void **state)
{
    (void)state;
    for (size_t b = 0; b < n_buses(); b++) {
        bus_t bus = buses(b);
        for (size_t i = 0; i < bus.n; i++) {
            const pssm_can_test_msg_t *m = &bus.msgs[i];
            _Alignas(8) uint8_t obj[256];
            uint8_t buf[8] = {0};
            assert_int_equal(m->init(obj), 0);
            if (m->length > 0) {
                assert_int_equal(m->pack(buf, obj, m->length - 1u), -PSSM_CAN_EINVAL);
                assert_int_equal(m->unpack(obj, buf, m->length - 1u), -PSSM_CAN_EINVAL);
            }
            assert_int_equal(m->pack(NULL, obj, 8), -PSSM_CAN_EINVAL);
            assert_int_equal(m->pack(buf, NULL, 8), -PSSM_CAN_EINVAL);
            assert_int_equal(m->unpack(NULL, buf, 8), -PSSM_CAN_EINVAL);
            assert_int_equal(m->unpack(obj, NULL, 8), -PSSM_CAN_EINVAL);
            assert_int_equal(m->init(NULL), -PSSM_CAN_EINVAL);
            /* A longer buffer is fine; the frame length is returned. */
            assert_int_equal(m->pack(buf, obj, 8), (int)m->length);
        }
    }
}

extern const pssm_can_test_msg_t pssm_can_test_engine_io_msgs[];
extern const size_t pssm_can_test_engine_io_msg_count;
#ifdef PSSM_CAN_HAVE_AIRCRAFT
extern const pssm_can_test_msg_t pssm_can_test_aircraft_msgs[];
extern const size_t pssm_can_test_aircraft_msg_count;
#endif

/* The golden fixture DBC (tests/unit/can/fixtures/golden.dbc) adds Motorola
 * signals to the walk. */
extern const pssm_can_test_msg_t pssm_can_test_golden_msgs[];
extern const size_t pssm_can_test_golden_msg_count;

static bus_t buses(size_t i)
{
    bus_t b = {pssm_can_test_engine_io_msgs, pssm_can_test_engine_io_msg_count, "engine_io"};
    if (i == 1) {
        b.msgs = pssm_can_test_golden_msgs;
        b.n = pssm_can_test_golden_msg_count;
        b.bus = "golden";
    }
#ifdef PSSM_CAN_HAVE_AIRCRAFT
    if (i == 2) {
        b.msgs = pssm_can_test_aircraft_msgs;
        b.n = pssm_can_test_aircraft_msg_count;
        b.bus = "aircraft";
    }
#endif
    return b;
}

static size_t n_buses(void)
{
#ifdef PSSM_CAN_HAVE_AIRCRAFT
    return 3;
#else
    return 2;
#endif
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_every_signal),
        cmocka_unit_test(test_physical_every_signal),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#endif /* CAN_CODEC_ROUNDTRIP_H */
