// gustload psd: Welch PSDs of a wind and of the loads it makes per model and station (and of
// measured accelerometer channels), with the model spectra of a turbulence input (psd.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "command_outputs.hpp"
#include "commands.hpp"
#include "gustload/analysis/psd.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/flight_data.hpp"
#include "gustload/output/report.hpp"
#include "gustload/output/result_json.hpp"
#include "resources.hpp"
#include "study_options.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

// Rows of the text table a decade of frequency (the CSV and JSON have every frequency).
constexpr double kTextRowsPerDecade = 8;

struct PsdCliOptions {
  StudyOptions study;
  std::string flight;
  std::vector<std::string> channels;
  std::string window = welch_window_name(PsdOptions{}.window);
  std::optional<double> segment_s;
  std::optional<std::size_t> segment_samples;
  double overlap_percent = PsdOptions{}.overlap_percent;
  std::string detrend = detrend_name(PsdOptions{}.detrend);
  std::string frequency_unit = frequency_unit_name(PsdOptions{}.frequency_unit);
  std::string out, csv, plot, plot_wind;
};

PsdOptions psd_options(const PsdCliOptions& o) {
  PsdOptions p;
  p.window = for_option("--window", [&] { return parse_welch_window(o.window); });
  p.detrend = for_option("--detrend", [&] { return parse_detrend(o.detrend); });
  p.frequency_unit =
      for_option("--frequency-unit", [&] { return parse_frequency_unit(o.frequency_unit); });
  p.overlap_percent = o.overlap_percent;
  if (o.segment_s) p.segment_s = *o.segment_s;
  if (o.segment_samples) p.segment_samples = *o.segment_samples;
  return p;
}

// The library names its option fields; the CLI names its flags.
template <class F>
decltype(auto) with_flags(F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    std::string m = e.what();
    for (const auto& [field, flag] : {std::pair{"segment_samples", "--segment-samples"},
                                      {"segment_s", "--segment-s"},
                                      {"overlap_percent", "--overlap"}}) {
      if (m.rfind(field, 0) == 0) m = flag + m.substr(std::string_view(field).size());
    }
    throw InputError(m);
  }
}

std::string series_name(const PsdSeries& s) {
  if (s.kind == PsdSeriesKind::wind) return "w_g";
  const std::string station =
      s.station_name.empty() ? fmt::format("d{:+}ft", s.station_ft) : s.station_name;
  if (s.kind == PsdSeriesKind::measured) return fmt::format("{} {}", s.column, station);
  StudySeries ss;
  ss.spec = *s.spec;
  ss.station_ft = s.station_ft;
  ss.station_name = s.station_name;
  std::string column = series_column(ss);  // "dn_m1_cg [g]"
  return column.substr(0, column.find(' '));
}

std::string series_legend(const PsdSeries& s) {
  if (s.kind == PsdSeriesKind::wind) return "Wind w_g";
  const std::string station = station_legend(s.station_name, s.station_ft);
  if (s.kind == PsdSeriesKind::measured) return fmt::format("Measured {}, {}", s.column, station);
  return paper_model_legend(*s.spec, LegendText::unicode) + ", " + station;
}

std::string psd_text(const PsdResult& r, const std::string& command) {
  const FrequencyUnit u = r.options.frequency_unit;
  const std::string fu = frequency_unit_name(u);
  std::string out = fmt::format(
      "# gustload {}: {} {}, V = {} ft/s, wind {}; one-sided Welch PSD per {}: window {}, "
      "overlap {} %, detrend {}\n",
      command, one_line(r.point.aircraft_name), one_line(r.point.condition_name),
      r.point.true_airspeed_ftps, one_line(r.wind_description), fu,
      welch_window_name(r.options.window), r.options.overlap_percent,
      detrend_name(r.options.detrend));
  TextTable summary(TextTable::Units::in_header);
  summary.column({"series", "", "", 24, TextTable::Align::left, 0})
      .column({"h", "s", "{:.6g}", 10})
      .column({"segment", "s", "{:.6g}", 14})
      .column({"N", "", "{:.0f}", 8})
      .column({"K", "", "{:.0f}", 7})
      .column({"nu", "", "{:.1f}", 9})
      .column({"variance", "", "{:.5g}", 12})
      .column({"in band", "", "{:.5g}", 12})
      .column({"unit", "", "", 0, TextTable::Align::left, 2});
  for (const PsdSeries& s : r.series) {
    summary.add_row({series_name(s), s.dt_s, static_cast<double>(s.welch.segment) * s.dt_s,
                     static_cast<double>(s.welch.segment), static_cast<double>(s.welch.segments),
                     s.welch.degrees_of_freedom, s.variance, s.band_variance,
                     fmt::format("({})^2", s.unit)});
  }
  out +=
      "# N samples a segment, K segments, nu equivalent degrees of freedom of a bin "
      "(P / S ~ chi^2_nu / nu); variance of the series and its PSD's integral over the band\n";
  out += summary.str();
  // The table of each group of series on one frequency grid (the study's, then each channel's).
  for (std::size_t first = 0; first < r.series.size();) {
    std::size_t last = first + 1;
    while (last < r.series.size() &&
           r.series[last].welch.frequency_hz == r.series[first].welch.frequency_hz) {
      ++last;
    }
    const std::vector<double>& f = r.series[first].welch.frequency_hz;
    const std::vector<std::size_t> rows = log_spaced_indices(f, kTextRowsPerDecade);
    const bool model = !r.series[first].sampled.empty();
    out += fmt::format(
        "\n# PSD at {} of {} frequencies (every frequency in --csv and JSON){}\n", rows.size(),
        f.size(),
        model ? "; /model: the estimate over the sampled model spectrum (docs/spectra.md)" : "");
    TextTable table(TextTable::Units::in_header);
    table.column({"f", fu, "{:.5g}", 12});
    for (std::size_t i = first; i < last; ++i) {
      const PsdSeries& s = r.series[i];
      table.column({series_name(s), fmt::format("({})^2/{}", s.unit, fu), "{:.4e}", 0,
                    TextTable::Align::right, 2});
      if (!s.sampled.empty()) table.column({"/model", "", "{:.3f}", 7});
    }
    for (std::size_t j : rows) {
      std::vector<TextTable::Cell> cells{frequency_in(u, f[j])};
      for (std::size_t i = first; i < last; ++i) {
        const PsdSeries& s = r.series[i];
        cells.emplace_back(density_in(u, s.welch.psd[j]));
        if (!s.sampled.empty()) cells.emplace_back(s.welch.psd[j] / s.sampled[j]);
      }
      table.add_row(cells);
    }
    out += table.str();
    first = last;
  }
  return out;
}

std::string psd_csv(const PsdResult& r) {
  const FrequencyUnit u = r.options.frequency_unit;
  const std::string fu = frequency_unit_name(u);
  std::string text = fmt::format(
      "# gustload psd: aircraft {}, condition {}, wind {}; one-sided Welch PSD per {} (window {}, "
      "overlap {} %, detrend {}); model_continuous |H(j w)|^2 Phi, model_sampled the discrete "
      "model times the sampled spectrum (empty without a turbulence wind)\n"
      "series,kind,model,lag [1/s],station,d [ft],column,frequency [{}],psd [unit^2/{}],"
      "model_continuous [unit^2/{}],model_sampled [unit^2/{}],unit\n",
      one_line(r.point.aircraft_name), one_line(r.point.condition_name),
      one_line(r.wind_description), fu, welch_window_name(r.options.window),
      r.options.overlap_percent, detrend_name(r.options.detrend), fu, fu, fu, fu);
  auto it = std::back_inserter(text);
  for (const PsdSeries& s : r.series) {
    const std::string model = s.spec ? fmt::format("{}", model_number(s.spec->kind)) : "";
    const std::string lag = s.spec && s.spec->has_lag() ? fmt::format("{}", s.spec->lag_per_s) : "";
    const std::string d = s.kind == PsdSeriesKind::wind ? "" : fmt::format("{}", s.station_ft);
    for (std::size_t j = 0; j < s.welch.frequency_hz.size(); ++j) {
      const auto model_value = [&](const std::vector<double>& v) {
        return v.empty() ? std::string() : fmt::format("{}", density_in(u, v[j]));
      };
      fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(series_name(s)),
                     psd_series_kind_name(s.kind), model, lag, csv_field(s.station_name), d,
                     csv_field(s.column), frequency_in(u, s.welch.frequency_hz[j]),
                     density_in(u, s.welch.psd[j]), model_value(s.continuous),
                     model_value(s.sampled), s.unit);
    }
  }
  return text;
}

// Log-log: each series' estimate, its sampled model and its continuous one; the loads' (g^2) or
// the wind's ((ft/s)^2: they share no axis).
XYChart psd_chart(const PsdResult& r, bool wind) {
  const FrequencyUnit u = r.options.frequency_unit;
  const std::string unit = wind ? "ft/s" : "g";
  XYChart chart{fmt::format("Frequency, {}", frequency_unit_name(u)),
                fmt::format("PSD, ({})^2/{}", unit, frequency_unit_name(u)),
                true,
                true,
                {}};
  for (const PsdSeries& s : r.series) {
    if (s.unit != unit) continue;
    std::vector<double> f, p;
    for (std::size_t j = 0; j < s.welch.frequency_hz.size(); ++j) {
      if (!(s.welch.psd[j] > 0)) continue;  // a log axis
      f.push_back(frequency_in(u, s.welch.frequency_hz[j]));
      p.push_back(density_in(u, s.welch.psd[j]));
    }
    if (f.size() >= 2) chart.series.push_back({series_legend(s) + " (Welch)", f, p});
    for (const auto& [model, name] :
         {std::pair{&s.sampled, "sampled model"}, {&s.continuous, "continuous model"}}) {
      if (model->empty()) continue;
      std::vector<double> fm, pm;
      for (std::size_t j = 0; j < model->size(); ++j) {
        if (!((*model)[j] > 0)) continue;
        fm.push_back(frequency_in(u, s.welch.frequency_hz[j]));
        pm.push_back(density_in(u, (*model)[j]));
      }
      if (fm.size() >= 2) chart.series.push_back({series_legend(s) + ", " + name, fm, pm});
    }
  }
  return chart;
}

void run_psd(const Context& ctx, const PsdCliOptions& o) {
  if (!o.flight.empty() && o.channels.empty()) {
    throw InputError("--flight needs --channel STATION=COLUMN (e.g. cg=nz_cg)");
  }
  if (o.flight.empty() && !o.channels.empty()) {
    throw InputError("--channel goes with --flight (the accelerometer record)");
  }
  if (o.segment_s && o.segment_samples) {
    throw InputError("--segment-s and --segment-samples both give the segment: give one");
  }
  const PsdOptions options = psd_options(o);
  const StudyRequest request = study_request(ctx, o.study);
  std::vector<std::string> inputs = input_files({request.wind});
  if (!o.flight.empty()) inputs.push_back(o.flight);
  CommandOutputs outputs(ctx, o.out, o.plot, o.csv, inputs, o.plot_wind);
  check_study_memory(ctx, request, request.models.size() * request.stations.size());
  const StudyResult study = run_study(ctx.aircraft(), request);
  ctx.warn(study.warnings);
  std::optional<TurbulenceSpec> turbulence;
  if (const auto* t = std::get_if<TurbulenceWind>(&request.wind.kind)) turbulence = t->turbulence;
  PsdResult r = with_flags([&] { return study_psd(study, turbulence, options); });
  if (!o.flight.empty()) {
    const std::vector<FlightChannel> channels =
        for_option("--channel", [&] { return parse_channels(ctx.aircraft(), o.channels); });
    FlightDataOptions fo;
    fo.dt_s = flight_sample_interval(o.flight);
    fo.max_gap_s = request.max_gap_s;
    FlightRecord rec = read_flight_data(o.flight, channels, fo);
    if (rec.first_time_s != rec.t0_s) {  // the grid on the record's own first time stamp
      fo.origin_s = rec.first_time_s;
      rec = read_flight_data(o.flight, channels, fo);
    }
    ctx.warn(rec.warnings);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      with_flags([&] {
        add_measured_psd(r, rec.dn_g[c], rec.dt_s, channels[c].station, channels[c].station_ft,
                         channels[c].column);
      });
    }
  }
  if (outputs.plot()) outputs.write_figure(psd_chart(r, false));
  if (outputs.second_plot()) outputs.write_second_figure(psd_chart(r, true));
  if (outputs.csv()) outputs.write_csv(psd_csv(r));
  const PsdSeries& wind = r.series.front();
  outputs.finish(ctx, ctx.json() ? to_json(r) + "\n" : psd_text(r, "psd"),
                 fmt::format("{} series, {} segments of {} samples", r.series.size(),
                             wind.welch.segments, wind.welch.segment));
}

}  // namespace

Command register_psd_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<PsdCliOptions>();
  auto* cmd = app.add_subcommand(
      "psd", "Welch power spectral densities of a wind and of its loads per model and station");
  add_study_options(*cmd, o->study);
  cmd->add_option(
         "--flight", o->flight,
         "also the PSD of measured channels of this accelerometer record (docs/validation.md)")
      ->check(non_empty_path_check());
  cmd->add_option("--channel", o->channels,
                  "STATION=COLUMN of the accelerometer record (repeatable; e.g. cg=nz_cg)");
  cmd->add_option("--window", o->window, "Welch window: hann, hamming, blackman or rectangular")
      ->capture_default_str();
  cmd->add_option("--segment-s", o->segment_s,
                  "Welch segment length, s (default: the largest power of two of samples within "
                  "an eighth of the record)")
      ->check(quantity_check(Quantity::psd_segment));
  cmd->add_option("--segment-samples", o->segment_samples,
                  "Welch segment length in samples (instead of --segment-s)");
  cmd->add_option("--overlap", o->overlap_percent, "overlap of consecutive segments, %")
      ->check(quantity_check(Quantity::psd_overlap))
      ->capture_default_str();
  cmd->add_option("--detrend", o->detrend, "removed from each segment: none, mean or linear")
      ->capture_default_str();
  cmd->add_option("--frequency-unit", o->frequency_unit,
                  "Hz, or rad/s (the density then per rad/s: the one per Hz / (2 pi))")
      ->capture_default_str();
  add_out_option(*cmd, o->out, "the table, or JSON with --format json");
  cmd->add_option("--csv", o->csv, "also every frequency of every series as CSV to FILE")
      ->check(non_empty_path_check());
  cmd->add_option(
         "--plot", o->plot,
         "also draw the loads' PSDs (log-log) with the model spectra to FILE.svg/.png/.pdf "
         "(gnuplot)")
      ->check(non_empty_path_check());
  cmd->add_option("--plot-wind", o->plot_wind,
                  "also draw the wind's PSD (log-log) with its model spectra to FILE.svg/.png/.pdf")
      ->check(non_empty_path_check());
  return {cmd, [&ctx, o] { run_psd(ctx, *o); }};
}

}  // namespace gustload::cli
