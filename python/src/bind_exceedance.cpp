// level_crossings.hpp and exceedance.hpp: level-crossing counts of one load series
// (gustload.exceedance), mergeable and picklable (LevelCrossings, what gustload.fleet.exceedance
// sends between processes), and the counts over wind files, synthetic records and measured
// channels (gustload.exceedance_files, what `gustload exceedance` runs).
#include "common.hpp"
#include "gustload/analysis/exceedance.hpp"
#include "gustload/numerics/level_crossings.hpp"

namespace gustload::python {
namespace {

py::array_t<std::int64_t> count_array(const std::vector<std::uint64_t>& v) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(v.size()));
  std::int64_t* p = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) p[i] = static_cast<std::int64_t>(v[i]);
  return out;
}

std::vector<std::uint64_t> counts_of(const py::handle& h) {
  std::vector<std::uint64_t> out;
  for (const py::handle item : h) out.push_back(item.cast<std::uint64_t>());
  return out;
}

py::object peaks_or_none(const LevelCrossings& c, const std::vector<std::uint64_t>& v) {
  return c.options.peaks ? py::object(count_array(v)) : py::none();
}

py::object peaks_per_hour_or_none(const LevelCrossings& c, const std::vector<std::uint64_t>& v) {
  return c.options.peaks ? py::object(copy_array(c.per_hour(v))) : py::none();
}

}  // namespace

void bind_exceedance(py::module_& m) {
  py::class_<LevelCrossings>(
      m, "LevelCrossings",
      "Level-crossing counts of one or more records (level_crossings.hpp): up-crossings of +y "
      "(dn_k < y <= dn_k+1) and down-crossings of -y (dn_k > -y >= dn_k+1) per level y >= 0, "
      "and with count_peaks the peaks between crossings of dn = 0 (dead band: hysteresis). "
      "Counts are int64 arrays; merge() adds another's counts exactly (no crossing joins two "
      "records).")
      .def(py::init(
               [](const py::handle& levels_g, double dt_s, bool count_peaks, double dead_band_g) {
                 return empty_level_crossings(vector_of(levels_g, "levels_g"), dt_s,
                                              {count_peaks, dead_band_g});
               }),
           "levels_g"_a, "dt_s"_a, "count_peaks"_a = LevelCrossingOptions{}.peaks,
           "dead_band_g"_a = LevelCrossingOptions{}.dead_band_g,
           "No record yet: levels y >= 0 [g] strictly ascending, h [s].")
      .def_property_readonly("levels_g",
                             [](const LevelCrossings& c) { return copy_array(c.levels_g); })
      .def_readonly("dt_s", &LevelCrossings::dt_s)
      .def_property_readonly("count_peaks", [](const LevelCrossings& c) { return c.options.peaks; })
      .def_property_readonly("dead_band_g",
                             [](const LevelCrossings& c) { return c.options.dead_band_g; })
      .def_property_readonly(
          "up", [](const LevelCrossings& c) { return count_array(c.up); },
          "up-crossings of +y per level")
      .def_property_readonly(
          "down", [](const LevelCrossings& c) { return count_array(c.down); },
          "down-crossings of -y per level")
      .def_property_readonly(
          "positive_peaks",
          [](const LevelCrossings& c) { return peaks_or_none(c, c.positive_peaks); },
          "positive excursions with peak >= y (None without count_peaks)")
      .def_property_readonly(
          "negative_peaks",
          [](const LevelCrossings& c) { return peaks_or_none(c, c.negative_peaks); },
          "negative excursions with peak <= -y (None without count_peaks)")
      .def_property_readonly(
          "records", [](const LevelCrossings& c) { return static_cast<std::int64_t>(c.records); })
      .def_property_readonly(
          "samples", [](const LevelCrossings& c) { return static_cast<std::int64_t>(c.samples); })
      .def_property_readonly(
          "intervals",
          [](const LevelCrossings& c) { return static_cast<std::int64_t>(c.intervals); },
          "sum over the records of (samples - 1)")
      .def_property_readonly("duration_s", &LevelCrossings::duration_s,
                             "intervals x h, s: the time the counts are per")
      .def_readonly("max_g", &LevelCrossings::max_g)
      .def_readonly("min_g", &LevelCrossings::min_g)
      .def_property_readonly("rms_g", &LevelCrossings::rms_g, "rms of dn about 0, g")
      .def_property_readonly("up_per_hour",
                             [](const LevelCrossings& c) { return copy_array(c.per_hour(c.up)); })
      .def_property_readonly("down_per_hour",
                             [](const LevelCrossings& c) { return copy_array(c.per_hour(c.down)); })
      .def_property_readonly(
          "positive_peaks_per_hour",
          [](const LevelCrossings& c) { return peaks_per_hour_or_none(c, c.positive_peaks); })
      .def_property_readonly(
          "negative_peaks_per_hour",
          [](const LevelCrossings& c) { return peaks_per_hour_or_none(c, c.negative_peaks); })
      .def(
          "up_per_nmi",
          [](const LevelCrossings& c, double v) { return copy_array(c.per_nmi(c.up, v)); },
          "true_airspeed_ftps"_a, "up-crossings per nautical mile flown at V [ft/s]")
      .def(
          "down_per_nmi",
          [](const LevelCrossings& c, double v) { return copy_array(c.per_nmi(c.down, v)); },
          "true_airspeed_ftps"_a, "down-crossings per nautical mile flown at V [ft/s]")
      .def(
          "add_record",
          [](LevelCrossings& c, const py::handle& dn_g) {
            c.add_record(span_of(vector_arg(dn_g, "loads_g")));
          },
          "loads_g"_a, "Counts one more record (on its own: no crossing joins it to another).")
      .def("merge", &LevelCrossings::merge, "other"_a,
           "Adds another's counts (same h and counting; levels equal, or a prefix whose further "
           "levels lie above its peak |dn|: padded with its exact zero counts).")
      .def(py::pickle(
          [](const LevelCrossings& c) {
            return py::make_tuple(c.levels_g, c.dt_s, c.options.peaks, c.options.dead_band_g, c.up,
                                  c.down, c.positive_peaks, c.negative_peaks, c.records, c.samples,
                                  c.intervals, c.max_g, c.min_g, c.sum_squares_g2.sum,
                                  c.sum_squares_g2.compensation);
          },
          [](const py::tuple& t) {
            if (t.size() != 15) throw InputError("LevelCrossings: a pickled state of 15 items");
            LevelCrossings c =
                empty_level_crossings(t[0].cast<std::vector<double>>(), t[1].cast<double>(),
                                      {t[2].cast<bool>(), t[3].cast<double>()});
            c.up = counts_of(t[4]), c.down = counts_of(t[5]);
            c.positive_peaks = counts_of(t[6]), c.negative_peaks = counts_of(t[7]);
            c.records = t[8].cast<std::uint64_t>(), c.samples = t[9].cast<std::uint64_t>();
            c.intervals = t[10].cast<std::uint64_t>();
            c.max_g = t[11].cast<double>(), c.min_g = t[12].cast<double>();
            c.sum_squares_g2.sum = t[13].cast<double>();
            c.sum_squares_g2.compensation = t[14].cast<double>();
            return c;
          }))
      .def("__repr__", [](const LevelCrossings& c) {
        return fmt::format("<LevelCrossings {} levels, {} record(s), {} s>", c.levels_g.size(),
                           c.records, c.duration_s());
      });

  m.def(
      "exceedance",
      [](const py::handle& loads_g, double dt_s, const py::handle& levels_g, bool count_peaks,
         double dead_band_g) {
        return count_level_crossings(span_of(vector_arg(loads_g, "loads_g")), dt_s,
                                     vector_of(levels_g, "levels_g"), {count_peaks, dead_band_g});
      },
      "loads_g"_a, "dt_s"_a, "levels_g"_a, py::kw_only(),
      "count_peaks"_a = LevelCrossingOptions{}.peaks,
      "dead_band_g"_a = LevelCrossingOptions{}.dead_band_g,
      "Level-crossing counts of one load series dn [g] at h = dt_s [s] (level_crossings.hpp): a "
      "LevelCrossings. levels_g: y >= 0, strictly ascending. InputError for fewer than 2 "
      "samples, a non-finite one, or bad levels.");

  m.def("level_grid", &level_grid, "step_g"_a, "peak_abs_g"_a,
        "The levels k step_g, k = 0, 1, ..., up to the largest not above peak_abs_g [g].");

  m.def(
      "rice_up_per_hour",
      [](const py::handle& levels_g, double sigma_g, double n0_hz) {
        return copy_array(rice_up_per_hour(vector_of(levels_g, "levels_g"), sigma_g, n0_hz));
      },
      "levels_g"_a, "sigma_g"_a, "n0_hz"_a,
      "Rice's up-crossing rate per flight hour: 3600 n0 exp(-y^2 / (2 sigma^2)).");

  m.def(
      "exceedance_files",
      [](const Aircraft& aircraft, std::string condition, std::vector<ModelSpec> models,
         const py::handle& stations, double dt_s, std::vector<std::string> inputs,
         std::size_t synthetic, const py::handle& synthetic_wind, double duration_s,
         std::uint64_t seed, unsigned threads, double max_gap_s, const py::object& levels_g,
         double step_g, bool count_peaks, double dead_band_g, std::optional<double> fg,
         std::string flight, std::vector<FlightChannel> channels) {
        ExceedanceRequest q;
        BatchFilesRequest& b = q.batch;
        b.condition = std::move(condition);
        b.models = std::move(models);
        b.stations = station_names_arg(stations);
        b.dt_s = dt_s;
        b.inputs = paths_arg(std::move(inputs), "inputs");
        b.synthetic = synthetic;
        b.synthetic_wind = wind_spec_arg(synthetic_wind);
        b.duration_s = duration_s;
        b.seed = seed;
        b.threads = threads;
        b.max_gap_s = max_gap_s;
        if (!levels_g.is_none()) q.levels_g = vector_of(levels_g, "levels_g");
        q.step_g = step_g;
        q.counting = {count_peaks, dead_band_g};
        q.fg = fg;
        q.flight = flight.empty() ? flight : path_arg(std::move(flight), "flight");
        q.channels = std::move(channels);
        ExceedanceResult r;
        {
          py::gil_scoped_release release;
          r = exceedance(aircraft, q);
        }
        warn(r.warnings);
        py::list rows;
        for (const ExceedanceRow& row : r.rows) {
          py::dict d;
          if (row.spec) {
            put_model(d, *row.spec);
          } else {
            d["model"] = py::none();
            d["lag_per_s"] = py::none();
            d["spec"] = py::none();
          }
          d["channel"] = row.spec ? py::object(py::none()) : py::object(py::str(row.channel));
          d["station_ft"] = row.station_ft;
          d["station"] = row.station_name;
          d["counts"] = row.counts;
          d["sigma_g"] = row.sigma_g;
          d["n0_hz"] = row.n0_hz;
          d["rice_up_per_hour"] = row.rice_up_per_hour.empty()
                                      ? py::object(py::none())
                                      : py::object(copy_array(row.rice_up_per_hour));
          d["sampled_up_per_hour"] = row.sampled_up_per_hour.empty()
                                         ? py::object(py::none())
                                         : py::object(copy_array(row.sampled_up_per_hour));
          d["design_dn_g"] = row.design_dn_g;
          rows.append(make_result("ExceedanceRow", d));
        }
        py::dict out;
        out["point"] = r.point;
        out["dt_s"] = r.dt_s;
        out["records"] = r.records;
        out["turbulence"] = r.turbulence;
        out["flight"] = r.flight.empty() ? py::object(py::none()) : py::object(py::str(r.flight));
        out["rows"] = rows;
        out["warnings"] = r.warnings;
        out["notes"] = r.notes;
        return make_result("ExceedanceResult", out);
      },
      "aircraft"_a, py::kw_only(), "condition"_a = "", "models"_a = std::vector<ModelSpec>{},
      "stations"_a = BatchFilesRequest{}.stations, "dt_s"_a = BatchFilesRequest{}.dt_s,
      "inputs"_a = std::vector<std::string>{}, "synthetic"_a = BatchFilesRequest{}.synthetic,
      "synthetic_wind"_a = BatchFilesRequest{}.synthetic_wind.text,
      "duration_s"_a = BatchFilesRequest{}.duration_s, "seed"_a = BatchFilesRequest{}.seed,
      "threads"_a = BatchFilesRequest{}.threads, "max_gap_s"_a = BatchFilesRequest{}.max_gap_s,
      "levels_g"_a = py::none(), "step_g"_a = ExceedanceRequest{}.step_g,
      "count_peaks"_a = LevelCrossingOptions{}.peaks,
      "dead_band_g"_a = LevelCrossingOptions{}.dead_band_g, "fg"_a = py::none(), "flight"_a = "",
      "channels"_a = std::vector<FlightChannel>{},
      "What `gustload exceedance` runs: level-crossing counts of every model and station over "
      "wind files, folders and `synthetic` realizations of synthetic_wind (as batch_files), and "
      "of the `channels` of a measured `flight` record, with Rice's curve where the records are "
      "von Karman turbulence. Returns an ExceedanceResult (rows of ExceedanceRow, each with its "
      "LevelCrossings `counts`).");
}

}  // namespace gustload::python
