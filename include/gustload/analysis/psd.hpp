// Power spectral densities of winds and loads: the Welch estimate (wind/turbulence.hpp's
// welch_psd: window, segment, overlap, detrending) of a record, of every series of a study, and of
// measured channels, with the model spectra a turbulence input predicts (docs/spectra.md):
//
//   wind        continuous  Phi(f) = 2 pi Phi_w(omega = 2 pi f)              [(ft/s)^2/Hz]
//               sampled     S_h(f) = 2 h sum_k R(k h V) cos(2 pi f k h)       (the aliased Phi)
//   load at d   continuous  |H(j 2 pi f, d)|^2 Phi(f)                           [g^2/Hz]
//               sampled     |H(exp(j 2 pi f h), d)|^2 S_h(f)
//
// The simulated loads are the discrete model (the triangle hold, Eq. 17) driven by the sampled
// wind w(k h), a stationary sequence of spectrum S_h: their spectrum is exactly the sampled line,
// which the Welch estimate converges to (the continuous one differs near Nyquist, where the
// sampled wind holds the aliased power and the discrete response departs from H(j w)).
// One-sided densities; in rad/s (frequency_in, density_in) omega = 2 pi f and the density per
// rad/s is the one per Hz divided by 2 pi, so that both integrate to the same variance.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gustload/engine/study.hpp"
#include "gustload/wind/turbulence.hpp"

namespace gustload {

enum class FrequencyUnit { hz, rad_per_s };
/// "Hz" or "rad/s"; parse_frequency_unit takes those (any case) and "rad_per_s".
std::string frequency_unit_name(FrequencyUnit unit);
FrequencyUnit parse_frequency_unit(const std::string& name);
/// f [Hz] in the unit (omega = 2 pi f for rad/s).
double frequency_in(FrequencyUnit unit, double f_hz);
/// A one-sided density per Hz in the unit (per rad/s: divided by 2 pi).
double density_in(FrequencyUnit unit, double per_hz);

/// The Welch settings, as the user gives them.
struct PsdOptions {
  /// Segment length, s (Quantity::psd_segment); 0 with segment_samples 0: automatic, the largest
  /// power of two of samples not over an eighth of the record (at least 8), about 15 segments at
  /// 50 % overlap.
  double segment_s = 0;
  std::size_t segment_samples = 0;  ///< N given in samples (wins over segment_s)
  double overlap_percent = 50;      ///< Quantity::psd_overlap, [0, 99] %
  WelchWindow window = WelchWindow::hann;
  Detrend detrend = Detrend::mean;
  FrequencyUnit frequency_unit = FrequencyUnit::hz;  ///< of the outputs (the library keeps Hz)
};

/// The WelchOptions of options for a record of n samples at h. InputError naming the option
/// (segment_s, segment_samples, overlap_percent) for a segment shorter than 8 samples or longer
/// than the record, or an overlap outside its range.
WelchOptions welch_options(const PsdOptions& options, std::size_t n, double dt_s);

/// welch_psd of x at h with these options (InputError as welch_options and welch_psd).
PsdEstimate psd(std::span<const double> x, double dt_s, const PsdOptions& options);

/// Indices into ascending frequencies f (all > 0) of about per_decade log-spaced ones, each at
/// most once, the first and the last included: the rows a table or a chart shows of a PSD.
std::vector<std::size_t> log_spaced_indices(const std::vector<double>& f_hz, double per_decade);

enum class PsdSeriesKind { wind, load, measured };
/// "wind", "load", "measured".
std::string psd_series_kind_name(PsdSeriesKind kind);

struct PsdSeries {
  PsdSeriesKind kind = PsdSeriesKind::wind;
  std::optional<ModelSpec> spec;  ///< loads
  std::string station_name;       ///< loads, measured channels ("" for a bare distance)
  double station_ft = 0;          ///< loads, measured channels
  std::string column;             ///< a measured channel's column
  std::string unit;               ///< of the series: "ft/s" or "g"
  double dt_s = 0;
  std::size_t samples = 0;
  PsdEstimate welch;         ///< per Hz, at welch.frequency_hz
  double band_variance = 0;  ///< sum_j P(f_j) / (N h): the variance within the band
  double variance = 0;       ///< of the series about its mean
  /// The model spectra at welch.frequency_hz, per Hz (empty without a turbulence input, for a
  /// measured channel, or for a model that grows without bound: no stationary spectrum).
  std::vector<double> continuous, sampled;
};

struct PsdResult {
  FlightPoint point;
  std::string wind_description;
  std::optional<TurbulenceSpec> turbulence;  ///< the input's, when it is turbulence
  PsdOptions options;
  std::vector<PsdSeries> series;  ///< the wind, the loads (spec-major, then station), measured
};

/// The PSD of the study's wind and of every series, with the model spectra when `turbulence` is
/// the wind's spectrum. InputError as welch_options.
PsdResult study_psd(const StudyResult& study, const std::optional<TurbulenceSpec>& turbulence,
                    const PsdOptions& options);

/// Appends the PSD of a measured channel (dn [g] at h) to the result.
void add_measured_psd(PsdResult& result, std::span<const double> dn_g, double dt_s,
                      const std::string& station_name, double station_ft,
                      const std::string& column);

}  // namespace gustload
