// Certification gust loads of CS-25.341 / 14 CFR 25.341 for the rigid pitch-plunge models of the
// paper (models 1-4) at any fuselage station: the tuned discrete 1-cosine gust (25.341(a)) and
// the continuous-turbulence A-bar and N0 (25.341(b)). Sources and what could not be sourced:
// docs/gust-loads.md.
//
// clang-format off
// Discrete gust, 25.341(a)(2)-(6) (CS-25 Amendment 12, ED Decision 2012/008/R; FAR 25 Amdt 25-86):
//   U(s)   = (U_ds/2)(1 - cos(pi s/H)),  0 <= s <= 2H,  s [ft] along the flight path, H [ft] in 30..350
//   U_ds   = U_ref F_g (H/350)^(1/6)                                              [ft/s EAS]
//   U_ref  = 56.0 ft/s EAS at sea level, linear to 44.0 at 15,000 ft, linear to 20.86 at 60,000 ft
//            (halved at V_D)
//   F_g    = 0.5 (F_gz + F_gm) at sea level, linear to 1 at Z_mo;  F_gz = 1 - Z_mo/250,000 ft,
//            F_gm = sqrt(R2 tan(pi R1/4)),  R1 = MLW/MTOW,  R2 = MZFW/MTOW
//   The gust is flown at the condition's true airspeed V, so t = s/V, and its velocity in true
//   airspeed is U_tas = U_eas / sqrt(sigma), sigma = rho/rho_0 (rho_0 = 1976 sea level).
//
// Exact response (no time step): H(s) = E s + D + sum_i r_i/(s - p_i) (partial fractions over the
// distinct poles p_i of the model, r_i = N(p_i)/prod_{j!=i}(p_i - p_j)); with u(t) = (U/2)(1 -
// cos w t), w = pi V/H, T = 2H/V, each pole state x_i' = p_i x_i + u is, for 0 <= t <= T,
//   x_i(t) = (U/2) [ (e^{p t} - 1)/p - (w sin w t + p (e^{p t} - cos w t)) / (w^2 + p^2) ]
// and x_i(t) = x_i(T) e^{p_i (t - T)} after the gust (free response), so that
//   dn(t) = E u'(t) + D u(t) + Re sum_i r_i x_i(t)                                 [g]
// Extremes: the roots of dn'(t) = E u'' + D u' + sum r_i (p_i x_i + u), bracketed on a grid finer
// than every time scale (T, 1/|p|, the oscillation period) and refined by bisection; the free
// response is followed until sum |r_i x_i(T)| e^{Re p_i (t - T)} < 1e-9 of the peak, a bound no
// later value can exceed. Accuracy: the peak is exact to ~1e-12 relative (tested against an
// independent high-resolution state-space integration, tests/analysis/gust_loads_test.cpp).
//
// Pratt-Walker check (the pre-1996 FAR 25.341 formula a loads engineer compares against): each row
// also carries K_g rho V a U_ds / (2 W/S) for its own U_ds, and the result the formula at the
// H = 12.5 cbar of Pratt's fit (plunge only, unsteady lift: model 5 --dof plunge reproduces it).
//
// Continuous turbulence, 25.341(b)(1)-(3) (14 CFR 25.341(b) as amended by Amdt 25-141, 2014;
// CS-25.341(b)):
//   A-bar = sqrt( int_0^w_c |H(j w)|^2 Phi(w) dw )                                [g per ft/s TAS]
//   N0    = (1/2 pi) sqrt( int_0^w_c w^2 |H|^2 Phi dw / int_0^w_c |H|^2 Phi dw )  [Hz]
//   Phi(w) = (1/V) Phi(Omega = w/V),  Phi(Omega) = (L/pi)(1 + (8/3)(a L Omega)^2)/(1 + (a L Omega)^2)^(11/6)
//   (von Karman, unit variance, L = 2500 ft; turbulence.hpp's spatial_psd with a = 1.33898, which
//   the standard prints rounded to 1.339), U_sigma = U_sigma_ref F_g with
//   U_sigma_ref = 90 ft/s TAS at sea level, linear to 79 at 24,000 ft, constant to 60,000 ft
//   (halved at V_D); design dn = A-bar U_sigma.
//   The integrals are adaptive Gauss-Kronrod (7/15) in log frequency to 1e-9 relative (claimed:
//   1e-6), the tail to infinity by the substitution x = w^(-2/3), in which it is smooth.
//   Convergence: every model has direct feedthrough (|H| -> const), so N0 diverges without a
//   cut-off w_c (as w_c^(2/3)), and A-bar converges only slowly (its square misses c^2 int_wc^inf
//   Phi ~ w_c^(-2/3)); an improper model (|H| ~ w: model 3, model 2 off the c.g.) makes A-bar
//   itself diverge (as w_c^(2/3)). Without a cut-off such a request is refused.
// clang-format on
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"

namespace gustload {

/// The design speed the gust velocities apply at: V_C (the reference values) or V_D (half).
enum class DesignSpeed { vc, vd };
/// "vc" / "vd"; InputError for anything else.
DesignSpeed parse_design_speed(const std::string& text);
const char* design_speed_name(DesignSpeed speed);

/// The exact response of H to one 1-cosine gust of amplitude U [ft/s] and gradient H_ft, flown at
/// V [ft/s]: extremes over all t >= 0, free response included.
struct GustResponse {
  double dn_max_g = 0, t_max_s = 0;  ///< most positive dn and its time (t = 0 at gust entry)
  double dn_min_g = 0, t_min_s = 0;  ///< most negative dn and its time
  double peak_abs_g() const { return dn_max_g > -dn_min_g ? dn_max_g : -dn_min_g; }
  double t_peak_s() const { return dn_max_g > -dn_min_g ? t_max_s : t_min_s; }
};

/// What both certification commands need from the condition: speed, density ratio, altitude and
/// F_g (given, or from the aircraft's certification data, or none).
struct CertificationCondition {
  FlightPoint point;
  double altitude_ft = 0;
  double density_ratio = 0;  ///< sigma = rho / rho_0
  DesignSpeed speed = DesignSpeed::vc;
  std::optional<double> fg;  ///< F_g, or none when neither given nor computable
  std::string fg_source;     ///< "given", "aircraft file (...)" or "none"
};

struct TunedGustRequest {
  std::string condition;                    ///< "" for the first
  std::vector<ModelSpec> models;            ///< at least one
  std::vector<std::string> stations{"cg"};  ///< names or distances in ft
  DesignSpeed speed = DesignSpeed::vc;
  std::optional<double> fg;  ///< F_g; none: from the aircraft's certification data
  double h_min_ft = 30;      ///< gradient range searched (Quantity::gust_gradient)
  double h_max_ft = 350;
};

struct TunedGustRow {
  ModelSpec spec;
  double station_ft = 0;
  std::string station_name;
  double critical_h_ft = 0;  ///< the H of the largest peak |dn| (found to < 0.01 ft)
  double u_ds_tas_ftps = 0;  ///< design gust velocity at critical H, true airspeed
  GustResponse response;     ///< at the critical H, for a positive (down) gust
  /// The Pratt-Walker load K_g rho V a U_ds / (2 W/S) for the same design gust U_ds [g].
  double pratt_walker_dn_g = 0;
};
/// The classical formula for the gust it was fitted to: K_g = 0.88 mu/(5.3 + mu) (NACA TR 1206;
/// mu of Eq. 10), H = 12.5 cbar, dn = K_g rho V a U_ds(H) / (2 W/S).
struct PrattWalkerLoad {
  double mu = 0;
  double k_g = 0;
  double h_ft = 0;           ///< 12.5 cbar
  double u_ds_tas_ftps = 0;  ///< U_ds at that H
  double dn_g = 0;
};
struct TunedGustCurve {
  ModelSpec spec;
  double station_ft = 0;
  std::vector<double> h_ft;        ///< the scan (every 2 ft by default), ft
  std::vector<double> peak_abs_g;  ///< peak |dn| over time at each H, g
};
struct TunedGustResult {
  CertificationCondition condition;
  double u_ref_eas_ftps = 0;
  double fg = 0;
  std::vector<TunedGustRow> rows;      ///< spec-major, then station
  std::vector<TunedGustCurve> curves;  ///< same order
  PrattWalkerLoad pratt_walker;
  std::vector<std::string> notes;
};
/// InputError without F_g (neither given nor in the aircraft file), for a bad H range or any
/// input outside its quantity's range.
TunedGustResult tuned_gust(const Aircraft& aircraft, const TunedGustRequest& request);

// ---- continuous turbulence ----

struct TurbulenceLoadsRequest {
  std::string condition;
  std::vector<ModelSpec> models;
  std::vector<std::string> stations{"cg"};
  DesignSpeed speed = DesignSpeed::vc;
  std::optional<double> fg;
  double scale_ft = 2500;  ///< L (Quantity::turbulence_scale)
  /// Cut-off f_c [Hz] (Quantity::frequency); none: to infinity (only where A-bar converges).
  std::optional<double> max_frequency_hz = 25.0;
  /// Time step h [s]: integrate the triangle-hold model's H(e^{j w h}) against the sampled
  /// input's (aliased) spectrum up to min(cut-off, Nyquist pi/h) instead of the continuous
  /// H(j w) against Phi: the rms a simulation at h gives per unit sigma_w.
  std::optional<double> dt_s;
};
struct TurbulenceLoadsRow {
  ModelSpec spec;
  double station_ft = 0;
  std::string station_name;
  double a_bar_g_per_ftps = 0;
  std::optional<double> n0_hz;
  std::optional<double> u_sigma_tas_ftps;
  std::optional<double> design_dn_g;
  std::optional<double> a_bar_at_twice_cutoff_g_per_ftps;  ///< convergence of A-bar
  /// With dt_s: the rate at which the sampled load sequence up-crosses its mean, Hz, exact for a
  /// Gaussian sequence: arccos(rho_1) / (2 pi h), rho_1 = 1 - (h^2/2) m2_h / m0, m2_h =
  /// int (2/h)^2 sin^2(w h/2) |H|^2 S dw (the variance of (dn_k+1 - dn_k)/h). What a count over
  /// the samples sees (exceedance.hpp); below N0, whose w^2 weighs the band near the Nyquist
  /// frequency, where samples miss crossings between them, more.
  std::optional<double> sampled_n0_hz;
  /// |H(j w)|^2 ~ w^p as w -> inf: p = 2 improper, 0 direct feedthrough, <= -2 strictly proper;
  /// -10 for the discrete model (dt_s given), integrated only up to the Nyquist frequency.
  int high_frequency_power = 0;
};
struct TurbulenceLoadsResult {
  CertificationCondition condition;
  double scale_ft = 0;
  std::optional<double> max_frequency_hz;  ///< the cut-off used (min with Nyquist for --dt)
  std::optional<double> dt_s;
  /// CS-25.341(b)(3)'s U_sigma_ref at the condition's altitude and speed (given with or without
  /// F_g: it does not depend on it; optional only for compatibility, always set).
  std::optional<double> u_sigma_ref_tas_ftps;
  std::vector<TurbulenceLoadsRow> rows;
  std::vector<std::string> notes;
};
/// InputError for a divergent integral without a cut-off (explaining why), or inputs out of range.
TurbulenceLoadsResult turbulence_loads(const Aircraft& aircraft,
                                       const TurbulenceLoadsRequest& request);

/// |H(j w)|^2 Phi(w) of one row on a log grid (for plots): where A-bar comes from.
struct TurbulenceIntegrand {
  std::vector<double> omega_rad_per_s;
  std::vector<double> value;  ///< |H|^2 Phi, g^2/(ft/s)^2 per rad/s
};
TurbulenceIntegrand turbulence_integrand(const Aircraft& aircraft, const std::string& condition,
                                         const ModelSpec& spec, double station_ft, double scale_ft,
                                         double max_frequency_hz, int points = 400);

}  // namespace gustload
