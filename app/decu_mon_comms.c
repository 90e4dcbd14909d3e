/* DECU comms monitor (see decu_mon_comms.h). */
#include "decu_mon_comms.h"

#include <string.h>

#include "decu_log.h"

/* The thresholds are the schedule file's (group monitor.comms, generated):
 * engine bus lost when ENG_SPEEDS (every frame) is older than
 * eng_lost_frames; aircraft bus lost when the command (every 2 frames) is
 * older than acft_lost_frames; the safe state after acft_safe_frames; E2E:
 * e2e_limit rejects on one message, leaking one per e2e_leak_frames. */
void decu_mon_comms_init(decu_mon_comms_t *c, const decu_mon_comms_cfg_t *cfg)
{
    (void)memset(c, 0, sizeof *c);
    c->cfg = *cfg;
}

static bool aged(const pssm_can_rx_status_t *st, uint32_t now, uint32_t age)
{
    return (st != NULL) && (st->received != 0u) && ((uint32_t)(now - st->last_frame) > age);
}

static void engine_bus(decu_mon_comms_t *c, const pssm_can_rx_status_t *sp, uint32_t now,
                       decu_fault_t *f, uint32_t frame, const decu_fault_freeze_t *ff)
{
    const bool lost = aged(sp, now, c->cfg.eng_lost_frames);
    if (lost && !c->eng_lost) {
        c->eng_losses++;
        c->eng_lost_frames = 0u;
        (void)decu_fault_record(f, DECU_FAULT_COMMS_ENGINE_BUS, frame, ff);
        decu_log(DECU_LOG_WARN,
                 "monitor: engine bus lost (no sensor frame for %u frames), frame %u: "
                 "demands fail-fixed",
                 (unsigned)(now - sp->last_frame), frame);
    }
    if (lost) {
        c->eng_lost_frames++;
    }
    const bool fresh = (sp != NULL) && (sp->received != 0u) && !lost;
    if (c->recovering) {
        c->sync_back_frames++;
        if (fresh) {
            c->recovering = false;
            decu_log(DECU_LOG_WARN,
                     "monitor: engine bus back: inputs fresh %u frames after the "
                     "first SYNC, frame %u",
                     c->sync_back_frames, frame);
        }
    }
    if (!lost && c->eng_lost) {
        decu_log(DECU_LOG_WARN, "monitor: engine bus back after %u lost frames, frame %u",
                 c->eng_lost_frames, frame);
        decu_fault_set_inactive(f, DECU_FAULT_COMMS_ENGINE_BUS);
    }
    c->eng_lost = lost;
}

static void acft_bus(decu_mon_comms_t *c, const pssm_can_rx_status_t *cmd, uint32_t now,
                     decu_fault_t *f, uint32_t frame, const decu_fault_freeze_t *ff)
{
    const bool aged_out = aged(cmd, now, c->cfg.acft_lost_frames);
    const bool lost = aged_out || c->acft_off;
    if (lost && !c->acft_lost) {
        c->acft_losses++;
        c->acft_lost_frames = 0u;
        (void)decu_fault_record(f, DECU_FAULT_COMMS_ACFT_BUS, frame, ff);
        if (aged_out) {
            decu_log(DECU_LOG_WARN,
                     "monitor: aircraft bus lost (no command for %u frames), frame %u: last "
                     "valid command held",
                     (unsigned)(now - cmd->last_frame), frame);
        } else {
            decu_log(DECU_LOG_WARN,
                     "monitor: aircraft bus lost (bus-off), frame %u: last valid command held",
                     frame);
        }
    }
    if (lost) {
        c->acft_lost_frames++;
        if ((c->acft_lost_frames == c->cfg.acft_safe_frames) && !c->acft_safe) {
            c->acft_safe = true;
            decu_log(DECU_LOG_WARN,
                     "monitor: aircraft bus lost 1 s, frame %u: safe state (max dry, no reheat)",
                     frame);
        }
    } else if (c->acft_lost) {
        decu_log(DECU_LOG_WARN, "monitor: aircraft bus back after %u frames, frame %u",
                 c->acft_lost_frames, frame);
        decu_fault_set_inactive(f, DECU_FAULT_COMMS_ACFT_BUS);
        c->acft_safe = false;
    } else {
        /* healthy */
    }
    c->acft_lost = lost;
}

static void e2e(decu_mon_comms_t *c, const pssm_can_rx_status_t *const eng[], uint32_t n_rows,
                decu_fault_t *f, uint32_t frame, const decu_fault_freeze_t *ff)
{
    bool any = false;
    for (uint32_t r = 0u; r < DECU_MON_E2E_ROWS; r++) {
        if (r >= n_rows) {
            break;
        }
        const pssm_can_rx_status_t *st = eng[r];
        if (st == NULL) {
            continue;
        }
        const uint32_t d = st->e2e_fail - c->e2e_seen[r];
        c->e2e_seen[r] = st->e2e_fail;
        c->e2e_faults += d;
        c->e2e_leak[r] += (d > 100u) ? 100u : d;
        if (((c->frames % c->cfg.e2e_leak_frames) == 0u) && (c->e2e_leak[r] > 0u)) {
            c->e2e_leak[r]--;
        }
        if (c->e2e_leak[r] >= c->cfg.e2e_limit) {
            if (!decu_fault_is_active(f, DECU_FAULT_COMMS_E2E)) {
                decu_log(DECU_LOG_WARN, "monitor: E2E faults on engine-bus row %u (%u), frame %u",
                         r, c->e2e_leak[r], frame);
            }
            (void)decu_fault_record(f, DECU_FAULT_COMMS_E2E, frame, ff);
            any = true;
        }
    }
    if (!any && c->e2e_fault) {
        decu_fault_set_inactive(f, DECU_FAULT_COMMS_E2E);
    }
    c->e2e_fault = any;
}

void decu_mon_comms_step(decu_mon_comms_t *c, const pssm_can_rx_status_t *const eng[],
                         uint32_t n_rows, uint32_t speeds_row, const pssm_can_rx_status_t *cmd,
                         uint32_t now, decu_fault_t *f, uint32_t frame,
                         const decu_fault_freeze_t *ff)
{
    c->frames++;
    if (c->sync_lost) {
        c->sync_lost = false; /* a frame runs: SYNC is back */
        c->recovering = true;
        c->sync_back_frames = 0u;
        decu_fault_set_inactive(f, DECU_FAULT_COMMS_ENGINE_BUS);
    }
    engine_bus(c, (speeds_row < n_rows) ? eng[speeds_row] : NULL, now, f, frame, ff);
    acft_bus(c, cmd, now, f, frame, ff);
    e2e(c, eng, n_rows, f, frame, ff);
}

void decu_mon_comms_sync_timeout(decu_mon_comms_t *c, decu_fault_t *f, uint32_t last_frame,
                                 uint32_t timeout_ms)
{
    if (!c->sync_lost) {
        c->sync_lost = true;
        c->eng_losses++;
        (void)decu_fault_record(f, DECU_FAULT_COMMS_ENGINE_BUS, last_frame, NULL);
        decu_log(DECU_LOG_WARN,
                 "monitor: engine bus lost (no SIM_SYNC for %u ms after frame %u): outputs "
                 "fail-fixed",
                 timeout_ms, last_frame);
    }
}

void decu_mon_comms_acft_bus_off(decu_mon_comms_t *c, bool off, uint32_t bus_offs,
                                 uint32_t recoveries, decu_fault_t *f, uint32_t frame,
                                 const decu_fault_freeze_t *ff)
{
    if (off && !c->acft_off_outage) {
        c->acft_off_outage = true;
        c->acft_off_outages++;
        c->acft_off_frames = 0u;
        (void)decu_fault_record(f, DECU_FAULT_COMMS_ACFT_BOFF, frame, ff);
        decu_log(DECU_LOG_WARN,
                 "monitor: aircraft bus bus-off (%u), frame %u: off the bus, last valid command "
                 "held",
                 bus_offs, frame);
    }
    if (c->acft_off_outage) {
        c->acft_off_frames++;
        /* over when the controller is back and the command valid again */
        if (!off && !c->acft_lost) {
            c->acft_off_outage = false;
            decu_fault_set_inactive(f, DECU_FAULT_COMMS_ACFT_BOFF);
            decu_log(DECU_LOG_WARN,
                     "monitor: aircraft bus back after bus-off: %u frames, %u bus-offs, %u "
                     "recoveries, frame %u",
                     c->acft_off_frames, bus_offs, recoveries, frame);
        }
    }
    c->acft_off = off;
    c->acft_bus_offs = bus_offs;
    c->acft_recoveries = recoveries;
}

bool decu_mon_comms_bus_off(decu_mon_comms_t *c, bool bus_off, decu_fault_t *f, uint32_t frame,
                            const decu_fault_freeze_t *ff)
{
    if (!bus_off) {
        c->bus_off_wait = 0u;
        decu_fault_set_inactive(f, DECU_FAULT_COMMS_BUS_OFF);
        return false;
    }
    if (c->bus_off_wait == 0u) {
        c->bus_offs++;
        (void)decu_fault_record(f, DECU_FAULT_COMMS_BUS_OFF, frame, ff);
        decu_log(DECU_LOG_WARN, "monitor: bus-off, frame %u: restarting the bus", frame);
    }
    c->bus_off_wait++;
    return true;
}
