// gustload validate / fit-lag: models against flight data (Table 4) and the model-4 lag fit
// (ValidationStudy, validate and fit_lag in validation.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "commands.hpp"
#include "gustload/analysis/validation.hpp"
#include "gustload/output/result_json.hpp"
#include "study_options.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

struct ValidateOptions {
  std::string condition;
  std::string wind;
  int fit_model = 4;  // fit-lag's --model: model 4 is the only one with an L
  FlightOptions flight;
  std::optional<double> dt_s;
  double max_gap_s = ValidationStudy{}.max_gap_s;
  std::uint64_t seed = ValidationStudy{}.seed;
  std::string out;
  ModelOptions models;                                       // validate
  std::string metric = metric_name(LagFitOptions{}.metric);  // fit-lag
  double lag_min = LagFitOptions{}.min_lag_per_s, lag_max = LagFitOptions{}.max_lag_per_s;
  int points_per_decade = LagFitOptions{}.points_per_decade;
  bool gravity = LagFitOptions{}.include_gravity;  // fit-lag
};

void add_common(CLI::App& cmd, ValidateOptions& o) {
  add_condition_option(cmd, o.condition);
  add_wind_option(cmd, o.wind, "wind spec, usually file:PATH (docs/wind.md); w_g positive down")
      ->required();
  add_flight_options(cmd, o.flight, true);
  add_record_dt_option(cmd, o.dt_s);
  add_max_gap_option(cmd, o.max_gap_s);
  add_seed_option(cmd, o.seed);
  add_out_option(cmd, o.out, "the tables, or JSON with --format json");
}

ValidationProblem build_problem(const Context& ctx, const ValidateOptions& o) {
  ValidationStudy v = *validation_study(ctx, o.flight, o.dt_s);
  v.condition = ctx.condition(o.condition);
  v.wind = for_option("--wind", [&] { return WindSpec::parse(o.wind); });
  v.max_gap_s = o.max_gap_s;
  v.seed = o.seed;
  ValidationProblem p = v.build(ctx.aircraft());
  ctx.warn(p.warnings());
  return p;
}

std::vector<std::string> inputs_of(const ValidateOptions& o) {
  return input_files({WindSpec::parse(o.wind)}, {o.flight.flight});
}

std::string station_title(const FlightChannel& ch) {
  std::string name = ch.station;
  if (name == "fwd") name = "Forward";
  if (name == "cg") name = "Center";
  if (name == "aft") name = "Aft";
  return fmt::format("{} ({:+.2f} ft)", name, ch.station_ft);
}

std::string spec_title(const ModelSpec& s) {
  std::string t = s.has_lag() ? fmt::format("Model 4 L={}", s.lag_per_s)
                              : fmt::format("Model {}", model_number(s.kind));
  if (s.has_lift_growth() && s.kussner_terms != 3) t += fmt::format(" K{}", s.kussner_terms);
  if (s.include_gravity) t += " +grav";
  return s.plunge_only() ? t + " plunge" : t;
}

std::string synthetic_note(const ValidationProblem& p) {
  const bool w = p.wind().labelled_synthetic, f = p.flight().labelled_synthetic;
  if (!w && !f) return "";
  return fmt::format("NOTE: SYNTHETIC data ({}{}{}), not flight measurements\n", w ? "wind" : "",
                     w && f ? " and " : "", f ? "flight record" : "");
}

std::string validate_text(const ValidationProblem& p, const std::vector<ModelSpec>& specs,
                          const std::vector<ValidationRow>& rows) {
  const auto& chans = p.flight().channels;
  const auto& wins = p.windows();
  // rows are spec-major, then channel, then window.
  auto row_at = [&](std::size_t s, std::size_t c, std::size_t w) -> const ValidationRow& {
    return rows[(s * chans.size() + c) * wins.size() + w];
  };
  struct Block {
    Metric metric;
    const char* title;
    const char* unit;
  };
  const Block blocks[] = {
      {Metric::sigma, "Standard deviation of error difference, sigma(dn_model - dn_flight)", "g"},
      {Metric::rms, "RMS error, rms(dn_model - dn_flight)", "g"},
      {Metric::peak, "Peak error, max |dn_model - dn_flight|", "g"},
      {Metric::corr, "Correlation of dn_model with dn_flight", "-"},
      {Metric::bias, "Bias, mean(dn_model - dn_flight)", "g"}};
  std::size_t station_width = 16;
  for (const auto& ch : chans)
    station_width = std::max(station_width, station_title(ch).size() + 2);
  std::size_t col_width = 10;
  for (const auto& s : specs) col_width = std::max(col_width, spec_title(s).size() + 2);
  std::string out =
      fmt::format("gustload validate: {} {}, flight data {}, wind {}\n", p.point().aircraft_name,
                  p.point().condition_name, p.flight().path, p.wind().description);
  out += fmt::format(
      "h = {} s, time offset {} s (wind time = flight time + offset){}; dn positive down\n",
      p.wind().dt_s, p.time_offset_s(), p.remove_mean() ? ", window means removed" : "");
  out += synthetic_note(p);
  const int decimals = time_decimals(p.wind().dt_s, wins.empty() ? 0.0 : wins.front().start_s);
  for (const auto& b : blocks) {
    out += fmt::format("\n{}, {}\n", b.title, b.unit);
    for (std::size_t w = 0; w < wins.size(); ++w) {
      // Table 4's layout: stations down, models across, the window centred under the header.
      TextTable table;
      table.column(
          {"Fuselage station", "", "", static_cast<int>(station_width), TextTable::Align::left});
      for (const auto& s : specs) {
        table.column(
            {spec_title(s), "", "{:.4f}", static_cast<int>(col_width), TextTable::Align::right, 0});
      }
      out += table.header();
      out += fmt::format(
          "{:^{}}\n",
          fmt::format("{} {}-{} s ({} samples)", p.point().condition_name,
                      time_text(wins[w].start_s, decimals), time_text(wins[w].end_s, decimals),
                      row_at(0, 0, w).metrics.samples),
          station_width + col_width * specs.size());
      for (std::size_t c = 0; c < chans.size(); ++c) {
        std::vector<TextTable::Cell> cells{station_title(chans[c])};
        for (std::size_t s = 0; s < specs.size(); ++s) {
          cells.emplace_back(row_at(s, c, w).metrics.value(b.metric));
        }
        table.add_row(cells);
      }
      out += table.rows();
    }
  }
  return out;
}

void run_validate(const Context& ctx, const ValidateOptions& o) {
  const auto specs = o.models.specs(ctx);
  const ValidationProblem p = build_problem(ctx, o);
  const auto rows = validate(p, specs);
  write_result(ctx, o.out, ctx.json() ? to_json(p, rows) + "\n" : validate_text(p, specs, rows),
               fmt::format("{} rows: models x stations x windows", rows.size()), inputs_of(o));
}

std::string fit_lag_text(const ValidationProblem& p, const LagFitOptions& lo,
                         const LagFitResult& r) {
  const bool in_g = r.metric != Metric::corr;
  std::string body = fmt::format(
      "gustload fit-lag: model 4, {} {}, metric {} (mean over {} station(s) x {} window(s)), L in "
      "[{}, {}] 1/s\n",
      p.point().aircraft_name, p.point().condition_name, metric_name(r.metric),
      p.flight().channels.size(), p.windows().size(), lo.min_lag_per_s, lo.max_lag_per_s);
  body += fmt::format("best L = {:.4g} 1/s, {} = {:.5f}{}{}\n", r.lag_per_s, metric_name(r.metric),
                      r.value, in_g ? " g" : "",
                      r.at_bound ? "  (at a bound of the search range)" : "");
  body += synthetic_note(p);
  // A minimum at a bound of the search range is where the metric still falls beyond it, not a
  // local minimum of the metric: at_bound says so above.
  const auto at_bound = [&](double L) {
    const double span = std::log(lo.max_lag_per_s / lo.min_lag_per_s);
    return std::log(L / lo.min_lag_per_s) < 1e-3 * span ||
           std::log(lo.max_lag_per_s / L) < 1e-3 * span;
  };
  std::vector<double> inner;
  for (double L : r.local_minima_per_s) {
    if (!at_bound(L)) inner.push_back(L);
  }
  if (inner.size() > 1 || (inner.size() == 1 && r.at_bound)) {
    body += "local minima inside the range, best first [1/s]:";
    for (double L : inner) body += fmt::format(" {:.4g}", L);
    body += "\n";
  }
  // The curve near the best L (within a factor of kNear), one point per grid step of the scan
  // (the golden-section refinements between them left out) and the best: the whole curve is the
  // JSON's.
  constexpr double kNear = 2.0;
  // (points at least 0.9 grid steps apart in ln L: the scan grid is uniform in ln L)
  const double grid_step = std::pow(10.0, 0.9 / lo.points_per_decade);
  TextTable table(TextTable::Units::in_header);
  table.column({"L", "1/s", "{:.4g}", 12})
      .column({metric_name(r.metric), in_g ? "g" : "", in_g ? "{:.5f}" : "{:.4f}", 14})
      .column({"", "", "", 0, TextTable::Align::left, 2});
  std::size_t shown = 0;
  double last = 0;
  bool best_shown = false;
  for (const auto& [L, v] : r.curve) {
    if (L < r.lag_per_s / kNear || L > r.lag_per_s * kNear) continue;
    const bool best = L == r.lag_per_s && !best_shown;
    if (!best && last > 0 && L / last < grid_step) continue;
    table.add_row({L, v, best ? "best" : ""});
    best_shown = best_shown || best;
    last = L;
    ++shown;
  }
  body += fmt::format(
      "\nthe metric within a factor {:g} of the best L ({} of {} evaluations in "
      "[{}, {}] 1/s; every one: --format json):\n",
      kNear, shown, r.curve.size(), lo.min_lag_per_s, lo.max_lag_per_s);
  body += table.str();
  return body;
}

void run_fit_lag(const Context& ctx, const ValidateOptions& o) {
  if (o.fit_model != 4) {
    // Only model 4 has a free lag; model 5's lift growth is fixed by Wagner's and Kussner's
    // functions of 2V/cbar (docs/method.md section 5), so there is nothing to fit.
    throw InputError(fmt::format(
        "--model {}: fit-lag fits model 4's aerodynamic lag L; model {} has no L to fit{}: compare "
        "it with the flight data with `gustload validate --model {}`",
        o.fit_model, o.fit_model,
        o.fit_model == 5 ? " (its lift growth is Wagner's and Kussner's functions of 2V/cbar; "
                           "validate's --kussner 3|2 selects the Kussner form)"
                         : "",
        o.fit_model));
  }
  LagFitOptions lo;
  lo.metric = parse_metric(o.metric);
  lo.min_lag_per_s = o.lag_min;
  lo.max_lag_per_s = o.lag_max;
  lo.points_per_decade = o.points_per_decade;
  lo.include_gravity = o.gravity;
  const ValidationProblem p = build_problem(ctx, o);
  const LagFitResult r = fit_lag(p, lo);
  write_result(ctx, o.out, ctx.json() ? to_json(p, lo, r) + "\n" : fit_lag_text(p, lo, r),
               fmt::format("best L = {:.4g} 1/s", r.lag_per_s), inputs_of(o));
}

}  // namespace

Command register_validate_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ValidateOptions>();
  auto* cmd = app.add_subcommand(
      "validate", "compare models with flight accelerometer records (Table 4 metrics)");
  add_common(*cmd, *o);
  add_model_options(*cmd, o->models);
  return {cmd, [&ctx, o] { run_validate(ctx, *o); }};
}

Command register_fit_lag_command(CLI::App& app, Context& ctx) {
  auto f = std::make_shared<ValidateOptions>();
  auto* fit = app.add_subcommand(
      "fit-lag", "find the model-4 aerodynamic lag L that best matches flight data");
  add_common(*fit, *f);
  fit->add_option("--metric", f->metric,
                  "metric to minimise: sigma, rms, peak, bias (|bias|) or corr (maximised)")
      ->check(CLI::IsMember({"sigma", "rms", "peak", "corr", "bias"}))
      ->capture_default_str();
  fit->add_option("--lag-min", f->lag_min, "smallest L searched, 1/s")
      ->check(quantity_check(Quantity::lag))
      ->capture_default_str();
  fit->add_option("--lag-max", f->lag_max, "largest L searched, 1/s")
      ->check(quantity_check(Quantity::lag))
      ->capture_default_str();
  fit->add_option("--points-per-decade", f->points_per_decade, "grid density of the scan")
      ->check(quantity_check(Quantity::lag_grid_density))
      ->capture_default_str();
  fit->add_option("--model", f->fit_model,
                  "the model whose L is fitted: 4, the only one with a lag (1-3 and 5 are refused: "
                  "model 5's lift growth has no L; compare it with `validate --model 5`)")
      ->check(model_number_check())
      ->capture_default_str();
  fit->add_flag("--gravity", f->gravity,
                "keep the -(g sin theta0) theta term of Eq. 6 (the paper sets theta0 = 0)");
  return {fit, [&ctx, f] { run_fit_lag(ctx, *f); }};
}

}  // namespace gustload::cli
