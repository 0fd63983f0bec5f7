// batch_files.hpp: batch runs over wind files, directories of files and synthetic seeds (what
// `gustload batch` runs), loaded in parallel and run through the batch engine.
#include "common.hpp"
#include "gustload/analysis/batch_files.hpp"

namespace gustload::python {
namespace {

py::list record_infos(const BatchFilesResult& r) {
  py::list out;
  for (const BatchRecordInfo& rec : r.records) {
    py::dict d;
    d["source"] = rec.source;
    d["seed"] = rec.seed;
    d["samples"] = rec.samples;
    d["t0_s"] = rec.t0_s;
    out.append(make_result("BatchRecord", d));
  }
  return out;
}

// Time [s] of each statistic's extreme in its record's own time (t0_r + k h).
py::array_t<double> extreme_times(const BatchFilesResult& r, bool of_max) {
  const std::size_t R = r.records.size(), M = r.models.size(), S = r.stations_ft.size();
  py::array_t<double> t(std::vector<py::ssize_t>{
      static_cast<py::ssize_t>(R), static_cast<py::ssize_t>(M), static_cast<py::ssize_t>(S)});
  double* out = t.mutable_data();
  for (std::size_t i = 0; i < R; ++i) {
    for (std::size_t mi = 0; mi < M; ++mi) {
      for (std::size_t s = 0; s < S; ++s) {
        const LoadStatistics& st = r.at(i, mi, s);
        *out++ = r.time_s(i, of_max ? st.max_sample : st.min_sample);
      }
    }
  }
  return t;
}

// A results.BatchSummary: arrays [model, station, column] (the percentiles, then the extreme).
py::object summary_result(const BatchFilesResult& r, const BatchSummary& s) {
  const std::size_t M = r.models.size(), S = r.stations_ft.size(), C = s.percentiles.size() + 1;
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(M), static_cast<py::ssize_t>(S),
                                       static_cast<py::ssize_t>(C)};
  py::array_t<double> peak(shape), min(shape), rms(shape);
  py::array_t<std::int64_t> records(std::vector<py::ssize_t>{shape[0], shape[1]});
  for (const BatchSummaryRow& row : s.rows) {
    for (std::size_t c = 0; c < C; ++c) {
      const auto i = static_cast<py::ssize_t>(row.model), j = static_cast<py::ssize_t>(row.station),
                 k = static_cast<py::ssize_t>(c);
      peak.mutable_at(i, j, k) = row.peak_abs_g[c];
      min.mutable_at(i, j, k) = row.min_g[c];
      rms.mutable_at(i, j, k) = row.rms_g[c];
    }
    records.mutable_at(static_cast<py::ssize_t>(row.model), static_cast<py::ssize_t>(row.station)) =
        static_cast<std::int64_t>(row.records);
  }
  std::vector<std::string> columns;
  for (std::size_t c = 0; c < C; ++c) columns.push_back(summary_column_label(s, c));
  py::dict d;
  d["percentiles"] = copy_array(s.percentiles);
  d["columns"] = columns;
  d["peak_abs_g"] = peak;
  d["min_g"] = min;
  d["rms_g"] = rms;
  d["records"] = records;
  return make_result("BatchSummary", d);
}

}  // namespace

void bind_batch_files(py::module_& m) {
  m.def(
      "batch_files",
      [](const Aircraft& aircraft, std::string condition, std::vector<ModelSpec> models,
         const py::handle& stations, double dt_s, std::vector<std::string> inputs,
         std::size_t synthetic, const py::handle& synthetic_wind, double duration_s,
         std::uint64_t seed, unsigned threads, double max_gap_s, const py::object& progress,
         const std::optional<std::vector<double>>& percentiles) {
        BatchFilesRequest q;
        q.condition = std::move(condition);
        q.models = std::move(models);
        q.stations = station_names_arg(stations);
        q.dt_s = dt_s;
        q.inputs = paths_arg(std::move(inputs), "inputs");
        q.synthetic = synthetic;
        q.synthetic_wind = wind_spec_arg(synthetic_wind);
        q.duration_s = duration_s;
        q.seed = seed;
        q.threads = threads;
        q.max_gap_s = max_gap_s;
        // Called between chunks from this thread: Ctrl-C (KeyboardInterrupt) stops the run there,
        // and the caller's progress(done, total) is called.
        const BatchProgress report = [&progress](std::size_t done, std::size_t total) {
          py::gil_scoped_acquire acquire;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (!progress.is_none()) progress(done, total);
        };
        BatchFilesResult r;
        std::optional<BatchSummary> summary;
        {
          py::gil_scoped_release release;
          r = batch_files(aircraft, q, report);
          if (percentiles) {
            BatchSummaryBuilder builder(r, *percentiles);
            builder.add(r);
            summary = builder.summary();
          }
        }
        warn(r.warnings);
        py::dict out = statistics_arrays(r.statistics, r.records.size(), r.models.size(),
                                         r.stations_ft.size());
        out["t_max_s"] = extreme_times(r, true);
        out["t_min_s"] = extreme_times(r, false);
        out["point"] = r.point;
        out["models"] = r.models;
        out["stations_ft"] = copy_array(r.stations_ft);
        out["station_names"] = r.station_names;
        out["dt_s"] = r.dt_s;
        out["records"] = record_infos(r);
        out["warnings"] = r.warnings;
        out["threads"] = r.threads;
        out["summary"] = summary ? summary_result(r, *summary) : py::none();
        return make_result("BatchFilesResult", out);
      },
      "aircraft"_a, py::kw_only(), "condition"_a = "", "models"_a,
      "stations"_a = BatchFilesRequest{}.stations, "dt_s"_a = BatchFilesRequest{}.dt_s,
      "inputs"_a = std::vector<std::string>{}, "synthetic"_a = BatchFilesRequest{}.synthetic,
      "synthetic_wind"_a = BatchFilesRequest{}.synthetic_wind.text,
      "duration_s"_a = BatchFilesRequest{}.duration_s, "seed"_a = BatchFilesRequest{}.seed,
      "threads"_a = BatchFilesRequest{}.threads, "max_gap_s"_a = BatchFilesRequest{}.max_gap_s,
      "progress"_a = py::none(), "percentiles"_a = py::none(),
      "What `gustload batch` runs: the load statistics of wind files, directories of *.csv files "
      "(sorted) and `synthetic` realizations of synthetic_wind (seeds seed, seed + 1, ...), for "
      "every model and station (names or ft; default every station of the aircraft), at h = "
      "dt_s [s]. Returns a BatchFilesResult of arrays [record, model, station]: max_g, min_g, "
      "rms_g, "
      "peak_abs_g [g], max_sample, min_sample, samples, t_max_s, t_min_s [s, in each record's "
      "own time: t0 + k h]; and point, models, stations_ft, station_names, dt_s, records (source, "
      "seed, samples, t0_s per record), warnings (also issued as GustloadWarning), threads. "
      "progress(done, total), if given, is called after each chunk of records. With "
      "percentiles (e.g. [50, 90, 99]) also summary: a BatchSummary of the percentiles across "
      "records (`gustload batch --summary`, docs/fleet.md).");
}

}  // namespace gustload::python
