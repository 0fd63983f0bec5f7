// A study with, optionally, a flight record to overlay and validate against: everything a report
// or a figure shows, computed once (what `gustload report` and `gustload plot` draw).
//
// Without flight data it is run_study (study.hpp). With flight data the wind and the record are
// aligned by ValidationStudy::build (validation.hpp: h defaults to the record's interval, a file
// wind sets the grid origin), the stations are the channels' first and then the requested ones,
// the study runs on the problem's wind, the validation rows are computed for every model, and the
// times are given in flight-record time, t = wind time - time offset (the paper's time axis).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/analysis/exceedance.hpp"
#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/psd.hpp"
#include "gustload/analysis/validation.hpp"
#include "gustload/engine/study.hpp"

namespace gustload {

struct ReportStudy {
  const Aircraft* aircraft = nullptr;
  const FlightCondition* condition = nullptr;
  std::vector<double> stations_ft;         ///< request order (flight channels' stations first)
  std::vector<std::string> station_names;  ///< "" for a bare distance
  WindSeries wind;
  /// run_study's result; t_s the wind's own times (t0 + k h) or, with flight data, flight-record
  /// time (wind time - time offset).
  StudyResult study;
  std::string time_axis;                     ///< what t_s means, for captions
  std::optional<ValidationProblem> problem;  ///< with flight data
  struct FlightTrace {
    std::size_t station = 0;  ///< index into stations_ft
    std::string column;
    std::vector<double> dn_g;  ///< on the study's grid, NaN where the record has no sample
  };
  std::vector<FlightTrace> flight;
  std::vector<ValidationRow> validation;  ///< spec-major, then channel, then window
  /// The exact load envelope along the cabin (cabin_envelope.hpp), one per model, on cabin_grid;
  /// none when the study has no cabin (an aircraft with no station but the c.g.). Times are the
  /// study's (flight-record time with flight data).
  std::optional<CabinGrid> cabin_grid;
  std::vector<CabinEnvelope> cabin;
  std::vector<std::string> warnings;
  /// A radar scan's hazard map (hazard_map.hpp) at the study's condition, models (those without
  /// the gravity term) and stations, with its radar-display figure (SVG): the report's scan
  /// section. None without a scan file.
  struct Scan {
    TurbulenceField field;
    HazardMapResult map;
    std::string figure_svg;
  };
  std::optional<Scan> scan;
  /// The load spectra of the study's loads (docs/spectra.md): the up- and down-crossing counts
  /// per flight hour of every model and station (study_exceedance, with Rice's curve where the
  /// wind is von Karman turbulence) and their Welch PSDs (study_psd with its default settings, the
  /// model spectra where the wind is turbulence): the report's spectra section. None unless asked.
  struct Spectra {
    ExceedanceResult exceedance;
    PsdResult psd;
  };
  std::optional<Spectra> spectra;
};

/// The spectra section of `study`, whose wind is a realization of `turbulence` (none: a wind of
/// no known spectrum, so no Rice curve and no model PSD). The levels: a grid of the 1-2-5 step
/// giving at least kReportSpectraLevels levels up to the largest |dn| (0.001 g at least).
/// InputError as study_exceedance and study_psd (a record too short for a Welch segment).
ReportStudy::Spectra report_spectra(const ReportStudy& study,
                                    const std::optional<TurbulenceSpec>& turbulence);
inline constexpr double kReportSpectraLevels = 40;

/// The scan section of `study` for `field` (classes from `thresholds`, if any): hazard_map at the
/// study's condition, models and stations (CS-25.341(b)'s default scale and cut-off), and its
/// figure drawn by gnuplot. InputError as hazard_map and draw_hazard_map_figure, or when every
/// model of the study has the gravity term (A-bar is not defined for it).
ReportStudy::Scan report_scan(const ReportStudy& study, TurbulenceField field,
                              const std::optional<SeverityThresholds>& thresholds = std::nullopt);

/// The study of `request`; with `flight` (its condition, models and wind are taken from the
/// request), the validation too. stations_given: whether request.stations was chosen by the user
/// (with flight data the default is the channels' stations only); request.dt_s is used with flight
/// data only when flight->dt_s is unset and dt_given is true. cabin: the grid of the cabin
/// envelope; none: aircraft_cabin_grid(aircraft), the span of its named stations every 1 ft.
ReportStudy compute_report_study(const Aircraft& aircraft, const StudyRequest& request,
                                 const std::optional<ValidationStudy>& flight, bool stations_given,
                                 const std::optional<CabinGrid>& cabin = std::nullopt);

}  // namespace gustload
