// Format-independent record steps (include/gustload/io/record.hpp).
#include "gustload/io/record.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "base/suggest_internal.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/suggest.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/csv.hpp"
#include "gustload/io/netcdf_record.hpp"
#include "gustload/io/npy.hpp"

namespace gustload {
namespace {

// in_range(q, v) with the table look-up hoisted out of a row loop: a finite value inside [min, max]
// of a quantity that need not be whole is in range; anything else is decided by in_range itself.
class RangeCheck {
 public:
  explicit RangeCheck(Quantity q) : q_(q) {
    const QuantityInfo& info = quantity_info(q);
    min_ = info.min, max_ = info.max, fast_ = !info.integer;
  }
  bool operator()(double v) const {
    return (fast_ && std::isfinite(v) && v >= min_ && v <= max_) || in_range(q_, v);
  }

 private:
  Quantity q_;
  double min_, max_;
  bool fast_;
};

// A zip archive's local-file or (empty archive) end-of-directory signature: an .npz.
bool is_zip_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  char magic[4] = {};
  const std::size_t n = std::fread(magic, 1, sizeof magic, f);
  std::fclose(f);
  return n == 4 &&
         (std::memcmp(magic, "PK\x03\x04", 4) == 0 || std::memcmp(magic, "PK\x05\x06", 4) == 0);
}

}  // namespace

std::string RecordColumn::label() const {
  return unit.empty() ? name : fmt::format("{} [{}]", name, unit);
}

std::optional<std::size_t> RecordReader::find_column(std::string_view name) const {
  const auto& cols = columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (ascii_iequals(cols[i].name, name)) return i;
  }
  return std::nullopt;
}

std::size_t RecordReader::require_column(std::string_view name) const {
  if (auto i = find_column(name)) return *i;
  std::string known;
  std::vector<std::string> names;
  for (const auto& c : columns()) {
    known += (known.empty() ? "" : ", ") + fmt::format("'{}'", c.label());
    names.push_back(c.name);
  }
  throw InputError(fmt::format("{}, {}: no {} named '{}'{} ({}s: {})", path(), header_location(),
                               column_noun(), name, did_you_mean(name, names), column_noun(),
                               known));
}

const RecordDirective* RecordReader::find_directive(std::string_view key) const {
  const RecordDirective* found = nullptr;
  for (const auto& d : directives()) {
    if (!ascii_iequals(d.key, key)) continue;
    if (found == nullptr) {
      found = &d;
    } else if (!ascii_iequals(found->value, d.value)) {
      throw InputError(fmt::format(
          "{}: directive '{}' given twice with different values, '{}'{} and '{}'{}: give it once",
          path(), found->key, found->value,
          found->line > 0 ? fmt::format(" (line {})", found->line) : "", d.value,
          d.line > 0 ? fmt::format(" (line {})", d.line) : ""));
    }
  }
  return found;
}

std::optional<std::string> RecordReader::directive(std::string_view key) const {
  const RecordDirective* d = find_directive(key);
  return d != nullptr ? std::optional(d->value) : std::nullopt;
}

std::string RecordReader::directive_location(const RecordDirective& d) const {
  return d.line > 0 ? fmt::format("{}, line {}", path(), d.line) : path();
}

std::vector<std::string> RecordReader::unknown_directive_warnings(
    std::span<const std::string_view> known, std::span<const std::string_view> meaning) const {
  // A recorder's header may carry dozens of its own directives: a directive with a known key
  // near it (a likely typo) is always named, of the others the first kListed, and the rest are
  // counted in one more warning.
  constexpr std::size_t kListed = 10;
  std::vector<std::string> out;
  std::size_t listed = 0, unlisted = 0, first_line = 0, last_line = 0;
  for (const auto& d : directives()) {
    const bool is_known = std::any_of(known.begin(), known.end(),
                                      [&](std::string_view k) { return ascii_iequals(k, d.key); });
    if (is_known) continue;
    const std::optional<std::string> nearest = closest_match(d.key, known);
    if (nearest && std::any_of(meaning.begin(), meaning.end(),
                               [&](std::string_view k) { return ascii_iequals(k, *nearest); })) {
      throw InputError(fmt::format(
          "{}: directive '{}: {}' is not one gustload reads; did you mean '{}'? It sets what the "
          "numbers mean (a sign, a reference or a unit), so it is not ignored: correct it",
          directive_location(d), d.key, d.value, *nearest));
    }
    const std::string suggestion = did_you_mean(d.key, known);
    if (suggestion.empty() && listed == kListed) {
      if (unlisted++ == 0) first_line = d.line;
      last_line = d.line;
      continue;
    }
    if (suggestion.empty()) ++listed;
    out.push_back(fmt::format("{}: directive '{}: {}' is not one gustload reads: ignored{}",
                              directive_location(d), d.key, d.value, suggestion));
  }
  if (unlisted > 0) {
    const std::string where =
        first_line == 0 ? path()
        : first_line == last_line
            ? fmt::format("{}, line {}", path(), first_line)
            : fmt::format("{}, lines {} to {}", path(), first_line, last_line);
    out.push_back(
        unlisted == 1
            ? fmt::format("{}: 1 more directive that is not one gustload reads: ignored", where)
            : fmt::format("{}: {} more directives that are not ones gustload reads: "
                          "ignored",
                          where, unlisted));
  }
  return out;
}

std::optional<Sampling> record_sampling(const RecordReader& record) {
  if (const RecordDirective* d = record.find_directive("sampling")) {
    return parse_sampling(
        d->value,
        fmt::format("{}, directive 'sampling: {}': ", record.directive_location(*d), d->value));
  }
  constexpr std::string_view kKey[] = {"sampling"};
  for (const auto& d : record.directives()) {
    if (!did_you_mean(d.key, kKey).empty()) {
      throw InputError(fmt::format(
          "{}: directive '{}: {}': did you mean 'sampling'? (how the record was sampled: "
          "'point' or 'anti-aliased', optionally ', butterworth:ORDER,CORNER_HZ')",
          record.directive_location(d), d.key, d.value));
    }
  }
  return std::nullopt;
}

std::unique_ptr<RecordReader> open_record(const std::string& path) {
  // By content: a NetCDF signature; a .nc name that is not NetCDF gets the NetCDF reader's error.
  const std::string extension = ascii_lower(std::filesystem::path(path).extension().string());
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::make_unique<CsvReader>(path);
  if (is_netcdf_file(path) || extension == ".nc" || extension == ".nc4" || extension == ".cdf") {
    return std::make_unique<NetcdfRecordReader>(path);
  }
  // Binary files the CSV reader would misread as a header of binary bytes.
  if (is_npy_file(path)) {
    throw InputError(fmt::format(
        "{}: a .npy file is not a flight record; flight records are CSV or NetCDF (a .npy array "
        "is read only as a wind: file:PATH or batch input, sampled at --dt)",
        path));
  }
  if (is_zip_file(path)) {
    throw InputError(fmt::format(
        "{}: a zip archive (a NumPy .npz?), not a record file: unpack it (numpy.load) and save "
        "each array as .npy (a wind), or write the record as CSV or NetCDF",
        path));
  }
  return std::make_unique<CsvReader>(path);
}

UniformResampler::UniformResampler(double dt_s, double origin_s, std::size_t channels)
    : h_(dt_s), origin_(origin_s), last_values_(channels), out_(channels) {
  GUSTLOAD_ASSERT(std::isfinite(dt_s) && dt_s > 0, "resampling interval must be > 0");
  GUSTLOAD_ASSERT(std::isfinite(origin_s), "resampling origin must be finite");
}

double UniformResampler::first_output_time() const {
  return origin_ + static_cast<double>(first_index_) * h_;
}

void UniformResampler::add(double t_s, std::span<const double> values) {
  GUSTLOAD_ASSERT(values.size() == out_.size(), "resampler channel count");
  const std::size_t channels = out_.size();
  if (count_ == 0) {
    first_t_ = t_s;
    first_index_ = static_cast<long long>(std::ceil((t_s - origin_) / h_ - kTolerance));
    next_index_ = first_index_;
    // A grid time that coincides with the first sample takes its value.
    const double tj = origin_ + static_cast<double>(next_index_) * h_;
    if (std::abs(tj - t_s) <= kTolerance * h_) {
      for (std::size_t c = 0; c < channels; ++c) out_[c].push_back(values[c]);
      ++next_index_;
    }
    for (std::size_t c = 0; c < channels; ++c) last_values_[c] = values[c];
    last_t_ = t_s;
    ++count_;
    return;
  }
  GUSTLOAD_ASSERT(t_s > last_t_, "resampler times must increase");
  append<0>(t_s, values.data());
}

void UniformResampler::reserve(std::size_t samples) {
  for (auto& channel : out_) channel.reserve(samples);
}

IndexCheck::IndexCheck(const RecordReader& record, IndexLimits limits)
    : record_(record), limits_(std::move(limits)) {}

void IndexCheck::add_checked(double index, double t_s) {
  const std::size_t col = limits_.column;
  if (rows_ > 0) {
    // Built for messages only: nothing is allocated for a good row.
    auto unit = [&] { return limits_.unit.empty() ? "" : fmt::format(" {}", limits_.unit); };
    if (!(index > previous_index_)) {
      record_.fail(col,
                   fmt::format("{} {}{} does not increase (previous row: {}{}); the {} must be "
                               "strictly increasing",
                               limits_.noun, index, unit(), previous_index_, unit(), limits_.noun));
    }
    const double gap = t_s - previous_t_;
    if (gap > limits_.max_gap_s) {
      // A QuantityError: the remedy may be a larger gap limit (the CLI names --max-gap).
      try {
        record_.fail(col, fmt::format("gap of {:.6g} s since the previous row exceeds the gap "
                                      "limit of {} s",
                                      gap, limits_.max_gap_s));
      } catch (const InputError& e) {
        throw QuantityError(Quantity::max_gap, e.what());
      }
    }
    if ((t_s - first_t_) / limits_.dt_s >= limits_.max_samples) {
      record_.fail(col, fmt::format("the record would need more than {} samples at h = {} s",
                                    limits_.max_samples, limits_.dt_s));
    }
    // A strictly increasing index can still round to an equal time (offset, unit conversion).
    if (!(t_s > previous_t_)) {
      record_.fail(col, fmt::format("{} {}{} gives t = {} s, not after the previous row's {} s",
                                    limits_.noun, index, unit(), t_s, previous_t_));
    }
  } else {
    first_t_ = t_s;
  }
  previous_index_ = index;
  previous_t_ = t_s;
  ++rows_;
}

void IndexCheck::finish() const {
  if (rows_ < 2) {
    throw InputError(fmt::format("{}: {} data row(s); {} needs at least 2", record_.path(), rows_,
                                 limits_.record));
  }
}

ResampledRecord read_resampled(RecordReader& record, const ResampleSpec& spec) {
  std::vector<std::size_t> columns{spec.index.column};
  for (const auto& v : spec.values) columns.push_back(v.column);
  record.select(columns, spec.missing_as_gaps);
  const double h = spec.index.dt_s;
  const std::size_t channels = spec.values.size();
  std::vector<double> row(columns.size());
  IndexCheck check(record, spec.index);
  // One resampler per column: with gaps, each interpolates between the samples it has.
  std::vector<UniformResampler> resamplers(channels,
                                           UniformResampler(h, spec.origin_s.value_or(0.0), 1));
  // After the first rows, each output is reserved at the length the rest of the record gives at
  // the same time per fraction read (not grown by doubling: each step copies it and touches fresh
  // pages). A hint only: the result is the same whatever the estimate.
  constexpr std::size_t kEstimateAfterRows = 256;
  double first_t = 0, last_t = 0;
  const RangeCheck time_in_range(Quantity::time_stamp);
  std::vector<std::optional<RangeCheck>> value_in_range;
  for (const auto& v : spec.values) {
    value_in_range.push_back(v.quantity ? std::optional(RangeCheck(*v.quantity)) : std::nullopt);
  }
  while (record.next(row)) {
    if (std::isnan(row[0])) {
      record.fail(spec.index.column,
                  fmt::format("no {} in this row (an absent value)", spec.index.noun));
    }
    const double t = row[0] * spec.index_to_s + spec.time_offset_s;
    if (!time_in_range(t)) {
      record.fail(spec.index.column, fmt::format("time {} s is outside the accepted range {}", t,
                                                 range_text(Quantity::time_stamp)));
    }
    check.add(row[0], t);
    if (check.rows() == 1) first_t = t;
    last_t = t;
    if (check.rows() == 1 && !spec.origin_s) {
      for (auto& r : resamplers) r = UniformResampler(h, t, 1);
    } else if (check.rows() == kEstimateAfterRows && record.fraction_read() > 0) {
      const double samples = (t - first_t) / h / record.fraction_read() * 1.02 + 16;
      if (samples < spec.index.max_samples && samples < 1e10) {
        for (auto& r : resamplers) r.reserve(static_cast<std::size_t>(samples));
      }
    }
    for (std::size_t c = 0; c < channels; ++c) {
      const ResampledColumn& col = spec.values[c];
      if (std::isnan(row[c + 1])) continue;  // a gap of this column (missing_as_gaps)
      double v = row[c + 1] * col.scale;
      if (col.offset != 0) v += col.offset;
      if (value_in_range[c] && !(*value_in_range[c])(v)) {
        const QuantityInfo& q = quantity_info(*col.quantity);
        record.fail(col.column, fmt::format("{} = {} {} is out of range {} (a unit error?)", q.name,
                                            v, q.unit, range_text(q.quantity)));
      }
      UniformResampler& r = resamplers[c];
      if (!r.empty() && t - r.last_time() > spec.index.max_gap_s) {
        record.fail(col.column,
                    fmt::format("no value for {:.6g} s (since t = {} s): longer than the gap limit "
                                "of {} s",
                                t - r.last_time(), r.last_time(), spec.index.max_gap_s));
      }
      r.add(t, v);
    }
  }
  check.finish();
  GUSTLOAD_ASSERT(channels > 0, "read_resampled needs a value column");
  ResampledRecord out;
  out.rows = check.rows();
  out.first_time_s = first_t;
  out.last_time_s = last_t;
  long long first = std::numeric_limits<long long>::min();
  long long last = std::numeric_limits<long long>::max();
  for (std::size_t c = 0; c < channels; ++c) {
    UniformResampler& r = resamplers[c];
    const std::size_t n = r.empty() ? 0 : r.output()[0].size();
    if (r.count() < 2 || n == 0) {
      const RecordColumn& col = record.columns()[spec.values[c].column];
      throw InputError(fmt::format("{}, {}: {} '{}' has {} value(s); {} needs at least 2",
                                   record.path(), record.header_location(), record.column_noun(),
                                   col.label(), r.count(), spec.index.record));
    }
    first = std::max(first, r.first_index());
    last = std::min(last, r.first_index() + static_cast<long long>(n) - 1);
  }
  if (last < first) {
    throw InputError(fmt::format(
        "{}: its {}s share no time of the grid (h = {} s): each has values where another has "
        "none",
        record.path(), record.column_noun(), h));
  }
  out.first_index = first;
  out.first_output_time_s = resamplers[0].first_output_time() +
                            static_cast<double>(first - resamplers[0].first_index()) * h;
  for (auto& r : resamplers) {
    const std::vector<double>& v = r.output()[0];
    const auto skip = static_cast<std::ptrdiff_t>(first - r.first_index());
    const auto n = static_cast<std::ptrdiff_t>(last - first + 1);
    if (skip == 0 && n == static_cast<std::ptrdiff_t>(v.size())) {
      out.values.push_back(std::move(r.output()[0]));  // the whole output: moved, not copied
    } else {
      out.values.emplace_back(v.begin() + skip, v.begin() + skip + n);
    }
  }
  return out;
}

}  // namespace gustload
