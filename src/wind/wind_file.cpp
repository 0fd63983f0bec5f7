// Wind record files (the file: spec; docs/wind.md): streamed, converted, resampled.
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/npy.hpp"
#include "gustload/io/record.hpp"
#include "gustload/io/record_units.hpp"
#include "gustload/wind/wind.hpp"
#include "wind/wind_file_reader.hpp"

namespace gustload {
namespace {

// The directives a wind file may carry: the sign, and what `gustload wind` writes.
constexpr std::string_view kKnownDirectives[] = {
    "wg positive", "gustload wind", "true airspeed", "sample interval", "condition", "source",
    "sampling",
    // written by derive-wind (derive_wind.hpp)
    "gustload derive-wind", "formula", "channels", "interpolated", "vane offset",
    "mean true airspeed"};
// Those that set what the numbers mean (a typo of one is an error: unknown_directive_warnings).
constexpr std::string_view kMeaningDirectives[] = {"wg positive", "true airspeed",
                                                   "mean true airspeed", "sample interval"};

// --duration truncates a file wind, or warns that the file is shorter.
void truncate_to_duration(WindSeries& w, const std::string& path, const WindContext& context) {
  if (context.duration_s <= 0) return;
  const std::size_t n = wind_sample_count(path, context.duration_s, context.dt_s);
  if (n < w.wg_ftps.size()) {
    w.wg_ftps.resize(n);
  } else if (n > w.wg_ftps.size()) {
    w.warnings.push_back(fmt::format(
        "{}: the duration {} s is longer than the file's {} s: the wind ends with the file", path,
        context.duration_s, static_cast<double>(w.wg_ftps.size() - 1) * context.dt_s));
  }
}

// A 1-D .npy array (npy.hpp): w_g [ft/s, positive down] at t = k h, h the context's time step.
WindSeries read_npy_wind(const std::string& path, const WindContext& context) {
  const NpyArray array(path);
  if (array.header().ndim != 1) {
    throw InputError(fmt::format(
        "{}: .npy header: header field 'shape' is ({}, {}): a single wind is a 1-D array "
        "[samples] (2-D arrays [records, samples] are batch input: gustload batch)",
        path, array.records(), array.samples()));
  }
  array.check_record(0);
  WindSeries out;
  out.dt_s = context.dt_s;
  out.t0_s = 0;
  const std::span<const double> w = array.record(0);
  out.wg_ftps.assign(w.begin(), w.end());
  return out;
}

}  // namespace

WindSeries read_wind_file(const std::string& path, const WindContext& context) {
  check_quantity(Quantity::time_step, context.dt_s, fmt::format("{}: ", path));
  check_quantity(Quantity::max_gap, context.max_gap_s, fmt::format("{}: ", path));
  if (is_npy_file(path)) {
    WindSeries out = read_npy_wind(path, context);
    out.description = "file:" + path;
    truncate_to_duration(out, path, context);
    return out;
  }
  const std::unique_ptr<RecordReader> record = open_record(path);
  RecordReader& csv = *record;
  const auto t_col = csv.find_column("t");
  const auto x_col = csv.find_column("x");
  if (t_col && x_col) {
    csv.fail_header(*x_col, "both 't' and 'x' columns: give one index, time or distance flown");
  }
  if (!t_col && !x_col) {
    throw InputError(fmt::format("{}, {}: no index column: need 't [s]' or 'x [ft]' / 'x [m]'",
                                 path, csv.header_location()));
  }
  const std::size_t index_col = t_col ? *t_col : *x_col;
  // The wind column: "wg", or else the one variable with the CF standard name
  // upward_air_velocity (a NetCDF file's vertical wind, positive up).
  bool standard_upward = false;
  std::size_t wg_col = 0;
  if (auto wg = csv.find_column("wg")) {
    wg_col = *wg;
  } else {
    std::vector<std::size_t> upward;
    for (std::size_t c = 0; c < csv.columns().size(); ++c) {
      if (csv.columns()[c].standard_name == "upward_air_velocity") upward.push_back(c);
    }
    if (upward.size() > 1) {
      std::string names;
      for (std::size_t c : upward)
        names += (names.empty() ? "'" : ", '") + csv.columns()[c].name + "'";
      throw InputError(fmt::format(
          "{}, {}: no 'wg' column, and {} are all upward_air_velocity: name the wind 'wg'", path,
          csv.header_location(), names));
    }
    if (upward.empty()) csv.require_column("wg");  // the message lists the columns
    wg_col = upward.front();
    standard_upward = true;
  }
  const std::string& index_unit = csv.columns()[index_col].unit;
  const std::string& wg_unit = csv.columns()[wg_col].unit;

  // Index -> seconds.
  double index_to_s = 1.0;
  if (t_col) {
    const auto f = unit_factor(UnitKind::time, index_unit);
    if (!f) {
      csv.fail_header(index_col,
                      fmt::format("unit '{}' not accepted for t: write 't [s]'", index_unit));
    }
    index_to_s = *f;
  } else {
    const auto x_to_ft = unit_factor(UnitKind::length, index_unit);
    if (!x_to_ft) {
      csv.fail_header(
          index_col,
          fmt::format("unit '{}' not accepted for x: write 'x [ft]' or 'x [m]'", index_unit));
    }
    const double V = context.true_airspeed_ftps;
    if (!in_range(Quantity::true_airspeed, V)) {
      csv.fail_header(index_col, fmt::format("a distance-indexed wind needs the true airspeed: {}",
                                             with_unit(Quantity::true_airspeed, V)));
    }
    index_to_s = *x_to_ft / V;
  }
  const auto speed = unit_factor(UnitKind::speed, wg_unit);
  if (!speed) {
    csv.fail_header(wg_col,
                    fmt::format("unit '{}' not accepted for wg: write 'wg [ft/s]' or 'wg [m/s]' "
                                "(or kt, km/h)",
                                wg_unit));
  }
  double wg_to_ftps = standard_upward ? -*speed : *speed;
  if (auto sign = csv.directive("wg positive")) {
    const std::string v = ascii_lower(*sign);
    if (standard_upward) {
      throw InputError(
          fmt::format("{}: a 'wg positive' directive and a wind variable '{}' whose standard name "
                      "upward_air_velocity fixes its sign: leave one out",
                      path, csv.columns()[wg_col].name));
    }
    if (v == "up") {
      wg_to_ftps = -wg_to_ftps;
    } else if (v != "down") {
      throw InputError(
          fmt::format("{}: comment '# wg positive: {}': expected 'up' or 'down'", path, *sign));
    }
  }

  ResampleSpec spec;
  spec.index.column = index_col;
  spec.index.record = "a wind";
  spec.index.dt_s = context.dt_s;
  spec.index.max_gap_s = context.max_gap_s;
  spec.index.max_samples = static_cast<double>(kMaxWindSamples);
  spec.index_to_s = index_to_s;
  spec.values.push_back({wg_col, wg_to_ftps, 0.0, Quantity::gust_velocity});
  spec.missing_as_gaps = true;
  // origin_s unset: the grid starts at the file's first time stamp.
  ResampledRecord resampled = read_resampled(csv, spec);
  WindSeries out;
  out.dt_s = context.dt_s;
  out.t0_s = resampled.first_output_time_s;
  out.wg_ftps = std::move(resampled.values[0]);
  out.description = "file:" + path;
  for (const auto& d : csv.directives()) out.directives.emplace_back(d.key, d.value);
  // The airspeed the wind was made at (airspeed_mismatch_warning compares it with the study's):
  // a value that does not read as one would silently lose that check.
  const RecordDirective* airspeed = csv.find_directive("true airspeed");
  if (airspeed == nullptr) airspeed = csv.find_directive("mean true airspeed");
  if (const RecordDirective* d = airspeed) {
    const std::optional<double> V = out.recorded_airspeed_ftps();
    if (!V || !in_range(Quantity::true_airspeed, *V)) {
      throw InputError(fmt::format(
          "{}: directive 'true airspeed: {}': expected the true airspeed the wind was made at, in "
          "ft/s or m/s, within {} (e.g. 'true airspeed: 771 ft/s')",
          csv.directive_location(*d), d->value, range_text(Quantity::true_airspeed)));
    }
  }
  out.sampling = record_sampling(csv);
  out.warnings = csv.unknown_directive_warnings(kKnownDirectives, kMeaningDirectives);
  out.labelled_synthetic = csv.metadata_mentions("SYNTHETIC");
  truncate_to_duration(out, path, context);
  return out;
}

namespace {
// make_wind (the core) reads file: winds through this (wind/wind_file_reader.hpp).
[[maybe_unused]] const bool kRegistered = (detail::set_wind_file_reader(&read_wind_file), true);
}  // namespace

}  // namespace gustload

// The symbol the link option -u names (CMakeLists.txt): it keeps this object, and so the
// registration above, in every program that links gustload::records.
extern "C" void gustload_records_wind_file_reader() {}
