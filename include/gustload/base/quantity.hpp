// One validated range per quantity a user gives gustload, whatever reads it (a CLI option, a TOML
// field, a wind spec, a file column, a Python argument).
//
// Every number that enters from outside is checked here, once: it must be finite and lie in its
// quantity's closed range [min, max] (in the unit below, the paper's units unless stated). The
// ranges are physical magnitudes wide enough for any aircraft from a glider to the largest
// transport, and narrow enough that the numerics stay well defined over the whole range (tested:
// tests/base/quantity_test.cpp and the domain tests of each component). docs/cli.md prints this
// table (a test keeps the two equal).
//
// Messages name the quantity, never a command-line flag, e.g.
//   "time step h = 1e+308 s is out of range: it must be within [1e-05, 10] s"
// so the same text serves the CLI (which prefixes the flag), TOML files (which prefix the file,
// line and key) and Python.
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "gustload/base/errors.hpp"

namespace gustload {

/// Highest geopotential altitude the standard atmosphere covers, ft (71 km, the top of the 1976
/// U.S. Standard Atmosphere's layer 6; model/atmosphere.hpp): Quantity::altitude's upper bound.
inline constexpr double kMaxStandardAtmosphereAltitude_ft = 71000.0 / 0.3048;

/// Largest number of samples a wind or record may have (memory guard: 2^28 samples = 2 GiB).
inline constexpr std::size_t kMaxWindSamples = std::size_t{1} << 28;

// clang-format off
enum class Quantity {
  time_step,            ///< h, s
  duration,             ///< length of a synthetic wind, s (0: its natural length)
  lag,                  ///< model 4 aerodynamic lag L, 1/s
  station,              ///< d, ft from the c.g., positive forward
  true_airspeed,        ///< u0, ft/s
  altitude,             ///< geopotential altitude, ft (1976 standard atmosphere)
  density,              ///< air density rho, slug/ft^3
  weight,               ///< gross weight W, lbf
  wing_area,            ///< S, ft^2
  chord,                ///< mean aerodynamic chord cbar, ft
  pitch_inertia,        ///< I_yy, slug ft^2
  radius_of_gyration,   ///< k_y, ft
  attitude_angle,       ///< trim pitch angle or angle of attack, rad
  derivative,           ///< nondimensional stability derivative, 1/rad
  lift_curve_slope,     ///< CL_alpha, 1/rad (positive)
  cg_position,          ///< centre of gravity, % mean aerodynamic chord
  indicated_airspeed,   ///< kt
  max_gap,              ///< largest time between consecutive samples of a record, s
  time_offset,          ///< wind time minus flight-record time, s
  time_stamp,           ///< a time in a record or a window bound, s
  distance_stamp,       ///< a distance index of a wind record, ft
  gust_velocity,        ///< w_g or an amplitude of a deterministic gust, ft/s
  turbulence_sigma,     ///< sigma_w, rms vertical turbulence, ft/s
  turbulence_scale,     ///< L_w, turbulence scale length, ft
  gust_gradient,        ///< H, gradient distance of a 1-cosine gust, ft
  frequency,            ///< a sine gust's frequency, Hz
  acceleration,         ///< a recorded load increment, g
  threads,              ///< worker threads (0: every core), count
  lag_grid_density,     ///< points per decade of a lag scan, count
  record_count,         ///< synthetic records of a batch, count
  vane_offset,          ///< l, distance of the flow-angle vane ahead of the c.g., ft
  flow_angle,           ///< a recorded angle of attack or of sideslip, rad
  pitch_attitude,       ///< a recorded pitch angle theta, rad
  roll_attitude,        ///< a recorded roll angle phi, rad
  vertical_speed,       ///< a recorded inertial vertical speed hdot, ft/s, positive up
  body_rate,            ///< a recorded body-axis rotation rate (pitch q, yaw r), rad/s
  station_step,         ///< spacing of a station grid along the cabin, ft
  hazard_window,        ///< length of the trailing window of a hazard metric, s
  load_threshold,       ///< a severity threshold on a load metric, g
  eddy_dissipation,     ///< EDR = eps^(1/3), m^(2/3)/s (SI, as ICAO reports it)
  edr_window,           ///< length of the windows of an EDR estimate, s
  alleviation_factor,   ///< F_g, the flight profile alleviation factor of CS-25.341(a)(6)
  operating_altitude,   ///< Z_mo, maximum operating altitude (CS-25.1527), ft
  angular_frequency,    ///< omega of a frequency response, rad/s
  radar_range,          ///< distance of a radar cell from the aircraft, ft
  scan_angle,           ///< azimuth or elevation of a radar cell, deg
  load_level,           ///< a level of an exceedance count, or its dead band, g (>= 0)
  filter_order,         ///< order N of a record's Butterworth filter (sampling.hpp), count
  psd_segment,          ///< length of a Welch PSD segment, s
  psd_overlap,          ///< overlap of consecutive Welch segments, % of a segment
  percentile,           ///< a percentile of a distribution, %
};
// clang-format on

struct QuantityInfo {
  Quantity quantity;
  std::string_view name;    ///< "time step h"
  std::string_view unit;    ///< "s" ("" when nondimensional)
  double min;               ///< smallest accepted value (inclusive)
  double max;               ///< largest accepted value (inclusive)
  bool integer;             ///< whole numbers only
  std::string_view reason;  ///< why these bounds (docs/cli.md)
};

/// Every quantity, in the order of the enum.
std::span<const QuantityInfo> quantities();
const QuantityInfo& quantity_info(Quantity q);

/// An InputError whose remedy is to give or change one quantity (F_g is unknown, a cut-off
/// frequency is needed, a record's gap exceeds the gap limit). The message names the quantity; a
/// front end adds how to set it (the CLI its option: cli::option_for in apps/cli.hpp).
class QuantityError : public InputError {
 public:
  QuantityError(Quantity q, const std::string& message) : InputError(message), quantity_(q) {}
  Quantity quantity() const { return quantity_; }

 private:
  Quantity quantity_;
};

/// True when value is finite, within [min, max] and whole where the quantity is an integer.
bool in_range(Quantity q, double value);

/// value if in_range; otherwise InputError "NAME = VALUE UNIT is out of range: it must be within
/// [MIN, MAX] UNIT" (or "... must be a finite number" / "a whole number"). `where`, when given,
/// prefixes the message ("b757.toml, line 12, key 'wing_area': ").
double check_quantity(Quantity q, double value, std::string_view where = {});

/// Index of the first of `values` that is not in_range(q, .); values.size() when every one is.
std::size_t first_out_of_range(Quantity q, std::span<const double> values);
/// check_quantity of every value: InputError for the first bad one, its message prefixed by
/// `where` and "sample K: " ("wind 'x': sample 3: gust velocity = 1e+300 ft/s is out of ...").
void check_samples(Quantity q, std::span<const double> values, std::string_view where = {});
/// The range as text: "[1e-05, 10] s".
std::string range_text(Quantity q);

/// A number with its unit in shortest round-trip form: "0.02 s", "65.21 ft", "3" (no unit).
std::string with_unit(Quantity q, double value);

}  // namespace gustload
