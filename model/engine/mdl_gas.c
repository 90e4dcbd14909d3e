/* Gas properties: Walsh & Fletcher polynomial set (see mdl_gas.h for the source). */
#include "mdl_gas.h"

#include <math.h>

/* Walsh & Fletcher eq. F3.23, dry air, cp in kJ/(kg K) as polynomial in T/1000. */
#define A0 0.992313
#define A1 0.236688
#define A2 (-1.852148)
#define A3 6.083152
#define A4 (-8.893933)
#define A5 7.097112
#define A6 (-3.234725)
#define A7 0.794571
#define A8 (-0.081873)
/* Walsh & Fletcher eq. F3.24, kerosene combustion products correction. */
#define B0 (-0.718874)
#define B1 8.747481
#define B2 (-15.863157)
#define B3 17.254096
#define B4 (-10.233795)
#define B5 3.081778
#define B6 (-0.361112)
#define B7 (-0.003919)

#define TZ_MIN 0.15
#define TZ_MAX 2.2
#define TZ_REF (MDL_GAS_T_REF_K / 1000.0)

/* cp, its integral (h, from 0) and int cp/Tz (phi without the c0 ln term), Horner */
static inline double cpa(double z)
{
    return A0 + z * (A1 + z * (A2 + z * (A3 + z * (A4 + z * (A5 + z * (A6 + z * (A7 + z * A8)))))));
}
static inline double cpb(double z)
{
    return B0 + z * (B1 + z * (B2 + z * (B3 + z * (B4 + z * (B5 + z * (B6 + z * B7))))));
}
static inline double ha(double z)
{
    return z *
           (A0 + z * (A1 / 2 +
                      z * (A2 / 3 +
                           z * (A3 / 4 +
                                z * (A4 / 5 +
                                     z * (A5 / 6 + z * (A6 / 7 + z * (A7 / 8 + z * (A8 / 9)))))))));
}
static inline double hb(double z)
{
    return z *
           (B0 +
            z * (B1 / 2 +
                 z * (B2 / 3 +
                      z * (B3 / 4 + z * (B4 / 5 + z * (B5 / 6 + z * (B6 / 7 + z * (B7 / 8))))))));
}
static inline double pa(double z)
{
    return z *
           (A1 +
            z * (A2 / 2 +
                 z * (A3 / 3 +
                      z * (A4 / 4 + z * (A5 / 5 + z * (A6 / 6 + z * (A7 / 7 + z * (A8 / 8))))))));
}
static inline double pb(double z)
{
    return z *
           (B1 + z * (B2 / 2 +
                      z * (B3 / 3 + z * (B4 / 4 + z * (B5 / 5 + z * (B6 / 6 + z * (B7 / 7)))))));
}

static inline double fb(double far)
{
    return far / (1.0 + far);
}

/* slope of cp at TZ_MAX, for the linear continuation above the fit range */
static double dcp_at_max(double f)
{
    const double d = 1e-3;
    return ((cpa(TZ_MAX) - cpa(TZ_MAX - d)) + f * (cpb(TZ_MAX) - cpb(TZ_MAX - d))) / d;
}

/* mixture functions (kJ, per 1000 K), f = burnt-fuel mass fraction */
static inline double cp_mix(double z, double f)
{
    if (z > TZ_MAX) {
        return cpa(TZ_MAX) + f * cpb(TZ_MAX) + dcp_at_max(f) * (z - TZ_MAX);
    }
    if (z < TZ_MIN) {
        z = TZ_MIN;
    }
    return cpa(z) + f * cpb(z);
}

static inline double h_mix(double z, double f)
{
    if (z > TZ_MAX) {
        double x = z - TZ_MAX;
        return ha(TZ_MAX) + f * hb(TZ_MAX) + (cpa(TZ_MAX) + f * cpb(TZ_MAX)) * x +
               0.5 * dcp_at_max(f) * x * x;
    }
    if (z < TZ_MIN) {
        return ha(TZ_MIN) + f * hb(TZ_MIN) + (cpa(TZ_MIN) + f * cpb(TZ_MIN)) * (z - TZ_MIN);
    }
    return ha(z) + f * hb(z);
}

static inline double phi_mix(double z, double f)
{
    if (z > TZ_MAX) {
        double c0 = cpa(TZ_MAX) + f * cpb(TZ_MAX), d = dcp_at_max(f);
        /* int (c0 + d (t - T)) / t dt = (c0 - d T) ln(t/T) + d (t - T) */
        return (A0 + f * B0) * log(TZ_MAX) + pa(TZ_MAX) + f * pb(TZ_MAX) +
               (c0 - d * TZ_MAX) * log(z / TZ_MAX) + d * (z - TZ_MAX);
    }
    if (z < TZ_MIN) {
        return (A0 + f * B0) * log(TZ_MIN) + pa(TZ_MIN) + f * pb(TZ_MIN) +
               (cpa(TZ_MIN) + f * cpb(TZ_MIN)) * log(z / TZ_MIN);
    }
    return (A0 + f * B0) * log(z) + pa(z) + f * pb(z);
}

double mdl_gas_cp(double t_k, double far)
{
    return 1000.0 * cp_mix(t_k / 1000.0, fb(far));
}

double mdl_gas_h(double t_k, double far)
{
    double f = fb(far), z = t_k / 1000.0;
    if (f == 0.0 && z >= TZ_MIN && z <= TZ_MAX) {
        return 1.0e6 * (ha(z) - ha(TZ_REF)); /* air */
    }
    return 1.0e6 * (h_mix(z, f) - (ha(TZ_REF) + f * hb(TZ_REF)));
}

double mdl_gas_phi(double t_k, double far)
{
    return 1000.0 * phi_mix(t_k / 1000.0, fb(far));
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

/*
 * The inversions are Newton iterations; they stop once the correction is below
 * NEWTON_STOP relative.  The error after a Newton step is about K dz^2 with
 * K = f''/(2 f'): for h(T) K = (dcp/dz)/(2 cp) < 0.3, for phi(T) K ~ 1/(2 z), z = T/1000 K,
 * so the answer after the stopping step is accurate to < 1e-12 relative (an
 * iteration fewer than iterating until the correction itself is 1e-12).
 */
#define NEWTON_STOP 1e-6

double mdl_gas_t_from_h(double h_jpkg, double far, double t_guess_k)
{
    double f = fb(far);
    double target = h_jpkg * 1e-6 + ha(TZ_REF) + f * hb(TZ_REF);
    double z = (t_guess_k > 50.0 && t_guess_k < 5000.0) ? t_guess_k / 1000.0 : 1.0;
    for (int i = 0; i < 30; ++i) {
        /* air (half the calls): the dry-air polynomials only */
        double dz = f == 0.0 && z >= TZ_MIN && z <= TZ_MAX ? (ha(z) - target) / cpa(z)
                                                           : (h_mix(z, f) - target) / cp_mix(z, f);
        if (dz > 0.5) {
            dz = 0.5;
        } else if (dz < -0.5) {
            dz = -0.5;
        }
        z -= dz;
        if (z < 0.03) {
            z = 0.03;
        }
        if (fabs(dz) < NEWTON_STOP * z) {
            break;
        }
    }
    return 1000.0 * z;
}

static double t_from_phi_z(double target, double f, double z)
{
    for (int i = 0; i < 30; ++i) {
        double d = (phi_mix(z, f) - target) * z / cp_mix(z, f);
        double lim = 0.5 * z;
        if (d > lim) {
            d = lim;
        } else if (d < -lim) {
            d = -lim;
        }
        z -= d;
        if (fabs(d) < NEWTON_STOP * z) {
            break;
        }
    }
    return 1000.0 * z;
}

double mdl_gas_t_from_phi(double phi_jpkgk, double far, double t_guess_k)
{
    double z = (t_guess_k > 50.0 && t_guess_k < 5000.0) ? t_guess_k / 1000.0 : 1.0;
    return t_from_phi_z(phi_jpkgk * 1e-3, fb(far), z);
}

double mdl_gas_t_isentropic(double t1_k, double pr, double far)
{
    double f = fb(far);
    double z1 = t1_k / 1000.0;
    double r_k = mdl_gas_r(far) * 1e-3, lnpr = log(pr);
    double target = phi_mix(z1, f) + r_k * lnpr;
    /* first guess: one Newton step in ln T from T1 (constant cp at T1):
     * T2 = T1 pr^(R/cp), the familiar T1 pr^((g-1)/g) */
    double z = z1 * exp(r_k * lnpr / cp_mix(z1, f));
    if (!(z > 0.05 && z < 5.0)) {
        z = 1.0;
    }
    return t_from_phi_z(target, f, z);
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
