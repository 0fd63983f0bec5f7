#include "gustload/model/aircraft.hpp"

#include <fmt/format.h>

#include <cmath>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/suggest.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/model/atmosphere.hpp"

namespace gustload {

double CertificationData::fg_sea_level() const {
  const double r1 = max_landing_weight_lbf / max_takeoff_weight_lbf;
  const double r2 = max_zero_fuel_weight_lbf / max_takeoff_weight_lbf;
  const double fgm = std::sqrt(r2 * std::tan(units::kPi * r1 / 4.0));
  const double fgz = 1.0 - max_operating_altitude_ft / 250000.0;
  return 0.5 * (fgz + fgm);
}

const FlightCondition& Aircraft::condition(std::string_view wanted) const {
  if (wanted.empty() && !conditions.empty()) return conditions.front();
  for (const auto& c : conditions) {
    if (c.name == wanted) return c;
  }
  std::string known;
  std::vector<std::string> names;
  for (const auto& c : conditions) {
    known += (known.empty() ? "" : ", ") + c.name;
    names.push_back(c.name);
  }
  throw InputError(fmt::format("unknown flight condition '{}' for aircraft '{}'{} (known: {})",
                               wanted, name, did_you_mean(wanted, names),
                               known.empty() ? "none" : known));
}

bool station_name_reads_as_distance(std::string_view name) {
  return parse_finite_double(name).has_value();
}

namespace {

void refuse_numeric_station_names(const Aircraft& a) {
  for (const Station& s : a.stations) {
    if (station_name_reads_as_distance(s.name)) {
      throw InputError(
          fmt::format("{}: station '{}' (d = {} ft): a station name must not be a number, "
                      "which means a distance d in ft wherever a station is given: rename it",
                      a.description(), s.name, s.d_ft));
    }
  }
}

}  // namespace

double Aircraft::station_ft(std::string_view text) const {
  refuse_numeric_station_names(*this);
  if (text == "cg") return 0.0;
  for (const auto& s : stations) {
    if (s.name == text) return s.d_ft;
  }
  if (const auto value = parse_finite_double(text)) {
    return check_quantity(Quantity::station, *value, fmt::format("station '{}': ", text));
  }
  std::string known = "cg";
  std::vector<std::string> names{"cg"};
  for (const auto& s : stations) {
    if (s.name != "cg") {
      known += ", " + s.name;
      names.push_back(s.name);
    }
  }
  throw InputError(
      fmt::format("unknown station '{}' for aircraft '{}'{}: give a name ({}) or a distance d in "
                  "ft from the c.g., positive forward",
                  text, name, did_you_mean(text, names), known));
}

std::string Aircraft::station_name(double d_ft) const {
  refuse_numeric_station_names(*this);
  for (const auto& s : stations) {
    if (std::abs(s.d_ft - d_ft) <= 1e-9) return s.name;
  }
  return d_ft == 0.0 ? "cg" : "";
}

namespace {

// A field of a resolved condition, checked against its quantity's range; the message names the
// aircraft, its source, the condition and the field.
struct FieldCheck {
  const Aircraft& a;
  const FlightCondition& c;
  double operator()(Quantity q, double value, std::string_view field) const {
    return check_quantity(q, value,
                          fmt::format("{}, condition '{}', {}: ", a.description(), c.name, field));
  }
};

}  // namespace

FlightPoint resolve(const Aircraft& a, const FlightCondition& c) {
  const FieldCheck check{a, c};
  FlightPoint p{};
  p.aircraft_name = a.name;
  p.condition_name = c.name;
  p.gravity_ftps2 = units::kStandardGravity_ftps2;
  p.wing_area_ft2 = check(Quantity::wing_area, a.wing_area_ft2, "wing_area");
  p.mean_aerodynamic_chord_ft =
      check(Quantity::chord, a.mean_aerodynamic_chord_ft, "mean_aerodynamic_chord");
  p.weight_lbf = check(Quantity::weight, c.weight_lbf, "weight");
  p.mass_slug = p.weight_lbf / p.gravity_ftps2;
  p.true_airspeed_ftps = check(Quantity::true_airspeed, c.true_airspeed_ftps, "true_airspeed");
  p.pitch_angle_rad = check(Quantity::attitude_angle, c.pitch_angle_rad, "pitch_angle");
  if (c.density_slugft3) {
    p.density_slugft3 = check(Quantity::density, *c.density_slugft3, "density");
  } else if (c.altitude_ft) {
    p.density_slugft3 =
        standard_density_slugft3(check(Quantity::altitude, *c.altitude_ft, "altitude"));
  } else {
    throw InputError(
        fmt::format("{}, condition '{}': give either altitude (ft) or density (slug/ft^3)",
                    a.description(), c.name));
  }
  const std::optional<double> inertia =
      c.pitch_inertia_slugft2 ? c.pitch_inertia_slugft2 : a.pitch_inertia_slugft2;
  if (inertia) {
    p.pitch_inertia_slugft2 = check(Quantity::pitch_inertia, *inertia, "pitch_inertia");
    p.radius_of_gyration_ft = std::sqrt(p.pitch_inertia_slugft2 / p.mass_slug);
  } else if (a.radius_of_gyration_ft) {
    p.radius_of_gyration_ft =
        check(Quantity::radius_of_gyration, *a.radius_of_gyration_ft, "radius_of_gyration");
    p.pitch_inertia_slugft2 = p.mass_slug * p.radius_of_gyration_ft * p.radius_of_gyration_ft;
  } else {
    throw InputError(fmt::format(
        "{}: give either pitch_inertia (slug ft^2) or radius_of_gyration (ft)", a.description()));
  }
  const auto& d = c.derivatives;
  p.derivatives = d;
  check(Quantity::lift_curve_slope, d.CL_alpha, "CLa");
  check(Quantity::derivative, d.CL_alphadot, "CLad");
  check(Quantity::derivative, d.CL_q, "CLq");
  check(Quantity::derivative, d.CM_alpha, "CMa");
  check(Quantity::derivative, d.CM_alphadot, "CMad");
  check(Quantity::derivative, d.CM_q, "CMq");
  return p;
}

FlightPoint resolve(const Aircraft& aircraft, std::string_view condition_name) {
  return resolve(aircraft, aircraft.condition(condition_name));
}

namespace {
constexpr std::string_view kBuiltInSource = "built-in (Buck & Newman 2006, Tables 1 and 3)";
}  // namespace

bool Aircraft::built_in() const { return source == kBuiltInSource; }

std::string Aircraft::description() const {
  return built_in() ? fmt::format("the built-in {} (Buck & Newman 2006, Tables 1 and 3)", name)
                    : fmt::format("aircraft '{}' (file '{}')", name, source);
}

const Aircraft& boeing_757_200() {
  static const Aircraft aircraft = [] {
    Aircraft a;
    a.name = "B757-200";
    a.source = std::string(kBuiltInSource);
    a.wing_area_ft2 = 1951.0;
    a.mean_aerodynamic_chord_ft = 16.0 + 7.7 / 12.0;  // 16 ft 7.7 in
    a.pitch_inertia_slugft2 = 4.661e6;
    a.stations = {{"fwd", 65.21}, {"cg", 0.0}, {"aft", -52.89}};
    struct Row {
      const char* name;
      const char* turbulence;
      double altitude_ft, weight_lbf, cg_mac, ias_kt, tas_ftps, alpha_deg, theta_deg;
      StabilityDerivatives d;
    };
    // Table 1 (test conditions) and Table 3 (nondimensional stability derivatives), as printed:
    // name, turbulence, altitude ft, weight lbf, c.g. % mac, IAS kt, TAS ft/s, alpha deg,
    // theta deg, {CLa, CLad, CLq, CMa, CMad, CMq} per rad.
    // clang-format off
    const Row rows[] = {
        {"R191-06", "Severe",                    33000, 177600, 19.27, 279.0, 771.00, 2.0200, 2.0200,
         {6.970, -7.360, 12.06, -2.361, -16.23, -37.88}},
        {"R233-01", "Severe",                    30000, 190000, 18.00, 290.0, 761.89, 2.0876, 2.0876,
         {6.775, -7.222, 11.64, -2.260, -15.21, -36.94}},
        {"R233-04", "Moderate and low altitude", 15000, 180000, 18.00, 290.0, 606.60, 2.187,  2.187,
         {5.564, -6.291, 9.617, -2.033, -11.52, -32.65}},
        {"R235-02", "Moderate",                  25000, 180000, 18.00, 290.0, 705.26, 2.0463, 2.0463,
         {6.005, -6.720, 10.52, -2.129, -13.21, -34.75}},
        {"R235-05", "Moderate",                  20000, 170000, 18.00, 290.0, 653.62, 1.9556, 1.9556,
         {5.757, -6.465, 9.99,  -2.068, -12.20, -33.56}},
        {"R240-09", "Extreme",                   25000, 180000, 18.00, 290.0, 705.26, 2.0463, 2.0463,
         {6.005, -6.720, 10.52, -2.129, -13.21, -34.75}},
    };
    // clang-format on
    for (const Row& r : rows) {
      FlightCondition c;
      c.name = r.name;
      c.description = r.turbulence;
      c.altitude_ft = r.altitude_ft;
      c.weight_lbf = r.weight_lbf;
      c.cg_percent_mac = r.cg_mac;
      c.indicated_airspeed_kt = r.ias_kt;
      c.true_airspeed_ftps = r.tas_ftps;
      c.angle_of_attack_rad = r.alpha_deg * units::kRadiansPerDegree;
      c.pitch_angle_rad = r.theta_deg * units::kRadiansPerDegree;
      c.derivatives = r.d;
      a.conditions.push_back(c);
    }
    return a;
  }();
  return aircraft;
}

}  // namespace gustload
