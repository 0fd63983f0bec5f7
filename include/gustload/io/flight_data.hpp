// Flight-data (accelerometer) record files (record.hpp; CSV: csv.hpp): a time column `t [s]` and
// one column per accelerometer, each mapped to a fuselage station.
//
// Channel units: [g] (also [ft/s^2] and [m/s^2], divided by g0 = 9.80665 m/s^2 = 32.174 ft/s^2).
// Directives (comment lines before the data):
// clang-format off
//   # acceleration: incremental     (default) the channels are Delta n
//   # acceleration: total           the channels are the load factor n; steady level flight reads
//                                   1 g upward, which is removed (Delta n = n - 1 for positive up,
//                                   n + 1 for positive down)
//   # acceleration positive: down   (default, the paper's convention for Delta n) or up (flipped)
//   # sampling: anti-aliased        how the recorder sampled (sampling.hpp; the EDR model)
// clang-format on
// Samples are resampled piecewise-linearly onto the grid t_j = origin + j h (as the wind is), so
// model and flight data are compared sample by sample.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gustload/base/sampling.hpp"
#include "gustload/model/aircraft.hpp"

namespace gustload {

/// One accelerometer channel: a fuselage station and the file column that records it.
struct FlightChannel {
  std::string station;    ///< "fwd", "cg", "aft", a TOML station name or a number of ft
  double station_ft = 0;  ///< d, positive forward
  std::string column;     ///< column name in the file
};

struct FlightDataOptions {
  double dt_s = 0;           ///< grid interval h
  double origin_s = 0;       ///< grid origin (any grid time)
  double max_gap_s = 1.0;    ///< a longer gap between samples is an error
  double time_offset_s = 0;  ///< added to the file's time stamps before resampling
};

struct FlightRecord {
  std::string path;
  double dt_s = 0;
  long long first_index = 0;  ///< grid index of sample 0: t = origin + index h
  double t0_s = 0;            ///< time of sample 0 (after the offset)
  std::vector<FlightChannel> channels;
  std::vector<std::vector<double>> dn_g;     ///< [channel][sample], incremental, positive down
  bool total = false;                        ///< the file declared total load factors
  bool positive_up = false;                  ///< the file declared positive up (flipped on reading)
  std::size_t rows = 0;                      ///< data rows read
  double first_time_s = 0, last_time_s = 0;  ///< span of the file's time stamps (after the offset)
  std::vector<std::string> warnings;         ///< non-fatal findings (unknown directives)
  bool labelled_synthetic = false;           ///< the file's comments say SYNTHETIC (not measured)
  std::optional<Sampling> sampling;          ///< its '# sampling:' directive (record_sampling)
};

/// "STATION=COLUMN" (e.g. "fwd=nz_fwd"): the station by name or d in ft (Aircraft::station_ft)
/// and the file column recording it. InputError for another form.
FlightChannel parse_channel(const Aircraft& aircraft, std::string_view text);
/// Several, refusing the same station and column twice.
std::vector<FlightChannel> parse_channels(const Aircraft& aircraft,
                                          const std::vector<std::string>& texts);

/// Reads the named channels. InputError naming file, line and column for every malformed input.
FlightRecord read_flight_data(const std::string& path, const std::vector<FlightChannel>& channels,
                              const FlightDataOptions& options);

/// A record of samples already on a grid t = origin_s + k h (e.g. arrays from Python): dn_g[c]
/// holds channel c's loads [g] (incremental, positive down) at t = t0_s + j dt_s, t0_s a grid time
/// in wind time (after any offset). InputError unless there is one series per channel (at least
/// one), all of one length of at least 2 samples, h, t0 and the origin are in range, t0 is on the
/// grid, every station is in range and every sample is a load increment in range.
FlightRecord flight_record_from_samples(std::vector<FlightChannel> channels,
                                        std::vector<std::vector<double>> dn_g, double dt_s,
                                        double t0_s = 0, double origin_s = 0);

/// The record's sample interval: the median of its first (up to) 1000 time steps, rounded to 12
/// significant digits (printed time stamps differ from a multiple of h by round-off), s. InputError
/// for fewer than 2 rows or a non-increasing time.
double flight_sample_interval(const std::string& path);

}  // namespace gustload
