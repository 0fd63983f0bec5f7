// gustload edr: the eddy dissipation rate of a vertical-wind record or, through a model, of an
// accelerometer record (edr_from_wind, edr_from_acceleration in edr.hpp).
#include <fmt/format.h>

#include "commands.hpp"
#include "gustload/analysis/edr.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/io/flight_data.hpp"
#include "gustload/output/result_json.hpp"
#include "gustload/wind/wind.hpp"
#include "resources.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

// The accuracy figures --help quotes, as docs/turbulence.md states them (its table, made by
// EdrAccuracy.BiasAndScatterPerWindowLength; tests/cli checks the page holds these words).
constexpr std::string_view kEdrWindowScatter = "10 % at 5 s, 7 % at 10 s, 4 % at 30 s, 3 % at 60 s";
constexpr std::string_view kEdrNoiseFloorCost = "-5 % at 10 s, -2 % at 60 s";

struct EdrCliOptions {
  std::string condition;
  std::string wind;
  std::string flight;
  std::string channel;
  ModelOptions models;
  std::optional<double> dt_s;
  double duration_s = WindContext{}.duration_s;
  std::uint64_t seed = WindContext{}.seed;
  double max_gap_s = WindContext{}.max_gap_s;
  double window_s = EdrOptions{}.window_s;
  bool noise_floor = EdrOptions{}.noise_floor;
  std::string sampling;  ///< --sampling: empty for the record's own, else the default
  std::string filter;    ///< --filter
  std::string out;
};

// The sampling model fitted: --sampling and --filter each override the record's '# sampling:'
// directive (a synthetic wind's own sampling), which overrides EdrOptions' default. `source` says
// where the model came from, for the text output.
Sampling resolve_sampling(const EdrCliOptions& o, const std::optional<Sampling>& record,
                          std::string& source) {
  Sampling s = record.value_or(EdrOptions{}.sampling);
  source = record ? "the record's" : "the default: recorders filter before they sample";
  if (!o.sampling.empty()) {
    s.kind = for_option("--sampling", [&] { return parse_sampling_kind(o.sampling); });
  }
  if (!o.filter.empty()) {
    s.filter = for_option("--filter", [&] { return parse_sampling_filter(o.filter); });
  }
  if (!o.sampling.empty() || !o.filter.empty()) {
    source = record ? fmt::format("set by the options; the record says '{}'", record->text())
                    : "set by the options";
  }
  return s;
}

// From the wind: h is --dt, else a file's own sample interval (resampling a record onto another
// grid smooths it, which biases the spectrum), else WindContext's default.
EdrEstimate from_wind(const Context& ctx, const EdrCliOptions& o, const FlightPoint& point,
                      EdrOptions eo, std::string& source) {
  const WindSpec spec = for_option("--wind", [&] { return WindSpec::parse(o.wind); });
  WindContext wc;
  wc.true_airspeed_ftps = point.true_airspeed_ftps;
  if (o.dt_s) wc.dt_s = *o.dt_s;
  if (!o.dt_s && spec.is_file()) {
    try {
      wc.dt_s = flight_sample_interval(std::get<FileWind>(spec.kind).path);
    } catch (const InputError&) {  // a distance-indexed file: the default h
      ctx.note(
          fmt::format("the wind file has no time column to take h from: using --dt {} s", wc.dt_s));
    }
  }
  wc.duration_s = o.duration_s;
  wc.seed = o.seed;
  wc.max_gap_s = o.max_gap_s;
  if (const auto footprint = wind_footprint(spec, wc)) {  // the output is one row a window
    check_size(ctx, "the memory of this wind", static_cast<double>(footprint->peak_bytes),
               kMemoryLimitBytes, fmt::format("{} samples", footprint->samples));
  }
  const WindSeries w = make_wind(spec, wc);
  ctx.warn(w.warnings);
  if (auto m = airspeed_mismatch_warning(w, point)) ctx.warn(*m);
  eo.sampling = resolve_sampling(o, w.sampling, source);
  return edr_from_wind(w.wg_ftps, w.dt_s, w.t0_s, point.true_airspeed_ftps, eo);
}

// From an accelerometer record through one model; `through` names the model and the station (the
// estimate depends on both: the record's spectrum is divided by that model's |H|^2 there).
EdrEstimate from_acceleration(const Context& ctx, const EdrCliOptions& o, const FlightPoint& point,
                              EdrOptions eo, std::string& through, std::string& source) {
  const std::vector<ModelSpec> specs = o.models.specs(ctx);
  if (specs.size() != 1) {
    throw InputError(fmt::format(
        "edr from an accelerometer record takes one model (--model N, one --lag for model 4), "
        "got {}",
        specs.size()));
  }
  const FlightChannel channel =
      for_option("--channel", [&] { return parse_channel(ctx.aircraft(), o.channel); });
  FlightDataOptions fo;
  fo.dt_s = o.dt_s ? *o.dt_s : flight_sample_interval(o.flight);
  fo.max_gap_s = o.max_gap_s;
  FlightRecord rec = read_flight_data(o.flight, {channel}, fo);
  if (rec.first_time_s != rec.t0_s) {  // put the grid on the record's own first time stamp
    fo.origin_s = rec.first_time_s;
    rec = read_flight_data(o.flight, {channel}, fo);
  }
  ctx.warn(rec.warnings);
  const DiscreteModel model = discretize(point, specs[0], rec.dt_s);
  through = fmt::format(" through {} at {} (d = {} ft, column {})", specs[0].label(),
                        channel.station, channel.station_ft, channel.column);
  eo.sampling = resolve_sampling(o, rec.sampling, source);
  return edr_from_acceleration(rec.dn_g[0], rec.dt_s, rec.t0_s, point.true_airspeed_ftps, model,
                               channel.station_ft, eo);
}

std::string edr_text(const FlightPoint& point, const EdrEstimate& e, const std::string& through,
                     const std::string& source) {
  std::string out = fmt::format(
      "# gustload edr ({}{}): {} {}, V = {} ft/s; EDR = eps^(1/3) in m^(2/3)/s; windows of {} s, "
      "band {:.4g} .. {:.4g} Hz ({} ordinates a window){}\n",
      e.method, through, point.aircraft_name, point.condition_name, point.true_airspeed_ftps,
      e.window_s, e.band_low_hz, e.band_high_hz, e.ordinates,
      e.noise_floor ? ", white noise floor fitted" : "");
  out += fmt::format("# sampling model: {} ({}; docs/turbulence.md)\n", e.sampling, source);
  TextTable table(TextTable::Units::in_header);
  table.column({"t_start", "s", "{:.8g}", 14})
      .column({"t_end", "s", "{:.8g}", 14})
      .column({"EDR", "m^(2/3)/s", "{:.4f}", 20})
      .column({"ICAO", "", "", 0, TextTable::Align::left, 2});
  for (const EdrWindow& w : e.windows) {
    table.add_row({w.t_start_s, w.t_end_s, w.edr_m23_per_s,
                   icao_category_name(icao_category(w.edr_m23_per_s))});
  }
  out += table.str();
  out += fmt::format(
      "median {:.4f} m^(2/3)/s, mean {:.4f} m^(2/3)/s, peak {:.4f} m^(2/3)/s: ICAO Annex 3 "
      "category of the peak: {}\n",
      e.median_edr_m23_per_s, e.mean_edr_m23_per_s, e.peak_edr_m23_per_s,
      icao_category_name(e.peak_category));
  return out;
}

void run_edr(const Context& ctx, const EdrCliOptions& o) {
  if (o.wind.empty() == o.flight.empty()) {
    throw InputError(
        "edr needs either --wind SPEC (a vertical-wind record, e.g. file:w.csv) or --flight FILE "
        "--channel STATION=COLUMN --model N (an accelerometer record), not both");
  }
  if (!o.flight.empty() && o.channel.empty()) {
    throw InputError("--flight needs --channel STATION=COLUMN (e.g. cg=nz_cg)");
  }
  if (o.flight.empty() && (!o.channel.empty() || !o.models.models.empty())) {
    throw InputError("--channel and --model go with --flight (the accelerometer method)");
  }
  const FlightPoint point = resolve(ctx.aircraft(), ctx.condition(o.condition));
  EdrOptions eo;
  eo.window_s = o.window_s;
  eo.noise_floor = o.noise_floor;
  std::string through;  // the model and station of the accelerometer method
  std::string source;   // where the sampling model came from
  const EdrEstimate e = o.flight.empty() ? from_wind(ctx, o, point, eo, source)
                                         : from_acceleration(ctx, o, point, eo, through, source);
  const std::vector<std::string> inputs =
      o.flight.empty() ? input_files({WindSpec::parse(o.wind)}) : std::vector{o.flight};
  write_result(ctx, o.out,
               ctx.json() ? to_json(e, &point) + "\n" : edr_text(point, e, through, source),
               fmt::format("{} window(s) of {} s, peak EDR {:.4f} m^(2/3)/s ({})", e.windows.size(),
                           e.window_s, e.peak_edr_m23_per_s, icao_category_name(e.peak_category)),
               inputs);
}

}  // namespace

Command register_edr_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<EdrCliOptions>();
  auto* cmd = app.add_subcommand(
      "edr",
      "eddy dissipation rate (ICAO's turbulence metric) from a wind or accelerometer record");
  add_condition_option(*cmd, o->condition);
  add_wind_option(*cmd, o->wind,
                  "vertical-wind record: file:PATH, or a synthetic spec (docs/wind.md)");
  cmd->add_option("--flight", o->flight,
                  "accelerometer record: t [s] and load columns in g (docs/validation.md)")
      ->check(non_empty_path_check());
  cmd->add_option("--channel", o->channel,
                  "STATION=COLUMN of the accelerometer record (e.g. cg=nz_cg)");
  add_model_options(*cmd, o->models, {.required = false, .one = true});
  add_record_dt_option(*cmd, o->dt_s);
  add_duration_option(*cmd, o->duration_s,
                      "length of a synthetic wind, s (0: its natural length); truncates a file");
  add_seed_option(*cmd, o->seed);
  add_max_gap_option(*cmd, o->max_gap_s);
  cmd->add_option("--window-s", o->window_s,
                  fmt::format("length of each EDR window, s (default {:g}); one window's scatter: "
                              "{} (docs/turbulence.md)",
                              EdrOptions{}.window_s, kEdrWindowScatter))
      ->check(quantity_check(Quantity::edr_window))
      ->capture_default_str();
  cmd->add_flag("--noise-floor", o->noise_floor,
                fmt::format("fit a white sensor-noise floor with the turbulence (removes the noise "
                            "bias of light turbulence); on a clean record it biases EDR by {} "
                            "(docs/turbulence.md)",
                            kEdrNoiseFloorCost));
  cmd->add_option("--sampling", o->sampling,
                  "how the record was sampled: point (the folded spectrum) or anti-aliased (cut "
                  "at the Nyquist frequency); overrides the record's '# sampling:' directive "
                  "(default: the record's, else anti-aliased, docs/turbulence.md)");
  cmd->add_option("--filter", o->filter,
                  "the recorder's filter before sampling: butterworth:ORDER,CORNER_HZ or none; "
                  "overrides the record's (default: the record's, else none)");
  add_out_option(*cmd, o->out, "the table, or JSON with --format json");
  return {cmd, [&ctx, o] { run_edr(ctx, *o); }};
}

}  // namespace gustload::cli
