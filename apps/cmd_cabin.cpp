// gustload cabin: the exact load envelope along the cabin (cabin_envelopes in cabin_envelope.hpp).
#include <fmt/format.h>

#include "commands.hpp"
#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/base/text.hpp"
#include "gustload/output/result_json.hpp"
#include "resources.hpp"
#include "study_options.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

std::string envelope_text(const Aircraft& aircraft, const StudyResult& r, const CabinGrid& grid,
                          const std::vector<CabinEnvelope>& envelopes) {
  std::string out = fmt::format(
      "# gustload cabin: {} {}, wind {}, h = {} s; dn positive down (g), station d positive "
      "forward (ft); dn_max and dn_min are exactly linear between listed stations (* = a corner "
      "of the envelope)\n",
      r.point.aircraft_name, r.point.condition_name, one_line(r.wind_description), r.dt_s);
  const int decimals = time_decimals(r.dt_s, r.t_s.empty() ? 0.0 : r.t_s.front());
  // The grid's stations with the decimals of its step and ends and named stations (at most 0.01
  // ft more: a corner).
  int station_decimals = std::max(
      {decimal_places(grid.step_ft), decimal_places(grid.from_ft), decimal_places(grid.to_ft)});
  for (const Station& s : grid.named) {
    if (s.d_ft >= grid.from_ft && s.d_ft <= grid.to_ft) {
      station_decimals = std::max(station_decimals, decimal_places(s.d_ft));
    }
  }
  for (const CabinEnvelope& e : envelopes) {
    const auto& c = e.rms_quadratic_g2;
    // 6 significant digits: rms to 4 decimals of g over the cabin needs fewer.
    out += fmt::format("\n{}: rms(d)^2 = {:.6g} g^2 {:+.6g} g^2/ft * d {:+.6g} g^2/ft^2 * d^2\n",
                       e.spec.label(), c[0], c[1], c[2]);
    TextTable table(TextTable::Units::in_header);
    table
        .column({"station", "ft", "", 12})  // the distance and '*' at a corner
        .column({"dn_max", "g", "{:.5f}", 10})
        .column({"t_max", "s", "", 11})
        .column({"dn_min", "g", "{:.5f}", 10})
        .column({"t_min", "s", "", 11})
        .column({"rms", "g", "{:.5f}", 9})
        .column({"name", "", "", 0, TextTable::Align::left, 2});
    for (const EnvelopeStation& s : e.stations) {
      // A corner lies anywhere: its station to 0.01 ft (loads are linear between stations).
      table.add_row({fmt::format("{:.{}f}{}", s.station_ft, s.breakpoint ? 2 : station_decimals,
                                 s.breakpoint ? '*' : ' '),
                     s.dn_max_g, time_text(s.t_max_s, decimals), s.dn_min_g,
                     time_text(s.t_min_s, decimals), s.rms_g, aircraft.station_name(s.station_ft)});
    }
    out += table.str();
    const EnvelopeStation &hi = e.worst_max(), &lo = e.worst_min();
    out += fmt::format(
        "largest dn_max {:.5f} g at {} ft (t = {} s); smallest dn_min {:.5f} g at {} ft (t = {} "
        "s)\n",
        hi.dn_max_g, hi.station_ft, time_text(hi.t_max_s, decimals), lo.dn_min_g, lo.station_ft,
        time_text(lo.t_min_s, decimals));
  }
  return out;
}

}  // namespace

Command register_cabin_command(CLI::App& app, Context& ctx) {
  auto options = std::make_shared<StudyOptions>();
  auto cabin = std::make_shared<CabinOptions>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "cabin", "exact load envelope (max, min, rms of dn) along the cabin for models 1-5");
  add_condition_option(*cmd, options->condition);
  add_model_options(*cmd, options->models);
  add_dt_option(*cmd, options->dt_s);
  add_wind_option(*cmd, options->wind,
                  "wind spec: step:A@T, vonkarman:edr=E,L=L, file:PATH, ... (docs/wind.md); w_g "
                  "positive down")
      ->capture_default_str();
  add_duration_option(*cmd, options->duration_s,
                      "length of a synthetic wind, s (0: its natural length); truncates a file");
  add_seed_option(*cmd, options->seed);
  add_max_gap_option(*cmd, options->max_gap_s);
  add_cabin_options(*cmd, *cabin);
  add_out_option(*cmd, *out, "the envelope table, or JSON with --format json");
  return {cmd, [&ctx, options, cabin, out] {
            const StudyRequest request = study_request(ctx, *options);
            const CabinGrid grid = cabin_grid(ctx, *cabin);
            // The study's series and, per model, the basis responses a_k and b_k (Eq. 16). The
            // output is the grid (at most kMaxCabinStations) and the breakpoints: no check.
            check_study_memory(ctx, request, request.models.size() * (request.stations.size() + 2));
            const StudyResult r = run_study(ctx.aircraft(), request);
            ctx.warn(r.warnings);
            const std::vector<CabinEnvelope> envelopes = cabin_envelopes(r, grid);
            std::size_t listed = 0;
            for (const auto& e : envelopes) listed += e.stations.size();
            write_result(ctx, *out,
                         ctx.json() ? to_json(r, envelopes) + "\n"
                                    : envelope_text(ctx.aircraft(), r, grid, envelopes),
                         fmt::format("{} model(s), {} .. {} ft, {} listed stations",
                                     envelopes.size(), grid.from_ft, grid.to_ft, listed),
                         input_files({request.wind}));
          }};
}

}  // namespace gustload::cli
