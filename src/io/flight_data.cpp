// Flight-data record files (include/gustload/io/flight_data.hpp).
#include "gustload/io/flight_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/record.hpp"
#include "gustload/io/record_units.hpp"
#include "io/flight_data_internal.hpp"

namespace gustload {
namespace {

// The directives a flight-data file may carry, and those of them that set what the numbers mean
// (a typo of one is an error: unknown_directive_warnings).
constexpr std::string_view kKnownDirectives[] = {
    "acceleration", "acceleration positive", "stations", "source", "condition", "sampling"};
constexpr std::string_view kMeaningDirectives[] = {"acceleration", "acceleration positive"};

// The time column's factor to seconds.
double time_unit_factor(const RecordReader& csv, std::size_t t_col) {
  const auto f = unit_factor(UnitKind::time, csv.columns()[t_col].unit);
  if (!f) {
    csv.fail_header(t_col, fmt::format("unit '{}' not accepted for t: write 't [s]'",
                                       csv.columns()[t_col].unit));
  }
  return *f;
}

// The time column's checks; the gap and size limits are set by read_flight_data.
IndexLimits flight_time_limits(std::size_t t_col) {
  IndexLimits limits;
  limits.column = t_col;
  limits.noun = "time";
  limits.unit = "s";
  limits.record = "a flight record";
  return limits;
}

// A record whose channel reads about +-1 g on average is a total load factor (level flight reads
// 1 g), not an increment: read as one it would bias every comparison by 1 g (2 g with the wrong
// sign). Within kLevelTolerance of 1 g it is refused unless the directives say what it is: the
// kind ('# acceleration: total' or an explicit 'incremental', for a sustained 1 g manoeuvre) and,
// for a total reading +1 g, the sign ('# acceleration positive: up'; the default is down).
constexpr double kLevelTolerance = 0.05;

void refuse_undeclared_level_reading(const FlightRecord& rec, bool kind_given, bool sign_given) {
  if (kind_given && (!rec.total || sign_given)) return;
  const double sign = rec.positive_up ? -1.0 : 1.0;  // dn = sign (reading - level)
  const double level = rec.positive_up ? 1.0 : -1.0;
  for (std::size_t c = 0; c < rec.dn_g.size(); ++c) {
    double sum = 0;
    std::size_t n = 0;
    for (double v : rec.dn_g[c]) {
      if (std::isfinite(v)) sum += v, ++n;
    }
    if (n == 0) continue;
    const double mean_dn = sum / static_cast<double>(n);
    // The mean reading in g as the file records it.
    const double reading = sign * mean_dn + (rec.total ? level : 0.0);
    const FlightChannel& ch = rec.channels[c];
    const std::string what = fmt::format("{}: column '{}' (station {}) reads {:+.3f} g on average",
                                         rec.path, ch.column, ch.station, reading);
    const char* up_or_down = reading > 0 ? "up" : "down";
    if (!kind_given && std::abs(std::abs(reading) - 1.0) <= kLevelTolerance) {
      throw InputError(fmt::format(
          "{}: a total load factor (level flight reads 1 g), not an increment: read as one, it "
          "would bias every load by {:+.0f} g. Add '# acceleration: total'{} to the file's "
          "header, or '# acceleration: incremental' if it is an increment",
          what, sign * (reading > 0 ? 1.0 : -1.0),
          sign_given ? ""
                     : fmt::format(" and '# acceleration positive: {}' (an accelerometer positive "
                                   "{} reads {:+.0f} g in level flight)",
                                   up_or_down, up_or_down, reading > 0 ? 1.0 : -1.0)));
    }
    if (kind_given && rec.total && !sign_given && std::abs(reading - 1.0) <= kLevelTolerance) {
      throw InputError(fmt::format(
          "{}: a total load factor positive up (+1 g in level flight): read as positive down "
          "(the default), it would bias every load by +2 g. Add '# acceleration positive: up' to "
          "the file's header (or '# acceleration positive: down' if it is)",
          what));
    }
  }
}

}  // namespace

FlightChannel parse_channel(const Aircraft& aircraft, std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == text.size()) {
    throw InputError(fmt::format(
        "channel '{}': expected STATION=COLUMN, a station and the file column recording it, e.g. "
        "fwd=nz_fwd",
        text));
  }
  FlightChannel ch;
  ch.station = std::string(text.substr(0, eq));
  ch.column = std::string(text.substr(eq + 1));
  ch.station_ft = aircraft.station_ft(ch.station);
  return ch;
}

std::vector<FlightChannel> parse_channels(const Aircraft& aircraft,
                                          const std::vector<std::string>& texts) {
  std::vector<FlightChannel> out;
  for (const auto& t : texts) {
    FlightChannel ch = parse_channel(aircraft, t);
    for (const auto& other : out) {
      if (other.column == ch.column && other.station == ch.station) {
        throw InputError(fmt::format("channel '{}' given twice", t));
      }
    }
    out.push_back(std::move(ch));
  }
  return out;
}

double flight_sample_interval(const std::string& path) { return record_sample_interval(path, {}); }

double record_sample_interval(const std::string& path, const std::vector<std::string>& columns) {
  const std::unique_ptr<RecordReader> record = open_record(path);
  RecordReader& csv = *record;
  const std::size_t t_col = csv.require_column("t");
  const double to_s = time_unit_factor(csv, t_col);
  std::vector<std::size_t> selection{t_col};
  for (const auto& name : columns) selection.push_back(csv.require_column(name));
  csv.select(selection, true);
  IndexCheck check(csv, flight_time_limits(t_col));
  std::vector<double> steps, row(selection.size());
  double t = 0, previous = 0;
  while (steps.size() < 1000 && csv.next(row)) {
    if (std::isnan(row[0])) csv.fail(t_col, "no time in this row (an absent value)");
    t = row[0] * to_s;
    check.add(row[0], t);
    if (check.rows() > 1) steps.push_back(t - previous);
    previous = t;
  }
  check.finish();
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  // Time stamps are printed decimals (0.02 = 59.98 - 59.96 + 4e-16): 12 significant digits, read
  // back by from_chars (std::stod throws for a subnormal step; the caller range-checks h).
  const double median = steps[steps.size() / 2];
  return parse_finite_double(fmt::format("{:.12g}", median)).value_or(median);
}

FlightRecord read_flight_data(const std::string& path, const std::vector<FlightChannel>& channels,
                              const FlightDataOptions& options) {
  if (channels.empty()) {
    throw InputError(fmt::format(
        "{}: no accelerometer channel requested (a station and the column recording it)", path));
  }
  const std::string where = fmt::format("{}: ", path);
  check_quantity(Quantity::time_step, options.dt_s, where);
  check_quantity(Quantity::max_gap, options.max_gap_s, where);
  check_quantity(Quantity::time_offset, options.time_offset_s, where);
  check_quantity(Quantity::time_stamp, options.origin_s, where);
  const std::unique_ptr<RecordReader> record = open_record(path);
  RecordReader& csv = *record;
  FlightRecord rec;
  rec.path = path;
  rec.dt_s = options.dt_s;
  rec.channels = channels;
  const std::size_t t_col = csv.require_column("t");
  ResampleSpec spec;
  spec.index_to_s = time_unit_factor(csv, t_col);
  spec.missing_as_gaps = true;
  spec.index = flight_time_limits(t_col);
  spec.index.dt_s = options.dt_s;
  spec.index.max_gap_s = options.max_gap_s;
  spec.index.max_samples = 2.7e8;
  spec.time_offset_s = options.time_offset_s;
  spec.origin_s = options.origin_s;
  for (const auto& ch : channels) {
    const std::size_t c = csv.require_column(ch.column);
    if (c == t_col) csv.fail_header(c, "the time column cannot be an accelerometer channel");
    const std::string& unit = csv.columns()[c].unit;
    double to_g = 1.0;
    if (unit == "g") {
      to_g = 1.0;
    } else if (const auto f = unit_factor(UnitKind::acceleration, unit)) {
      to_g = *f / units::kStandardGravity_ftps2;
    } else {
      csv.fail_header(c, fmt::format("unit '{}' not accepted for an accelerometer: write "
                                     "'{} [g]' (or [ft/s^2], [m/s^2])",
                                     unit, ch.column));
    }
    spec.values.push_back({c, to_g, 0.0, Quantity::acceleration});
  }
  if (auto kind = csv.directive("acceleration")) {
    const std::string v = ascii_lower(*kind);
    if (v == "total") {
      rec.total = true;
    } else if (v != "incremental") {
      throw InputError(
          fmt::format("{}: comment '# acceleration: {}': expected 'incremental' or "
                      "'total'",
                      path, *kind));
    }
  }
  if (auto sign = csv.directive("acceleration positive")) {
    const std::string v = ascii_lower(*sign);
    if (v == "up") {
      rec.positive_up = true;
    } else if (v != "down") {
      throw InputError(
          fmt::format("{}: comment '# acceleration positive: {}': expected 'up' or "
                      "'down'",
                      path, *sign));
    }
  }
  // Steady level flight reads 1 g upward: +1 in a positive-up file, -1 in a positive-down one.
  // Delta n (positive down) = sign (reading [g] - level reading), sign = -1 for a positive-up
  // file; as sign = +-1, scale and offset below round exactly as that expression does.
  const double level_reading_g = rec.positive_up ? 1.0 : -1.0;
  const double sign = rec.positive_up ? -1.0 : 1.0;
  for (auto& value : spec.values) {
    value.scale *= sign;
    if (rec.total) value.offset = -sign * level_reading_g;
  }
  rec.sampling = record_sampling(csv);
  rec.warnings = csv.unknown_directive_warnings(kKnownDirectives, kMeaningDirectives);
  rec.labelled_synthetic = csv.metadata_mentions("SYNTHETIC");
  ResampledRecord resampled = read_resampled(csv, spec);
  rec.rows = resampled.rows;
  rec.first_time_s = resampled.first_time_s;
  rec.last_time_s = resampled.last_time_s;
  rec.first_index = resampled.first_index;
  rec.t0_s = resampled.first_output_time_s;
  rec.dn_g = std::move(resampled.values);
  refuse_undeclared_level_reading(rec, csv.find_directive("acceleration") != nullptr,
                                  csv.find_directive("acceleration positive") != nullptr);
  return rec;
}

FlightRecord flight_record_from_samples(std::vector<FlightChannel> channels,
                                        std::vector<std::vector<double>> dn_g, double dt_s,
                                        double t0_s, double origin_s) {
  const std::string where = "flight record from samples: ";
  check_quantity(Quantity::time_step, dt_s, where);
  check_quantity(Quantity::time_stamp, t0_s, where);
  check_quantity(Quantity::time_stamp, origin_s, where);
  if (channels.empty()) throw InputError(where + "no channel given");
  if (dn_g.size() != channels.size()) {
    throw InputError(
        fmt::format("{}{} channels but {} series of samples", where, channels.size(), dn_g.size()));
  }
  const std::size_t n = dn_g.front().size();
  if (n < 2) throw InputError(fmt::format("{}{} sample(s); a record needs at least 2", where, n));
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const std::string channel = fmt::format("{}channel {} ({}): ", where, c, channels[c].column);
    check_quantity(Quantity::station, channels[c].station_ft, channel);
    if (dn_g[c].size() != n) {
      throw InputError(fmt::format("{}{} samples, channel 0 has {}", channel, dn_g[c].size(), n));
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (!in_range(Quantity::acceleration, dn_g[c][j])) {
        check_quantity(Quantity::acceleration, dn_g[c][j],
                       fmt::format("{}sample {}: ", channel, j));
      }
    }
  }
  // Grid index of sample 0; a t0 off the grid by more than round-off cannot be compared sample by
  // sample with the wind.
  const double index = (t0_s - origin_s) / dt_s;
  const double k = std::round(index);
  if (std::abs(index - k) > 1e-6) {
    throw InputError(fmt::format(
        "{}t0 = {} s is not on the grid {} s + k x {} s (it is {} steps from the origin)", where,
        t0_s, origin_s, dt_s, index));
  }
  FlightRecord rec;
  rec.path = "<samples>";
  rec.dt_s = dt_s;
  rec.first_index = static_cast<long long>(k);
  rec.t0_s = t0_s;
  rec.channels = std::move(channels);
  rec.dn_g = std::move(dn_g);
  rec.rows = n;
  rec.first_time_s = t0_s;
  rec.last_time_s = t0_s + static_cast<double>(n - 1) * dt_s;
  return rec;
}

}  // namespace gustload
