// gustload batch: peak and rms loads of many wind records (files, directories of files, rows of
// .npy arrays, or N synthetic turbulence realizations with consecutive seeds) for every model and
// station (BatchFilesStream in batch_files.hpp, on all cores). CSV (one row per record, model and
// station) or JSON (result_json.hpp), written chunk by chunk as the records finish, in record
// order; times are in each record's own time (a file's time stamps).
#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "commands.hpp"
#include "gustload/analysis/batch_files.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/npy.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/output/result_json.hpp"
#include "resources.hpp"

namespace gustload::cli {
namespace {

struct BatchOptions {
  std::vector<std::string> inputs;
  std::string condition;
  ModelOptions models;
  std::vector<std::string> stations = BatchFilesRequest{}.stations;
  double dt_s = BatchFilesRequest{}.dt_s;
  bool dt_given = false;  // set from the parser: a .npy input needs it
  std::size_t synthetic = BatchFilesRequest{}.synthetic;
  std::string wind = BatchFilesRequest{}.synthetic_wind.text;
  double duration_s = BatchFilesRequest{}.duration_s;
  std::uint64_t seed = BatchFilesRequest{}.seed;
  unsigned threads = BatchFilesRequest{}.threads;
  double max_gap_s = BatchFilesRequest{}.max_gap_s;
  std::string out;
  bool no_progress = false;
  bool summary = false;
  std::vector<double> percentiles = kDefaultSummaryPercentiles;
};

std::string batch_csv_header(const BatchFilesResult& r) {
  return fmt::format(
      "# gustload batch: aircraft {}, condition {}, h = {} s; dn = load increment, positive down; "
      "times in each record's own time\n"
      "record,source,seed,model,lag [1/s],station,d [ft],samples,max_dn [g],t_max [s],"
      "min_dn [g],t_min [s],peak_abs_dn [g],rms_dn [g]\n",
      one_line(r.point.aircraft_name), one_line(r.point.condition_name), r.dt_s);
}

std::string batch_csv_rows(const BatchFilesResult& r, const BatchChunk& chunk) {
  std::string text;
  auto it = std::back_inserter(text);
  for (std::size_t i = 0; i < chunk.records.size(); ++i) {
    const BatchRecordInfo& rec = chunk.records[i];
    const auto time_s = [&](std::size_t k) { return rec.t0_s + static_cast<double>(k) * r.dt_s; };
    const std::string seed = rec.seed ? fmt::format("{}", *rec.seed) : "";
    for (std::size_t m = 0; m < r.models.size(); ++m) {
      const std::string lag = r.models[m].has_lag() ? fmt::format("{}", r.models[m].lag_per_s) : "";
      for (std::size_t s = 0; s < r.stations_ft.size(); ++s) {
        const LoadStatistics& st =
            chunk.statistics[(i * r.models.size() + m) * r.stations_ft.size() + s];
        fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", chunk.first + i + 1,
                       csv_field(rec.source), seed, model_number(r.models[m].kind), lag,
                       csv_field(r.station_names[s]), r.stations_ft[s], rec.samples, st.max_g,
                       time_s(st.max_sample), st.min_g, time_s(st.min_sample), st.peak_abs_g(),
                       st.rms_g);
      }
    }
  }
  return text;
}

// The summary across records as rows of the same table (after the records): record "p50", ...,
// "max", source "summary of N records", the percentile of peak_abs_dn, min_dn (read downward) and
// rms_dn, the other columns empty.
std::string batch_csv_summary_rows(const BatchFilesResult& r, const BatchSummary& summary) {
  std::string text = fmt::format(
      "# summary across records: percentiles (Hyndman & Fan type 7, numpy.percentile's default) "
      "of peak_abs_dn and rms_dn, min_dn read downward (its pP is the (100 - P)th percentile, its "
      "max the most negative minimum)\n");
  auto it = std::back_inserter(text);
  for (const BatchSummaryRow& row : summary.rows) {
    const ModelSpec& spec = r.models[row.model];
    const std::string lag = spec.has_lag() ? fmt::format("{}", spec.lag_per_s) : "";
    for (std::size_t c = 0; c < row.peak_abs_g.size(); ++c) {
      fmt::format_to(it, "{},summary of {} records,,{},{},{},{},,,,{},,{},{}\n",
                     summary_column_label(summary, c), row.records, model_number(spec.kind), lag,
                     csv_field(r.station_names[row.station]), r.stations_ft[row.station],
                     row.min_g[c], row.peak_abs_g[c], row.rms_g[c]);
    }
  }
  return text;
}

// An upper bound of the output: per record, its text with every number 0 and the longest source
// name, plus kBytesPerNumber for each of its numbers (CSV: 12 a row; JSON: 5 a record, 8 a load).
double batch_output_bound(const BatchFilesResult& setup, const BatchFilesRequest& q,
                          std::size_t records, bool json) {
  std::string longest = q.synthetic > 0 ? q.synthetic_wind.text : "";
  for (const std::string& file : batch_input_files(q)) {
    if (file.size() + 22 > longest.size()) longest = file + "[" + std::string(20, '0') + "]";
  }
  const std::size_t loads = setup.models.size() * setup.stations_ft.size();
  BatchChunk zero;
  zero.records.push_back({longest, 0, 0, 0});
  zero.statistics.assign(loads, LoadStatistics{});
  const double text = static_cast<double>(json ? batch_json_records(setup, zero).size()
                                               : batch_csv_rows(setup, zero).size());
  const double numbers =
      json ? 5.0 + 8.0 * static_cast<double>(loads) : 12.0 * static_cast<double>(loads);
  const double head =
      static_cast<double>(json ? batch_json_begin(setup).size() : batch_csv_header(setup).size());
  return head + static_cast<double>(records) * (text + numbers * kBytesPerNumber);
}

// A .npy array carries no time: its sample interval must be given, not defaulted.
void require_dt_for_arrays(const BatchFilesRequest& q, bool dt_given) {
  if (dt_given) return;
  for (const std::string& file : batch_input_files(q)) {
    if (is_npy_file(file)) {
      throw InputError(fmt::format(
          "{}: a .npy wind array carries no time: give its sample interval with --dt", file));
    }
  }
}

void run_batch(const Context& ctx, const BatchOptions& o) {
  BatchFilesRequest q;
  q.condition = ctx.condition(o.condition);
  q.models = o.models.specs(ctx);
  q.stations = o.stations;
  check_stations(ctx, q.stations);
  q.dt_s = o.dt_s;
  q.inputs = o.inputs;
  q.synthetic = o.synthetic;
  q.synthetic_wind = for_option("--wind", [&] { return WindSpec::parse(o.wind); });
  q.duration_s = o.duration_s;
  q.seed = o.seed;
  q.threads = o.threads;
  q.max_gap_s = o.max_gap_s;
  q.force = ctx.force;
  require_dt_for_arrays(q, o.dt_given);
  BatchFilesStream stream(ctx.aircraft(), q);
  const BatchFilesResult& setup = stream.setup();
  std::optional<BatchSummaryBuilder> summary;
  if (o.summary) summary.emplace(setup, o.percentiles);
  check_size(ctx, ctx.json() ? "the JSON output" : "the CSV output",
             batch_output_bound(setup, q, stream.records(), ctx.json()), kOutputLimitBytes,
             fmt::format("{} records x {} models x {} stations, numbers at up to {:.0f} bytes",
                         stream.records(), setup.models.size(), setup.stations_ft.size(),
                         kBytesPerNumber));
  if (const auto& f = stream.synthetic_footprint()) {
    // One record made per thread at a time, and a chunk of winds held for the engine.
    const double threads = setup.threads;
    check_size(ctx, "the memory of this batch",
               threads * static_cast<double>(f->peak_bytes) +
                   8 * std::max(static_cast<double>(kBatchChunkSamples),
                                threads * static_cast<double>(f->samples)),
               kMemoryLimitBytes,
               fmt::format("{} threads making records of {} samples", setup.threads, f->samples));
  }
  // The files read, directories expanded: the output may be none of them (checked before the
  // batch runs).
  std::vector<std::string> read = batch_input_files(q);
  for (const std::string& f : input_files({q.synthetic_wind})) read.push_back(f);
  StreamedOutput output(ctx, o.out, read);
  output.write(ctx.json() ? batch_json_begin(setup) : batch_csv_header(setup));
  std::vector<std::string> warnings = setup.warnings;
  ProgressBar bar("batch records", !o.no_progress);
  bar.update(0, stream.records());
  BatchChunk chunk;
  while (stream.next(chunk)) {
    output.write(ctx.json() ? batch_json_records(setup, chunk) : batch_csv_rows(setup, chunk));
    if (summary) summary->add(chunk);
    warnings.insert(warnings.end(), chunk.warnings.begin(), chunk.warnings.end());
    bar.update(stream.done(), stream.records());
  }
  if (summary) {
    const BatchSummary s = summary->summary();
    output.write(ctx.json() ? batch_json_end(setup, s) : batch_csv_summary_rows(setup, s));
  } else if (ctx.json()) {
    output.write(batch_json_end());
  }
  bar.finish();
  ctx.warn(warnings);
  output.finish(ctx, fmt::format("{} records x {} models x {} stations", stream.records(),
                                 setup.models.size(), setup.stations_ft.size()));
}

}  // namespace

Command register_batch_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<BatchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "peak and rms loads of many wind records (files, directories of *.csv, *.nc and *.npy, "
      "rows of .npy arrays, or N synthetic turbulence realizations) per model and station, on "
      "all cores");
  cmd->add_option(
      "inputs", o->inputs,
      "wind files (CSV, NetCDF, .npy arrays [records, samples]: a .npy carries no time, "
      "so it needs --dt; docs/wind.md) or directories of them");
  add_condition_option(*cmd, o->condition);
  add_model_options(*cmd, o->models);
  add_station_option(*cmd, o->stations,
                     "station: cg, fwd, aft, a TOML name, or d in ft, positive forward "
                     "(repeatable; default: every station of the aircraft)");
  CLI::Option* dt = add_dt_option(*cmd, o->dt_s);
  cmd->add_option("--synthetic", o->synthetic,
                  "N synthetic realizations of --wind, seeds --seed, --seed + 1, ...")
      ->check(quantity_check(Quantity::record_count))
      ->capture_default_str();
  add_wind_option(*cmd, o->wind, "wind spec of the synthetic records (docs/wind.md)")
      ->capture_default_str();
  add_duration_option(
      *cmd, o->duration_s,
      "length of each synthetic record, s (0: its natural length); truncates files");
  add_seed_option(*cmd, o->seed, "seed of the first synthetic record");
  cmd->add_option("--threads", o->threads, "worker threads (0: every core)")
      ->check(quantity_check(Quantity::threads))
      ->capture_default_str();
  add_max_gap_option(*cmd, o->max_gap_s);
  add_out_option(*cmd, o->out, "CSV, or JSON with --format json");
  cmd->add_flag("--no-progress", o->no_progress, "no progress bar even on a terminal");
  cmd->add_flag("--summary", o->summary,
                "after the records, percentiles across them of each model and station's peak, "
                "min and rms (docs/cli.md)");
  CLI::Option* percentiles =
      cmd->add_option("--percentiles", o->percentiles,
                      "the summary's percentiles, % (comma-separated; the max is always given)")
          ->delimiter(',')
          ->check(quantity_check(Quantity::percentile))
          ->default_str(fmt::format("{}", fmt::join(kDefaultSummaryPercentiles, ",")));
  return {cmd, [&ctx, o, dt, percentiles] {
            o->dt_given = dt->count() > 0;
            if (percentiles->count() > 0 && !o->summary) {
              throw InputError("--percentiles: it goes with --summary (the summary's columns)");
            }
            run_batch(ctx, *o);
          }};
}

}  // namespace gustload::cli
