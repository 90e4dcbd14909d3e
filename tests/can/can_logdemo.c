/* Writes a candump-format log of frames packed by the generated code (double
 * build, E2E protected where the DBC says so) and, beside it, the physical
 * values the rig would log for them, so a third-party DBC tool can decode
 * the log and be compared value by value (tests/can/test_canmatrix.sh).
 *
 *   can_test_logdemo LOG VALUES [SEED]
 * LOG lines:    (seconds.micros) iface id#hexdata
 * VALUES lines: iface id message signal raw physical
 * Buses: engine_io -> "engio", aircraft -> "acft", golden fixture -> "gold". */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pssm_can_testtab.h"
#include "pssm_e2e.h"

extern const pssm_can_test_msg_t pssm_can_test_golden_msgs[];
extern const size_t pssm_can_test_golden_msg_count;

static uint64_t rng = 0x243F6A8885A308D3u;

static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static int64_t pick(const pssm_can_test_sig_t *s, int k)
{
    if (k == 0) {
        return s->raw_min;
    }
    if (k == 1) {
        return s->raw_max;
    }
    uint64_t span = (uint64_t)(s->raw_max - s->raw_min) + 1u;
    return s->raw_min + (int64_t)(next() % span);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s LOG VALUES [SEED]\n", argv[0]);
        return 2;
    }
    if (argc > 3) {
        rng = strtoull(argv[3], NULL, 0) | 1u;
    }
    FILE *log = fopen(argv[1], "w");
    FILE *val = fopen(argv[2], "w");
    if (log == NULL || val == NULL) {
        perror("fopen");
        return 1;
    }
    struct {
        const pssm_can_test_msg_t *m;
        size_t n;
        const char *iface;
    } buses[] = {
        {pssm_can_test_engine_io_msgs, pssm_can_test_engine_io_msg_count, "engio"},
        {pssm_can_test_aircraft_msgs, pssm_can_test_aircraft_msg_count, "acft"},
        {pssm_can_test_golden_msgs, pssm_can_test_golden_msg_count, "gold"},
    };
    uint64_t t_us = 1700000000000000u;
    unsigned frames = 0;
    for (size_t b = 0; b < sizeof(buses) / sizeof(buses[0]); b++) {
        for (size_t i = 0; i < buses[b].n; i++) {
            const pssm_can_test_msg_t *m = &buses[b].m[i];
            pssm_e2e_tx_t tx;
            pssm_e2e_tx_init(&tx);
            for (int k = 0; k < 12; k++) {
                _Alignas(8) uint8_t obj[256];
                _Alignas(8) uint8_t back[256];
                uint8_t f[8] = {0};
                m->init(obj);
                for (size_t s = 0; s < m->n_sigs; s++) {
                    m->sigs[s].set(obj, pick(&m->sigs[s], k));
                }
                if (m->pack(f, obj, sizeof(f)) != (int)m->length) {
                    fprintf(stderr, "%s: pack failed\n", m->name);
                    return 1;
                }
                if (m->e2e && pssm_e2e_protect(&tx, m->e2e_data_id, f, m->length) != 0) {
                    fprintf(stderr, "%s: protect failed\n", m->name);
                    return 1;
                }
                /* The rig's view: unpack what goes on the wire, decode. */
                if (m->unpack(back, f, m->length) != 0) {
                    return 1;
                }
                /* candump: 3 hex digits for 11-bit ids, 8 for 29-bit ones. */
                const int id_width = (m->id > 0x7FFu) ? 8 : 3;
                fprintf(log, "(%" PRIu64 ".%06" PRIu64 ") %s %0*" PRIX32 "#", t_us / 1000000u,
                        t_us % 1000000u, buses[b].iface, id_width, m->id);
                for (unsigned j = 0; j < m->length; j++) {
                    fprintf(log, "%02X", f[j]);
                }
                fputc('\n', log);
                for (size_t s = 0; s < m->n_sigs; s++) {
                    const pssm_can_test_sig_t *sg = &m->sigs[s];
                    int64_t raw = sg->get(back);
                    fprintf(val, "%s %0*" PRIX32 " %s %s %" PRId64 " %.17g\n", buses[b].iface,
                            id_width, m->id, m->name, sg->name, raw, sg->decode(raw));
                }
                t_us += 1000000u / 140u;
                frames++;
            }
        }
    }
    fclose(log);
    fclose(val);
    printf("%u frames\n", frames);
    return 0;
}
