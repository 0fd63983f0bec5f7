// Radar turbulence fields from NetCDF and CSV, hazard maps to CF NetCDF
// (include/gustload/analysis/hazard_map_file.hpp).
#include "gustload/analysis/hazard_map_file.hpp"

#include <fmt/format.h>
#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/csv.hpp"
#include "gustload/io/netcdf_record.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/io/record_units.hpp"
#include "gustload/version.hpp"
#include "io/netcdf_classic_header.hpp"
#include "io/netcdf_common.hpp"

namespace gustload {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Largest grid read: 8 bytes a cell and per kept zone in the result.
constexpr std::size_t kMaxFieldCells = std::size_t{1} << 25;
constexpr const char* kGUnits = "9.80665 m s-2";  // one standard gravity: g (not UDUNITS' gram)

using detail::NetcdfLock;
using detail::number_attribute;
using detail::text_attribute;

std::optional<ScanAxisRole> role_of(std::string_view name) {
  const std::string n = ascii_lower(trim(name));
  if (n == "range") return ScanAxisRole::range;
  if (n == "azimuth" || n == "az") return ScanAxisRole::azimuth;
  if (n == "elevation" || n == "el") return ScanAxisRole::elevation;
  if (n == "time") return ScanAxisRole::time;
  return std::nullopt;
}

// The factor of `units` to the axis's library unit (ft, deg, s), or none.
std::optional<double> axis_factor(ScanAxisRole role, const std::string& units) {
  switch (role) {
    case ScanAxisRole::range:
      return unit_factor(UnitKind::length, units);
    case ScanAxisRole::azimuth:
    case ScanAxisRole::elevation:
      if (auto f = unit_factor(UnitKind::angle, units)) return *f / units::kRadiansPerDegree;
      return std::nullopt;
    case ScanAxisRole::time:
      return detail::time_factor(units);
  }
  return std::nullopt;
}

std::string_view axis_examples(ScanAxisRole role) {
  switch (role) {
    case ScanAxisRole::range:
      return "m, km or ft";
    case ScanAxisRole::azimuth:
    case ScanAxisRole::elevation:
      return "degree or rad";
    case ScanAxisRole::time:
      return "s or 'seconds since DATE'";
  }
  return "";
}

// ---- NetCDF input ----

class NcFile {
 public:
  explicit NcFile(const std::string& path) {
    const int status = nc_open(path.c_str(), NC_NOWRITE, &id);
    if (status != NC_NOERR) {
      throw InputError(fmt::format("{}: cannot open as NetCDF: {}", path, nc_strerror(status)));
    }
  }
  ~NcFile() { nc_close(id); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  int id = -1;
};

// The values of variable v (n of them), unpacked, NaN where absent. Callers hold the lock.
std::vector<double> read_values(int ncid, int v, std::size_t n, const std::string& where) {
  std::vector<double> x(n);
  if (n > 0) {
    const int status = nc_get_var_double(ncid, v, x.data());
    if (status != NC_NOERR) {
      throw InputError(fmt::format("{}: cannot read: {}", where, nc_strerror(status)));
    }
  }
  nc_type type = 0;
  nc_inq_vartype(ncid, v, &type);
  std::vector<double> absent;
  const auto fill = number_attribute(ncid, v, "_FillValue");
  absent.push_back(fill.size() == 1 ? fill[0] : detail::default_fill(type));
  for (double m : number_attribute(ncid, v, "missing_value")) absent.push_back(m);
  double scale = 1, offset = 0;
  if (auto f = number_attribute(ncid, v, "scale_factor"); f.size() == 1) scale = f[0];
  if (auto f = number_attribute(ncid, v, "add_offset"); f.size() == 1) offset = f[0];
  for (double& value : x) {
    const bool missing =
        std::isnan(value) || std::find(absent.begin(), absent.end(), value) != absent.end();
    value = missing ? kNaN : value * scale + offset;
  }
  return x;
}

TurbulenceField read_netcdf_field(const std::string& path, const std::string& variable) {
  const std::optional<std::uint64_t> classic_bytes = check_classic_header(path);
  const NetcdfLock lock;
  const NcFile file(path);
  const int ncid = file.id;
  TurbulenceField f;
  f.source = path;
  f.variable = variable;
  const std::string where = fmt::format("{}, variable '{}'", path, variable);
  int v = -1;
  if (nc_inq_varid(ncid, variable.c_str(), &v) != NC_NOERR) {
    int nvars = 0;
    nc_inq_nvars(ncid, &nvars);
    std::string names;
    for (int i = 0; i < nvars; ++i) names += (i ? ", " : "") + detail::variable_name(ncid, i);
    throw InputError(fmt::format("{}: no variable '{}' (variables: {})", path, variable,
                                 names.empty() ? "none" : names));
  }
  int ndims = 0;
  nc_type type = 0;
  nc_inq_varndims(ncid, v, &ndims);
  nc_inq_vartype(ncid, v, &type);
  if (!detail::numeric(type)) throw InputError(where + ": not a numeric variable");
  if (ndims < 2 || ndims > 4) {
    throw InputError(fmt::format(
        "{}: {} dimension(s); sigma_w has 2 to 4: range and azimuth, optionally elevation and "
        "time",
        where, ndims));
  }
  const std::optional<std::string> units = text_attribute(ncid, v, "units");
  if (!units || units->empty()) {
    throw InputError(where + ": no units attribute (give sigma_w's units: m/s or ft/s)");
  }
  const std::optional<double> speed = unit_factor(UnitKind::speed, *units);
  if (!speed) {
    throw InputError(fmt::format("{}: units '{}' are not a speed (accepted: {})", where, *units,
                                 accepted_units(UnitKind::speed)));
  }
  f.units = *units;
  int dims[4] = {};
  nc_inq_vardimid(ncid, v, dims);
  std::size_t cells = 1;
  for (int k = 0; k < ndims; ++k) {
    char dim_name[NC_MAX_NAME + 1] = {};
    std::size_t length = 0;
    nc_inq_dim(ncid, dims[k], dim_name, &length);
    const std::string name = dim_name;
    const std::optional<ScanAxisRole> role = role_of(name);
    if (!role) {
      throw InputError(fmt::format(
          "{}: dimension '{}' is not range, azimuth (az), elevation (el) or time: name the "
          "dimensions for what they are",
          where, name));
    }
    ScanAxis axis;
    axis.role = *role;
    axis.name = name;
    int cv = -1;
    int cv_dims = 0, cv_dim = -1;
    if (nc_inq_varid(ncid, dim_name, &cv) == NC_NOERR) {
      nc_inq_varndims(ncid, cv, &cv_dims);
      if (cv_dims == 1) nc_inq_vardimid(ncid, cv, &cv_dim);
    }
    const std::string cwhere = fmt::format("{}, variable '{}'", path, name);
    if (cv < 0 || cv_dims != 1 || cv_dim != dims[k]) {
      throw InputError(fmt::format(
          "{}: dimension '{}' has no coordinate variable (a variable '{}'({}) with units)", where,
          name, name, name));
    }
    const std::optional<std::string> cu = text_attribute(ncid, cv, "units");
    if (!cu || cu->empty()) {
      throw InputError(fmt::format("{}: no units attribute (give the {} in {})", cwhere,
                                   scan_axis_role_name(*role), axis_examples(*role)));
    }
    const std::optional<double> factor = axis_factor(*role, *cu);
    if (!factor) {
      throw InputError(fmt::format("{}: units '{}' are not a {} unit (accepted: {})", cwhere, *cu,
                                   scan_axis_role_name(*role), axis_examples(*role)));
    }
    axis.units = *cu;
    axis.to_library = *factor;
    axis.standard_name = text_attribute(ncid, cv, "standard_name").value_or("");
    if (classic_bytes && length > *classic_bytes) {
      throw InputError(fmt::format("{}: {} values declared in a file of {} bytes", cwhere, length,
                                   *classic_bytes));
    }
    axis.values = read_values(ncid, cv, length, cwhere);
    cells *= std::max<std::size_t>(length, 1);
    if (cells > kMaxFieldCells) {
      throw InputError(
          fmt::format("{}: more than {} cells; split the scan", where, kMaxFieldCells));
    }
    f.axes.push_back(std::move(axis));
  }
  if (classic_bytes && cells > *classic_bytes) {
    throw InputError(
        fmt::format("{}: {} cells declared in a file of {} bytes", where, cells, *classic_bytes));
  }
  f.sigma_w_ftps = read_values(ncid, v, f.cells(), where);
  for (double& s : f.sigma_w_ftps) s *= *speed;
  return f;
}

// ---- CSV input ----

TurbulenceField read_csv_field(const std::string& path, const std::string& variable) {
  CsvReader csv(path);
  TurbulenceField f;
  f.source = path;
  f.variable = variable;
  // Columns in the axes' order (time, elevation, range, azimuth), then sigma_w.
  std::vector<std::size_t> columns;
  for (ScanAxisRole role :
       {ScanAxisRole::time, ScanAxisRole::elevation, ScanAxisRole::range, ScanAxisRole::azimuth}) {
    std::optional<std::size_t> c = csv.find_column(scan_axis_role_name(role));
    if (!c && role == ScanAxisRole::azimuth) c = csv.find_column("az");
    if (!c && role == ScanAxisRole::elevation) c = csv.find_column("el");
    if (!c) {
      if (role == ScanAxisRole::range || role == ScanAxisRole::azimuth) {
        csv.require_column(scan_axis_role_name(role));  // the error listing the columns
      }
      continue;
    }
    const RecordColumn& col = csv.columns()[*c];
    if (col.unit.empty()) {
      csv.fail_header(*c, fmt::format("no unit: write '{} [{}]' with the unit in brackets",
                                      col.name, axis_examples(role)));
    }
    const std::optional<double> factor = axis_factor(role, col.unit);
    if (!factor) {
      csv.fail_header(*c, fmt::format("'{}' is not a {} unit (accepted: {})", col.unit,
                                      scan_axis_role_name(role), axis_examples(role)));
    }
    ScanAxis axis;
    axis.role = role;
    axis.name = col.name;
    axis.units = col.unit;
    axis.to_library = *factor;
    f.axes.push_back(std::move(axis));
    columns.push_back(*c);
  }
  const std::size_t value_column = csv.require_column(variable);
  const RecordColumn& vcol = csv.columns()[value_column];
  if (vcol.unit.empty()) {
    csv.fail_header(value_column,
                    fmt::format("no unit: write '{} [m/s]' or '{} [ft/s]'", vcol.name, vcol.name));
  }
  const std::optional<double> speed = unit_factor(UnitKind::speed, vcol.unit);
  if (!speed) {
    csv.fail_header(value_column, fmt::format("'{}' is not a speed (accepted: {})", vcol.unit,
                                              accepted_units(UnitKind::speed)));
  }
  f.units = vcol.unit;
  columns.push_back(value_column);
  const std::size_t na = f.axes.size();
  csv.select(columns, /*allow_missing=*/true);
  struct Row {
    std::vector<double> key;
    double value;
    std::size_t line;
  };
  std::vector<Row> rows;
  std::vector<double> values(columns.size());
  while (csv.next(values)) {
    for (std::size_t k = 0; k < na; ++k) {
      if (std::isnan(values[k])) csv.fail(columns[k], "empty: every cell needs its coordinates");
    }
    if (rows.size() >= kMaxFieldCells) {
      csv.fail_row(fmt::format("more than {} cells; split the scan", kMaxFieldCells));
    }
    rows.push_back({std::vector<double>(values.begin(), values.begin() + static_cast<long>(na)),
                    values[na], csv.line_number()});
  }
  if (rows.empty()) throw InputError(fmt::format("{}: no cells (no data rows)", path));
  std::size_t cells = 1;
  for (std::size_t k = 0; k < na; ++k) {
    std::vector<double>& axis = f.axes[k].values;
    for (const Row& r : rows) axis.push_back(r.key[k]);
    std::sort(axis.begin(), axis.end());
    axis.erase(std::unique(axis.begin(), axis.end()), axis.end());
    cells *= axis.size();
    if (cells > kMaxFieldCells) {
      throw InputError(
          fmt::format("{}: a grid of more than {} cells; split the scan", path, kMaxFieldCells));
    }
  }
  f.sigma_w_ftps.assign(cells, kNaN);
  std::vector<std::size_t> line_of(cells, 0);
  for (const Row& r : rows) {
    std::size_t cell = 0;
    for (std::size_t k = 0; k < na; ++k) {
      const std::vector<double>& axis = f.axes[k].values;
      const auto at = std::lower_bound(axis.begin(), axis.end(), r.key[k]);
      cell = cell * axis.size() + static_cast<std::size_t>(at - axis.begin());
    }
    if (line_of[cell] != 0) {
      throw InputError(fmt::format("{}, line {}: the cell of line {} again (each cell once)", path,
                                   r.line, line_of[cell]));
    }
    line_of[cell] = r.line;
    f.sigma_w_ftps[cell] = r.value * *speed;
  }
  return f;
}

// ---- NetCDF output ----

void check(int status, const std::string& what) {
  if (status != NC_NOERR) {
    throw InputError(fmt::format("writing the hazard map: {}: {}", what, nc_strerror(status)));
  }
}

void put_text(int ncid, int varid, const char* name, const std::string& value) {
  check(nc_put_att_text(ncid, varid, name, value.size(), value.c_str()), name);
}

void put_double(int ncid, int varid, const char* name, double value) {
  check(nc_put_att_double(ncid, varid, name, NC_DOUBLE, 1, &value), name);
}

std::string a_bar_table(const HazardMapResult& r) {
  std::string out;
  for (const TurbulenceLoadsRow& row : r.factors.rows) {
    out += fmt::format("{}{} at {} ft: {} g/(ft/s)", out.empty() ? "" : "; ", row.spec.label(),
                       row.station_ft, row.a_bar_g_per_ftps);
  }
  return out;
}

}  // namespace

TurbulenceField read_turbulence_field(const std::string& path, const std::string& variable) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(fmt::format("{}: is a directory, not a turbulence field file", path));
  }
  TurbulenceField f =
      is_netcdf_file(path) ? read_netcdf_field(path, variable) : read_csv_field(path, variable);
  f.check();
  return f;
}

std::string hazard_map_netcdf_bytes(const TurbulenceField& field, const HazardMapResult& r,
                                    const std::string& history) {
  GUSTLOAD_ASSERT(r.cells == field.cells(), "hazard map of another field");
  const NetcdfLock lock;
  int ncid = -1;
  check(nc_create_mem("hazard_map.nc", NC_64BIT_OFFSET, 1 << 16, &ncid), "create");
  // Closed (and its memory freed) on every path.
  struct Closer {
    int id;
    bool open = true;
    ~Closer() {
      if (!open) return;
      NC_memio memio{};
      if (nc_close_memio(id, &memio) == NC_NOERR) std::free(memio.memory);
    }
  } closer{ncid};
  const TurbulenceLoadsResult& loads = r.factors;
  // Dimensions and coordinates as the input.
  std::vector<int> grid_dims, coord_ids;
  for (const ScanAxis& a : field.axes) {
    int dim = -1, var = -1;
    check(nc_def_dim(ncid, a.name.c_str(), a.values.size(), &dim), a.name);
    check(nc_def_var(ncid, a.name.c_str(), NC_DOUBLE, 1, &dim, &var), a.name);
    put_text(ncid, var, "units", a.units);
    put_text(ncid, var, "long_name", fmt::format("radar {}", scan_axis_role_name(a.role)));
    // CF has a standard name for time only among the scan's coordinates.
    if (!a.standard_name.empty() || a.role == ScanAxisRole::time) {
      put_text(ncid, var, "standard_name", a.standard_name.empty() ? "time" : a.standard_name);
    }
    if (a.role == ScanAxisRole::time) put_text(ncid, var, "axis", "T");
    grid_dims.push_back(dim);
    coord_ids.push_back(var);
  }
  std::size_t label_length = 1;
  for (std::size_t z : r.zones) {
    label_length = std::max(label_length, loads.rows[z].spec.label().size());
  }
  int zone_dim = -1, label_dim = -1;
  check(nc_def_dim(ncid, "zone", r.zones.size(), &zone_dim), "zone");
  check(nc_def_dim(ncid, "zone_label_length", label_length, &label_dim), "zone_label_length");
  int zone_model = -1, zone_station = -1, zone_a_bar = -1;
  const int label_dims[2] = {zone_dim, label_dim};
  check(nc_def_var(ncid, "zone_model", NC_CHAR, 2, label_dims, &zone_model), "zone_model");
  put_text(ncid, zone_model, "long_name", "model of the zone (gustload's label)");
  check(nc_def_var(ncid, "zone_station_ft", NC_DOUBLE, 1, &zone_dim, &zone_station), "station");
  put_text(ncid, zone_station, "units", "ft");
  put_text(ncid, zone_station, "long_name", "fuselage station from the c.g., positive forward");
  check(nc_def_var(ncid, "zone_a_bar", NC_DOUBLE, 1, &zone_dim, &zone_a_bar), "zone_a_bar");
  // g per ft/s = (9.80665 m s-2) / (0.3048 m s-1), in UDUNITS terms a rate.
  put_text(ncid, zone_a_bar, "units",
           fmt::format("{} s-1", units::kStandardGravity_mps2 / units::kMetersPerFoot));
  put_text(ncid, zone_a_bar, "long_name",
           "A-bar: rms load per unit rms vertical gust velocity (CS-25.341(b)), g per ft/s TAS");
  const auto data_var = [&](const char* name, nc_type type, const std::vector<int>& dims) {
    int id = -1;
    check(nc_def_var(ncid, name, type, static_cast<int>(dims.size()), dims.data(), &id), name);
    return id;
  };
  const int sigma_w = data_var("sigma_w", NC_DOUBLE, grid_dims);
  put_text(ncid, sigma_w, "units", "ft s-1");
  put_text(ncid, sigma_w, "long_name", "rms vertical gust velocity sigma_w (true airspeed)");
  put_double(ncid, sigma_w, "_FillValue", NC_FILL_DOUBLE);
  std::vector<int> zone_grid{zone_dim};
  zone_grid.insert(zone_grid.end(), grid_dims.begin(), grid_dims.end());
  const int sigma_dn = data_var("sigma_dn", NC_DOUBLE, zone_grid);
  put_text(ncid, sigma_dn, "units", kGUnits);
  put_text(ncid, sigma_dn, "long_name",
           "rms normal load increment at the zone, in g: A-bar(zone) sigma_w");
  put_double(ncid, sigma_dn, "_FillValue", NC_FILL_DOUBLE);
  const int worst = data_var("worst_sigma_dn", NC_DOUBLE, grid_dims);
  put_text(ncid, worst, "units", kGUnits);
  put_text(ncid, worst, "long_name", "rms normal load increment at the worst zone, in g");
  put_double(ncid, worst, "_FillValue", NC_FILL_DOUBLE);
  int klass = -1;
  if (!r.class_names.empty()) {
    klass = data_var("hazard_class", NC_BYTE, grid_dims);
    const signed char fill = kMissingClass;
    check(nc_put_att_schar(ncid, klass, "_FillValue", NC_BYTE, 1, &fill), "_FillValue");
    std::vector<signed char> flags;
    std::string meanings;
    for (std::size_t k = 0; k < r.class_names.size(); ++k) {
      flags.push_back(static_cast<signed char>(k));
      meanings += (k ? " " : "") + r.class_names[k];
    }
    check(nc_put_att_schar(ncid, klass, "flag_values", NC_BYTE, flags.size(), flags.data()),
          "flag_values");
    put_text(ncid, klass, "flag_meanings", meanings);
    std::string thresholds;
    for (std::size_t k = 0; k < r.class_thresholds_g.size(); ++k) {
      thresholds +=
          fmt::format("{}{}={}", k ? "," : "", r.class_names[k + 1], r.class_thresholds_g[k]);
    }
    put_text(ncid, klass, "long_name", "severity class of worst_sigma_dn");
    put_text(ncid, klass, "gustload_thresholds_g", thresholds);
  }
  const TurbulenceLoadsRow& w = loads.rows[r.worst_row];
  put_text(ncid, NC_GLOBAL, "Conventions", "CF-1.8");
  put_text(ncid, NC_GLOBAL, "title",
           "gustload hazard map: rms cabin loads from a turbulence field");
  put_text(ncid, NC_GLOBAL, "history", fmt::format("gustload {}: {}", kVersion, history));
  put_text(ncid, NC_GLOBAL, "source",
           fmt::format("gustload {} (Buck & Newman 2006 models, CS-25.341(b) A-bar) from {}",
                       kVersion, field.source.empty() ? "a field in memory" : field.source));
  put_text(ncid, NC_GLOBAL, "gustload_aircraft", loads.condition.point.aircraft_name);
  put_text(ncid, NC_GLOBAL, "gustload_condition", loads.condition.point.condition_name);
  put_double(ncid, NC_GLOBAL, "gustload_true_airspeed_ftps",
             loads.condition.point.true_airspeed_ftps);
  put_double(ncid, NC_GLOBAL, "gustload_scale_ft", loads.scale_ft);
  if (loads.max_frequency_hz) {
    put_double(ncid, NC_GLOBAL, "gustload_cutoff_hz", *loads.max_frequency_hz);
  }
  put_text(ncid, NC_GLOBAL, "gustload_a_bar", a_bar_table(r));
  put_text(ncid, NC_GLOBAL, "gustload_worst_zone",
           fmt::format("{} at {} ft", w.spec.label(), w.station_ft));
  put_double(ncid, NC_GLOBAL, "gustload_worst_a_bar", w.a_bar_g_per_ftps);
  const int missing = static_cast<int>(r.missing_cells);  // at most kMaxFieldCells
  check(nc_put_att_int(ncid, NC_GLOBAL, "gustload_missing_cells", NC_INT, 1, &missing),
        "gustload_missing_cells");
  check(nc_enddef(ncid), "enddef");
  for (std::size_t k = 0; k < field.axes.size(); ++k) {
    check(nc_put_var_double(ncid, coord_ids[k], field.axes[k].values.data()), field.axes[k].name);
  }
  std::string labels(r.zones.size() * label_length, '\0');
  std::vector<double> stations, a_bars;
  for (std::size_t z = 0; z < r.zones.size(); ++z) {
    const std::string label = loads.rows[r.zones[z]].spec.label();
    std::copy(label.begin(), label.end(), labels.begin() + static_cast<long>(z * label_length));
    stations.push_back(loads.rows[r.zones[z]].station_ft);
    a_bars.push_back(loads.rows[r.zones[z]].a_bar_g_per_ftps);
  }
  check(nc_put_var_text(ncid, zone_model, labels.data()), "zone_model");
  check(nc_put_var_double(ncid, zone_station, stations.data()), "zone_station_ft");
  check(nc_put_var_double(ncid, zone_a_bar, a_bars.data()), "zone_a_bar");
  // Missing cells as the fill value (CF), never as numbers.
  const auto filled = [](const std::vector<double>& x) {
    std::vector<double> out(x);
    for (double& v : out) {
      if (std::isnan(v)) v = NC_FILL_DOUBLE;
    }
    return out;
  };
  check(nc_put_var_double(ncid, sigma_w, filled(field.sigma_w_ftps).data()), "sigma_w");
  check(nc_put_var_double(ncid, sigma_dn, filled(r.sigma_dn_g).data()), "sigma_dn");
  check(nc_put_var_double(ncid, worst, filled(r.worst_sigma_dn_g).data()), "worst_sigma_dn");
  if (klass >= 0) {
    std::vector<signed char> c(r.class_index.begin(), r.class_index.end());
    check(nc_put_var_schar(ncid, klass, c.data()), "hazard_class");
  }
  NC_memio memio{};
  closer.open = false;
  check(nc_close_memio(ncid, &memio), "close");
  const std::unique_ptr<void, decltype(&std::free)> owned(memio.memory, &std::free);
  return std::string(static_cast<const char*>(memio.memory), memio.size);
}

void write_hazard_map_netcdf(const std::string& path, const TurbulenceField& field,
                             const HazardMapResult& result, const std::string& history,
                             const std::vector<std::string>& inputs) {
  check_output_path(path, inputs);
  write_file_atomically(path, hazard_map_netcdf_bytes(field, result, history), inputs);
}

}  // namespace gustload
