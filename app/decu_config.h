/* DECU run-time configuration from the command line (decu_main.c). */
#ifndef DECU_CONFIG_H
#define DECU_CONFIG_H

#include <stdint.h>

#include "decu_log.h"

typedef enum {
    DECU_CLOCK_REALTIME = 0, /* own monotonic clock, frames released on deadlines */
    DECU_CLOCK_LOCKSTEP = 1  /* each minor frame released by the rig's SIM_SYNC */
} decu_clock_mode_t;

#define DECU_IFNAME_MAX 32u

typedef struct {
    char engine_if[DECU_IFNAME_MAX];   /* engine I/O bus, e.g. "vcan0" */
    char aircraft_if[DECU_IFNAME_MAX]; /* aircraft bus, "" when not connected */
    uint8_t engine_id;                 /* 1 or 2: which engine this box controls */
    decu_clock_mode_t clock_mode;
    decu_log_level_t log_level;
    uint64_t max_frames;          /* stop after this many minor frames; 0 = run until signalled */
    uint32_t sync_timeout_ms;     /* lockstep: report a missing SYNC after this long */
    uint32_t watchdog_ms;         /* software watchdog timeout; 0 = off */
    uint32_t stats_period_frames; /* period of the exit-style report on stderr; 0 = only at exit */
} decu_config_t;

#endif /* DECU_CONFIG_H */
