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

/* Below the lowest tabulated speed line a compressor map is continued down to
 * zero speed (docs/engine.md, sub-idle), in the spirit of the zero-speed-line
 * extrapolation of Gaudet & Gauthier (ASME GT2007-27193):
 *  - rotating part from the lowest line by the similarity laws on the same
 *    R-line: corrected flow ~ N, pressure rise (PR - 1) ~ N^2, efficiency
 *    falling to half its edge value at zero speed;
 *  - a locked-rotor (zero-speed) line: the stationary blading is a flow
 *    resistance, PR_Z = 1 - z_p s and Wc_Z = z_w Wc_L(beta_max) sqrt(s), with
 *    s = 0..1 along the R-line from the solver's lower R-line bound to the upper;
 *  - blended with weight k = N / N_lowest: Wc = k Wc_rot + (1 - k) Wc_Z,
 *    PR = PR_rot - (1 - k)^2 (1 - PR_Z).
 * Where PR < 1 the blading expands the flow (windmilling); its efficiency is
 * multiplied by k so the power goes to zero with the speed (finite torque). */
#define ZS_W 0.5 /* locked-rotor flow at full loss, fraction of the lowest line's choke flow */
#define ZS_P 0.6 /* locked-rotor pressure loss at the upper R-line bound */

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
    double b_lo = m->beta[0] - 0.6, b_hi = m->beta[m->n_beta - 1] + 2.0;
    double sz = (beta - b_lo) / (b_hi - b_lo);
    sz = sz < 0.0 ? 0.0 : (sz > 1.0 ? 1.0 : sz);
    double wz = ZS_W * wch * sqrt(sz), pz = 1.0 - ZS_P * sz;
    double p = 1.0 + k * k * (p0 - 1.0) - (1.0 - k) * (1.0 - k) * (1.0 - pz);
    if (wc) {
        *wc = k * w0 + (1.0 - k) * wz;
    }
    if (pr) {
        *pr = p;
    }
    if (eff) {
        double ef = e0 * (1.0 - 0.5 * (1.0 - k) * (1.0 - k));
        *eff = p < 1.0 ? ef * (k > 0.05 ? k : 0.05) : ef;
    }
}

static void lookup_grid(const mdl_map_t *m, double speed, double beta, double *wc, double *pr,
                        double *eff)
{
    int i = seg(m->speed, m->n_speed, speed);
    int j = seg(m->beta, m->n_beta, beta);
    double fs = (speed - m->speed[i]) / (m->speed[i + 1] - m->speed[i]);
    double fb = (beta - m->beta[j]) / (m->beta[j + 1] - m->beta[j]);
    double w00 = (1 - fs) * (1 - fb), w10 = fs * (1 - fb), w01 = (1 - fs) * fb, w11 = fs * fb;
#define BIL(t)                                                                                     \
    (w00 * (t)[i][j] + w10 * (t)[i + 1][j] + w01 * (t)[i][j + 1] + w11 * (t)[i + 1][j + 1])
    if (wc) {
        *wc = BIL(m->wc);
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
