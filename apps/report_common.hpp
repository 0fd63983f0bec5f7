// Pieces shared by `gustload report` and `gustload plot`: the study and, when flight data are
// given, the validation problem (the inputs of `gustload simulate` and `gustload validate`), the
// study's options as a canonical command line, and the paper's names for models and stations in
// legends (Fig. 12: "Model 1", "Model 4, L = 20 s^-1").
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "gustload/coefficients.hpp"
#include "gustload/study.hpp"
#include "gustload/validation.hpp"
#include "study_options.hpp"

namespace gustload::cli {

/// The flight-data inputs of `gustload validate`: --flight FILE --channel STATION=COLUMN
/// (repeatable) --window A:B (repeatable, flight-record time) --time-offset s --remove-mean
/// (and --max-gap from the study options). All optional here: without --flight there is no overlay
/// and no validation.
struct FlightOptions {
  std::string flight;
  std::vector<std::string> channels;
  std::vector<std::string> windows;
  double time_offset_s = 0;
  bool remove_mean = false;
};
void add_flight_options(CLI::App& command, FlightOptions& options);

/// A flight channel on the study's time grid: NaN where the record has no sample.
struct FlightTrace {
  std::size_t station = 0;  ///< index into ReportStudy::stations_ft
  std::string column;
  std::vector<double> dn_g;
};

/// Everything a report or a figure shows, computed once.
struct ReportStudy {
  const Aircraft* aircraft = nullptr;
  const FlightCondition* condition = nullptr;
  std::vector<double> stations_ft;         ///< request order (flight channels' stations first)
  std::vector<std::string> station_names;  ///< "" for a bare distance
  WindSeries wind;
  /// run_study's result, with t_s the wind's own times t0 + k h (t0 = 0 for synthetic winds) or,
  /// with flight data, flight-record time (wind time - time offset), the paper's time axis.
  StudyResult study;
  std::string time_axis;                     ///< what t_s means, for captions
  std::optional<ValidationProblem> problem;  ///< with --flight
  std::vector<FlightTrace> flight;
  std::vector<ValidationRow> validation;  ///< spec-major, then channel, then window
};

/// Runs the study (and the validation when options.flight is set). dt_given / stations_given:
/// whether --dt / --station were on the command line (with flight data, h defaults to the
/// record's sample interval and the stations to the channels').
ReportStudy compute_report_study(Context& ctx, const StudyOptions& study,
                                 const FlightOptions& flight, bool dt_given, bool stations_given);

/// The options as a canonical argument list ("--condition R191-06 --model 1 ..."), shell-quoted.
std::string study_arguments(const StudyOptions& study, const FlightOptions& flight, bool dt_given,
                            bool stations_given);

/// Legend text in the paper's style: "Model 1", "Model 4, L = 20 s^-1". unicode: the exponent as
/// "s\u207b\u00b9" (HTML); otherwise gnuplot enhanced text "s^{-1}".
std::string paper_model_legend(const ModelSpec& spec, bool unicode);

/// "cg (d = 0 ft)", "fwd (d = +65.21 ft)", "d = +12 ft".
std::string station_legend(const std::string& name, double d_ft);

/// Station for file names and ids: its name, or the distance ("d+12.5ft").
std::string station_slug(const std::string& name, double d_ft);

/// Shortest decimal that reads back as the same double ("20", "0.06", "65.21").
std::string shortest(double value);

/// Writes the HTML report of `computed`, compute_report_study(ctx, study, no flight, true, true),
/// to out_path atomically: what `gustload report <study options> --out out_path` writes. Used by
/// `gustload step-study`, which shows the same study in its summary (so it runs once).
void write_study_report(Context& ctx, const StudyOptions& study, const ReportStudy& computed,
                        const std::string& out_path);

/// A word quoted for a POSIX shell only when it needs it.
std::string shell_word(const std::string& word);

}  // namespace gustload::cli
