#include "study_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/flight_data.hpp"
#include "gustload/io/output_file.hpp"

namespace gustload::cli {

void add_study_options(CLI::App& cmd, StudyOptions& o) {
  add_condition_option(cmd, o.condition);
  add_model_options(cmd, o.models);
  add_station_option(cmd, o.stations,
                     fmt::format("station: cg, fwd, aft, a TOML name, or d in ft, positive forward "
                                 "(repeatable; default {})",
                                 fmt::join(StudyRequest{}.stations, " ")));
  add_dt_option(cmd, o.dt_s);
  add_wind_option(cmd, o.wind,
                  "wind spec: step:A@T, vonkarman:sigma=S,L=L, vonkarman:edr=E,L=L, file:PATH, ... "
                  "(docs/wind.md); "
                  "w_g positive down")
      ->capture_default_str();
  add_duration_option(cmd, o.duration_s,
                      "length of a synthetic wind, s (0: its natural length); truncates a file");
  add_seed_option(cmd, o.seed);
  add_max_gap_option(cmd, o.max_gap_s);
}

StudyRequest study_request(const Context& ctx, const StudyOptions& o) {
  StudyRequest q;
  q.condition = ctx.condition(o.condition);
  q.models = o.models.specs(ctx);
  q.stations = o.stations;
  check_stations(ctx, q.stations);
  q.wind = for_option("--wind", [&] { return WindSpec::parse(o.wind); });
  q.dt_s = o.dt_s;
  q.duration_s = o.duration_s;
  q.seed = o.seed;
  q.max_gap_s = o.max_gap_s;
  q.force = ctx.force;
  return q;
}

void add_cabin_options(CLI::App& cmd, CabinOptions& o) {
  cmd.add_option("--from", o.from_ft,
                 "first (aftmost) station of the cabin, ft from the c.g., positive forward "
                 "(default: the aircraft's most aft named station)")
      ->check(quantity_check(Quantity::station));
  cmd.add_option("--to", o.to_ft,
                 "last (foremost) station, ft (default: the aircraft's most forward named station)")
      ->check(quantity_check(Quantity::station));
  cmd.add_option("--step-ft", o.step_ft, "spacing of the station grid, ft")
      ->check(quantity_check(Quantity::station_step))
      ->capture_default_str();
}

std::optional<CabinGrid> aircraft_cabin(const Context& ctx, const CabinOptions& o) {
  return for_option("--from/--to/--step-ft", [&] {
    return aircraft_cabin_grid(ctx.aircraft(), o.from_ft, o.to_ft, o.step_ft);
  });
}

CabinGrid cabin_grid(const Context& ctx, const CabinOptions& o) {
  const std::optional<CabinGrid> g = aircraft_cabin(ctx, o);
  if (!g) {
    throw InputError(fmt::format(
        "aircraft '{}' has no station but the c.g.: give the cabin as --from D1 --to D2 (ft)",
        ctx.aircraft().name));
  }
  return *g;
}

void check_cabin_choice(bool cabin, bool stations_given, bool grid_given) {
  if (cabin && stations_given) {
    throw InputError(
        "--station and --cabin exclude each other: --cabin takes the stations of "
        "--from, --to and --step-ft");
  }
  if (!cabin && grid_given) {
    throw InputError(
        "--from, --to and --step-ft set the cabin grid: add --cabin (or give "
        "--station for single stations)");
  }
}

void add_flight_options(CLI::App& cmd, FlightOptions& o, bool required) {
  auto* flight = cmd.add_option("--flight", o.flight,
                                "flight-data record: t [s] and accelerometer columns in g "
                                "(docs/validation.md)")
                     ->check(non_empty_path_check());
  auto* channel =
      cmd.add_option("--channel", o.channels,
                     "STATION=COLUMN: a station (fwd, cg, aft, a TOML name or d in ft) and the "
                     "record's column for it (repeatable)")
          ->expected(1)
          ->allow_extra_args(false)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  if (required) {
    flight->required();
    channel->required();
  }
  cmd.add_option("--window", o.windows,
                 "START:END in flight-record time, s (repeatable; default: the whole overlap)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.add_option("--time-offset", o.time_offset_s,
                 fmt::format("wind time minus flight-record time for the same instant, s "
                             "(default {:g})",
                             ValidationStudy{}.time_offset_s))
      ->check(quantity_check(Quantity::time_offset));
  cmd.add_flag("--remove-mean", o.remove_mean, "subtract each signal's mean in every window");
}

std::optional<ValidationStudy> validation_study(const Context& ctx, const FlightOptions& o,
                                                std::optional<double> dt_s) {
  if (o.flight.empty()) {
    if (!o.channels.empty() || !o.windows.empty()) {
      throw InputError("--channel and --window need --flight FILE (the flight-data record)");
    }
    if (o.time_offset_s || o.remove_mean) {
      throw InputError(
          "--time-offset and --remove-mean need --flight FILE (they align and centre the flight "
          "record)");
    }
    return std::nullopt;
  }
  if (o.channels.empty()) {
    throw InputError("--flight needs at least one --channel STATION=COLUMN (e.g. cg=nz_cg)");
  }
  ValidationStudy v;
  v.flight_path = o.flight;
  v.channels = o.channels;
  for_option("--channel", [&] { parse_channels(ctx.aircraft(), o.channels); });
  for (const auto& w : o.windows) {
    v.windows.push_back(for_option("--window", [&] { return parse_window(w); }));
  }
  v.dt_s = dt_s;
  if (o.time_offset_s) v.time_offset_s = *o.time_offset_s;
  v.remove_mean = o.remove_mean;
  return v;
}

std::string series_column(const StudySeries& s) {
  std::string model = s.spec.has_lag() ? fmt::format("m4_L{}", s.spec.lag_per_s)
                                       : fmt::format("m{}", model_number(s.spec.kind));
  if (s.spec.has_lift_growth() && s.spec.kussner_terms != 3) {
    model += fmt::format("_k{}", s.spec.kussner_terms);
  }
  if (s.spec.include_gravity) model += "_grav";
  if (s.spec.plunge_only()) model += "_plunge";
  const std::string station =
      s.station_name.empty() ? fmt::format("d{:+}ft", s.station_ft) : s.station_name;
  return fmt::format("dn_{}_{} [g]", model, station);
}

std::string study_csv_header(const StudyResult& r) {
  std::string out = fmt::format(
      "# gustload simulate: {} {}, h = {} s; dn positive down (g), wg positive down (ft/s)\n",
      one_line(r.point.aircraft_name), one_line(r.point.condition_name), r.dt_s);
  out += "t [s],wg [ft/s]";
  for (const auto& s : r.series) out += "," + csv_field(series_column(s));
  out += "\n";
  return out;
}

// Times as grid_time writes them (base/text.hpp): "0.7", not "0.7000000000000001".
void append_study_csv_rows(const StudyBlock& b, int decimals, std::string& out) {
  auto it = std::back_inserter(out);
  for (std::size_t k = 0; k < b.t_s.size(); ++k) {
    fmt::format_to(it, "{},{}", grid_time(b.t_s[k], decimals), b.wg_ftps[k]);
    for (const auto& y : b.dn_g) fmt::format_to(it, ",{}", y[k]);
    out += "\n";
  }
}

std::string study_csv(const StudyResult& r) {
  StudyBlock all;
  all.t_s = r.t_s;
  all.wg_ftps = r.wg_ftps;
  for (const auto& s : r.series) all.dn_g.push_back(s.dn_g);
  std::string out = study_csv_header(r);
  append_study_csv_rows(all, grid_time_decimals(r.dt_s, r.t_s.empty() ? 0.0 : r.t_s.front()), out);
  return out;
}

void write_study_csv(const Context& ctx, const std::string& out, StudyStream& stream,
                     std::string_view summary, const std::vector<std::string>& inputs) {
  // 2^16 samples a block: ~0.5 MB per series in memory plus its text (~25 bytes a number).
  constexpr std::size_t kBlockSamples = std::size_t{1} << 16;
  StreamedOutput output(ctx, out, inputs);
  std::string text = study_csv_header(stream.setup());
  output.write(text);
  ProgressBar progress(fmt::format("simulate {}", output.to_stdout() ? "-" : out),
                       !output.to_stdout());
  StudyBlock block;
  const int decimals = grid_time_decimals(stream.setup().dt_s, stream.time_s(0));
  while (stream.next(kBlockSamples, block)) {
    text.clear();
    append_study_csv_rows(block, decimals, text);
    output.write(text);
    progress.update(stream.done(), stream.samples());
  }
  progress.finish();
  output.finish(ctx, summary);
}

}  // namespace gustload::cli
