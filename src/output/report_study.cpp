// Studies with flight data (include/gustload/output/report_study.hpp).
#include "gustload/output/report_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "gustload/base/errors.hpp"
#include "gustload/output/figure.hpp"

namespace gustload {
namespace {

std::size_t add_station(ReportStudy& r, double d_ft) {
  for (std::size_t j = 0; j < r.stations_ft.size(); ++j) {
    if (r.stations_ft[j] == d_ft) return j;
  }
  r.stations_ft.push_back(d_ft);
  r.station_names.push_back(r.aircraft->station_name(d_ft));
  return r.stations_ft.size() - 1;
}

std::string shortest(double v) { return fmt::format("{}", v); }

}  // namespace

namespace {

ReportStudy study_of(const Aircraft& aircraft, const StudyRequest& q,
                     const std::optional<ValidationStudy>& flight, bool stations_given);

}  // namespace

ReportStudy compute_report_study(const Aircraft& aircraft, const StudyRequest& q,
                                 const std::optional<ValidationStudy>& flight, bool stations_given,
                                 const std::optional<CabinGrid>& cabin) {
  const std::optional<CabinGrid> grid = cabin ? cabin : aircraft_cabin_grid(aircraft);
  if (grid) grid->stations();  // a bad grid fails before the study runs
  ReportStudy r = study_of(aircraft, q, flight, stations_given);
  if (grid) {
    r.cabin_grid = grid;
    r.cabin = cabin_envelopes(r.study, *grid);
  }
  return r;
}

namespace {

ReportStudy study_of(const Aircraft& aircraft, const StudyRequest& q,
                     const std::optional<ValidationStudy>& flight, bool stations_given) {
  ReportStudy r;
  r.aircraft = &aircraft;
  r.condition = &aircraft.condition(q.condition);
  if (!flight) {
    for (double d : resolve_stations(aircraft, q.stations)) add_station(r, d);
    r.study = run_study(aircraft, q);
    r.wind.dt_s = r.study.dt_s;
    r.wind.wg_ftps = r.study.wg_ftps;
    r.wind.description = r.study.wind_description;
    r.wind.t0_s = r.study.t_s.empty() ? 0.0 : r.study.t_s.front();
    r.time_axis = "time [s]";
    r.warnings = r.study.warnings;
    return r;
  }
  ValidationStudy v = *flight;
  v.condition = q.condition;
  v.wind = q.wind;
  v.seed = q.seed;
  v.max_gap_s = q.max_gap_s;
  if (v.duration_s == 0) v.duration_s = q.duration_s;
  r.problem.emplace(v.build(aircraft));
  const ValidationProblem& p = *r.problem;
  for (const auto& ch : p.flight().channels) add_station(r, ch.station_ft);
  if (stations_given) {
    for (double d : resolve_stations(aircraft, q.stations)) add_station(r, d);
  }
  r.wind = p.wind();
  r.validation = validate(p, q.models);
  r.study = run_study(aircraft, r.condition->name, q.models, r.stations_ft, r.wind, q.force);
  r.warnings = p.warnings();
  // The study's own findings (a divergence); the rest it shares with the validation problem.
  for (const std::string& w : r.study.warnings) {
    if (std::find(r.warnings.begin(), r.warnings.end(), w) == r.warnings.end()) {
      r.warnings.push_back(w);
    }
  }
  const double offset = p.time_offset_s();
  for (std::size_t k = 0; k < r.study.t_s.size(); ++k) {
    r.study.t_s[k] = r.wind.t0_s + static_cast<double>(k) * r.wind.dt_s - offset;
  }
  r.time_axis = offset == 0
                    ? "time [s]"
                    : fmt::format("flight-record time [s] (= wind time - {} s)", shortest(offset));
  const auto traces = p.flight_on_wind_grid(r.study.t_s.size());
  for (std::size_t c = 0; c < p.flight().channels.size(); ++c) {
    r.flight.push_back({add_station(r, p.flight().channels[c].station_ft),
                        p.flight().channels[c].column, traces[c]});
  }
  return r;
}

}  // namespace

ReportStudy::Scan report_scan(const ReportStudy& rs, TurbulenceField field,
                              const std::optional<SeverityThresholds>& thresholds) {
  GUSTLOAD_ASSERT(rs.aircraft && rs.condition, "report_scan: a computed ReportStudy");
  HazardMapRequest request;
  request.condition = rs.condition->name;
  for (const ModelCoefficients& c : rs.study.coefficients) {
    if (!c.spec.include_gravity) request.models.push_back(c.spec);
  }
  if (request.models.empty()) {
    throw InputError(
        "the scan's hazard map: every model of the report has the gravity term, for which A-bar "
        "is not defined; add a model without --gravity");
  }
  request.stations.clear();
  for (double d : rs.stations_ft) request.stations.push_back(shortest(d));
  request.thresholds = thresholds;
  ReportStudy::Scan scan{std::move(field), {}, {}};
  scan.map = hazard_map(*rs.aircraft, scan.field, request);
  FigureOptions figure;
  figure.width_px = 640;
  figure.height_px = 560;
  scan.figure_svg = draw_hazard_map_figure(scan.field, scan.map, FigureFormat::svg, figure);
  return scan;
}

ReportStudy::Spectra report_spectra(const ReportStudy& rs,
                                    const std::optional<TurbulenceSpec>& turbulence) {
  GUSTLOAD_ASSERT(rs.aircraft && rs.condition, "report_spectra: a computed ReportStudy");
  double peak = 0;
  for (const StudySeries& s : rs.study.series) {
    for (double x : s.dn_g) {
      if (std::isfinite(x)) peak = std::max(peak, std::fabs(x));
    }
  }
  // The largest step of 1, 2 or 5 times a power of ten that gives the levels wanted.
  double step = 0.001;
  const double wanted = peak / kReportSpectraLevels;
  if (wanted > step) {
    const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
    for (double m : {5.0, 2.0, 1.0}) {
      if (m * decade <= wanted) {
        step = m * decade;
        break;
      }
    }
  }
  ExceedanceRequest request;
  request.step_g = step;
  return {study_exceedance(*rs.aircraft, rs.study, turbulence, request),
          study_psd(rs.study, turbulence, PsdOptions{})};
}

}  // namespace gustload
