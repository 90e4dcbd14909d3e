/*
 * mdl_gas: thermodynamic properties of dry air and kerosene combustion
 * products as functions of temperature and fuel-air ratio (FAR).
 *
 * Correlation: P. P. Walsh and P. Fletcher, "Gas Turbine Performance", 2nd ed.,
 * Blackwell 2004, eqs. F3.23 (dry air, coefficients A0..A8) and F3.24 (kerosene
 * products correction, B0..B7):
 *     cp(T, FAR) = A(Tz) + FAR / (1 + FAR) * B(Tz),   Tz = T / 1000 K,  kJ/(kg K)
 * valid 200..2000 K (used with linear continuation of cp above 2200 K).
 * Enthalpy and the entropy function are the exact integrals of that cp,
 * referenced to 298.15 K (so the fuel heating value closes the burner energy
 * balance).  Gas constant: from the molar mass of the products of C H(1.917)
 * (kerosene) burnt in air (own derivation): each kg of fuel adds
 * (y/4)/(12.011 + 1.008 y) kmol of gas.
 */
#ifndef MDL_GAS_H
#define MDL_GAS_H

#define MDL_GAS_T_REF_K           298.15
#define MDL_GAS_P_REF_PA          101325.0
/* Lower heating value of kerosene (Jet A-1), Walsh & Fletcher table 3.x: 43.124 MJ/kg. */
#define MDL_GAS_LHV_KEROSENE_JPKG 43.124e6
#define MDL_GAS_FAR_STOICH        0.0676

double mdl_gas_cp(double t_k, double far);  /* J/(kg K) */
double mdl_gas_h(double t_k, double far);   /* J/kg, zero at 298.15 K */
double mdl_gas_phi(double t_k, double far); /* entropy function int cp/T dT, J/(kg K) */
double mdl_gas_r(double far);               /* J/(kg K) */
double mdl_gas_gamma(double t_k, double far);
/* entropy s = phi(T) - R ln(P / P_ref), J/(kg K) */
double mdl_gas_s(double t_k, double p_pa, double far);
/* Inverse functions (Newton on T, to 1e-12 relative). */
double mdl_gas_t_from_h(double h_jpkg, double far, double t_guess_k);
double mdl_gas_t_from_phi(double phi_jpkgk, double far, double t_guess_k);
/* Temperature after an isentropic pressure change by pr (>1 compression). */
double mdl_gas_t_isentropic(double t1_k, double pr, double far);
/* Mixing helper: fuel mass in a gas stream of w kg/s and fuel-air ratio far. */
double mdl_gas_fuel_of(double w_kgps, double far);
/* FAR of a stream of w kg/s holding wfuel kg/s of burnt fuel. */
double mdl_gas_far_of(double w_kgps, double wfuel_kgps);

#endif
