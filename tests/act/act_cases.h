/* The paper's Fig. 3 (ABFCU loop at 70 Hz vs 140 Hz) and Fig. 4 (main
 * metering valve tracking, idle -> max reheat -> idle) as reusable test
 * cases: a DECU-like proportional position law (current proportional to
 * position error, the paper's HW/SW interface) closes the loop around the
 * plant models.  Used by the unit tests and the plot program. */
#ifndef ACT_CASES_H
#define ACT_CASES_H

#define ACT_CASE_MAXN 2100 /* samples at 140 Hz: 15 s */

/* Proportional gains of the test harness's HW/SW interface. */
#define ACT_CASE_KP_ABFCU_MA_PER_M 8000.0 /* 8 mA/mm: K = 160 1/s at 7 MPa servo supply */
#define ACT_CASE_KP_MFMU_MA_PER_M  6000.0 /* 6 mA/mm: K = 60 1/s at 7 MPa */

typedef struct {
    int n;
    double t_s[ACT_CASE_MAXN];
    double dem_m[ACT_CASE_MAXN]; /* position demand */
    double x_m[ACT_CASE_MAXN];   /* valve position */
    double i_ma[ACT_CASE_MAXN];  /* torque-motor current applied */
    double wf_kgps[ACT_CASE_MAXN];
} act_trace_t;

/* Fig. 3: ABFCU zone 0 at steady max reheat conditions; demand 12 mm held
 * from t = 0 (valve settled there), small step to 12.1 mm at t_step_s = 0.2 s,
 * run for 0.8 s.  The DECU law is evaluated every `law_div` minor frames
 * (1: 140 Hz, 2: 70 Hz) and its current held in between (zero-order hold). */
#define ACT_FIG3_T_STEP_S 0.2
#define ACT_FIG3_X0_M     0.012
#define ACT_FIG3_DX_M     0.0001
int act_case_fig3(int law_div, act_trace_t *tr);

/* Fig. 4: MFMU main metering valve, idle -> max reheat -> idle (12 s), law at
 * 140 Hz, with a first-order stand-in for N2 and combustor pressure. */
int act_case_fig4(act_trace_t *tr);

#endif
