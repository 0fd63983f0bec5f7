// What `gustload report`, `gustload plot` and `gustload step-study` share on the command line: the
// study of the options (with the flight data when given) and the options as the canonical command
// line a report's header shows. The report and the figures are library components (report.hpp,
// figure.hpp).
#pragma once

#include <functional>
#include <string>

#include "cli.hpp"
#include "gustload/output/report_study.hpp"
#include "study_options.hpp"

namespace gustload::cli {

/// Called with a study's samples and load series before it runs, when they are known then (a
/// synthetic wind): for a size check that should not wait for the study.
using SampleCheck = std::function<void(std::size_t samples, std::size_t series)>;

/// The study of report and plot: the options' study, with the flight data when given and the
/// cabin envelope on the cabin options' grid (default: the aircraft's named span every 1 ft); its
/// warnings are shown. Its memory is checked first (resources.hpp), then check_samples is called.
ReportStudy report_study(const Context& ctx, const StudyOptions& study, const FlightOptions& flight,
                         bool dt_given, bool stations_given, const CabinOptions& cabin = {},
                         const SampleCheck& check_samples = {});

/// "gustload [--aircraft FILE] report --condition R191-06 --model 1 ... --out OUT": the options as
/// a canonical, shell-quoted `gustload report` command line (what a report's header shows).
std::string report_command_line(const Context& ctx, const StudyOptions& study,
                                const FlightOptions& flight, bool dt_given, bool stations_given,
                                const std::string& out, const CabinOptions& cabin = {});

/// A word quoted for a POSIX shell only when it needs it (the command lines a report shows).
std::string shell_word(const std::string& word);

/// The HTML report of `computed` (a study without flight data): what `gustload report <study
/// options> --out out_path` writes. Used by `gustload step-study`, which shows the same study in
/// its summary (so it runs once).
std::string study_report_html(const Context& ctx, const StudyOptions& study,
                              const ReportStudy& computed, const std::string& out_path);

}  // namespace gustload::cli
