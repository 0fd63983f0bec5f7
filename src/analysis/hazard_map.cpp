// Hazard maps from radar turbulence fields (include/gustload/analysis/hazard_map.hpp).
#include "gustload/analysis/hazard_map.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"

namespace gustload {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Quantity axis_quantity(ScanAxisRole role) {
  switch (role) {
    case ScanAxisRole::range:
      return Quantity::radar_range;
    case ScanAxisRole::azimuth:
    case ScanAxisRole::elevation:
      return Quantity::scan_angle;
    case ScanAxisRole::time:
      return Quantity::time_stamp;
  }
  GUSTLOAD_ASSERT(false, "scan axis role");
  return Quantity::radar_range;
}

std::string field_name(const TurbulenceField& f) {
  const std::string var = f.variable.empty() ? "sigma_w" : f.variable;
  return f.source.empty() ? fmt::format("turbulence field '{}'", var)
                          : fmt::format("{}, variable '{}'", f.source, var);
}

}  // namespace

const char* scan_axis_role_name(ScanAxisRole role) {
  switch (role) {
    case ScanAxisRole::range:
      return "range";
    case ScanAxisRole::azimuth:
      return "azimuth";
    case ScanAxisRole::elevation:
      return "elevation";
    case ScanAxisRole::time:
      return "time";
  }
  return "?";
}

std::size_t TurbulenceField::cells() const {
  std::size_t n = axes.empty() ? 0 : 1;
  for (const ScanAxis& a : axes) n *= a.values.size();
  return n;
}

const ScanAxis* TurbulenceField::axis(ScanAxisRole role) const {
  for (const ScanAxis& a : axes) {
    if (a.role == role) return &a;
  }
  return nullptr;
}

TurbulenceField TurbulenceField::polar(std::vector<double> range_ft,
                                       std::vector<double> azimuth_deg,
                                       std::vector<double> sigma_w_ftps) {
  TurbulenceField f;
  f.variable = "sigma_w";
  f.units = "ft/s";
  f.axes.push_back({ScanAxisRole::range, "range", "ft", std::move(range_ft), 1.0});
  f.axes.push_back({ScanAxisRole::azimuth, "azimuth", "degree", std::move(azimuth_deg), 1.0});
  f.sigma_w_ftps = std::move(sigma_w_ftps);
  f.check();
  return f;
}

void TurbulenceField::check() const {
  const std::string what = field_name(*this);
  for (ScanAxisRole role :
       {ScanAxisRole::range, ScanAxisRole::azimuth, ScanAxisRole::elevation, ScanAxisRole::time}) {
    int count = 0;
    for (const ScanAxis& a : axes) count += a.role == role;
    const bool required = role == ScanAxisRole::range || role == ScanAxisRole::azimuth;
    if (count > 1 || (required && count == 0)) {
      throw InputError(fmt::format("{}: {} {} dimension(s); it needs {} one", what, count,
                                   scan_axis_role_name(role), required ? "exactly" : "at most"));
    }
  }
  for (const ScanAxis& a : axes) {
    if (a.values.empty()) {
      throw InputError(fmt::format("{}: the {} coordinate '{}' is empty", what,
                                   scan_axis_role_name(a.role), a.name));
    }
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      const double v = a.values[i] * a.to_library;
      check_quantity(axis_quantity(a.role), v,
                     fmt::format("{}: coordinate '{}' [{}], index {}: ", what, a.name, a.units, i));
      if (i > 0 && !(v > a.values[i - 1] * a.to_library)) {
        throw InputError(
            fmt::format("{}: coordinate '{}' [{}], index {}: {} does not increase (after {}); the "
                        "coordinates of a grid increase strictly",
                        what, a.name, a.units, i, a.values[i], a.values[i - 1]));
      }
    }
  }
  if (sigma_w_ftps.size() != cells()) {
    throw InputError(
        fmt::format("{}: {} values for a grid of {} cells", what, sigma_w_ftps.size(), cells()));
  }
  for (std::size_t c = 0; c < sigma_w_ftps.size(); ++c) {
    const double s = sigma_w_ftps[c];
    if (std::isnan(s)) continue;  // missing
    if (in_range(Quantity::turbulence_sigma, s)) continue;
    // Named by its coordinates as the file gives them.
    std::string where;
    std::size_t rest = c;
    for (std::size_t k = axes.size(); k-- > 0;) {
      const ScanAxis& a = axes[k];
      where = fmt::format("{} {} {}{}{}", a.name, a.values[rest % a.values.size()], a.units,
                          where.empty() ? "" : ", ", where);
      rest /= a.values.size();
    }
    check_quantity(Quantity::turbulence_sigma, s,
                   fmt::format("{}, cell {} ({}): ", what, c, where));
  }
}

std::vector<double> cell_coordinates(const TurbulenceField& field, std::size_t cell) {
  std::vector<double> out(field.axes.size());
  for (std::size_t k = field.axes.size(); k-- > 0;) {
    const ScanAxis& a = field.axes[k];
    out[k] = a.values[cell % a.values.size()] * a.to_library;
    cell /= a.values.size();
  }
  return out;
}

HazardMapResult hazard_map(const Aircraft& aircraft, const TurbulenceField& field,
                           const HazardMapRequest& request) {
  field.check();
  TurbulenceLoadsRequest t;
  t.condition = request.condition;
  t.models = request.models;
  t.scale_ft = request.scale_ft;
  t.max_frequency_hz = request.max_frequency_hz;
  if (request.cabin) {
    t.stations.clear();
    for (double d : request.cabin->stations()) t.stations.push_back(fmt::format("{}", d));
  } else {
    t.stations = request.stations;
  }
  HazardMapResult out;
  out.factors = turbulence_loads(aircraft, t);  // A-bar once per (model, station)
  const std::vector<TurbulenceLoadsRow>& rows = out.factors.rows;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].a_bar_g_per_ftps > rows[out.worst_row].a_bar_g_per_ftps) out.worst_row = r;
  }
  if (request.cabin) {  // each model's worst station (rows are spec-major)
    const std::size_t per_model = rows.size() / request.models.size();
    for (std::size_t m = 0; m < request.models.size(); ++m) {
      std::size_t best = m * per_model;
      for (std::size_t r = best; r < (m + 1) * per_model; ++r) {
        if (rows[r].a_bar_g_per_ftps > rows[best].a_bar_g_per_ftps) best = r;
      }
      out.zones.push_back(best);
    }
  } else {
    for (std::size_t r = 0; r < rows.size(); ++r) out.zones.push_back(r);
  }
  const std::size_t n = field.cells();
  out.cells = n;
  out.sigma_dn_g.resize(out.zones.size() * n);
  for (std::size_t z = 0; z < out.zones.size(); ++z) {
    const double a_bar = rows[out.zones[z]].a_bar_g_per_ftps;
    for (std::size_t c = 0; c < n; ++c) out.sigma_dn_g[z * n + c] = a_bar * field.sigma_w_ftps[c];
  }
  const double worst = out.worst_a_bar_g_per_ftps();
  out.worst_sigma_dn_g.resize(n);
  if (request.thresholds) {
    if (request.thresholds->classes.size() > 100) {
      throw InputError(fmt::format("hazard map: {} severity classes; at most 100",
                                   request.thresholds->classes.size()));
    }
    out.class_names.push_back("none");
    for (const auto& [name, g] : request.thresholds->classes) {
      out.class_names.push_back(name);
      out.class_thresholds_g.push_back(g);
    }
    out.class_index.assign(n, kMissingClass);
    out.class_counts.assign(out.class_names.size(), 0);
  }
  for (std::size_t c = 0; c < n; ++c) {
    const double s = field.sigma_w_ftps[c];
    if (std::isnan(s)) {
      out.worst_sigma_dn_g[c] = kNaN;
      ++out.missing_cells;
      continue;
    }
    const double dn = worst * s;
    out.worst_sigma_dn_g[c] = dn;
    if (!out.worst_cell || s > field.sigma_w_ftps[*out.worst_cell]) out.worst_cell = c;
    if (request.thresholds) {
      const std::string name = request.thresholds->classify(dn);
      std::int8_t k = 0;
      while (out.class_names[static_cast<std::size_t>(k)] != name) ++k;
      out.class_index[c] = k;
      ++out.class_counts[static_cast<std::size_t>(k)];
    }
  }
  return out;
}

}  // namespace gustload
