// JSON serialisation of the result types: the one writer of the CLI's `--format json`. (The Python
// module builds its typed results from the same structs; python/tests/test_cli_results.py checks
// that their to_dict() is this JSON.)
//
// Rules (every function):
//   * keys carry their unit (t_s, dn_max_g, station_ft, lag_per_s, ...);
//   * doubles in shortest round-trip form (they read back bit for bit); a non-finite double
//     (NaN: "not defined", e.g. an rms before its window is full) is written as null;
//   * a model is "model": its number 1-5 (coefficients.hpp, model_number) and "lag_per_s": L for
//     model 4, null otherwise; model 5 adds "kussner_terms" (3 or 2), the plunge-only setting
//     "dof": "plunge";
//   * indent < 0: one line; otherwise that many spaces per level (the CLI keeps the indentation
//     each command printed before). The text has no trailing newline.
// The API returns text so that nlohmann::json (the writer inside) stays out of the installed
// headers. The documents that grow with the samples or records (simulate's, wind's, batch's) are
// written in parts as they are produced, to a TextSink, in memory bounded by a block of 2^16
// numbers or a chunk of records: the same text as one document built whole.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gustload/analysis/batch_files.hpp"
#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/analysis/derive_wind.hpp"
#include "gustload/analysis/edr.hpp"
#include "gustload/analysis/exceedance.hpp"
#include "gustload/analysis/forecast.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/psd.hpp"
#include "gustload/analysis/validation.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/model/model_summary.hpp"
#include "gustload/output/figure.hpp"
#include "gustload/output/report_study.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {

/// Where a streamed writer puts its text, part after part.
using TextSink = std::function<void(std::string_view)>;

/// simulate: aircraft, condition, dt_s, series (dn_g [], gravity, lag_per_s, model, station,
/// station_ft), t_s [], wg_ftps [], on one line with a newline. The stream is run once per series
/// from sample 0 (StudyStream::restart), so that no series is held whole; it is left done.
void write_study_json(StudyStream& stream, const TextSink& sink);

/// wind: description, dt_s, t0_s, true_airspeed_ftps, wg_ftps [], wg_positive ("down"), on one
/// line with a newline.
void write_wind_json(const WindSeries& wind, double true_airspeed_ftps, const TextSink& sink);

/// batch, indented by 2, in three parts written as the chunks of a BatchFilesStream finish:
/// aircraft, condition, dt_s, models (model, label, lag_per_s; kussner_terms and dof where they
/// apply), stations (name, d_ft), then records (record (from 1), source, seed (null for a file),
/// samples, t0_s, duration_s, loads (model, label, station, d_ft, max_g, t_max_s, min_g, t_min_s,
/// peak_abs_g, rms_g)), then the end.
std::string batch_json_begin(const BatchFilesResult& setup);
std::string batch_json_records(const BatchFilesResult& setup, const BatchChunk& chunk);
std::string batch_json_end();
/// The end with the summary across records (`batch --summary`, batch_files.hpp) after the
/// records: summary (percentile_definition, percentiles [], columns ["p50", ..., "max"], rows
/// (model, label, lag_per_s, station, d_ft, records, peak_abs_g {p50: .., max: ..}, min_g {..},
/// rms_g {..}))).
std::string batch_json_end(const BatchFilesResult& setup, const BatchSummary& summary);

/// psd: aircraft, condition, true_airspeed_ftps, wind, turbulence (form, sigma_ftps, scale_ft;
/// null unless the wind is turbulence), frequency_unit ("Hz" or "rad/s"), window, detrend,
/// overlap_percent, series (kind ("wind", "load", "measured"), model, lag_per_s, station_ft,
/// station (null for the wind), column (measured), unit, psd_unit ("g^2/Hz", ...), dt_s, samples,
/// segment_samples, segment_s, overlap_samples, segments, degrees_of_freedom, bin_correlation,
/// enbw (in the frequency unit), variance, band_variance, frequency_hz or frequency_rad_per_s [],
/// psd [], model_continuous [] and model_sampled [] (null where not defined)).
std::string to_json(const PsdResult& r, int indent = 2);

/// tuned_gust: aircraft, condition, altitude_ft, true_airspeed_ftps, speed, u_ref_eas_ftps, fg,
/// fg_source, sigma, rows (model, lag_per_s, station_ft, station, critical_h_ft, u_ds_tas_ftps,
/// peak_abs_g, dn_max_g, dn_min_g, t_peak_s, n_max_g, n_min_g, pratt_walker_dn_g), pratt_walker
/// (mu, k_g, h_ft, u_ds_tas_ftps, dn_g), curves (model, lag_per_s, station_ft, h_ft [],
/// peak_abs_g []), notes.
std::string to_json(const TunedGustResult& r, int indent = 2);

/// turbulence_loads: aircraft, condition, altitude_ft, speed, fg, fg_source, scale_ft,
/// max_frequency_hz, dt_s, u_sigma_ref_tas_ftps (null when absent), rows (model, lag_per_s,
/// station_ft, station, a_bar_g_per_ftps, n0_hz, u_sigma_tas_ftps, design_dn_g,
/// a_bar_at_twice_cutoff_g_per_ftps), notes.
std::string to_json(const TurbulenceLoadsResult& r, int indent = 2);

/// hazard_map: source, variable, sigma_w_units, factors (turbulence_loads' object), axes (role,
/// name, units, to_library, values as in the file), zones (model, lag_per_s, station_ft,
/// station, a_bar_g_per_ftps, sigma_dn_g per cell), worst_zone, cells, missing_cells,
/// sigma_w_ftps and worst_sigma_dn_g per cell (null: missing), classes (name, threshold_g, cells;
/// null without thresholds) and class_index per cell (null: missing), worst_cell (cell,
/// coordinates in ft/deg/s per axis, sigma_w_ftps, worst_sigma_dn_g; null when all are missing).
/// Cells are row-major over the axes, the last fastest.
std::string to_json(const TurbulenceField& field, const HazardMapResult& r, int indent = -1);
/// exceedance: aircraft, condition, true_airspeed_ftps, dt_s, records, turbulence (form,
/// sigma_ftps, scale_ft; null unless known), flight (null without), count (peaks, dead_band_g),
/// rows (model and lag_per_s, null for a measured channel; channel, null for a model; station_ft,
/// station, duration_s, records, samples, max_g, min_g, rms_g, levels_g [], up_crossings [],
/// down_crossings [], up_per_hour [], down_per_hour [], up_per_nmi [], down_per_nmi [],
/// positive_peaks [], negative_peaks [], positive_peaks_per_hour [], negative_peaks_per_hour []
/// (the four null without --count peaks), sigma_g, n0_hz, rice_up_per_hour [] (null where
/// Rice's curve is not defined), sampled_up_per_hour [] (likewise), design_dn_g), notes.
std::string to_json(const ExceedanceResult& r, int indent = 2);

/// One model's cabin envelope: model, lag_per_s, gravity, samples, rms_quadratic_g2 [c0, c1,
/// c2], stations (station_ft, dn_max_g, t_max_s, dn_min_g, t_min_s, rms_g, breakpoint).
std::string to_json(const CabinEnvelope& e, int indent = -1);
/// cabin_envelopes of a study: aircraft, condition, wind, dt_s, rows (one envelope each).
std::string to_json(const StudyResult& study, const std::vector<CabinEnvelope>& envelopes,
                    int indent = -1);

/// An EDR estimate: method, window_s, window_samples, noise_floor, band_hz [low, high],
/// ordinates, windows (t_start_s, t_end_s, edr_m23_per_s), median/peak/mean_edr_m23_per_s,
/// icao_category (of the peak); with a condition also "condition" and "true_airspeed_ftps".
std::string to_json(const EdrEstimate& e, const FlightPoint* condition = nullptr, int indent = -1);

/// One hazard row: model, lag_per_s, station_ft, station, rms_max_g, t_rms_max_s, window_max_g,
/// window_min_g, t_rms_max_s (null when the record is shorter than the window), peak_abs_g,
/// t_peak_s, severity (only with thresholds). The rolling rms is not in the row (hazard's result
/// has it).
std::string to_json(const HazardRow& row, int indent = -1);

/// hazard of a study: aircraft, condition, dt_s, window_s, window_samples, rows, t_s and
/// rolling_rms_g (one array per row, null until the window is full).
std::string to_json(const StudyResult& study, const HazardResult& h, int indent = -1);

/// cabin_hazard of a study: aircraft, condition, dt_s, window_s, window_samples, cabin (from_ft,
/// to_ft, step_ft), rows (along the cabin) and worst (one per model).
std::string to_json(const StudyResult& study, const CabinGrid& grid, const CabinHazard& c,
                    int indent = -1);

/// Validation rows (validate, ValidationProblem::evaluate): an array of model, lag_per_s,
/// gravity, station, station_ft, column, window_s [start, end], samples, rms_g, sigma_g, peak_g,
/// corr, bias_g (null when not defined, e.g. corr of a constant signal).
std::string to_json(const std::vector<ValidationRow>& rows, int indent = -1);
/// validate of a problem: aircraft, condition, wind, flight, dt_s, time_offset_s, remove_mean,
/// synthetic_data, rows (as above).
std::string to_json(const ValidationProblem& problem, const std::vector<ValidationRow>& rows,
                    int indent = 2);
/// fit-lag of a problem: condition, synthetic_data, lag_per_s, metric, value_g (value for corr,
/// which has no unit; null when not defined), at_bound, local_minima_per_s, evaluations,
/// lag_range_per_s [min, max] (of the options), stations (station, station_ft), windows_s
/// ([start, end] each), curve ([L, value] each).
std::string to_json(const ValidationProblem& problem, const LagFitOptions& options,
                    const LagFitResult& fit, int indent = -1);

/// derive-wind, keys in this order: source, directives (the wind file's, in file order; absent
/// when none), interpolated, mean_true_airspeed_ftps, wg_positive ("down"), t_s [], wg_ftps [].
std::string to_json(const DerivedWind& wind, int indent = -1);

/// model: model, lag_per_s, gravity, condition, station_ft, dt_s, continuous (Table 2's
/// K_g_s_per_ft, mu, ky_ft, lambda0_per_s2, lambda1_per_s, eta1-3, eta2pp, eta3pp, eta2_prime and
/// eta3_prime at the station, eta_units, short_period_natural_frequency_rad_per_s,
/// short_period_damping_ratio), transfer_function (numerator_ascending_g_per_ftps,
/// denominator_ascending, poles_per_s, zeros_per_s), discrete (a, b_g_per_ftps, gamma,
/// beta_g_per_ftps, anticipation_samples, poles), table2_form (H is Table 2's closed form), and for
/// model 5 aerodynamic_lag (kussner_poles_per_s, wagner_rates_per_s); a complex number is [re, im].
std::string to_json(const ModelSummary& summary, int indent = 2);
/// An array of the above, one per summary.
std::string to_json(const std::vector<ModelSummary>& summaries, int indent = 2);

/// conditions: aircraft (name, source, wing_area_ft2, mean_aerodynamic_chord_ft,
/// pitch_inertia_slugft2, radius_of_gyration_ft: null when the file gives none), stations (name,
/// d_ft), conditions (name, description, Table 1/3 values with their units (angles in deg; null
/// when not given), derivatives_per_rad (CLa, CLad, CLq, CMa, CMad, CMq), the derived
/// density_slugft3, mass_slug, pitch_inertia_slugft2, radius_of_gyration_ft, K_g_s_per_ft, mu,
/// short_period_natural_frequency_rad_per_s, short_period_damping_ratio, short_period_stable).
std::string to_json(const Aircraft& aircraft, const std::vector<ConditionSummary>& conditions,
                    int indent = 2);

/// What step-study's JSON holds beside its study: the paper's values and the files written.
struct StepStudyOutput {
  /// Per model of the study (StudyResult::discrete order): the value the paper's text gives for
  /// Fig. 12 at the centre station, (dn g, t s), or none.
  std::vector<std::optional<std::pair<double, double>>> paper;
  std::string csv_path;
  std::string report_path;  ///< "" when no report was written (null)
};
/// step-study (Fig. 12): condition, dt_s, K_g_s_per_ft (of the first model), rows (one per model:
/// model, lag_per_s, dn_at_0_04_s_g and dn_at_0_06_s_g (samples 2 and 3 of the model's first
/// station, t = 0.04 and 0.06 s at Fig. 12's h = 0.02 s), paper_g and paper_t_s (null when none),
/// and STATION_max_g, STATION_min_g of each station), csv, report (null when none).
std::string to_json(const StudyResult& study, const StepStudyOutput& output, int indent = 2);

/// plot: figures, one per figure written (station, station_ft, out: WrittenFigure::path, traces).
std::string to_json(const ReportStudy& study, const std::vector<WrittenFigure>& figures,
                    int indent = -1);
/// plot --cabin: figures, one: station ("cabin"), from_ft, to_ft (of the grid), out, traces.
std::string to_json(const CabinGrid& grid, const WrittenFigure& figure, int indent = -1);

/// report: out (the page's absolute path; with --out - nothing is printed), plots
/// (report_chart_count), series (load series of the study), samples.
std::string to_json(const ReportStudy& study, const std::string& page_path, int indent = -1);

/// One forecast of `gustload predict` (Predictor::update), a JSON line: t_s, t_first_s, horizon_s,
/// samples, rows (model, lag_per_s, station_ft, station, peak_abs_g, t_peak_s, lead_time_s,
/// dn_max_g, dn_min_g, rms_max_g (null before a window is full), sigma_noise_g, severity (only
/// with thresholds), dn_g (only when kept)), alerts (model, lag_per_s, station_ft, station, level,
/// threshold_g, t_s, lead_time_s), notes.
std::string to_json(const Forecast& f, int indent = -1);

}  // namespace gustload
