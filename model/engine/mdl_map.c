/* Component map tables: bilinear interpolation in (speed, beta) with linear
 * extrapolation, so that the Newton solver sees a continuous function outside
 * the tabulated range (bounded by the solver's map-coordinate limits). */
#include <math.h>

#include "mdl_engine_comp.h"

static int seg(const double *x, int n, double v)
{
    int i = 0;
    while (i < n - 2 && v > x[i + 1]) {
        ++i;
    }
    return i;
}

static void lookup_grid(const mdl_map_t *m, double speed, double beta, double *wc, double *pr,
                        double *eff);

/* Below the lowest tabulated speed line the compressor flow is continued
 * down to zero speed (docs/engine.md, sub-idle), after the zero-speed-line
 * idea of Gaudet & Gauthier (ASME GT2007-27193): the similarity law on the
 * same R-line (corrected flow ~ N) blended with weight k = N / N_lowest with a
 * locked-rotor line (the stationary blading passes flow as a resistance):
 *     Wc = k Wc_L(beta) + (1 - k) Wc_Z(beta),
 *     Wc_Z = ZS_W Wc_L(beta_max) s,  s = 0..1 along the solver's R-line range
 * (linear: the locked rotor's pressure loss ~ flow^2 comes from the loss term
 * of the work branch, so the R-line only has to order the flows).
 * Pressure ratio and efficiency returned here are the similarity values
 * (PR - 1 ~ N^2, efficiency of the lowest line); the fan and HPC replace them
 * by the torque-finite work branch (mdl_compressor_offmap) wherever
 * mdl_map_offmap_ref() says the point is off the tabulated map. */
#define ZS_W 0.5 /* locked-rotor flow at full R-line, fraction of the lowest line's choke flow */

void mdl_map_lookup(const mdl_map_t *m, double speed, double beta, double *wc, double *pr,
                    double *eff)
{
    if (m->is_turbine || speed >= m->speed[0]) {
        lookup_grid(m, speed, beta, wc, pr, eff);
        return;
    }
    double k = speed > 0.0 ? speed / m->speed[0] : 0.0;
    double w0, p0, e0, wch;
    lookup_grid(m, m->speed[0], beta, &w0, &p0, &e0);
    lookup_grid(m, m->speed[0], m->beta[m->n_beta - 1], &wch, NULL, NULL);
    double b_lo = m->beta[0] - MDL_MAP_RLINE_STALL, b_hi = m->beta[m->n_beta - 1] + 2.0;
    double sz = (beta - b_lo) / (b_hi - b_lo);
    sz = sz < 0.0 ? 0.0 : (sz > 1.0 ? 1.0 : sz);
    if (wc) {
        *wc = k * w0 + (1.0 - k) * ZS_W * wch * sz;
    }
    if (pr) {
        *pr = 1.0 + k * k * (p0 - 1.0);
    }
    if (eff) {
        *eff = e0;
    }
}

int mdl_map_offmap_ref(const mdl_map_t *m, double speed, double beta, double *speed_ref,
                       double *beta_ref)
{
    double bmin = m->beta[0], bmax = m->beta[m->n_beta - 1];
    *speed_ref = speed > m->speed[0] ? speed : m->speed[0];
    *beta_ref = beta < bmin ? bmin : (beta > bmax ? bmax : beta);
    return speed < m->speed[0] || beta > bmax || beta < bmin;
}

static void lookup_grid(const mdl_map_t *m, double speed, double beta, double *wc, double *pr,
                        double *eff)
{
    /* compressor beyond its surge-side R-line range (stalled side, sub-idle
     * run-down): pressure ratio and efficiency held at the lowest R-line,
     * corrected flow falling linearly to zero MDL_MAP_RLINE_STALL below it */
    double fw = 1.0, bq = beta;
    if (!m->is_turbine && beta < m->beta[0]) {
        fw = 1.0 - (m->beta[0] - beta) / MDL_MAP_RLINE_STALL;
        fw = fw > 0.0 ? fw : 0.0;
        bq = m->beta[0];
    }
    int i = seg(m->speed, m->n_speed, speed);
    int j = seg(m->beta, m->n_beta, bq);
    double fs = (speed - m->speed[i]) / (m->speed[i + 1] - m->speed[i]);
    double fb = (bq - m->beta[j]) / (m->beta[j + 1] - m->beta[j]);
    double w00 = (1 - fs) * (1 - fb), w10 = fs * (1 - fb), w01 = (1 - fs) * fb, w11 = fs * fb;
#define BIL(t)                                                                                     \
    (w00 * (t)[i][j] + w10 * (t)[i + 1][j] + w01 * (t)[i][j + 1] + w11 * (t)[i + 1][j + 1])
    if (wc) {
        *wc = fw * BIL(m->wc);
    }
    if (pr) {
        *pr = m->is_turbine ? beta : BIL(m->pr);
    }
    if (eff) {
        *eff = BIL(m->eff);
    }
#undef BIL
}

void mdl_map_surge(const mdl_map_t *m, double speed, double *wc, double *pr)
{
    mdl_map_lookup(m, speed, m->beta_stall, wc, pr, NULL);
}

double mdl_map_beta_min(const mdl_map_t *m)
{
    return m->beta[0];
}

double mdl_map_beta_max(const mdl_map_t *m)
{
    return m->beta[m->n_beta - 1];
}

double mdl_tab1(const mdl_tab1_t *t, double x)
{
    if (t->n <= 0) {
        return 0.0;
    }
    if (t->n == 1 || x <= t->x[0]) {
        return t->y[0];
    }
    if (x >= t->x[t->n - 1]) {
        return t->y[t->n - 1];
    }
    int i = seg(t->x, t->n, x);
    double f = (x - t->x[i]) / (t->x[i + 1] - t->x[i]);
    return t->y[i] + f * (t->y[i + 1] - t->y[i]);
}
