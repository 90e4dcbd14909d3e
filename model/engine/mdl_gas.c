/* Gas properties: Walsh & Fletcher polynomial set (see mdl_gas.h for the source). */
#include "mdl_gas.h"

#include <math.h>

/* Walsh & Fletcher eq. F3.23, dry air, cp in kJ/(kg K) as polynomial in T/1000. */
static const double k_a[9] = {0.992313, 0.236688,  -1.852148, 6.083152, -8.893933,
                              7.097112, -3.234725, 0.794571,  -0.081873};
/* Walsh & Fletcher eq. F3.24, kerosene combustion products correction. */
static const double k_b[8] = {-0.718874,  8.747481, -15.863157, 17.254096,
                              -10.233795, 3.081778, -0.361112,  -0.003919};

#define TZ_MIN 0.15
#define TZ_MAX 2.2

static double poly_cp(const double *c, int n, double tz)
{
    double v = 0.0;
    for (int i = n - 1; i >= 0; --i) {
        v = v * tz + c[i];
    }
    return v;
}

/* integral of cp dTz (per 1000 K) */
static double poly_h(const double *c, int n, double tz)
{
    double v = 0.0;
    for (int i = n - 1; i >= 0; --i) {
        v = v * tz + c[i] / (double)(i + 1);
    }
    return v * tz;
}

/* integral of cp / Tz dTz, without the c0 ln(Tz) term */
static double poly_phi(const double *c, int n, double tz)
{
    double v = 0.0;
    for (int i = n - 1; i >= 1; --i) {
        v = v * tz + c[i] / (double)i;
    }
    return v * tz;
}

static double fb(double far)
{
    return far / (1.0 + far);
}

/* Raw (kJ, per 1000 K) functions with linear cp continuation outside [TZ_MIN,TZ_MAX]. */
static double cp_raw(const double *c, int n, double tz)
{
    if (tz > TZ_MAX) {
        double d = (poly_cp(c, n, TZ_MAX) - poly_cp(c, n, TZ_MAX - 1e-3)) / 1e-3;
        return poly_cp(c, n, TZ_MAX) + d * (tz - TZ_MAX);
    }
    if (tz < TZ_MIN) {
        return poly_cp(c, n, TZ_MIN);
    }
    return poly_cp(c, n, tz);
}

static double h_raw(const double *c, int n, double tz)
{
    if (tz > TZ_MAX) {
        double c0 = poly_cp(c, n, TZ_MAX);
        double d = (c0 - poly_cp(c, n, TZ_MAX - 1e-3)) / 1e-3;
        double x = tz - TZ_MAX;
        return poly_h(c, n, TZ_MAX) + c0 * x + 0.5 * d * x * x;
    }
    if (tz < TZ_MIN) {
        return poly_h(c, n, TZ_MIN) + poly_cp(c, n, TZ_MIN) * (tz - TZ_MIN);
    }
    return poly_h(c, n, tz);
}

static double phi_raw(const double *c, int n, double tz)
{
    if (tz > TZ_MAX) {
        double c0 = poly_cp(c, n, TZ_MAX);
        double d = (c0 - poly_cp(c, n, TZ_MAX - 1e-3)) / 1e-3;
        /* int (c0 + d (t - T)) / t dt = (c0 - d T) ln(t/T) + d (t - T) */
        return c[0] * log(TZ_MAX) + poly_phi(c, n, TZ_MAX) + (c0 - d * TZ_MAX) * log(tz / TZ_MAX) +
               d * (tz - TZ_MAX);
    }
    if (tz < TZ_MIN) {
        return c[0] * log(TZ_MIN) + poly_phi(c, n, TZ_MIN) +
               poly_cp(c, n, TZ_MIN) * log(tz / TZ_MIN);
    }
    return c[0] * log(tz) + poly_phi(c, n, tz);
}

double mdl_gas_cp(double t_k, double far)
{
    double tz = t_k / 1000.0;
    return 1000.0 * (cp_raw(k_a, 9, tz) + fb(far) * cp_raw(k_b, 8, tz));
}

double mdl_gas_h(double t_k, double far)
{
    static const double tz_ref = MDL_GAS_T_REF_K / 1000.0;
    double tz = t_k / 1000.0;
    double ha = h_raw(k_a, 9, tz) - h_raw(k_a, 9, tz_ref);
    double hb = h_raw(k_b, 8, tz) - h_raw(k_b, 8, tz_ref);
    return 1.0e6 * (ha + fb(far) * hb);
}

double mdl_gas_phi(double t_k, double far)
{
    double tz = t_k / 1000.0;
    return 1000.0 * (phi_raw(k_a, 9, tz) + fb(far) * phi_raw(k_b, 8, tz));
}

double mdl_gas_r(double far)
{
    /* kerosene C H_1.917: molar gain (y/4)/(12.011+1.008y) kmol per kg fuel */
    const double mw_air = 28.9647;
    const double gain = (1.917 / 4.0) / (12.011 + 1.008 * 1.917);
    double f = far > 0.0 ? far : 0.0;
    double mw = (1.0 + f) / (1.0 / mw_air + f * gain);
    return 8314.462618 / mw;
}

double mdl_gas_gamma(double t_k, double far)
{
    double cp = mdl_gas_cp(t_k, far);
    return cp / (cp - mdl_gas_r(far));
}

double mdl_gas_s(double t_k, double p_pa, double far)
{
    return mdl_gas_phi(t_k, far) - mdl_gas_r(far) * log(p_pa / MDL_GAS_P_REF_PA);
}

double mdl_gas_t_from_h(double h_jpkg, double far, double t_guess_k)
{
    double t = (t_guess_k > 50.0 && t_guess_k < 5000.0) ? t_guess_k : 1000.0;
    for (int i = 0; i < 30; ++i) {
        double dt = (mdl_gas_h(t, far) - h_jpkg) / mdl_gas_cp(t, far);
        if (dt > 500.0) {
            dt = 500.0;
        } else if (dt < -500.0) {
            dt = -500.0;
        }
        t -= dt;
        if (t < 30.0) {
            t = 30.0;
        }
        if (fabs(dt) < 1e-12 * t) {
            break;
        }
    }
    return t;
}

double mdl_gas_t_from_phi(double phi_jpkgk, double far, double t_guess_k)
{
    double t = (t_guess_k > 50.0 && t_guess_k < 5000.0) ? t_guess_k : 1000.0;
    for (int i = 0; i < 30; ++i) {
        double d = (mdl_gas_phi(t, far) - phi_jpkgk) / (mdl_gas_cp(t, far) / t);
        double lim = 0.5 * t;
        if (d > lim) {
            d = lim;
        } else if (d < -lim) {
            d = -lim;
        }
        t -= d;
        if (fabs(d) < 1e-12 * t) {
            break;
        }
    }
    return t;
}

double mdl_gas_t_isentropic(double t1_k, double pr, double far)
{
    double phi2 = mdl_gas_phi(t1_k, far) + mdl_gas_r(far) * log(pr);
    double g = mdl_gas_gamma(t1_k, far);
    double guess = t1_k * pow(pr, (g - 1.0) / g);
    return mdl_gas_t_from_phi(phi2, far, guess);
}

double mdl_gas_fuel_of(double w_kgps, double far)
{
    return w_kgps * far / (1.0 + far);
}

double mdl_gas_far_of(double w_kgps, double wfuel_kgps)
{
    double air = w_kgps - wfuel_kgps;
    return air > 1e-12 ? wfuel_kgps / air : 0.0;
}
