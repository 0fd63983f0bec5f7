// The ranges of include/gustload/base/quantity.hpp.
#include "gustload/base/quantity.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"

namespace gustload {
namespace {

constexpr double kMaxTrimAngle_rad = 80 * units::kRadiansPerDegree;
constexpr double kPi = units::kPi;

// clang-format off
constexpr std::array kQuantities = {
  QuantityInfo{Quantity::time_step, "time step h", "s", 1e-5, 10, false,
    "10 us resolves any rigid-body mode; above 10 s the short period (0.5-5 s) is not sampled"},
  QuantityInfo{Quantity::duration, "duration", "s", 0, 1e6, false,
    "0 means the wind's own length; 1e6 s is 11.6 days of flight"},
  QuantityInfo{Quantity::lag, "aerodynamic lag L", "1/s", 1e-3, 1e5, false,
    "model 4 equals model 1 (L -> 0) and model 3 (L -> inf) to 1e-4 beyond these bounds"},
  QuantityInfo{Quantity::station, "station d", "ft", -1000, 1000, false,
    "several times the half-length of the longest aircraft flown"},
  QuantityInfo{Quantity::true_airspeed, "true airspeed", "ft/s", 10, 3000, false,
    "from a slow glider to Mach 3"},
  QuantityInfo{Quantity::altitude, "geopotential altitude", "ft", -1000,
    kMaxStandardAtmosphereAltitude_ft, false, "the 1976 U.S. Standard Atmosphere's layers 0-6"},
  QuantityInfo{Quantity::density, "air density", "slug/ft^3", 1e-8, 0.01, false,
    "sea level is 0.00238 slug/ft^3, 71 km 1.2e-7 slug/ft^3"},
  QuantityInfo{Quantity::weight, "gross weight W", "lbf", 1, 1e8, false,
    "a model aircraft to 50 times the heaviest transport"},
  QuantityInfo{Quantity::wing_area, "wing area S", "ft^2", 0.01, 1e6, false,
    "a model aircraft to 100 times the largest wing"},
  QuantityInfo{Quantity::chord, "mean aerodynamic chord", "ft", 0.01, 1000, false,
    "a model aircraft to 20 times the largest chord"},
  QuantityInfo{Quantity::pitch_inertia, "pitch inertia I_yy", "slug ft^2", 1e-6, 1e11, false,
    "a model aircraft to 1000 times the largest transport"},
  QuantityInfo{Quantity::radius_of_gyration, "radius of gyration k_y", "ft", 1e-3, 1000, false,
    "a model aircraft to 20 times the largest transport"},
  QuantityInfo{Quantity::attitude_angle, "trim angle", "rad", -kMaxTrimAngle_rad,
    kMaxTrimAngle_rad, false, "a small-perturbation model about level flight: +-80 deg at most"},
  QuantityInfo{Quantity::derivative, "stability derivative", "1/rad", -1e4, 1e4, false,
    "transport derivatives are O(1-100) per rad"},
  QuantityInfo{Quantity::lift_curve_slope, "lift-curve slope CLa", "1/rad", 0.01, 100, false,
    "positive: lift grows with the angle of attack (2 pi for a thin aerofoil)"},
  QuantityInfo{Quantity::cg_position, "centre of gravity", "% mac", -100, 200, false,
    "informational (Table 1); any position within two chords"},
  QuantityInfo{Quantity::indicated_airspeed, "indicated airspeed", "kt", 1, 2000, false,
    "informational (Table 1)"},
  QuantityInfo{Quantity::max_gap, "gap limit", "s", 1e-6, 1e6, false,
    "the longest time between two samples that is interpolated over"},
  QuantityInfo{Quantity::time_offset, "time offset", "s", -1e10, 1e10, false,
    "records may use seconds since midnight or since 1970"},
  QuantityInfo{Quantity::time_stamp, "time", "s", -1e10, 1e10, false,
    "records may use seconds since midnight or since 1970 (1.7e9 s in 2024)"},
  QuantityInfo{Quantity::distance_stamp, "distance", "ft", -1e13, 1e13, false,
    "the distance flown in 1e10 s at 1000 ft/s"},
  QuantityInfo{Quantity::gust_velocity, "gust velocity", "ft/s", -1000, 1000, false,
    "design gusts are below 100 ft/s; a larger value is almost surely a unit error"},
  QuantityInfo{Quantity::turbulence_sigma, "turbulence intensity sigma_w", "ft/s", 0, 200, false,
    "severe turbulence is ~20 ft/s"},
  QuantityInfo{Quantity::turbulence_scale, "turbulence scale L_w", "ft", 1, 1e6, false,
    "MIL-HDBK-1797 uses 1750 ft (Dryden) and 2500 ft (von Karman) at altitude"},
  QuantityInfo{Quantity::gust_gradient, "gust gradient distance H", "ft", 1, 1e5, false,
    "CS-25.341 tunes H over 30-350 ft"},
  QuantityInfo{Quantity::frequency, "frequency", "Hz", 1e-6, 1e5, false,
    "and at most the Nyquist frequency 1/(2h) where it is sampled"},
  QuantityInfo{Quantity::acceleration, "load increment", "g", -100, 100, false,
    "a larger recorded value is almost surely a unit error"},
  QuantityInfo{Quantity::threads, "thread count", "", 0, 1024, true,
    "0 means every core"},
  QuantityInfo{Quantity::lag_grid_density, "lag scan density", "points per decade", 2, 1000, true,
    "the fit refines every local minimum of the scan"},
  QuantityInfo{Quantity::record_count, "synthetic record count", "", 0, 1e8, true,
    "records are generated and processed in bounded chunks"},
  QuantityInfo{Quantity::vane_offset, "vane offset l", "ft", -500, 500, false,
    "noseboom and radome vanes sit 10-60 ft ahead of the c.g.; larger is a unit error"},
  QuantityInfo{Quantity::flow_angle, "flow angle", "rad", -kPi / 3, kPi / 3, false,
    "vanes read within +-40 deg; beyond +-60 deg is a unit error (degrees read as radians)"},
  QuantityInfo{Quantity::pitch_attitude, "pitch angle theta", "rad", -kPi / 2, kPi / 2, false,
    "Euler pitch is within +-90 deg by definition"},
  QuantityInfo{Quantity::roll_attitude, "roll angle phi", "rad", -kPi, kPi, false,
    "Euler roll is within +-180 deg by definition"},
  QuantityInfo{Quantity::vertical_speed, "vertical speed hdot", "ft/s", -1000, 1000, false,
    "60,000 ft/min; a larger value is almost surely a unit error (ft/min read as ft/s)"},
  QuantityInfo{Quantity::body_rate, "body rate", "rad/s", -10, 10, false,
    "agile aircraft stay below 5 rad/s; a larger value is a unit error (deg/s read as rad/s)"},
  QuantityInfo{Quantity::station_step, "station step", "ft", 1e-3, 1000, false,
    "0.001 ft resolves any cabin; the envelope's breakpoints are listed whatever the step"},
  QuantityInfo{Quantity::hazard_window, "hazard window", "s", 1e-3, 3600, false,
    "from a few samples to an hour; it must also hold at least 2 samples of h"},
  QuantityInfo{Quantity::load_threshold, "load threshold", "g", 1e-6, 100, false,
    "positive; a larger load is almost surely a unit error"},
  QuantityInfo{Quantity::eddy_dissipation, "eddy dissipation rate EDR", "m^(2/3)/s", 0, 2, false,
    "ICAO Annex 3's severe class starts at 0.45; reported values stay below 1"},
  QuantityInfo{Quantity::edr_window, "EDR window", "s", 1, 3600, false,
    "the inertial-range band needs several wavelengths of 200 m in a window"},
  QuantityInfo{Quantity::alleviation_factor, "alleviation factor F_g", "", 0.01, 1, false,
    "CS-25.341(a)(6) gives F_g in (0, 1]: 1 at Z_mo, about 0.3-0.5 at sea level for transports"},
  QuantityInfo{Quantity::operating_altitude, "maximum operating altitude Z_mo", "ft", 1000, 60000,
    false, "CS-25.341 tabulates the gust velocities to 60,000 ft"},
  QuantityInfo{Quantity::angular_frequency, "angular frequency omega", "rad/s", 0, 1e12, false,
    "0 (steady) to far above any sampled motion (pi/h <= 3.2e5 rad/s); H(j omega) stays finite"},
  QuantityInfo{Quantity::radar_range, "radar range", "ft", 0, 1e7, false,
    "airborne weather radars see 300 nmi (1.8e6 ft) at most; a larger value is a unit error"},
  QuantityInfo{Quantity::scan_angle, "scan angle", "deg", -360, 360, false,
    "an azimuth or elevation is within one turn either way"},
  QuantityInfo{Quantity::load_level, "load level", "g", 0, 100, false,
    "levels y >= 0 are counted at +y (up) and -y (down); a larger load is a unit error"},
  QuantityInfo{Quantity::filter_order, "filter order", "", 1, 16, true,
    "recorders' anti-alias filters are of order 2-8; order 16 falls 96 dB an octave"},
  QuantityInfo{Quantity::psd_segment, "Welch segment", "s", 1e-4, 1e7, false,
    "8 samples at the smallest h to a segment of 115 days; it must also hold 8 samples of h"},
  QuantityInfo{Quantity::psd_overlap, "Welch overlap", "%", 0, 99, false,
    "0 (disjoint segments) to 99 %: each segment starts at least 1 % after the last"},
  QuantityInfo{Quantity::percentile, "percentile", "%", 0, 100, false,
    "0 (the least value) to 100 (the greatest)"},
};
// clang-format on

std::string number_text(double v) { return fmt::format("{}", v); }

// A bound as a person reads it: exact when 8 significant digits hold it (1e-05, 1000000), else 8
// significant digits (the top of the standard atmosphere, 71 km: 232939.63 ft, not
// 232939.63254593176).
std::string bound_text(double v) {
  const std::string short_form = fmt::format("{:.8g}", v);
  return parse_finite_double(short_form) == v ? number_text(v) : short_form;
}

std::string unit_suffix(const QuantityInfo& q) {
  return q.unit.empty() ? std::string() : fmt::format(" {}", q.unit);
}

}  // namespace

std::span<const QuantityInfo> quantities() { return kQuantities; }

const QuantityInfo& quantity_info(Quantity q) {
  const auto index = static_cast<std::size_t>(q);
  GUSTLOAD_ASSERT(index < kQuantities.size() && kQuantities[index].quantity == q,
                  "quantity table order");
  return kQuantities[index];
}

bool in_range(Quantity q, double value) {
  const QuantityInfo& info = quantity_info(q);
  if (!std::isfinite(value) || value < info.min || value > info.max) return false;
  return !info.integer || value == std::floor(value);
}

std::string range_text(Quantity q) {
  const QuantityInfo& info = quantity_info(q);
  return fmt::format("[{}, {}]{}", bound_text(info.min), bound_text(info.max), unit_suffix(info));
}

std::string with_unit(Quantity q, double value) {
  return number_text(value) + unit_suffix(quantity_info(q));
}

double check_quantity(Quantity q, double value, std::string_view where) {
  if (in_range(q, value)) return value;
  const QuantityInfo& info = quantity_info(q);
  std::string why;
  if (!std::isfinite(value)) {
    why =
        fmt::format("{} must be a finite number{}, got {}", info.name,
                    info.unit.empty() ? "" : fmt::format(" of {}", info.unit), number_text(value));
  } else if (value >= info.min && value <= info.max) {
    why = fmt::format("{} must be a whole number, got {}", info.name, number_text(value));
  } else {
    why = fmt::format("{} = {} is out of range: it must be within {}", info.name,
                      with_unit(q, value), range_text(q));
  }
  throw InputError(std::string(where) + why);
}

std::size_t first_out_of_range(Quantity q, std::span<const double> values) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!in_range(q, values[k])) return k;
  }
  return values.size();
}

void check_samples(Quantity q, std::span<const double> values, std::string_view where) {
  const std::size_t k = first_out_of_range(q, values);
  if (k < values.size()) check_quantity(q, values[k], fmt::format("{}sample {}: ", where, k));
}

}  // namespace gustload
