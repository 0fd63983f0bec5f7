// Forecasts of the cabin loads from radar scans of the wind ahead (the paper's application): per
// scan, the loads of every model and station (or the exact cabin envelope's worst zone) from the
// scan's time to the end of the wind it reaches. docs/turbulence.md ("Forecasts from radar scans")
// states the semantics and every edge case.
//
// Samples. t_k = t0 + k h, t0 the first accepted scan's time. A scan at t_n (range r_j ahead of
// the c.g. [ft], w_g,j [ft/s] positive down) starts at sample k_n = ceil((t_n - t0)/h) (to 1e-9
// h) and becomes the wind of samples k = k_n .. k_n + K - 1 by frozen turbulence at the true
// airspeed V [ft/s]: the aircraft reaches range r = V (t_k - t_n) at t_k, so
//   u[k] = w_g(V (t_k - t_n))       piecewise-linear between the finite bins (as wind files are
//                                   resampled), the first finite bin held nearer than its range,
//   K = the samples with V (t_k - t_n) <= the last finite bin's range (the reach), horizon (K-1) h.
// The state carried to t_n is the engine's after the flown wind of every earlier sample, each
// taken from the freshest scan that reached it: u[k] for k_{n-1} <= k < k_n from scan n-1 (its
// last input held past its reach, with a note). The forecast is the same engine (StreamingEngine,
// the recursion simulate() runs) copied from that state, fed u[k_n ..], then finish()ed: with a
// perfect radar (every scan an exact window of one wind) it is simulate() of that wind up to the
// scan's reach, sample for sample (tests/analysis/forecast_test.cpp: 1e-9 g).
//
// Per row (model, station), over the forecast samples k_n .. k_n + K - 1 [g, s]:
//   peak_abs_g = max |dn_k| at t_peak_s, lead_time_s = t_peak_s - t_n; dn_max_g, dn_min_g;
//   rms_max_g  = max over the forecast samples of the trailing rms of hazard.hpp (window n =
//                round(window_s / h) samples) over past and forecast loads together (NaN while
//                fewer than n loads exist);
//   severity   = SeverityThresholds::classify(rms_max_g) (with thresholds), and an alert for a
//                class above "none": its level, threshold and the first forecast sample whose
//                trailing rms reaches it (t_s, lead_time_s).
// Cabin (request.cabin): one row per model, at the worst zone: the station of the grid (or a
// breakpoint) with the largest peak |dn| of the exact envelope (cabin_envelope.hpp) of the
// forecast.
//
// Noise (noise_ftps = S: white, independent per bin, standard deviation S ft/s). The forecast
// load is affine in the current scan's bins b_j: dn_kp = free response + sum_j w_j b_j with
//   w_j = sum_i g[kp - i] W_ij,
// g the load's impulse response (the engine's response to a unit sample from rest, g[-1] the
// anticipation of models 2 and 3) and W the resampling's weights (u[i] = sum_j W_ij b_j, the held
// last input included). So sigma_noise_g = S ||w||_2 at the row's peak sample, exactly. The noise
// of earlier scans, which reaches the carried state, is not included (documented).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/engine/streaming.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"

namespace gustload {

/// What a Predictor forecasts, as the user gives it (the CLI's defaults come from here).
struct ForecastRequest {
  std::string condition;                    ///< "" for the aircraft's first condition
  std::vector<ModelSpec> models;            ///< at least one
  std::vector<std::string> stations{"cg"};  ///< names or ft (Aircraft::station_ft); not with cabin
  std::optional<CabinGrid> cabin;           ///< the exact envelope's worst zone per model
  double dt_s = 0.02;                       ///< h (Quantity::time_step)
  double window_s = 5;                      ///< trailing rms window (Quantity::hazard_window)
  std::optional<SeverityThresholds> thresholds;
  double noise_ftps = 0;     ///< S: radar noise per bin, ft/s (Quantity::gust_velocity, >= 0)
  bool keep_series = false;  ///< each row's forecast loads (dn_g)
};

struct ForecastRow {
  ModelSpec spec;
  double station_ft = 0;
  std::string station_name;  ///< "cg", "fwd", ... or "" for a bare distance
  double peak_abs_g = 0;
  double t_peak_s = 0;
  double lead_time_s = 0;  ///< t_peak_s - the scan's time
  double dn_max_g = 0;
  double dn_min_g = 0;
  double rms_max_g = 0;      ///< NaN while past and forecast hold fewer loads than the window
  double sigma_noise_g = 0;  ///< 0 without noise_ftps
  std::optional<std::string> severity;  ///< with thresholds (and a full window)
  std::vector<double> dn_g;             ///< keep_series: the loads of the forecast samples
};

struct ForecastAlert {
  ModelSpec spec;
  double station_ft = 0;
  std::string station_name;
  std::string level;
  double threshold_g = 0;
  double t_s = 0;          ///< the first forecast sample whose trailing rms reaches the level
  double lead_time_s = 0;  ///< t_s - the scan's time
};

struct Forecast {
  double t_s = 0;                 ///< the scan's time
  double t_first_s = 0;           ///< t_{k_n}: the first forecast sample
  double horizon_s = 0;           ///< (K - 1) h
  std::int64_t first_sample = 0;  ///< k_n
  std::size_t samples = 0;        ///< K
  std::vector<ForecastRow> rows;  ///< spec-major then station (cabin: one per spec)
  std::vector<ForecastAlert> alerts;
  std::vector<std::string> notes;  ///< what was filled or changed, said once per scan
};

/// The forecaster: the carried state, the previous scan and the past loads of the window.
class Predictor {
 public:
  /// InputError for a bad request (no model, an unknown condition or station, quantities out of
  /// range, an unstable short period, stations with cabin).
  Predictor(const Aircraft& aircraft, const ForecastRequest& request);

  /// Carries the state to t_s and forecasts over this scan. range_ft strictly increasing, >= 0;
  /// wg_ftps one per range, NaN for a missing bin. InputError, the state unchanged, for a refused
  /// scan: out of order (t_s before the latest accepted scan: late), a duplicate time, no finite
  /// bin, a reach shorter than one sample, sizes that differ, values out of range, a gap beyond
  /// kMaxWindSamples samples.
  Forecast update(double t_s, std::span<const double> range_ft, std::span<const double> wg_ftps);

  const FlightPoint& point() const { return point_; }
  double dt_s() const { return dt_s_; }
  std::size_t window_samples() const { return window_; }
  double window_s() const { return static_cast<double>(window_) * dt_s_; }
  const std::vector<ModelSpec>& specs() const { return specs_; }
  /// The engine's stations: the request's, or the cabin grid's ends.
  const std::vector<double>& stations_ft() const { return engine_stations_; }
  std::size_t scans() const { return scans_; }  ///< accepted so far

 private:
  void carry_to(std::int64_t k_n, double t_s, Forecast& out);
  void remember(std::int64_t sample);
  const double* past_row(std::int64_t sample) const;
  void impulse_responses(std::size_t samples);

  Aircraft aircraft_;
  FlightPoint point_;
  std::vector<ModelSpec> specs_;
  std::vector<double> stations_ft_;  // the rows' stations (not cabin)
  std::vector<std::string> station_names_;
  std::optional<CabinGrid> cabin_;
  std::vector<double> engine_stations_;
  double dt_s_ = 0;
  std::size_t window_ = 0;
  std::optional<SeverityThresholds> thresholds_;
  double noise_ftps_ = 0;
  bool keep_series_ = false;
  std::optional<StreamingEngine> carried_;  // pushed through sample k_n - 1 (loads: k_n - 1 - L)
  std::optional<StreamingEngine> work_;     // the forecast's copy of it
  std::optional<StreamingEngine> rest_;     // at rest: the impulse responses
  std::size_t loads_ = 0;                   // models x engine stations
  // Past loads: a ring of the last window - 1 + latency samples' loads, [sample][load].
  std::vector<double> past_;
  std::size_t past_rows_ = 0;
  std::int64_t past_last_ = -1;  // sample of the newest row (slot: sample mod past_rows_)
  std::vector<double> series_;   // scratch: [sample][load] of a forecast, past loads first
  std::vector<double> block_;    // scratch: [input][load] of the forecast's engine block
  // The previous scan's input (u[k_prev ..]) and where it started.
  std::vector<double> prev_u_;
  std::int64_t prev_k_ = 0;
  double t0_s_ = 0, last_t_s_ = 0;
  std::size_t scans_ = 0;
  std::vector<double> prev_range_ft_;  // the last grid (for the note of a change)
  // Impulse responses per load [load][m + 1], m = -1 ..; rows of impulse_len_.
  std::vector<double> impulse_;
  std::size_t impulse_len_ = 0;
};

}  // namespace gustload
