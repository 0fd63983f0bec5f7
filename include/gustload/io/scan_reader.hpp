// Radar scans of the wind ahead of the aircraft, read one at a time (the input of a Predictor,
// analysis/forecast.hpp; docs/turbulence.md, "Forecasts from radar scans").
//
// A scan: its time t [s], the range of each bin along the flight path ahead of the c.g. [ft], and
// w_g in each bin [ft/s], positive down unless the file says up; NaN for a missing bin. SI is
// converted here, once (base/units.hpp). Formats:
//   * JSON lines, one scan a line (the live format: standard input is read line by line, as the
//     lines arrive):
//       {"t_s": 12.5, "range_ft": [0, 15.42, ...], "wg_ftps": [0.3, null, ...]}
//     "range_m" / "wg_mps" for SI, "wg_positive": "up" or "down" (default down); null is a missing
//     bin; the range may be left out after the first scan (the last one given repeats); other keys
//     are refused (a misspelt key would otherwise be lost). Blank lines are skipped.
//   * CSV (a file): '#' directives ("# wg positive: up"), the header "t [s],range [ft],wg [ft/s]"
//     (any order; units of time, length and speed as record_units.hpp reads them), one row per
//     bin; consecutive rows of one time are one scan (complete at the next time or the end, so CSV
//     is for files, JSON lines for live feeds); an empty wg field is a missing bin.
//   * NetCDF (a file): variables time(time) with CF units ("seconds since ..." or "s"),
//     range(range) with units of length, wg(time, range) with units of speed; absent values
//     (_FillValue, missing_value, NaN) are missing bins; w_g positive up when wg's `positive`
//     attribute is "up" or the global attribute gustload_wg_positive = "up".
// Every failure is an InputError naming the file (or "standard input"), the line or index, and the
// key or column. A broken JSON line does not end the stream: next() throws for it and the next
// call reads on (recoverable()); the CSV and NetCDF readers end at their first error.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace gustload {

struct RadarScan {
  double t_s = 0;
  std::vector<double> range_ft;  ///< strictly increasing (checked by the Predictor)
  std::vector<double> wg_ftps;   ///< positive down; NaN: a missing bin
  std::size_t line = 0;          ///< the line (JSON lines, CSV: its first row) or time index + 1
};

class ScanReader {
 public:
  virtual ~ScanReader() = default;
  /// The next scan: true; false at the end. InputError for a scan that does not read.
  virtual bool next(RadarScan& scan) = 0;
  /// Whether next() may be called again after it threw (JSON lines: the stream goes on).
  virtual bool recoverable() const = 0;
  /// "FILE" or "standard input", for messages.
  virtual const std::string& name() const = 0;
};

/// JSON lines from a stream (standard input, or any istream) named `name` in messages. The stream
/// must outlive the reader.
std::unique_ptr<ScanReader> json_lines_scan_reader(std::istream& in, std::string name);

/// A scan file: NetCDF by its signature, JSON lines when its first non-blank character is '{',
/// else CSV. InputError for a file that does not open or whose header does not read.
std::unique_ptr<ScanReader> open_scan_file(const std::string& path);

}  // namespace gustload
