// Certification gust loads (include/gustload/analysis/gust_loads.hpp): the CS-25.341 tables, the
// condition both commands start from, and the anchors. The discrete gust is in tuned_gust.cpp, the
// continuous turbulence in turbulence_loads.cpp.
#include "gustload/analysis/gust_loads.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <initializer_list>

#include "analysis/gust_loads_internal.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/model/atmosphere.hpp"

namespace gustload {
namespace {

// Piecewise-linear table in altitude [ft].
double linear_in_altitude(double altitude_ft, std::initializer_list<std::array<double, 2>> table) {
  const auto* prev = table.begin();
  for (const auto* p = table.begin() + 1; p != table.end(); ++p) {
    if (altitude_ft <= (*p)[0]) {
      const double f = (altitude_ft - (*prev)[0]) / ((*p)[0] - (*prev)[0]);
      return (*prev)[1] + f * ((*p)[1] - (*prev)[1]);
    }
    prev = p;
  }
  return (*prev)[1];
}

void check_certification_altitude(double altitude_ft) {
  if (!(altitude_ft >= 0 && altitude_ft <= 60000)) {
    throw InputError(fmt::format(
        "altitude {} ft is outside the 0-60,000 ft of the CS-25.341 gust velocity tables",
        altitude_ft));
  }
}

}  // namespace

DesignSpeed parse_design_speed(const std::string& text) {
  if (text == "vc" || text == "VC" || text == "Vc") return DesignSpeed::vc;
  if (text == "vd" || text == "VD" || text == "Vd") return DesignSpeed::vd;
  throw InputError(fmt::format("design speed '{}': expected vc or vd", text));
}

const char* design_speed_name(DesignSpeed speed) { return speed == DesignSpeed::vc ? "vc" : "vd"; }

double reference_gust_velocity_eas_ftps(double altitude_ft, DesignSpeed speed) {
  check_certification_altitude(altitude_ft);
  const double v = linear_in_altitude(altitude_ft, {{0, 56.0}, {15000, 44.0}, {60000, 20.86}});
  return speed == DesignSpeed::vd ? 0.5 * v : v;
}

double reference_turbulence_intensity_tas_ftps(double altitude_ft, DesignSpeed speed) {
  check_certification_altitude(altitude_ft);
  const double v = linear_in_altitude(altitude_ft, {{0, 90.0}, {24000, 79.0}, {60000, 79.0}});
  return speed == DesignSpeed::vd ? 0.5 * v : v;
}
double flight_profile_alleviation_factor(const CertificationData& data, double altitude_ft) {
  const double fg0 = data.fg_sea_level();
  if (altitude_ft >= data.max_operating_altitude_ft) return 1.0;
  if (altitude_ft <= 0) return fg0;
  return fg0 + (1.0 - fg0) * altitude_ft / data.max_operating_altitude_ft;
}

CertificationCondition certification_condition(const Aircraft& aircraft,
                                               const std::string& condition, DesignSpeed speed,
                                               std::optional<double> fg) {
  const FlightCondition& c = aircraft.condition(condition);
  CertificationCondition out;
  out.point = resolve(aircraft, c);
  check_stability(out.point);
  if (!c.altitude_ft) {
    throw InputError(fmt::format(
        "aircraft '{}', condition '{}': the CS-25.341 gust velocities are tabulated by altitude, "
        "and the condition gives only a density; give its altitude",
        aircraft.name, c.name));
  }
  out.altitude_ft = *c.altitude_ft;
  check_certification_altitude(out.altitude_ft);
  out.density_ratio = out.point.density_slugft3 / standard_density_slugft3(0.0);
  out.speed = speed;
  if (fg) {
    out.fg = check_quantity(Quantity::alleviation_factor, *fg);
    out.fg_source = "given";
  } else if (aircraft.certification) {
    const CertificationData& d = *aircraft.certification;
    out.fg = flight_profile_alleviation_factor(d, out.altitude_ft);
    out.fg_source = fmt::format(
        "aircraft file (MTOW {} lbf, MLW {} lbf, MZFW {} lbf, Z_mo {} ft; F_g at sea level {:.6g})",
        d.max_takeoff_weight_lbf, d.max_landing_weight_lbf, d.max_zero_fuel_weight_lbf,
        d.max_operating_altitude_ft, d.fg_sea_level());
  } else {
    // The same words for the built-in aircraft and a file (which is not named here).
    out.fg_source = "not given, and the aircraft has no [certification] data";
  }
  return out;
}

void refuse_gravity(const ModelSpec& spec, const char* what) {
  if (spec.include_gravity) {
    throw InputError(fmt::format(
        "{}: the gravity term adds a near-neutral (often unstable) pole to {}, for which neither "
        "the peak of the free response nor the rms in turbulence exists; use the theta0 = 0 model",
        what, spec.label()));
  }
}

double pratt_walker_factor(double mu) { return 0.88 * mu / (5.3 + mu); }

double pratt_walker_dn(const FlightPoint& point, double gust_tas_ftps) {
  const double a = point.derivatives.CL_alpha;
  const double wing_loading = point.weight_lbf / point.wing_area_ft2;
  const double mu =
      2 * wing_loading /
      (point.density_slugft3 * point.mean_aerodynamic_chord_ft * a * point.gravity_ftps2);
  return pratt_walker_factor(mu) * point.density_slugft3 * point.true_airspeed_ftps * a *
         gust_tas_ftps / (2 * wing_loading);
}

}  // namespace gustload
