// Vertical wind inputs w_g [ft/s], positive DOWN as in the paper, sampled at t_k = t0 + k h.
//
// A wind is described by a WindSpec, parsed from one string in one place (docs/wind.md). Each kind
// has a positional and a keyword form; numbers are in ft/s, ft, s and Hz and each is checked
// against its quantity's range (quantity.hpp):
//
// clang-format off
//   step:A@T                step:A=9.84,T=0.06          A ft/s from time T s on (0 before)
//   ramp:A@T0..T1           ramp:A=5,T0=1,T1=2          0 up to T0, linear to A at T1, A after
//   sine:A,F[@T]            sine:A=3,F=0.5,T=0          A sin(2 pi F (t - T)) for t >= T, F in Hz
//   1-cos:U,H[@T]           1-cos:U=30,H=350,T=1        CS-25.341(a) gust (U/2)(1 - cos(pi x/H)),
//                                                       0 <= x <= 2H, x = V (t - T) flown at the
//                                                       true airspeed V
//   dryden:SIGMA,L          dryden:sigma=6,L=1750       Dryden vertical turbulence, sigma_w ft/s,
//                                                       scale L_w ft (turbulence.hpp)
//   vonkarman:SIGMA,L       vonkarman:sigma=6,L=2500    von Karman vertical turbulence
//                           vonkarman:edr=0.3,L=2500    ... of EDR 0.3 m^(2/3)/s (edr.hpp: sigma_w^2
//                                                       = 1.2544 eps^(2/3) L^(2/3) in SI; dryden too)
//                           vonkarman:edr=0.3,L=2500,sampling=anti-aliased
//                                                       ... band-limited at the Nyquist frequency
//                                                       (turbulence.hpp); sampling=point (default):
//                                                       point samples of the field, aliased
//   file:PATH                                           a wind record file (t [s] or x [ft]/[m],
//                                                       wg [ft/s] or [m/s]), resampled to h by
//                                                       piecewise-linear interpolation (the triangle
//                                                       hold's own assumption between samples)
// clang-format on
//
// Keywords are case-insensitive; a keyword form must give every parameter without a default (T
// defaults to 0). Distances along the flight path become times with the true airspeed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "gustload/base/quantity.hpp"
#include "gustload/base/sampling.hpp"
#include "gustload/wind/turbulence.hpp"

namespace gustload {

struct StepGust {
  double amplitude_ftps = 0;
  double start_s = 0;
};
struct RampGust {
  double amplitude_ftps = 0;
  double start_s = 0, end_s = 0;  ///< end_s > start_s
};
struct SineGust {
  double amplitude_ftps = 0;
  double frequency_hz = 0;  ///< below the Nyquist frequency 1/(2h) (checked when sampled)
  double start_s = 0;
};
/// CS-25.341(a): U(x) = (U_ds/2)(1 - cos(pi x / H)) for 0 <= x <= 2H.
struct OneMinusCosineGust {
  double amplitude_ftps = 0;  ///< U_ds, the design gust velocity (the peak)
  double gradient_ft = 0;     ///< H
  double start_s = 0;
};
struct TurbulenceWind {
  TurbulenceSpec turbulence;
};
struct FileWind {
  std::string path;
};

using WindKind =
    std::variant<StepGust, RampGust, SineGust, OneMinusCosineGust, TurbulenceWind, FileWind>;

/// A parsed wind spec.
struct WindSpec {
  WindKind kind;
  std::string text;  ///< the string it was parsed from (for messages and file headers)

  /// Parses a spec string (forms above). InputError naming the spec and what is wrong.
  static WindSpec parse(std::string_view text);

  bool is_file() const { return std::holds_alternative<FileWind>(kind); }
  bool is_random() const { return std::holds_alternative<TurbulenceWind>(kind); }
  /// Needs the true airspeed to turn distance into time (1-cos, turbulence; files indexed by x).
  bool needs_airspeed() const;
  /// The length it naturally has: the event plus 10 s (step, ramp, sine), the gust plus 2 s but at
  /// least 10 s (1-cos), 10 s (turbulence); nullopt for a file (its own span). InputError for a
  /// true airspeed out of range (where the spec needs one; elsewhere 0 means none given).
  std::optional<double> natural_duration_s(double true_airspeed_ftps) const;
};

struct WindSeries {
  double dt_s = 0;              ///< sample interval h
  std::vector<double> wg_ftps;  ///< w_g at t_k = t0_s + k dt_s, positive down
  std::string description;      ///< the spec or file it came from
  double t0_s = 0;              ///< time of sample 0 (a file's first time stamp; 0 otherwise)
  /// Directives of a wind file (e.g. "true airspeed" -> "771 ft/s") and non-fatal findings.
  std::vector<std::pair<std::string, std::string>> directives;
  std::vector<std::string> warnings;
  bool labelled_synthetic = false;  ///< a file whose comments say SYNTHETIC (not measured)
  /// How the record was sampled (sampling.hpp), when known: a synthetic wind's (point, or
  /// anti-aliased for a band-limited turbulence spec), a file's '# sampling:' directive.
  std::optional<Sampling> sampling;
  double time_s(std::size_t k) const { return t0_s + static_cast<double>(k) * dt_s; }
  /// The airspeed a file was made at, read from its "# true airspeed: V ft/s" directive (written
  /// by `gustload wind`) or "# mean true airspeed: V ft/s" (written by derive-wind).
  std::optional<double> recorded_airspeed_ftps() const;
};

/// What a wind spec needs to know about the simulation. Every field is checked by make_wind
/// against its quantity (time step, duration, gap limit, airspeed where needed).
struct WindContext {
  double true_airspeed_ftps = 0;  ///< for distance-indexed winds and turbulence scales (0: none)
  double dt_s = 0.02;             ///< h
  double duration_s = 0;   ///< length for synthetic winds, truncation of files (0: natural length)
  std::uint64_t seed = 1;  ///< for random (turbulence) specs
  double max_gap_s = 1.0;  ///< file winds: a longer gap between samples is an error
};

/// Samples a wind. InputError naming the spec (or file, line, column). A `file:` spec is read by
/// read_wind_file, part of gustload::records: a program linking gustload::core alone gets an
/// InputError saying so.
WindSeries make_wind(const WindSpec& spec, const WindContext& context);
/// make_wind(WindSpec::parse(spec), context).
WindSeries make_wind(std::string_view spec, const WindContext& context);

/// What make_wind takes, known before it runs: the samples it makes and its peak memory, bytes (8
/// a sample; a turbulence wind's embedding too: turbulence_memory_bytes).
struct WindFootprint {
  std::size_t samples = 0;
  std::uint64_t peak_bytes = 0;
};
/// The footprint of a synthetic spec; nullopt for a file (known once read: at most
/// kMaxWindSamples samples, 8 bytes each, and the file's rows). InputError as make_wind for a
/// context out of range or too many samples.
std::optional<WindFootprint> wind_footprint(const WindSpec& spec, const WindContext& context);

/// A wind of samples a caller already has (e.g. an array from Python): w_g [ft/s, positive down]
/// at t_k = t0_s + k dt_s. InputError unless h is a time step in range, t0 a time in range, there
/// is at least one sample (at most kMaxWindSamples) and every sample is a gust velocity in range
/// (named by its index).
WindSeries wind_from_samples(std::vector<double> wg_ftps, double dt_s, double t0_s = 0,
                             std::string description = "samples");

/// Reads a wind record file (the file: spec) and resamples it to t_k = t_first + k h up to the
/// last time stamp. Sign: positive down unless a directive "# wg positive: up" says otherwise.
/// Defined in gustload::records.
WindSeries read_wind_file(const std::string& path, const WindContext& context);

/// Number of samples of duration_s at dt_s (floor(T/h) + 1), InputError beyond kMaxWindSamples.
std::size_t wind_sample_count(std::string_view what, double duration_s, double dt_s);

/// The wind as CSV text: '#' directives (the description, "wg positive: down", "sampling" when
/// known, "true airspeed" when given), the header "t [s],wg [ft/s]", then one row per sample with
/// times and values in shortest round-trip form (they read back bit for bit).
std::string wind_csv(const WindSeries& wind, std::optional<double> true_airspeed_ftps = {});
/// wind_csv in parts, for writing a long wind as it is formatted: the directives and the header,
/// and the rows of samples first .. first + count - 1 (clamped to the wind) appended to out.
std::string wind_csv_header(const WindSeries& wind, std::optional<double> true_airspeed_ftps = {});
void append_wind_csv_rows(const WindSeries& wind, std::size_t first, std::size_t count,
                          std::string& out);

}  // namespace gustload
