// Records: tables of channels indexed by time (or distance flown), whatever the file format.
//
// Wind files, flight-data files (and every later reader of recorder channels) read through one
// interface, RecordReader: named columns with units, "directives" (key: value metadata: '#'
// comments of a CSV file, attributes of other formats), and rows of numbers. A new file format is
// one new RecordReader class registered in open_record(); every command then reads it.
//
// The indexed-record steps are format-independent and live here too:
//   IndexCheck       the index strictly increases, consecutive times are at most max_gap_s apart,
//                    the record spans fewer than max_samples steps of h, at least 2 rows;
//   UniformResampler piecewise-linear resampling onto t_j = origin + j h (the triangle hold's own
//                    model of the input between samples, so a record on the grid passes unchanged);
//   read_resampled   an index column and value columns streamed through both.
// Every failure is an InputError naming the file, the row (line or index) and the column.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gustload/base/quantity.hpp"
#include "gustload/base/sampling.hpp"

namespace gustload {

/// One column (channel) "name [unit]".
struct RecordColumn {
  std::string name;                ///< "t", "wg", "nz_fwd" (trimmed)
  std::string unit;                ///< "s", "ft/s", "g" ("" when none is given)
  std::string standard_name = {};  ///< CF `standard_name` of a NetCDF variable ("" for CSV)
  std::string label() const;       ///< "wg [ft/s]"
};

/// A key: value item of a record's metadata.
struct RecordDirective {
  std::size_t line = 0;  ///< where it was written (0 when the format has no lines)
  std::string key;       ///< as written, trimmed
  std::string value;     ///< trimmed
};

class RecordReader {
 public:
  virtual ~RecordReader() = default;

  virtual const std::string& path() const = 0;
  virtual const std::vector<RecordColumn>& columns() const = 0;
  /// Every key: value directive, in file order.
  virtual const std::vector<RecordDirective>& directives() const = 0;

  /// Chooses the columns next() returns, in this order (default: every column). With
  /// allow_missing, an absent value (an empty CSV field, a fill value) reads as NaN instead of
  /// failing; otherwise every selected value must be a finite number.
  virtual void select(std::vector<std::size_t> columns, bool allow_missing = false) = 0;
  /// Reads the next row into values (one per selected column). False at the end.
  virtual bool next(std::span<double> values) = 0;
  /// Rows returned by next() so far.
  virtual std::size_t rows_read() const = 0;
  /// The fraction of the record read through the row last returned, 0 when the format cannot
  /// tell: read_resampled() sizes its output from it.
  virtual double fraction_read() const { return 0.0; }

  /// InputError "PATH, <row>, column C (label): message" for the row last returned.
  [[noreturn]] virtual void fail(std::size_t column, std::string_view message) const = 0;
  /// InputError "PATH, <row>: message" for the row last returned.
  [[noreturn]] virtual void fail_row(std::string_view message) const = 0;
  /// InputError "PATH, <header>, column C (label): message".
  [[noreturn]] virtual void fail_header(std::size_t column, std::string_view message) const = 0;
  /// "header (line 3)" for CSV: where the columns are declared, for messages.
  virtual std::string header_location() const = 0;
  /// What the format calls a column, for messages: "column" (CSV), "variable" (NetCDF).
  virtual std::string_view column_noun() const { return "column"; }
  /// Whether the record's free-text metadata (CSV '#' comments) contains `word` (case-sensitive):
  /// e.g. "SYNTHETIC", which every output then repeats.
  virtual bool metadata_mentions(std::string_view word) const = 0;

  /// Index of the column named `name` (case-insensitive), if any.
  std::optional<std::size_t> find_column(std::string_view name) const;
  /// As find_column, InputError naming the file and listing the columns when absent.
  std::size_t require_column(std::string_view name) const;
  /// The directive `key` (compared case-insensitively), if any. A key written twice with different
  /// values (compared case-insensitively) is an InputError naming both lines: which one holds
  /// cannot be told; the same value written twice is accepted.
  const RecordDirective* find_directive(std::string_view key) const;
  /// The value of find_directive(key).
  std::optional<std::string> directive(std::string_view key) const;
  /// Where a directive is written, for messages: "PATH, line N" (or "PATH" for a format without
  /// lines).
  std::string directive_location(const RecordDirective& directive) const;
  /// Warnings for the directives whose keys are not among `known`: one for each that is near a
  /// known key (named with it) and for the first 10 others; further ones are counted in one more
  /// warning. A directive nearest one of `meaning` (the known keys that change what the numbers
  /// mean: a sign, a reference, a unit) is an InputError instead, naming the file, line, the
  /// directive and that key: a typo such as "wg positiv: up" would silently keep the default sign.
  std::vector<std::string> unknown_directive_warnings(
      std::span<const std::string_view> known,
      std::span<const std::string_view> meaning = {}) const;
};

/// The record's '# sampling: KIND[, FILTER]' directive (sampling.hpp), nullopt without one.
/// InputError naming the file and line for a value that does not read, and for a directive whose
/// key is a near miss of 'sampling' (a misspelt one would silently change the EDR model).
std::optional<Sampling> record_sampling(const RecordReader& record);

/// Opens a record file by its format: NetCDF (classic or netCDF-4, recognised by its first bytes,
/// netcdf_record.hpp) or CSV (everything else, csv.hpp). InputError for a missing file, a
/// directory, a malformed header, or a file whose first bytes say it is neither: a NumPy .npy
/// array or a zip archive (.npz), named as such instead of read as a header of binary bytes.
std::unique_ptr<RecordReader> open_record(const std::string& path);

/// Piecewise-linear resampling of a streamed record with strictly increasing times onto the grid
/// t_j = origin + j h (j integer), for every grid time within [first time, last time]. Memory: the
/// output only.
class UniformResampler {
 public:
  UniformResampler(double dt_s, double origin_s, std::size_t channels);
  /// Adds a sample. The caller has checked t > last_time() (GUSTLOAD_ASSERT otherwise).
  void add(double t_s, std::span<const double> values);
  /// The same for a resampler of one channel (inline: the row loop of read_resampled).
  void add(double t_s, double value);
  bool empty() const { return count_ == 0; }
  std::size_t count() const { return count_; }  ///< samples added
  double first_time() const { return first_t_; }
  double last_time() const { return last_t_; }
  /// Grid index of output sample 0: its time is origin + first_index() h.
  long long first_index() const { return first_index_; }
  double first_output_time() const;
  /// Output samples [channel][j]; valid after at least one add().
  std::vector<std::vector<double>>& output() { return out_; }
  /// Reserves room for this many output samples per channel (a hint; the output grows past it).
  void reserve(std::size_t samples);

 private:
  double h_, origin_;
  std::size_t count_ = 0;
  double first_t_ = 0, last_t_ = 0;
  long long first_index_ = 0, next_index_ = 0;
  std::vector<double> last_values_;
  std::vector<std::vector<double>> out_;
  // Grid times within kTolerance h of a sample count as on it (times written with finite
  // precision).
  static constexpr double kTolerance = 1e-9;
  // Every grid time in (last_time(), t_s] (within the tolerance), interpolated linearly from the
  // previous sample's values to `values`; then t_s and `values` become the previous sample.
  // Channels: the channel count when known at compile time (1: the row loop of a wind), else 0.
  template <std::size_t Channels>
  void append(double t_s, const double* values);
};

template <std::size_t Channels>
inline void UniformResampler::append(double t_s, const double* values) {
  // Locals: the members would be reloaded after every push_back (a double store may alias).
  const double h = h_, origin = origin_, last_t = last_t_, span = t_s - last_t;
  const double limit = t_s + kTolerance * h;
  const std::size_t channels = Channels > 0 ? Channels : out_.size();
  long long j = next_index_;
  for (double tj = origin + static_cast<double>(j) * h; tj <= limit;
       tj = origin + static_cast<double>(++j) * h) {
    const double w = std::clamp((tj - last_t) / span, 0.0, 1.0);
    for (std::size_t c = 0; c < channels; ++c) {
      const double last = last_values_[c];
      out_[c].push_back(last + w * (values[c] - last));
    }
  }
  next_index_ = j;
  for (std::size_t c = 0; c < channels; ++c) last_values_[c] = values[c];
  last_t_ = t_s;
  ++count_;
}

inline void UniformResampler::add(double t_s, double value) {
  if (count_ == 0 || out_.size() != 1 || !(t_s > last_t_)) {
    add(t_s, std::span<const double>(&value, 1));  // the first sample, or the assertion's message
    return;
  }
  append<1>(t_s, &value);
}

/// The index column (time or distance flown) of a record and its limits, as IndexCheck and
/// read_resampled() use them; the names (string literals) only shape the messages.
struct IndexLimits {
  std::size_t column = 0;                ///< column of the index
  std::string_view noun = "index";       ///< "index 0.01 does not increase", "time 0.1 s ..."
  std::string_view unit;                 ///< printed after index values in messages ("s"; "": none)
  std::string_view record = "a record";  ///< "1 data row(s); a wind needs at least 2"
  double dt_s = 1;                       ///< grid interval h, s (for max_samples)
  double max_gap_s = kNoLimit;           ///< largest time between consecutive rows, s
  double max_samples = kNoLimit;         ///< (time - first time) / h must stay below this
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
};

/// The row-by-row checks of a record's index column (see the top of this file).
class IndexCheck {
 public:
  IndexCheck(const RecordReader& record, IndexLimits limits);
  /// Checks the row record.next() last returned: its index value and its time t_s.
  void add(double index, double t_s);
  /// InputError "PATH: N data row(s); RECORD needs at least 2" for fewer than 2 rows.
  void finish() const;
  std::size_t rows() const { return rows_; }
  const IndexLimits& limits() const { return limits_; }

 private:
  const RecordReader& record_;
  IndexLimits limits_;
  std::size_t rows_ = 0;
  double previous_index_ = 0, first_t_ = 0, previous_t_ = 0;
  // The first row, and every row that fails a check (the message), out of line.
  void add_checked(double index, double t_s);
};

// A row that passes every check, inline: the negation of each failure condition of add_checked,
// so a NaN (no comparison true) takes the checked path too.
inline void IndexCheck::add(double index, double t_s) {
  if (rows_ > 0 && index > previous_index_ && !(t_s - previous_t_ > limits_.max_gap_s) &&
      !((t_s - first_t_) / limits_.dt_s >= limits_.max_samples) && t_s > previous_t_) {
    previous_index_ = index;
    previous_t_ = t_s;
    ++rows_;
    return;
  }
  add_checked(index, t_s);
}

/// A value column read by read_resampled(): output = value * scale (+ offset, added only when
/// nonzero, so a -0 in the file stays -0).
struct ResampledColumn {
  std::size_t column = 0;
  double scale = 1;
  double offset = 0;
  std::optional<Quantity> quantity;  ///< the converted value's range, checked per row when given
};

/// What read_resampled() reads: t = index * index_to_s + time_offset_s, checked by IndexCheck,
/// and the value columns, converted, resampled onto t_j = origin + j h (h = index.dt_s).
struct ResampleSpec {
  IndexLimits index;
  double index_to_s = 1;
  double time_offset_s = 0;
  std::vector<ResampledColumn> values;
  std::optional<double> origin_s;  ///< grid origin; none: the first row's time
  /// An absent value (empty CSV field, NetCDF fill value or NaN) is a gap of that column: each
  /// column is interpolated between the samples it has, and the time between two of them must not
  /// exceed index.max_gap_s. Otherwise an absent value is an error.
  bool missing_as_gaps = false;
};

/// A record resampled onto t_j = origin + (first_index + j) h, every column on the same grid
/// times (those within every column's span).
struct ResampledRecord {
  std::size_t rows = 0;                      ///< data rows read
  double first_time_s = 0, last_time_s = 0;  ///< first and last row's time
  long long first_index = 0;                 ///< grid index of output sample 0
  double first_output_time_s = 0;            ///< origin + first_index h
  std::vector<std::vector<double>> values;   ///< [column, in spec.values order][j]
};

/// Streams the rest of the record through IndexCheck and one UniformResampler per column: the
/// column-reading step of wind and flight-data files. Each time must lie in the time-stamp range
/// and each value in its column's quantity range (quantity.hpp). InputError (file, row, column)
/// for every failure, and for columns that share no grid time.
ResampledRecord read_resampled(RecordReader& record, const ResampleSpec& spec);

}  // namespace gustload
