#include "report_common.hpp"

#include <fmt/format.h>

#include "gustload/base/errors.hpp"
#include "gustload/output/report.hpp"
#include "resources.hpp"

namespace gustload::cli {
namespace {

// The options as a canonical argument list ("--condition R191-06 --model 1 ..."), shell-quoted.
std::string study_arguments(const StudyOptions& o, const FlightOptions& f, bool dt_given,
                            bool stations_given, const CabinOptions& cabin) {
  const StudyOptions defaults;  // what needs no option
  std::string out = "--condition " + shell_word(o.condition);
  for (int m : o.models.models) out += fmt::format(" --model {}", m);
  for (double lag : o.models.lags_per_s) out += " --lag " + shortest_decimal(lag);
  if (o.models.gravity) out += " --gravity";
  if (o.models.dof != ModelOptions{}.dof) out += " --dof " + shell_word(o.models.dof);
  if (o.models.kussner_terms != ModelOptions{}.kussner_terms)
    out += fmt::format(" --kussner {}", o.models.kussner_terms);
  if (stations_given || f.flight.empty()) {
    for (const auto& s : o.stations) out += " --station " + shell_word(s);
  }
  out += " --wind " + shell_word(o.wind);
  if (dt_given || f.flight.empty()) out += " --dt " + shortest_decimal(o.dt_s);
  if (o.duration_s > 0) out += " --duration " + shortest_decimal(o.duration_s);
  if (o.seed != defaults.seed) out += fmt::format(" --seed {}", o.seed);
  if (!f.flight.empty()) {
    out += " --flight " + shell_word(f.flight);
    for (const auto& c : f.channels) out += " --channel " + shell_word(c);
    for (const auto& w : f.windows) out += " --window " + shell_word(w);
    if (f.time_offset_s && *f.time_offset_s != ValidationStudy{}.time_offset_s)
      out += " --time-offset " + shortest_decimal(*f.time_offset_s);
    if (f.remove_mean) out += " --remove-mean";
  }
  if (o.max_gap_s != defaults.max_gap_s) out += " --max-gap " + shortest_decimal(o.max_gap_s);
  if (cabin.from_ft) out += " --from " + shortest_decimal(*cabin.from_ft);
  if (cabin.to_ft) out += " --to " + shortest_decimal(*cabin.to_ft);
  if (cabin.step_ft != CabinOptions{}.step_ft)
    out += " --step-ft " + shortest_decimal(cabin.step_ft);
  return out;
}

}  // namespace

std::string shell_word(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-+=.,:@/%") == std::string::npos) {
    return word;
  }
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

ReportStudy report_study(const Context& ctx, const StudyOptions& study, const FlightOptions& flight,
                         bool dt_given, bool stations_given, const CabinOptions& cabin,
                         const SampleCheck& check_samples) {
  const StudyRequest request = study_request(ctx, study);
  // The whole study is held: t, w_g and a series per model and station (and flight channel).
  const std::size_t series =
      request.models.size() * (request.stations.size() + flight.channels.size());
  const std::optional<std::size_t> samples = check_study_memory(ctx, request, series);
  if (samples && check_samples) check_samples(*samples, series);
  const auto v =
      validation_study(ctx, flight, dt_given ? std::optional<double>(study.dt_s) : std::nullopt);
  const std::optional<CabinGrid> grid = aircraft_cabin(ctx, cabin);
  ReportStudy r = compute_report_study(ctx.aircraft(), request, v, stations_given, grid);
  ctx.warn(r.warnings);
  return r;
}

std::string report_command_line(const Context& ctx, const StudyOptions& study,
                                const FlightOptions& flight, bool dt_given, bool stations_given,
                                const std::string& out, const CabinOptions& cabin) {
  return "gustload " +
         (ctx.aircraft_path.empty() ? std::string()
                                    : "--aircraft " + shell_word(ctx.aircraft_path) + " ") +
         (ctx.force ? "--force " : "") + "report " +
         study_arguments(study, flight, dt_given, stations_given, cabin) + " --out " +
         shell_word(out);
}

std::string study_report_html(const Context& ctx, const StudyOptions& study,
                              const ReportStudy& computed, const std::string& out_path) {
  GUSTLOAD_ASSERT(!computed.problem, "study_report_html: a study without flight data");
  return report_html(computed,
                     report_command_line(ctx, study, FlightOptions{}, true, true, out_path));
}

}  // namespace gustload::cli
