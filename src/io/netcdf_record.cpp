// NetCDF records (include/gustload/io/netcdf_record.hpp).
#include "gustload/io/netcdf_record.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <string_view>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/record_units.hpp"
#include "io/netcdf_classic_header.hpp"
#include "io/netcdf_common.hpp"
#include "io/netcdf_scans.hpp"

namespace gustload {

struct NetcdfRecordReader::Variable {
  int id = -1;
  std::string name;
  std::size_t samples = 1;  // per time step (the second dimension, or 1)
  bool two_dimensional = false;
  double scale = 1, offset = 0;  // unpacking
  std::vector<double> absent;    // _FillValue (or the default fill) and missing_value(s)
  double valid_min = -std::numeric_limits<double>::infinity();
  double valid_max = std::numeric_limits<double>::infinity();
};

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kChunkBytes = std::size_t{1} << 20;  // per selected column
constexpr std::size_t kMaxRate = 10000;                    // rows per time step

using detail::default_fill;
using detail::NetcdfLock;
using detail::number_attribute;
using detail::numeric;
using detail::text_attribute;
using detail::time_factor;
using detail::variable_name;

bool is_cf_time(const std::string& units) {
  return ascii_lower(units).find(" since ") != std::string::npos && time_factor(units).has_value();
}

// The time coordinate of a file (netcdf_record.hpp): the variable, its units as written, its
// dimension and that dimension's length.
struct TimeCoordinate {
  int id = -1;
  std::string variable, units, dimension;
  int dimension_id = -1;
  std::size_t steps = 0;
};

// T(T) with CF time units, else a plain time unit, else standard_name = "time" or axis = "T";
// InputError without one. Callers hold the lock.
TimeCoordinate find_time_coordinate(int ncid, const std::string& path) {
  int nvars = 0;
  nc_inq_nvars(ncid, &nvars);
  int time_id = -1, rank_found = 4;
  for (int v = 0; v < nvars; ++v) {
    int ndims = 0, dim = -1;
    nc_type type = 0;
    nc_inq_varndims(ncid, v, &ndims);
    nc_inq_vartype(ncid, v, &type);
    if (ndims != 1 || !numeric(type)) continue;
    nc_inq_vardimid(ncid, v, &dim);
    char dim_name[NC_MAX_NAME + 1] = {};
    nc_inq_dimname(ncid, dim, dim_name);
    const std::string name = variable_name(ncid, v);
    const std::string units = text_attribute(ncid, v, "units").value_or("");
    const bool coordinate = name == dim_name;
    int rank = 4;
    if (coordinate && is_cf_time(units)) {
      rank = 0;
    } else if (coordinate && time_factor(units)) {
      rank = 1;
    } else if ((ascii_lower(text_attribute(ncid, v, "standard_name").value_or("")) == "time" ||
                text_attribute(ncid, v, "axis").value_or("") == "T") &&
               time_factor(units)) {
      rank = 2;
    }
    if (rank < rank_found) {
      rank_found = rank;
      time_id = v;
    }
  }
  if (time_id < 0) {
    throw InputError(fmt::format(
        "{}: no time variable: expected a coordinate variable such as Time(Time) with CF units "
        "'seconds since <date>' (or a time unit such as 's'; or standard_name 'time' or axis "
        "'T')",
        path));
  }
  TimeCoordinate time;
  time.id = time_id;
  time.variable = variable_name(ncid, time_id);
  time.units = text_attribute(ncid, time_id, "units").value_or("");
  nc_inq_vardimid(ncid, time_id, &time.dimension_id);
  char dim_name[NC_MAX_NAME + 1] = {};
  nc_inq_dim(ncid, time.dimension_id, dim_name, &time.steps);
  time.dimension = dim_name;
  return time;
}

// Variable v as a column: numeric, V(T) or V(T, spsN) with 1 <= N <= kMaxRate, not named "t" (the
// time column's name); its unpacking and absent values from its attributes. Nothing for any
// other variable. Callers hold the lock.
std::optional<NetcdfRecordReader::Variable> column_variable(int ncid, int v, int time_dim) {
  int ndims = 0;
  nc_type type = 0;
  nc_inq_varndims(ncid, v, &ndims);
  nc_inq_vartype(ncid, v, &type);
  if (ndims < 1 || ndims > 2 || !numeric(type)) return std::nullopt;
  int dims[2] = {-1, -1};
  nc_inq_vardimid(ncid, v, dims);
  if (dims[0] != time_dim) return std::nullopt;
  NetcdfRecordReader::Variable var;
  var.id = v;
  var.name = variable_name(ncid, v);
  if (ascii_lower(var.name) == "t") return std::nullopt;
  if (ndims == 2) {
    nc_inq_dimlen(ncid, dims[1], &var.samples);
    if (var.samples == 0 || var.samples > kMaxRate) return std::nullopt;
    var.two_dimensional = true;
  }
  if (auto f = number_attribute(ncid, v, "scale_factor"); f.size() == 1) var.scale = f[0];
  if (auto f = number_attribute(ncid, v, "add_offset"); f.size() == 1) var.offset = f[0];
  const auto fill = number_attribute(ncid, v, "_FillValue");
  var.absent.push_back(fill.size() == 1 ? fill[0] : default_fill(type));
  for (double m : number_attribute(ncid, v, "missing_value")) var.absent.push_back(m);
  if (auto r = number_attribute(ncid, v, "valid_range"); r.size() == 2) {
    var.valid_min = r[0];
    var.valid_max = r[1];
  }
  if (auto m = number_attribute(ncid, v, "valid_min"); m.size() == 1) var.valid_min = m[0];
  if (auto m = number_attribute(ncid, v, "valid_max"); m.size() == 1) var.valid_max = m[0];
  return var;
}

// T[i] in seconds, NaN where absent (NaN or the fill value). InputError for units that are not a
// time, a classic file declaring more steps than it has bytes, or a failed read. Callers hold
// the lock.
std::vector<double> read_times_s(int ncid, const std::string& path, const TimeCoordinate& time,
                                 std::optional<std::uint64_t> classic_bytes) {
  const auto factor = time_factor(time.units);
  if (!factor) {
    throw InputError(fmt::format(
        "{}, variable '{}': units '{}' are not a time: write CF units 'seconds since <date>'", path,
        time.variable, time.units));
  }
  // A classic file stores every time it declares (at least a byte each): a header declaring
  // more steps than the file holds would have the times allocated from its word alone (a
  // 232-byte file declaring 268 million steps: 2 GB; found by fuzzing flight_data).
  if (classic_bytes && time.steps > *classic_bytes) {
    throw InputError(fmt::format(
        "{}: not a readable NetCDF file: its time dimension '{}' declares {} steps in a {}-byte "
        "file",
        path, time.dimension, time.steps, *classic_bytes));
  }
  std::vector<double> times(time.steps);
  if (time.steps > 0) {
    const std::size_t start = 0;
    if (nc_get_vara_double(ncid, time.id, &start, &time.steps, times.data()) != NC_NOERR) {
      throw InputError(
          fmt::format("{}, variable '{}': cannot read the times", path, time.variable));
    }
  }
  const auto time_fill = number_attribute(ncid, time.id, "_FillValue");
  nc_type time_type = 0;
  nc_inq_vartype(ncid, time.id, &time_type);
  const double tf = time_fill.size() == 1 ? time_fill[0] : default_fill(time_type);
  for (double& t : times) t = (std::isnan(t) || t == tf) ? kNan : t * *factor;
  return times;
}

// Directives (the global attributes named gustload_KEY, underscores in KEY read as spaces) and
// free-text metadata (every text global attribute). Callers hold the lock.
void read_global_attributes(int ncid, std::vector<RecordDirective>& directives,
                            std::vector<std::string>& text_metadata) {
  int natts = 0;
  nc_inq_natts(ncid, &natts);
  for (int a = 0; a < natts; ++a) {
    char name[NC_MAX_NAME + 1] = {};
    nc_inq_attname(ncid, NC_GLOBAL, a, name);
    std::string value;
    if (auto text = text_attribute(ncid, NC_GLOBAL, name)) {
      value = *text;
      text_metadata.push_back(value);
    } else if (auto n = number_attribute(ncid, NC_GLOBAL, name); n.size() == 1) {
      value = fmt::format("{}", n[0]);
    }
    const std::string key = name;
    if (ascii_lower(key).rfind("gustload_", 0) == 0 && key.size() > 9) {
      std::string k = key.substr(9);
      std::replace(k.begin(), k.end(), '_', ' ');
      directives.push_back({0, k, value});
    }
  }
}

}  // namespace

bool is_netcdf_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  unsigned char magic[8] = {};
  const std::size_t n = std::fread(magic, 1, sizeof magic, f);
  std::fclose(f);
  if (n >= 4 && magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F' &&
      (magic[3] == 1 || magic[3] == 2 || magic[3] == 5)) {
    return true;
  }
  static const unsigned char hdf5[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  return n == 8 && std::equal(magic, magic + 8, hdf5);
}

NetcdfRecordReader::NetcdfRecordReader(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec)) {
    throw InputError(fmt::format("{}: is a directory, not a record file", path_));
  }
  const std::optional<std::uint64_t> classic_bytes = check_classic_header(path_);
  const NetcdfLock lock;
  const int status = nc_open(path_.c_str(), NC_NOWRITE, &ncid_);
  if (status != NC_NOERR) {
    ncid_ = -1;
    throw InputError(fmt::format("{}: cannot open as NetCDF: {}", path_, nc_strerror(status)));
  }
  try {
    const TimeCoordinate time = find_time_coordinate(ncid_, path_);
    time_variable_ = time.variable;
    time_units_ = time.units;
    time_dimension_ = time.dimension;
    // The columns: t, then every numeric variable along the time dimension.
    columns_.push_back({"t", "s", "time"});
    variables_.emplace_back();
    variables_[0].id = time.id;
    variables_[0].name = time_variable_;
    int nvars = 0;
    nc_inq_nvars(ncid_, &nvars);
    for (int v = 0; v < nvars; ++v) {
      if (v == time.id) continue;
      std::optional<Variable> var = column_variable(ncid_, v, time.dimension_id);
      if (!var) continue;
      columns_.push_back({var->name, text_attribute(ncid_, v, "units").value_or(""),
                          text_attribute(ncid_, v, "standard_name").value_or("")});
      variables_.push_back(std::move(*var));
    }
    time_s_ = read_times_s(ncid_, path_, time, classic_bytes);
    read_global_attributes(ncid_, directives_, text_metadata_);
  } catch (...) {
    nc_close(ncid_);
    ncid_ = -1;
    throw;
  }
  select({});
}

NetcdfRecordReader::~NetcdfRecordReader() {
  if (ncid_ >= 0) {
    const NetcdfLock lock;
    nc_close(ncid_);
  }
}

std::string NetcdfRecordReader::header_location() const {
  return fmt::format("variables along '{}'", time_dimension_);
}

bool NetcdfRecordReader::metadata_mentions(std::string_view word) const {
  return std::any_of(text_metadata_.begin(), text_metadata_.end(),
                     [&](const std::string& t) { return t.find(word) != std::string::npos; });
}

void NetcdfRecordReader::select(std::vector<std::size_t> columns, bool allow_missing) {
  allow_missing_ = allow_missing;
  const bool every_column = columns.empty();
  if (every_column) {
    columns.resize(columns_.size());
    std::iota(columns.begin(), columns.end(), std::size_t{0});
  }
  // Rows per time step: the lcm of the selected variables' samples (the file's fastest when only
  // the time is selected).
  std::size_t rate = 1;
  bool any = false;
  for (std::size_t c : columns) {
    GUSTLOAD_ASSERT(c < columns_.size(), "selected column out of range");
    if (c == 0) continue;
    any = true;
    rate = std::lcm(rate, variables_[c].samples);
    if (rate > kMaxRate && every_column) {
      // The default selection: rows at the fastest rate (samples between rows are not read).
      rate = 1;
      for (std::size_t v = 1; v < variables_.size(); ++v)
        rate = std::max(rate, variables_[v].samples);
      break;
    }
    if (rate > kMaxRate) {
      fail_header(c, fmt::format("its {} samples per '{}' step and the other selected "
                                 "variables' share no row rate below {} per step",
                                 variables_[c].samples, time_dimension_, kMaxRate));
    }
  }
  if (!any) {
    for (std::size_t c = 1; c < variables_.size(); ++c)
      rate = std::max(rate, variables_[c].samples);
  }
  selected_ = std::move(columns);
  rate_ = rate;
  row_ = 0;
  rows_ = 0;
  chunk_first_ = 0;
  chunk_steps_ = 0;
  chunk_.assign(selected_.size(), {});
}

void NetcdfRecordReader::load_chunk(std::size_t step) {
  std::size_t per_step = 1;
  for (std::size_t c : selected_) per_step = std::max(per_step, variables_[c].samples);
  const std::size_t steps =
      std::min(time_s_.size() - step, std::max<std::size_t>(1, kChunkBytes / 8 / per_step));
  const NetcdfLock lock;
  for (std::size_t s = 0; s < selected_.size(); ++s) {
    const std::size_t c = selected_[s];
    if (c == 0) continue;
    const Variable& v = variables_[c];
    chunk_[s].resize(steps * v.samples);
    const std::size_t start[2] = {step, 0};
    const std::size_t count[2] = {steps, v.samples};
    const int status = nc_get_vara_double(ncid_, v.id, start, count, chunk_[s].data());
    if (status != NC_NOERR) {
      throw InputError(fmt::format("{}, variable '{}', index {}: cannot read: {}", path_, v.name,
                                   step, nc_strerror(status)));
    }
  }
  chunk_first_ = step;
  chunk_steps_ = steps;
}

bool NetcdfRecordReader::next(std::span<double> values) {
  GUSTLOAD_ASSERT(values.size() >= selected_.size(), "values span shorter than the selection");
  for (;;) {
    const std::size_t step = row_ / rate_, k = row_ % rate_;
    if (step >= time_s_.size()) return false;
    if (step < chunk_first_ || step >= chunk_first_ + chunk_steps_) load_chunk(step);
    ++row_;
    ++rows_;
    for (std::size_t s = 0; s < selected_.size(); ++s) {
      const std::size_t c = selected_[s];
      double value = kNan;
      if (c == 0) {
        const double t = time_s_[step];
        if (k == 0) {
          value = t;
        } else {
          // Sample k of step i at T[i] + k (T[i+1] - T[i]) / R (the previous step's length last).
          const double next = step + 1 < time_s_.size() ? time_s_[step + 1] : kNan;
          const double span = step + 1 < time_s_.size() ? next - t
                              : step > 0                ? t - time_s_[step - 1]
                                                        : kNan;
          value = t + static_cast<double>(k) * span / static_cast<double>(rate_);
        }
        values[s] = value;
        continue;
      }
      const Variable& v = variables_[c];
      // Sample j of the step is at the fraction j / samples of it, row k at k / rate.
      if ((k * v.samples) % rate_ != 0) {
        if (!allow_missing_) {
          fail(c, fmt::format("no sample in this row: the variable has {} per '{}' step, the "
                              "selection {} (mixed rates: derive-wind interpolates them)",
                              v.samples, time_dimension_, rate_));
        }
        values[s] = kNan;
        continue;
      }
      const double raw = chunk_[s][(step - chunk_first_) * v.samples + k * v.samples / rate_];
      const bool absent = std::isnan(raw) || raw < v.valid_min || raw > v.valid_max ||
                          std::find(v.absent.begin(), v.absent.end(), raw) != v.absent.end();
      if (absent) {
        if (!allow_missing_) {
          fail(c, std::isnan(raw) ? std::string("NaN (a missing value; a number is required)")
                                  : fmt::format("{} is a missing value (_FillValue, missing_value "
                                                "or outside the valid range); a number is required",
                                                raw));
        }
        values[s] = kNan;
        continue;
      }
      value = raw * v.scale + v.offset;
      if (!std::isfinite(value)) fail(c, fmt::format("{} is not a finite number", value));
      values[s] = value;
    }
    return true;
  }
}

std::string NetcdfRecordReader::location(std::size_t column) const {
  const std::size_t row = row_ == 0 ? 0 : row_ - 1;
  const std::size_t step = row / rate_, k = row % rate_;
  if (column >= variables_.size()) return fmt::format("index {}", step);
  const Variable& v = variables_[column];
  if (column == 0) {
    return rate_ > 1 ? fmt::format("index {} (sample {} of {} per step)", step, k, rate_)
                     : fmt::format("index {}", step);
  }
  return v.two_dimensional ? fmt::format("index [{}, {}]", step, k * v.samples / rate_)
                           : fmt::format("index {}", step);
}

void NetcdfRecordReader::fail(std::size_t column, std::string_view message) const {
  const std::string name = column < variables_.size() ? variables_[column].name : "?";
  const std::string label = column < columns_.size() ? columns_[column].label() : "?";
  throw InputError(
      fmt::format("{}, variable '{}' ({}), {}: {}", path_, name, label, location(column), message));
}

void NetcdfRecordReader::fail_row(std::string_view message) const {
  throw InputError(fmt::format("{}, {}: {}", path_, location(0), message));
}

void NetcdfRecordReader::fail_header(std::size_t column, std::string_view message) const {
  const std::string name = column < variables_.size() ? variables_[column].name : "?";
  const std::string label = column < columns_.size() ? columns_[column].label() : "?";
  throw InputError(fmt::format("{}, variable '{}' ({}): {}", path_, name, label, message));
}

// ---- radar scans: time(time), range(range), wg(time, range) ----

namespace {

class NetcdfScanReader final : public ScanReader {
 public:
  explicit NetcdfScanReader(std::string path) : path_(std::move(path)) {
    const std::optional<std::uint64_t> classic_bytes = check_classic_header(path_);
    const NetcdfLock lock;
    if (const int status = nc_open(path_.c_str(), NC_NOWRITE, &ncid_); status != NC_NOERR) {
      ncid_ = -1;
      throw InputError(fmt::format("{}: cannot open as NetCDF: {}", path_, nc_strerror(status)));
    }
    try {
      open(classic_bytes);
    } catch (...) {
      nc_close(ncid_);
      ncid_ = -1;
      throw;
    }
  }
  ~NetcdfScanReader() override {
    if (ncid_ >= 0) {
      const NetcdfLock lock;
      nc_close(ncid_);
    }
  }
  NetcdfScanReader(const NetcdfScanReader&) = delete;
  NetcdfScanReader& operator=(const NetcdfScanReader&) = delete;

  bool next(RadarScan& scan) override {
    if (step_ >= times_s_.size()) return false;
    const std::size_t i = step_++;
    if (std::isnan(times_s_[i])) {
      throw InputError(
          fmt::format("{}, variable '{}', index {}: the time is absent", path_, time_variable_, i));
    }
    RadarScan s;
    s.t_s = times_s_[i];
    s.line = i + 1;
    s.range_ft = range_ft_;
    s.wg_ftps.resize(range_ft_.size());
    {
      const NetcdfLock lock;
      const std::size_t start[2] = {i, 0}, count[2] = {1, range_ft_.size()};
      if (nc_get_vara_double(ncid_, wg_.id, start, count, s.wg_ftps.data()) != NC_NOERR) {
        throw InputError(fmt::format("{}, variable 'wg', index {}: cannot read", path_, i));
      }
    }
    for (double& x : s.wg_ftps) {
      const bool absent = std::isnan(x) || x < wg_.valid_min || x > wg_.valid_max ||
                          std::find(wg_.absent.begin(), wg_.absent.end(), x) != wg_.absent.end();
      x = absent ? kNan : (x * wg_.scale + wg_.offset) * wg_factor_;
    }
    scan = std::move(s);
    return true;
  }
  bool recoverable() const override { return false; }
  const std::string& name() const override { return path_; }

 private:
  // Callers hold the lock.
  void open(std::optional<std::uint64_t> classic_bytes) {
    const TimeCoordinate time = find_time_coordinate(ncid_, path_);
    time_variable_ = time.variable;
    int wg_id = -1;
    if (nc_inq_varid(ncid_, "wg", &wg_id) != NC_NOERR) {
      throw InputError(fmt::format("{}: no variable 'wg' (wg(time, range), a speed)", path_));
    }
    int ndims = 0;
    nc_inq_varndims(ncid_, wg_id, &ndims);
    int dims[2] = {-1, -1};
    if (ndims == 2) nc_inq_vardimid(ncid_, wg_id, dims);
    if (ndims != 2 || dims[0] != time.dimension_id) {
      throw InputError(
          fmt::format("{}, variable 'wg': expected wg({}, range)", path_, time.dimension));
    }
    char range_dim[NC_MAX_NAME + 1] = {};
    std::size_t bins = 0;
    nc_inq_dim(ncid_, dims[1], range_dim, &bins);
    int range_id = -1;
    if (nc_inq_varid(ncid_, range_dim, &range_id) != NC_NOERR) {
      throw InputError(fmt::format("{}: no coordinate variable '{}'({}) for wg's ranges", path_,
                                   range_dim, range_dim));
    }
    const std::string range_units = text_attribute(ncid_, range_id, "units").value_or("");
    const auto range_factor = unit_factor(UnitKind::length, range_units);
    if (!range_factor) {
      throw InputError(fmt::format("{}, variable '{}': units '{}' are not a length (ft or m)",
                                   path_, range_dim, range_units));
    }
    const std::string wg_units = text_attribute(ncid_, wg_id, "units").value_or("");
    const auto speed = unit_factor(UnitKind::speed, wg_units);
    if (!speed) {
      throw InputError(fmt::format("{}, variable 'wg': units '{}' are not a speed (ft/s or m/s)",
                                   path_, wg_units));
    }
    wg_factor_ = *speed;
    const std::string positive = ascii_lower(
        text_attribute(ncid_, wg_id, "positive")
            .value_or(text_attribute(ncid_, NC_GLOBAL, "gustload_wg_positive").value_or("down")));
    if (positive == "up") {
      wg_factor_ = -wg_factor_;
    } else if (positive != "down") {
      throw InputError(fmt::format("{}, variable 'wg': positive = '{}': expected 'up' or 'down'",
                                   path_, positive));
    }
    if (bins == 0 || (classic_bytes && bins > *classic_bytes)) {
      throw InputError(
          fmt::format("{}: the range dimension '{}' has {} bins", path_, range_dim, bins));
    }
    range_ft_.resize(bins);
    const std::size_t start = 0;
    if (nc_get_vara_double(ncid_, range_id, &start, &bins, range_ft_.data()) != NC_NOERR) {
      throw InputError(fmt::format("{}, variable '{}': cannot read the ranges", path_, range_dim));
    }
    for (double& r : range_ft_) r *= *range_factor;
    wg_.id = wg_id;
    nc_type type = 0;
    nc_inq_vartype(ncid_, wg_id, &type);
    if (auto f = number_attribute(ncid_, wg_id, "scale_factor"); f.size() == 1) wg_.scale = f[0];
    if (auto f = number_attribute(ncid_, wg_id, "add_offset"); f.size() == 1) wg_.offset = f[0];
    const auto fill = number_attribute(ncid_, wg_id, "_FillValue");
    wg_.absent.push_back(fill.size() == 1 ? fill[0] : default_fill(type));
    for (double m : number_attribute(ncid_, wg_id, "missing_value")) wg_.absent.push_back(m);
    if (auto r = number_attribute(ncid_, wg_id, "valid_range"); r.size() == 2) {
      wg_.valid_min = r[0];
      wg_.valid_max = r[1];
    }
    if (auto m = number_attribute(ncid_, wg_id, "valid_min"); m.size() == 1) wg_.valid_min = m[0];
    if (auto m = number_attribute(ncid_, wg_id, "valid_max"); m.size() == 1) wg_.valid_max = m[0];
    times_s_ = read_times_s(ncid_, path_, time, classic_bytes);
  }

  std::string path_;
  int ncid_ = -1;
  std::string time_variable_;
  std::vector<double> times_s_, range_ft_;
  NetcdfRecordReader::Variable wg_;
  double wg_factor_ = 1;
  std::size_t step_ = 0;
};

}  // namespace

std::unique_ptr<ScanReader> netcdf_scan_reader(const std::string& path) {
  return std::make_unique<NetcdfScanReader>(path);
}

}  // namespace gustload
