// Eddy dissipation rate (EDR): the turbulence intensity ICAO and the WMO report, estimated from a
// measured wind or accelerometer record. The relation of EDR to a turbulence spec's sigma_w and
// L_w (sigma_from_edr_ftps, edr_from_sigma) is turbulence.hpp's, derived below.
//
// Convention (docs/turbulence.md derives it): EDR = eps^(1/3) in m^(2/3) s^-1 (SI, as reported),
// eps the dissipation rate of turbulent kinetic energy per unit mass, m^2 s^-3. Kolmogorov's
// inertial range with the 3-D spectrum E(k) = C_K eps^(2/3) k^(-5/3), C_K = 1.5, gives the
// one-sided transverse (vertical) 1-D spectrum of the along-track wavenumber Omega [rad/m]
// clang-format off
//   Phi_w(Omega) = C_T eps^(2/3) Omega^(-5/3),   C_T = (4/3)(18/55) C_K = 0.654545...
// The von Karman spectrum (turbulence.hpp) tends to sigma^2 (8/3) / (pi a^(5/3)) L^(-2/3) Omega^(-5/3)
// for Omega >> 1/(a L); equating the two:
//   sigma_w^2 = K eps^(2/3) L^(2/3),   K = (3 pi / 8) a^(5/3) C_T = 1.2544   (SI: m/s, m)
// clang-format on
// Dryden has no -5/3 range (its spectrum falls as Omega^-2); `dryden:edr=` uses the same relation,
// i.e. the Dryden field with the sigma_w and L_w of the von Karman field of that EDR (the
// standards' pairing of the two forms). Stated, not derived.
//
// Estimation (per window of n = round(T / h) samples, consecutive, not overlapping):
//   1. the one-sided Hann periodogram P_j of the window (welch_psd with one segment), j = 1 ..;
//   2. for an accelerometer record, P_j / |H(exp(j w_j h), d)|^2 (the discrete model's response at
//      the station, frequency_response.hpp): the sampled wind's spectrum (the discrete model is a
//      linear filter of the wind samples, so this division is exact for a modelled record; the
//      idea of Cornman, Morse & Cunning, "Real-time estimation of atmospheric turbulence severity
//      from in-situ aircraft measurements", J. Aircraft 32(1), 1995);
//   3. over the inertial-range band, wavelengths from max_wavelength_m (200 m: within 1 % of the
//      -5/3 asymptote for L_w >= 300 m) down to min_wavelength_m (20 m), capped at 0.8 of the
//      Nyquist frequency and at a filter's corner, with f = V / lambda (Taylor's frozen field, V
//      the true airspeed), the model of the sampled wind spectrum with eps^(2/3) = 1 is
//        m(f) = C_T (2 pi / V)^(-2/3) f^(-5/3) A(f)
//      with A the record's sampling (sampling.hpp; f_s = 1/h, G the optional filter):
//        point:         A(f) = sum_{m in Z} |G(f + m f_s)|^2 |1 + m f_s / f|^(-5/3)
//                       (the -5/3 law folded by sampling f_s, summed exactly)
//        anti-aliased:  A(f) = |G(f)|^2          (the spectrum cut at the Nyquist frequency)
//      For an accelerometer record the model is |H|^2 m(f): the recorded loads are the discrete
//      model's response to the wind samples, which carry the record's sampling. The default is
//      anti-aliased: flight data recorders and research-aircraft products filter before they
//      sample (docs/turbulence.md); a point model fitted to an anti-aliased record reads low
//      (and the reverse high) by the folded power in the band: 6-8 % at h = 0.02 s.
//   4. maximum likelihood under the periodogram's exponential law (Whittle):
//        eps^(2/3) = mean_j (P_j / m(f_j)),   EDR = sqrt(eps^(2/3));
//      with noise_floor, the two-parameter Whittle fit of P_j ~ eps^(2/3) m(f_j) + N (N >= 0, white
//      noise of the record) by Fisher scoring: removes a sensor-noise bias at some cost in scatter.
// Accuracy (measured on synthetic von Karman records, docs/turbulence.md's table): bias and
// scatter per window length, tested in tests/analysis/edr_test.cpp.
//
// ICAO category of a value (Annex 3, Amendment 79 thresholds): nil < 0.10 <= light < 0.20 <=
// moderate < 0.45 <= severe, m^(2/3) s^-1.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "gustload/base/sampling.hpp"
#include "gustload/model/triangle_hold.hpp"
#include "gustload/wind/turbulence.hpp"

namespace gustload {

enum class IcaoTurbulence { nil, light, moderate, severe };
/// InputError for a NaN, infinite or negative EDR (any finite EDR >= 0.45 is severe).
IcaoTurbulence icao_category(double edr_m23_per_s);
std::string icao_category_name(IcaoTurbulence category);  ///< "nil", "light", ...

struct EdrOptions {
  double window_s = 10;           ///< T, checked against Quantity::edr_window
  double max_wavelength_m = 200;  ///< the band's longest wavelength
  double min_wavelength_m = 20;   ///< the band's shortest (capped at 0.8 Nyquist)
  /// Fit a white noise floor N of the record along with eps^(2/3): P_j ~ eps^(2/3) m(f_j) + N
  /// (the record's own unit: for an accelerometer the noise is white in g, not in wind).
  bool noise_floor = false;
  /// How the record was sampled (default anti-aliased, no filter). InputError from the estimate
  /// for an anti-aliased record whose filter corner is not below the Nyquist frequency.
  Sampling sampling;
};

struct EdrWindow {
  double t_start_s = 0;  ///< time of the window's first sample
  double t_end_s = 0;    ///< time of its last sample
  double edr_m23_per_s = 0;
};

struct EdrEstimate {
  std::string method;  ///< "wind" or "acceleration"
  std::vector<EdrWindow> windows;
  double median_edr_m23_per_s = 0;
  double peak_edr_m23_per_s = 0;
  double mean_edr_m23_per_s = 0;
  IcaoTurbulence peak_category = IcaoTurbulence::nil;
  double window_s = 0;  ///< n h
  std::size_t window_samples = 0;
  double band_low_hz = 0, band_high_hz = 0;  ///< the fitted band
  std::size_t ordinates = 0;                 ///< periodogram ordinates per window in the band
  bool noise_floor = false;                  ///< fitted with a noise floor
  std::string sampling;                      ///< the sampling model fitted (Sampling::text)
};

/// From a vertical-wind record w_g [ft/s] at t_k = t0 + k h flown at true airspeed V [ft/s].
/// InputError for a record shorter than one window, a band with fewer than 8 ordinates, a sample
/// outside the gust velocity range (Quantity::gust_velocity) or a start time t0 out of range.
EdrEstimate edr_from_wind(std::span<const double> wg_ftps, double dt_s, double t0_s,
                          double true_airspeed_ftps, const EdrOptions& options = {});

/// From an accelerometer record dn [g] at station d [ft]: the wind spectrum is the load spectrum
/// over |H(exp(j w h), d)|^2 of the model (discretized at the record's h). Samples are checked as
/// load increments (Quantity::acceleration).
EdrEstimate edr_from_acceleration(std::span<const double> dn_g, double dt_s, double t0_s,
                                  double true_airspeed_ftps, const DiscreteModel& model,
                                  double station_ft, const EdrOptions& options = {});

}  // namespace gustload
