// gustload wind SPEC --out w.csv: writes any wind (synthetic or a resampled file) as a CSV file
// (make_wind and wind_csv in wind.hpp) or JSON (write_wind_json in result_json.hpp), written in
// blocks: memory is the wind's samples (and a turbulence embedding while it is made).
#include <fmt/format.h>

#include "commands.hpp"
#include "gustload/output/result_json.hpp"
#include "gustload/wind/wind.hpp"
#include "resources.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

struct WindOptions {
  std::string spec;
  std::string out;
  std::string condition;
  std::optional<double> airspeed_ftps;  // overrides the condition's
  double dt_s = WindContext{}.dt_s;
  double duration_s = WindContext{}.duration_s;
  std::uint64_t seed = WindContext{}.seed;
  double max_gap_s = WindContext{}.max_gap_s;
};

void run_wind(const Context& ctx, const WindOptions& o) {
  const WindSpec spec = for_option("SPEC", [&] { return WindSpec::parse(o.spec); });
  const std::string condition = o.airspeed_ftps ? std::string() : ctx.condition(o.condition);
  WindContext wc;
  wc.true_airspeed_ftps =
      o.airspeed_ftps ? *o.airspeed_ftps : ctx.aircraft().condition(condition).true_airspeed_ftps;
  wc.dt_s = o.dt_s;
  wc.duration_s = o.duration_s;
  wc.seed = o.seed;
  wc.max_gap_s = o.max_gap_s;
  const char* what = ctx.json() ? "the JSON output" : "the CSV output";
  const std::optional<WindFootprint> footprint = wind_footprint(spec, wc);
  if (footprint) {
    check_size(ctx, "the memory of this wind", static_cast<double>(footprint->peak_bytes),
               kMemoryLimitBytes, fmt::format("{} samples", footprint->samples));
    check_rows_output(ctx, what, footprint->samples, 2);
  }
  const WindSeries w = make_wind(spec, wc);
  if (!footprint) check_rows_output(ctx, what, w.wg_ftps.size(), 2);
  ctx.warn(w.warnings);
  StreamedOutput output(ctx, o.out, input_files({spec}));
  if (ctx.json()) {
    write_wind_json(w, wc.true_airspeed_ftps, [&](std::string_view text) { output.write(text); });
  } else {
    constexpr std::size_t kBlockSamples = std::size_t{1} << 16;
    std::string text = wind_csv_header(w, wc.true_airspeed_ftps);
    for (std::size_t first = 0; first < w.wg_ftps.size(); first += kBlockSamples) {
      append_wind_csv_rows(w, first, kBlockSamples, text);
      output.write(text);
      text.clear();
    }
  }
  output.finish(
      ctx, fmt::format("{} samples, h = {} s, t = {} .. {} s", w.wg_ftps.size(), w.dt_s,
                       time_text(w.t0_s, time_decimals(w.dt_s, w.t0_s)),
                       time_text(w.time_s(w.wg_ftps.size() - 1), time_decimals(w.dt_s, w.t0_s))));
}

}  // namespace

Command register_wind_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<WindOptions>();
  auto* cmd = app.add_subcommand(
      "wind",
      "write a wind (step, ramp, sine, 1-cos, dryden, vonkarman, file:) as CSV, w_g positive down");
  cmd->add_option(
         "spec", o->spec,
         "wind spec: step:A@T, ramp:A@T0..T1, sine:A,F[@T], 1-cos:U,H[@T], "
         "dryden:SIGMA,L, vonkarman:SIGMA,L (or keywords: vonkarman:sigma=6,L=2500, or the "
         "eddy dissipation rate: vonkarman:edr=0.3,L=2500, m^(2/3)/s), "
         "file:PATH (docs/wind.md); ft/s, ft, s, Hz")
      ->required();
  add_out_option(*cmd, o->out, "CSV, or JSON with --format json");
  add_condition_option(*cmd, o->condition);
  cmd->add_option("--airspeed", o->airspeed_ftps,
                  "true airspeed, ft/s (instead of the condition's): turns distance into time")
      ->check(quantity_check(Quantity::true_airspeed));
  add_dt_option(*cmd, o->dt_s);
  add_duration_option(*cmd, o->duration_s,
                      "length of a synthetic wind, s (0: its natural length); truncates a file");
  add_seed_option(*cmd, o->seed);
  add_max_gap_option(*cmd, o->max_gap_s);
  return {cmd, [&ctx, o] { run_wind(ctx, *o); }};
}

}  // namespace gustload::cli
