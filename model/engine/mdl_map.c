/* Component map tables: bilinear interpolation in (speed, beta) with linear
 * extrapolation, so that the Newton solver sees a continuous function outside
 * the tabulated range (bounded by the solver's map-coordinate limits). */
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

/* Below the lowest tabulated speed line a compressor map continues by the
 * similarity (fan) laws from that line, on the same R-line: corrected flow
 * ~ N, pressure rise (PR - 1) ~ N^2 (work ~ U^2), efficiency falling to half
 * its edge value at zero speed (incidence losses).  This reaches zero speed
 * with zero flow and zero pressure rise (docs/engine.md, sub-idle). */
void mdl_map_lookup(const mdl_map_t *m, double speed, double beta, double *wc, double *pr,
                    double *eff)
{
    if (m->is_turbine || speed >= m->speed[0]) {
        lookup_grid(m, speed, beta, wc, pr, eff);
        return;
    }
    double k = speed > 0.0 ? speed / m->speed[0] : 0.0;
    double w0, p0, e0;
    lookup_grid(m, m->speed[0], beta, &w0, &p0, &e0);
    if (wc) {
        *wc = k * w0;
    }
    if (pr) {
        *pr = 1.0 + k * k * (p0 - 1.0);
    }
    if (eff) {
        *eff = e0 * (1.0 - 0.5 * (1.0 - k) * (1.0 - k));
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
