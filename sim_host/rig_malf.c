/* rig_malf: the malfunction catalogue and its run-time insert / remove (see
 * rig_malf.h, docs/malfunctions.md). */
#include "rig_malf.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mdl_sens.h"

#define FRAME_HZ 140.0

/* How an entry acts on the plant / the DECU's SIM_CONTROL. */
typedef enum {
    K_SENS = 0,      /* lane, mode: mdl_sens failure of one lane */
    K_SENS_TBT_DUAL, /* both TBT lanes open (the paper's TBT dual-line failure) */
    K_ENG_FLAMEOUT,  /* one-shot hooks of the engine model */
    K_ENG_SURGE,
    K_ENG_STARTER, /* continuous engine hooks (value 0 = healthy) */
    K_ENG_HPC_EFF,
    K_ENG_HPC_FLOW,
    K_ENG_COOLING,
    K_ACT_VIGV_JAM, /* actuator flags */
    K_ACT_NOZ_JAM,
    K_ACT_RH_NO_LIGHT,
    K_SUB_OIL_PUMP,
    K_SUB_OIL_LEAK,
    K_SUB_OIL_COOLER,
    K_SUB_OIL_FILTER,
    K_SUB_HYD_PUMP,
    K_SUB_UNBAL_LP,
    K_SUB_UNBAL_HP,
    K_SUB_BRG_LP,
    K_SUB_BRG_HP,
    K_DECU_FAIL, /* SIM_CONTROL flags */
    K_DECU_LANE_A,
    K_DECU_LANE_B,
    K_DECU_CPU,
    K_DECU_NVM,
    K_DECU_TX_STOP,
    K_DECU_ACFT_BUS_OFF,
    K_RH_EXTINCTION, /* plant malfunctions of the MALF lane (rig_plant.c, model/) */
    K_RH_BUZZ,
    K_RH_SCREECH,
    K_FAN_SURGE,
    K_HPC_STALL,
    K_ACT_MMV_JAM,
    K_ACT_MMV_SLOW,
    K_ACT_VIGV_SLOW,
    K_ACT_NOZ_SLOW,
    K_BUS_EIO_MUTE, /* lane = tx row bit mask of the engine I/O bus */
    K_BUS_ACFT_CMD,
    K_BUS_FCS,
    K_START_FUEL,
    K_START_VALVE,
    K_ACT_MMV_RUNAWAY,
} kind_t;

typedef struct {
    const char *key, *unit;
    double lo, hi, def;
    double healthy; /* the value that means "no malfunction" (ramps start here) */
} param_t;

typedef struct {
    rig_malf_info_t info;
    kind_t kind;
    int lane, mode; /* K_SENS */
    int np;
    param_t p[RIG_MALF_MAX_PARAMS];
    bool rampable, oneshot;
} entry_t;

#define NOPAR                                                                                      \
    0,                                                                                             \
    {                                                                                              \
        {                                                                                          \
            0                                                                                      \
        }                                                                                          \
    }
#define P1(k, u, lo, hi, def, h)                                                                   \
    1,                                                                                             \
    {                                                                                              \
        {                                                                                          \
            k, u, lo, hi, def, h                                                                   \
        }                                                                                          \
    }

/* clang-format off */
#define SLOWP P1("factor", "-", 0.01, 1.0, 0.2, 0.0)
#define ROWBIT(m) (int)PSSM_CAN_ENGINE_IO_RIG_ROW_##m
#define LOSS(name, msg)                                                                    \
    {{name, "bus", "none", false,                                                           \
      "instructor clear (the frame " #msg " is sent again; its E2E counter continues)"},   \
     K_BUS_EIO_MUTE, ROWBIT(msg), -1, NOPAR, false, false}
/* clang-format on */

/* Non-sensor entries (sensor entries are generated per lane and mode). */
static const entry_t k_fixed[] = {
    {{"tbt_dual_line", "sensor", "none", false,
      "instructor clear (both TBT lanes healthy again); the DECU's reversion latches until reset"},
     K_SENS_TBT_DUAL,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"flameout", "engine", "none", true,
      "one-shot: the main burner goes out at once; relights with igniters in the relight envelope"},
     K_ENG_FLAMEOUT,
     -1,
     -1,
     NOPAR,
     false,
     true},
    {{"hpc_surge", "engine", "none", true,
      "one-shot: one HPC surge cycle (collapse, hold, recovery); repeats if the cause persists"},
     K_ENG_SURGE,
     -1,
     -1,
     NOPAR,
     false,
     true},
    {{"starter_weak", "engine", "factor - 0.01..2 (0.5): starter torque factor", true,
      "instructor clear"},
     K_ENG_STARTER,
     -1,
     -1,
     P1("factor", "-", 0.01, 2.0, 0.5, 0.0),
     false,
     false},
    {{"hpc_eff", "engine", "delta - -0.3..0.05 (-0.03): HPC efficiency change", false,
      "instructor clear"},
     K_ENG_HPC_EFF,
     -1,
     -1,
     P1("delta", "-", -0.3, 0.05, -0.03, 0.0),
     true,
     false},
    {{"hpc_flow", "engine", "delta - -0.3..0.1 (-0.03): HPC flow capacity change", false,
      "instructor clear"},
     K_ENG_HPC_FLOW,
     -1,
     -1,
     P1("delta", "-", -0.3, 0.1, -0.03, 0.0),
     true,
     false},
    {{"cooling_loss", "engine", "factor - 0.01..2 (0.5): turbine cooling air factor", false,
      "instructor clear"},
     K_ENG_COOLING,
     -1,
     -1,
     P1("factor", "-", 0.01, 2.0, 0.5, 0.0),
     false,
     false},
    {{"vigv_jam", "actuator", "none", false, "instructor clear (the ram moves again)"},
     K_ACT_VIGV_JAM,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"noz_jam", "actuator", "none", false, "instructor clear (the ram moves again)"},
     K_ACT_NOZ_JAM,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"rh_no_light", "actuator", "none", false, "instructor clear (the reheat igniter works)"},
     K_ACT_RH_NO_LIGHT,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"oil_pump_fail", "subsystem", "none", false, "instructor clear"},
     K_SUB_OIL_PUMP,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"oil_leak", "subsystem", "frac - 0..2 (0.3): leak area / bearing-jet area", false,
      "instructor clear (the oil lost stays lost)"},
     K_SUB_OIL_LEAK,
     -1,
     -1,
     P1("frac", "-", 0.0, 2.0, 0.3, 0.0),
     true,
     false},
    {{"oil_cooler_block", "subsystem", "frac - 0..1 (0.8): FCOC oil-side blockage", false,
      "instructor clear"},
     K_SUB_OIL_COOLER,
     -1,
     -1,
     P1("frac", "-", 0.0, 1.0, 0.8, 0.0),
     true,
     false},
    {{"oil_filter_clog", "subsystem", "frac - 0..0.999 (0.9): blocked filter area", false,
      "instructor clear"},
     K_SUB_OIL_FILTER,
     -1,
     -1,
     P1("frac", "-", 0.0, 0.999, 0.9, 0.0),
     true,
     false},
    {{"hyd_pump_fail", "subsystem", "none", false, "instructor clear"},
     K_SUB_HYD_PUMP,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"unbalance_lp", "subsystem", "kgm kg m 0..0.01 (0.002): extra LP unbalance", false,
      "instructor clear"},
     K_SUB_UNBAL_LP,
     -1,
     -1,
     P1("kgm", "kg m", 0.0, 0.01, 0.002, 0.0),
     true,
     false},
    {{"unbalance_hp", "subsystem", "kgm kg m 0..0.01 (0.001): extra HP unbalance", false,
      "instructor clear"},
     K_SUB_UNBAL_HP,
     -1,
     -1,
     P1("kgm", "kg m", 0.0, 0.01, 0.001, 0.0),
     true,
     false},
    {{"bearing_lp", "subsystem", "none", false,
      "instructor clear (stops the growth; the defect stays)"},
     K_SUB_BRG_LP,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"bearing_hp", "subsystem", "none", false,
      "instructor clear (stops the growth; the defect stays)"},
     K_SUB_BRG_HP,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"decu_fail", "decu", "none", false, "instructor clear (SIM_CONTROL flag off)"},
     K_DECU_FAIL,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"lane_a_fail", "decu", "none", false, "instructor clear (SIM_CONTROL flag off)"},
     K_DECU_LANE_A,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"lane_b_fail", "decu", "none", false, "instructor clear (SIM_CONTROL flag off)"},
     K_DECU_LANE_B,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"cpu_overload", "decu", "none", false, "instructor clear (SIM_CONTROL flag off)"},
     K_DECU_CPU,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"nvm_fail", "decu", "none", false, "instructor clear (SIM_CONTROL flag off)"},
     K_DECU_NVM,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"tx_stop", "decu", "none", false, "instructor clear (SIM_CONTROL flag off)"},
     K_DECU_TX_STOP,
     -1,
     -1,
     NOPAR,
     false,
     false},
    {{"acft_bus_off", "decu", "none", false,
      "instructor clear (SIM_CONTROL flag off): the DECU's aircraft-bus controller goes bus-off "
      "and again after each recovery while set"},
     K_DECU_ACFT_BUS_OFF,
     -1,
     -1,
     NOPAR,
     false,
     false},
    /* clang-format off */
    {{"rh_extinction", "engine", "none", true,
      "one-shot: the reheat flame goes out; it relights only on a new light-up (reheat igniter "
      "off, then on again with the reheat fuel above the light limit: the DECU's reselection)"},
     K_RH_EXTINCTION, -1, -1, NOPAR, false, true},
    {{"rh_buzz", "engine",
      "amp frac 0.005..0.3 (0.06): jet-pipe pressure oscillation / mean Pt6, ramp; "
      "freq_hz Hz 20..250 (90)",
      true,
      "instructor clear; acts only while the reheat burns (reheat cancel stops it: the "
      "pilot's recovery)"},
     K_RH_BUZZ, -1, -1, 2,
     {{"amp", "frac", 0.005, 0.3, 0.06, 0.0}, {"freq_hz", "Hz", 20.0, 250.0, 90.0, 0.0}},
     true, false},
    {{"rh_screech", "engine",
      "amp frac 0.005..0.2 (0.03): jet-pipe pressure oscillation / mean Pt6, ramp; "
      "freq_hz Hz 500..6000 (2500)",
      true, "instructor clear; acts only while the reheat burns (reheat cancel stops it)"},
     K_RH_SCREECH, -1, -1, 2,
     {{"amp", "frac", 0.005, 0.2, 0.03, 0.0}, {"freq_hz", "Hz", 500.0, 6000.0, 2500.0, 0.0}},
     true, false},
    {{"fan_surge", "engine", "none", true,
      "one-shot: one fan surge cycle (W2, P3, Pt6 collapse and rebound, about 0.3 s)"},
     K_FAN_SURGE, -1, -1, NOPAR, false, true},
    {{"hpc_stall", "engine", "none", true,
      "one-shot: the HPC locks into rotating stall (P3 held low); it clears when the fuel "
      "falls below 70 % of the lock-in flow (throttle back) or the HP cock shuts"},
     K_HPC_STALL, -1, -1, NOPAR, false, true},
    {{"mmv_jam", "actuator", "none", false,
      "instructor clear (the main metering valve moves again)"},
     K_ACT_MMV_JAM, -1, -1, NOPAR, false, false},
    {{"mmv_slow", "actuator", "factor - 0.01..1 (0.2): servo flow and rate limit factor", false,
      "instructor clear"},
     K_ACT_MMV_SLOW, -1, -1, SLOWP, false, false},
    {{"vigv_slow", "actuator", "factor - 0.01..1 (0.2): servo flow and rate limit factor", false,
      "instructor clear"},
     K_ACT_VIGV_SLOW, -1, -1, SLOWP, false, false},
    {{"noz_slow", "actuator", "factor - 0.01..1 (0.2): servo flow and rate limit factor", false,
      "instructor clear"},
     K_ACT_NOZ_SLOW, -1, -1, SLOWP, false, false},
    {{"eio_bus_mute", "bus", "none", false,
      "instructor clear (every ENG_* sensor frame stops; SIM_SYNC, SIM_CONTROL, "
      "SIM_QUICKSTART go on: the simulator's time base)"},
     K_BUS_EIO_MUTE, -2, -1, NOPAR, false, false},
    LOSS("loss_eng_speeds", ENG_SPEEDS),
    LOSS("loss_eng_speeds_b", ENG_SPEEDS_B),
    LOSS("loss_eng_act_pos", ENG_ACT_POS),
    LOSS("loss_eng_rh_pos", ENG_RH_POS),
    LOSS("loss_eng_press", ENG_PRESS),
    LOSS("loss_eng_temps", ENG_TEMPS),
    LOSS("loss_eng_fuel", ENG_FUEL),
    LOSS("loss_eng_oil_misc", ENG_OIL_MISC),
    LOSS("loss_eng_status", ENG_STATUS),
    LOSS("loss_eng_vib_trk", ENG_VIB_TRK),
    {{"acft_cmd_loss", "bus", "none", false,
      "instructor clear (this engine's ACFT_ENG_CMD_En on the aircraft bus stops)"},
     K_BUS_ACFT_CMD, -1, -1, NOPAR, false, false},
    {{"fcs_air_data_loss", "bus", "none", false,
      "instructor clear (FCS_AIR_DATA stops: both DECUs see it, inserted on either engine)"},
     K_BUS_FCS, -1, -1, NOPAR, false, false},
    {{"start_fuel_rich", "engine",
      "factor - 1.5..20 (8): start-fuel orifice flow factor (rich light-off: hot start)", true,
      "instructor clear (the pilot's recovery: the DECU's start abort, a dry motoring run)"},
     K_START_FUEL, -1, -1, P1("factor", "-", 1.5, 20.0, 8.0, 0.0), false, false},
    {{"starter_valve_fail", "engine", "none", true,
      "instructor clear (the air-starter valve stuck shut: no starter air, no ground start; "
      "a windmill relight still works)"},
     K_START_VALVE, -1, -1, NOPAR, false, false},
    {{"mmv_runaway", "actuator",
      "ma mA 0.1..10 (10): torque-motor current the failed driver holds, whatever the DECU "
      "commands (10 = rated: hard over, the metering valve runs fully open at its full rate; "
      "less opens it slower)", false,
      "instructor clear (the DECU's current drives the metering valve again); the DECU's "
      "overspeed protection shuts the HP cock"},
     K_ACT_MMV_RUNAWAY, -1, -1, P1("ma", "mA", 0.1, 10.0, 10.0, 0.0), false, false},
    /* clang-format on */
};
#define N_FIXED (sizeof k_fixed / sizeof k_fixed[0])

/* Sensor modes with an entry per lane (mdl_sens_fail_t order, NONE left out). */
static const struct {
    const char *suffix;
    mdl_sens_fail_t mode;
    const char *params;
    param_t p;
} k_sens_modes[] = {
    {"open", MDL_SENS_FAIL_OPEN, "none", {NULL, NULL, 0, 0, 0, 0}},
    {"short", MDL_SENS_FAIL_SHORT, "none", {NULL, NULL, 0, 0, 0, 0}},
    {"stuck", MDL_SENS_FAIL_STUCK, "none", {NULL, NULL, 0, 0, 0, 0}},
    {"drift",
     MDL_SENS_FAIL_DRIFT,
     "rate units/s -1e6..1e6 (0 = the lane's default drift)",
     {"rate", "units/s", -1e6, 1e6, 0.0, 0.0}},
    {"noise_burst",
     MDL_SENS_FAIL_NOISE_BURST,
     "factor - 0..1000 (0 = the lane's default, 20): noise sd multiplier",
     {"factor", "-", 0.0, 1000.0, 0.0, 0.0}},
    {"intermittent",
     MDL_SENS_FAIL_INTERMITTENT,
     "p - 0..1 (0 = the lane's default, 0.3): drop-out probability per frame",
     {"p", "-", 0.0, 1.0, 0.0, 0.0}},
    {"bias",
     MDL_SENS_FAIL_BIAS,
     "offset lane units -1e6..1e6 (0 = 5 % of the lane's span): in-range calibration shift",
     {"offset", "units", -1e6, 1e6, 0.0, 0.0}},
};
#define N_SMODES (sizeof k_sens_modes / sizeof k_sens_modes[0])
#define N_SENS   ((size_t)MDL_SENS_NCHAN * N_SMODES)
#define N_ALL    (N_FIXED + N_SENS)

static entry_t g_sens[N_SENS];
static char g_sens_names[N_SENS][40];
static char g_sens_clears[N_SENS][24];
static bool g_built;

static void build(void)
{
    if (g_built) {
        return;
    }
    for (int lane = 0; lane < MDL_SENS_NCHAN; lane++) {
        for (size_t m = 0; m < N_SMODES; m++) {
            const size_t i = (size_t)lane * N_SMODES + m;
            entry_t *x = &g_sens[i];
            memset(x, 0, sizeof *x);
            snprintf(g_sens_names[i], sizeof g_sens_names[i], "%s_%s", mdl_sens_chan_name(lane),
                     k_sens_modes[m].suffix);
            snprintf(g_sens_clears[i], sizeof g_sens_clears[i], "instructor clear");
            x->info.name = g_sens_names[i];
            x->info.target = "sensor";
            x->info.params = k_sens_modes[m].params;
            x->info.recoverable = false;
            x->info.clears = g_sens_clears[i];
            x->kind = K_SENS;
            x->lane = lane;
            x->mode = (int)k_sens_modes[m].mode;
            if (k_sens_modes[m].p.key != NULL) {
                x->np = 1;
                x->p[0] = k_sens_modes[m].p;
            }
        }
    }
    g_built = true;
}

static const entry_t *entry(size_t i)
{
    build();
    if (i < N_FIXED) {
        return &k_fixed[i];
    }
    return (i < N_ALL) ? &g_sens[i - N_FIXED] : NULL;
}

size_t rig_malf_count(void)
{
    return N_ALL;
}

const rig_malf_info_t *rig_malf_info(size_t i)
{
    const entry_t *x = entry(i);
    return (x != NULL) ? &x->info : NULL;
}

int rig_malf_find(const char *name)
{
    if (name == NULL) {
        return -1;
    }
    for (size_t i = 0; i < N_ALL; i++) {
        if (strcmp(entry(i)->info.name, name) == 0) {
            return (int)i;
        }
    }
    return -1;
}

bool rig_malf_rampable(size_t i)
{
    const entry_t *x = entry(i);
    return (x != NULL) && x->rampable;
}

bool rig_malf_oneshot(size_t i)
{
    const entry_t *x = entry(i);
    return (x != NULL) && x->oneshot;
}

const char *rig_malf_param_key(size_t i, int j)
{
    const entry_t *x = entry(i);
    return (x != NULL && j >= 0 && j < x->np) ? x->p[j].key : NULL;
}

static void set_err(char *err, size_t n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void set_err(char *err, size_t n, const char *fmt, ...)
{
    if (err == NULL || n == 0u) {
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

/* Closest names for "unknown malfunction" (same target word or prefix). */
static void suggest(const char *name, char *buf, size_t n)
{
    buf[0] = '\0';
    const size_t nl = strlen(name);
    if (nl == 0u) {
        return;
    }
    const size_t pre = (nl >= 3u) ? 3u : nl;
    size_t len = 0u, shown = 0u;
    for (size_t i = 0; i < N_ALL && shown < 8u && len + 1u < n; i++) {
        const char *c = entry(i)->info.name;
        if (strncmp(c, name, pre) == 0) {
            const int w = snprintf(buf + len, n - len, "%s%s", (shown != 0u) ? ", " : "", c);
            len = (w > 0) ? len + (size_t)w : len;
            shown++;
        }
    }
    if (len >= n) {
        buf[n - 1u] = '\0';
    }
}

/* Parse ARGS for entry X into VAL (defaults where not given). */
static int parse_args(const entry_t *x, const char *args, double *val, char *err, size_t n)
{
    for (int j = 0; j < x->np; j++) {
        val[j] = x->p[j].def;
    }
    if (args == NULL) {
        return 0;
    }
    const char *s = args;
    while (*s != '\0') {
        while (*s == ' ' || *s == ',' || *s == '\t') {
            s++;
        }
        if (*s == '\0') {
            break;
        }
        const char *k0 = s;
        while (*s != '\0' && *s != '=' && *s != ' ' && *s != ',' && *s != '\t') {
            s++;
        }
        const size_t kl = (size_t)(s - k0);
        if (*s != '=') {
            set_err(err, n, "%s: argument '%.*s' is not key=value", x->info.name, (int)kl, k0);
            return -1;
        }
        s++;
        const char *v0 = s;
        while (*s != '\0' && *s != ' ' && *s != ',' && *s != '\t') {
            s++;
        }
        const size_t vl = (size_t)(s - v0);
        int j = -1;
        for (int q = 0; q < x->np; q++) {
            if (strlen(x->p[q].key) == kl && strncmp(x->p[q].key, k0, kl) == 0) {
                j = q;
            }
        }
        if (j < 0) {
            if (x->np == 0) {
                set_err(err, n, "%s takes no parameters (got '%.*s')", x->info.name, (int)kl, k0);
            } else {
                set_err(err, n, "%s: unknown parameter '%.*s' (%s)", x->info.name, (int)kl, k0,
                        x->info.params);
            }
            return -1;
        }
        char tmp[64];
        if (vl == 0u || vl >= sizeof tmp) {
            set_err(err, n, "%s: %s needs a number", x->info.name, x->p[j].key);
            return -1;
        }
        memcpy(tmp, v0, vl);
        tmp[vl] = '\0';
        char *end = NULL;
        errno = 0;
        const double v = strtod(tmp, &end);
        if (end == tmp || *end != '\0' || errno != 0 || !isfinite(v)) {
            set_err(err, n, "%s: %s = '%s' is not a number", x->info.name, x->p[j].key, tmp);
            return -1;
        }
        if (!(v >= x->p[j].lo && v <= x->p[j].hi)) {
            set_err(err, n, "%s: %s = %g %s is outside %g .. %g", x->info.name, x->p[j].key, v,
                    x->p[j].unit, x->p[j].lo, x->p[j].hi);
            return -1;
        }
        val[j] = v;
    }
    return 0;
}

static int check_entry(const char *name, const char *args, double delay_s, double ramp_s, int *idx,
                       double *val, char *err, size_t errlen)
{
    const int i = rig_malf_find(name);
    if (i < 0) {
        char s[300];
        suggest((name != NULL) ? name : "", s, sizeof s);
        set_err(err, errlen, "unknown malfunction '%s'%s%s%s (rig --list-malfunctions)",
                (name != NULL) ? name : "(null)", (s[0] != '\0') ? " (did you mean: " : "", s,
                (s[0] != '\0') ? ")" : "");
        return -1;
    }
    const entry_t *x = entry((size_t)i);
    if (!(delay_s >= 0.0 && delay_s <= 86400.0)) {
        set_err(err, errlen, "%s: delay %g s is outside 0 .. 86400", name, delay_s);
        return -1;
    }
    if (!(ramp_s >= 0.0 && ramp_s <= 86400.0)) {
        set_err(err, errlen, "%s: ramp %g s is outside 0 .. 86400", name, ramp_s);
        return -1;
    }
    if (ramp_s > 0.0 && !x->rampable) {
        set_err(err, errlen, "%s cannot ramp (it is on or off%s)", name,
                x->oneshot ? ", one-shot" : "");
        return -1;
    }
    if (parse_args(x, args, val, err, errlen) != 0) {
        return -1;
    }
    *idx = i;
    return 0;
}

int rig_malf_check(const char *name, const char *args, double delay_s, double ramp_s, char *err,
                   size_t errlen)
{
    int i;
    double v[RIG_MALF_MAX_PARAMS];
    return check_entry(name, args, delay_s, ramp_s, &i, v, err, errlen);
}

static uint64_t frames_of(double t_s)
{
    return (uint64_t)ceil(t_s * FRAME_HZ - 1e-9);
}

static int engine_of(const rig_t *rig, int engine, char *err, size_t errlen)
{
    if (engine < 1 || engine > rig->n_eng) {
        set_err(err, errlen, "engine %d: the rig runs engine%s 1%s", engine,
                (rig->n_eng > 1) ? "s" : "", (rig->n_eng > 1) ? " and 2" : "");
        return -1;
    }
    return engine - 1;
}

/* ---------------------------------------------------------------- apply */

/* Every sensor frame the rig sends on an engine bus (not the SIM_* frames). */
static const uint64_t k_eio_sensor_rows =
    (1ull << ROWBIT(ENG_SPEEDS)) | (1ull << ROWBIT(ENG_SPEEDS_B)) | (1ull << ROWBIT(ENG_ACT_POS)) |
    (1ull << ROWBIT(ENG_RH_POS)) | (1ull << ROWBIT(ENG_PRESS)) | (1ull << ROWBIT(ENG_TEMPS)) |
    (1ull << ROWBIT(ENG_FUEL)) | (1ull << ROWBIT(ENG_OIL_MISC)) | (1ull << ROWBIT(ENG_STATUS)) |
    (1ull << ROWBIT(ENG_VIB_TRK));

/* The rows muted by the bus entries that are in and acting on engine E. */
static uint64_t mutes_in(const rig_engine_t *e)
{
    uint64_t m = 0u;
    for (int i = 0; i < RIG_MALF_MAX_ACTIVE; i++) {
        const rig_malf_slot_t *s = &e->malf.slot[i];
        if (s->used && s->applied_r >= 0.0) {
            const entry_t *x = entry(s->entry);
            if (x->kind == K_BUS_EIO_MUTE) {
                m |= (x->lane == -2) ? k_eio_sensor_rows : (1ull << (unsigned)x->lane);
            }
        }
    }
    return m;
}

/* Act (ON) or undo (!ON) entry X on engine E with its values V at ramp
 * fraction R. */
static void apply(rig_t *rig, int ei, const entry_t *x, const double *v, double r, bool on)
{
    rig_engine_t *e = &rig->eng[ei];
    rig_plant_malf_t *pm = &e->plant.malf;
    pssm_can_sim_control_phys_t *c = &e->sim_ctl;
    const double val = on ? x->p[0].healthy + r * (v[0] - x->p[0].healthy) : x->p[0].healthy;
    const uint8_t flag = on ? 1u : 0u;
    switch (x->kind) {
    case K_SENS:
        (void)rig_plant_set_sensor_fail(&e->plant, x->lane,
                                        on ? (mdl_sens_fail_t)x->mode : MDL_SENS_FAIL_NONE,
                                        (x->np > 0) ? val : 0.0);
        break;
    case K_SENS_TBT_DUAL:
        (void)rig_plant_set_sensor_fail(&e->plant, MDL_SENS_TBT_A,
                                        on ? MDL_SENS_FAIL_OPEN : MDL_SENS_FAIL_NONE, 0.0);
        (void)rig_plant_set_sensor_fail(&e->plant, MDL_SENS_TBT_B,
                                        on ? MDL_SENS_FAIL_OPEN : MDL_SENS_FAIL_NONE, 0.0);
        break;
    case K_ENG_FLAMEOUT:
        pm->engine.force_flameout = on;
        break;
    case K_ENG_SURGE:
        pm->engine.force_surge = on;
        break;
    case K_ENG_STARTER:
        pm->engine.starter_torque_factor = val;
        break;
    case K_ENG_HPC_EFF:
        pm->engine.hpc_eff_delta = val;
        break;
    case K_ENG_HPC_FLOW:
        pm->engine.hpc_flow_delta = val;
        break;
    case K_ENG_COOLING:
        pm->engine.cooling_factor = val;
        break;
    case K_ACT_VIGV_JAM:
        pm->vigv_jam = on;
        break;
    case K_ACT_NOZ_JAM:
        pm->noz_jam = on;
        break;
    case K_ACT_RH_NO_LIGHT:
        pm->rh_no_light = on;
        break;
    case K_SUB_OIL_PUMP:
        pm->oil.pump_fail = flag;
        break;
    case K_SUB_OIL_LEAK:
        pm->oil.leak_frac = val;
        break;
    case K_SUB_OIL_COOLER:
        pm->oil.cooler_block_frac = val;
        break;
    case K_SUB_OIL_FILTER:
        pm->oil.filter_clog_frac = val;
        break;
    case K_SUB_HYD_PUMP:
        pm->hyd_pump_fail = on;
        break;
    case K_SUB_UNBAL_LP:
        pm->vib.extra_unbalance_kgm[0] = val;
        break;
    case K_SUB_UNBAL_HP:
        pm->vib.extra_unbalance_kgm[1] = val;
        break;
    case K_SUB_BRG_LP:
        pm->vib.bearing_degr[0] = flag;
        break;
    case K_SUB_BRG_HP:
        pm->vib.bearing_degr[1] = flag;
        break;
    case K_DECU_FAIL:
        c->malf_decu_fail = flag;
        break;
    case K_DECU_LANE_A:
        c->malf_lane_a_fail = flag;
        break;
    case K_DECU_LANE_B:
        c->malf_lane_b_fail = flag;
        break;
    case K_DECU_CPU:
        c->malf_cpu_overload = flag;
        break;
    case K_DECU_NVM:
        c->malf_nvm_fail = flag;
        break;
    case K_DECU_TX_STOP:
        c->malf_tx_stop = flag;
        break;
    case K_DECU_ACFT_BUS_OFF:
        c->malf_acft_bus_off = flag;
        break;
    case K_RH_EXTINCTION:
        pm->rh_extinguish = on;
        break;
    case K_RH_BUZZ:
        pm->rh_buzz_amp = val;
        pm->rh_buzz_hz = on ? v[1] : 0.0;
        break;
    case K_RH_SCREECH:
        pm->rh_screech_amp = val;
        pm->rh_screech_hz = on ? v[1] : 0.0;
        break;
    case K_FAN_SURGE:
        pm->engine.force_fan_surge = on;
        break;
    case K_HPC_STALL:
        pm->engine.force_stall = on;
        break;
    case K_ACT_MMV_JAM:
        pm->mmv_jam = on;
        break;
    case K_ACT_MMV_SLOW:
        pm->mmv_slow = on ? v[0] : 0.0;
        break;
    case K_ACT_VIGV_SLOW:
        pm->vigv_slow = on ? v[0] : 0.0;
        break;
    case K_ACT_NOZ_SLOW:
        pm->noz_slow = on ? v[0] : 0.0;
        break;
    case K_BUS_EIO_MUTE: {
        const uint64_t m = (x->lane == -2) ? k_eio_sensor_rows : (1ull << (unsigned)x->lane);
        if (on) {
            e->eio.mute_rows |= m;
        } else {
            e->eio.mute_rows &= ~m;
            /* what the other mute entries still in hold stays muted */
            e->eio.mute_rows |= mutes_in(e);
        }
        break;
    }
    case K_BUS_ACFT_CMD:
        rig->acft.mute_cmd[ei] = on;
        break;
    case K_BUS_FCS:
        rig->acft.mute_fcs = on;
        break;
    case K_START_FUEL:
        pm->start_fuel_factor = on ? v[0] : 0.0;
        break;
    case K_START_VALVE:
        pm->start_valve_fail = on;
        break;
    case K_ACT_MMV_RUNAWAY:
        pm->mmv_runaway_ma = on ? v[0] : 0.0;
        break;
    default:
        break;
    }
}

/* Entries that act on the same thing (a sensor lane, both TBT lanes): one
 * slot each, a new insert replaces the old one. */
static bool same_target(const entry_t *a, const entry_t *b)
{
    if (a == b) {
        return true;
    }
    const bool a_tbt =
        (a->kind == K_SENS_TBT_DUAL) ||
        (a->kind == K_SENS && (a->lane == MDL_SENS_TBT_A || a->lane == MDL_SENS_TBT_B));
    const bool b_tbt =
        (b->kind == K_SENS_TBT_DUAL) ||
        (b->kind == K_SENS && (b->lane == MDL_SENS_TBT_A || b->lane == MDL_SENS_TBT_B));
    if (a->kind == K_SENS && b->kind == K_SENS) {
        return a->lane == b->lane;
    }
    return (a->kind == K_SENS_TBT_DUAL || b->kind == K_SENS_TBT_DUAL) && a_tbt && b_tbt;
}

static void slot_undo(rig_t *rig, int ei, rig_malf_slot_t *s)
{
    const entry_t *x = entry(s->entry);
    s->used = false; /* first: the undo sees what else is in */
    if (s->applied_r >= 0.0) {
        apply(rig, ei, x, s->value, 0.0, false);
    }
    rig->eng[ei].malf.cleared++;
}

int rig_malf_insert_at(rig_t *rig, int engine, const char *name, const char *args, uint64_t k_start,
                       double ramp_s, char *err, size_t errlen)
{
    const int ei = engine_of(rig, engine, err, errlen);
    if (ei < 0) {
        return -1;
    }
    int idx;
    double v[RIG_MALF_MAX_PARAMS] = {0.0, 0.0};
    if (check_entry(name, args, 0.0, ramp_s, &idx, v, err, errlen) != 0) {
        return -1;
    }
    rig_engine_t *e = &rig->eng[ei];
    const entry_t *x = entry((size_t)idx);
    int free_i = -1;
    for (int i = 0; i < RIG_MALF_MAX_ACTIVE; i++) {
        const rig_malf_slot_t *s = &e->malf.slot[i];
        if (!s->used || same_target(entry(s->entry), x)) {
            free_i = (free_i < 0) ? i : free_i;
        }
    }
    if (free_i < 0) {
        set_err(err, errlen, "engine %d: %d malfunctions in already, at most %d", engine,
                RIG_MALF_MAX_ACTIVE, RIG_MALF_MAX_ACTIVE);
        return -1;
    }
    /* replace what acts on the same target (undone first) */
    for (int i = 0; i < RIG_MALF_MAX_ACTIVE; i++) {
        rig_malf_slot_t *s = &e->malf.slot[i];
        if (s->used && same_target(entry(s->entry), x)) {
            slot_undo(rig, ei, s);
        }
    }
    rig_malf_slot_t *s = &e->malf.slot[free_i];
    memset(s, 0, sizeof *s);
    s->used = true;
    s->entry = (uint16_t)idx;
    memcpy(s->value, v, sizeof s->value);
    s->k_start = k_start;
    s->ramp_frames = frames_of(ramp_s);
    s->applied_r = -1.0;
    e->malf.inserted++;
    return 0;
}

int rig_malf_insert(rig_t *rig, int engine, const char *name, const char *args, double delay_s,
                    double ramp_s, char *err, size_t errlen)
{
    if (engine_of(rig, engine, err, errlen) < 0) {
        return -1;
    }
    if (rig_malf_check(name, args, delay_s, ramp_s, err, errlen) != 0) {
        return -1;
    }
    return rig_malf_insert_at(rig, engine, name, args, rig->k + 1u + frames_of(delay_s), ramp_s,
                              err, errlen);
}

int rig_malf_clear(rig_t *rig, int engine, const char *name, char *err, size_t errlen)
{
    const int ei = engine_of(rig, engine, err, errlen);
    if (ei < 0) {
        return -1;
    }
    if (name == NULL) {
        set_err(err, errlen, "no malfunction name");
        return -1;
    }
    rig_engine_t *e = &rig->eng[ei];
    const bool all = strcmp(name, "all") == 0;
    int lane = -1;
    for (int l = 0; l < MDL_SENS_NCHAN; l++) {
        if (strcmp(name, mdl_sens_chan_name(l)) == 0) {
            lane = l;
        }
    }
    const int idx = rig_malf_find(name);
    if (!all && lane < 0 && idx < 0) {
        char s[300];
        suggest(name, s, sizeof s);
        set_err(err, errlen, "unknown malfunction '%s'%s%s%s (rig --list-malfunctions)", name,
                (s[0] != '\0') ? " (did you mean: " : "", s, (s[0] != '\0') ? ")" : "");
        return -1;
    }
    for (int i = 0; i < RIG_MALF_MAX_ACTIVE; i++) {
        rig_malf_slot_t *s = &e->malf.slot[i];
        if (!s->used) {
            continue;
        }
        const entry_t *x = entry(s->entry);
        const bool hit =
            all || ((int)s->entry == idx) ||
            (lane >= 0 &&
             ((x->kind == K_SENS && x->lane == lane) ||
              (x->kind == K_SENS_TBT_DUAL && (lane == MDL_SENS_TBT_A || lane == MDL_SENS_TBT_B))));
        if (hit) {
            slot_undo(rig, ei, s);
        }
    }
    /* clearing what is not in is not an error (idempotent) */
    return 0;
}

void rig_malf_step(rig_t *rig, uint64_t k)
{
    for (int ei = 0; ei < rig->n_eng; ei++) {
        rig_engine_t *e = &rig->eng[ei];
        /* Frames this step did not run in (total freeze, reset: the
         * scenario task is held) are not malfunction time: a pending delay
         * or a ramp in progress goes on where it stopped, it does not jump
         * by the frozen time.  Only what was in before the gap moves. */
        const uint64_t gap =
            (e->malf.have_last && (k > e->malf.k_last + 1u)) ? (k - e->malf.k_last - 1u) : 0u;
        e->malf.k_last = k;
        e->malf.have_last = true;
        for (int i = 0; i < RIG_MALF_MAX_ACTIVE; i++) {
            rig_malf_slot_t *s = &e->malf.slot[i];
            if (s->used && s->seen) {
                s->k_start += gap;
            }
            if (s->used) {
                s->seen = true;
            }
            if (!s->used || k < s->k_start) {
                continue;
            }
            const entry_t *x = entry(s->entry);
            if (x->oneshot && s->applied_r >= 0.0) {
                /* acted in an earlier frame: the plant has consumed the hook */
                s->used = false;
                continue;
            }
            double r = 1.0;
            if (s->ramp_frames > 0u) {
                r = fmin((double)(k - s->k_start + 1u) / (double)s->ramp_frames, 1.0);
            }
            if (r != s->applied_r) {
                apply(rig, ei, x, s->value, r, true);
                s->applied_r = r;
            }
        }
    }
}

int rig_malf_active(const rig_t *rig, int engine, char *buf, size_t len)
{
    if (len > 0u) {
        buf[0] = '\0';
    }
    if (engine < 1 || engine > rig->n_eng) {
        return 0;
    }
    const rig_engine_t *e = &rig->eng[engine - 1];
    int n = 0;
    size_t l = 0u;
    for (int i = 0; i < RIG_MALF_MAX_ACTIVE; i++) {
        const rig_malf_slot_t *s = &e->malf.slot[i];
        if (!s->used) {
            continue;
        }
        if (l < len) {
            l += (size_t)snprintf(buf + l, len - l, "%s%s%s", (n != 0) ? "," : "",
                                  entry(s->entry)->info.name,
                                  (rig->k < s->k_start) ? "(pending)" : "");
        }
        n++;
    }
    return n;
}

void rig_malf_print_catalogue(FILE *fp)
{
    fprintf(fp,
            "# %zu malfunctions: name | target | parameters (unit range (default)) | "
            "recoverable | clears | ramp\n",
            rig_malf_count());
    for (size_t i = 0; i < N_ALL; i++) {
        const entry_t *x = entry(i);
        fprintf(fp, "%s | %s | %s | %s | %s | %s\n", x->info.name, x->info.target, x->info.params,
                x->info.recoverable ? "recoverable" : "non-recoverable", x->info.clears,
                x->rampable ? "ramp" : (x->oneshot ? "one-shot" : "on/off"));
    }
}
