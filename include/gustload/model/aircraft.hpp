// Aircraft and flight-condition data (the paper's Tables 1 and 3), and the resolved numbers the
// models use.
//
// Units (the paper's): wing area ft^2, chord ft, pitch inertia slug ft^2, weight lbf, speed ft/s,
// altitude ft (geopotential), density slug/ft^3, angles rad, derivatives per rad. Station d is the
// distance along the centreline from the centre of gravity, ft, positive FORWARD (Eq. 12).
//
// Mass and inertia (Eq. 10):  m = W / g,   k_y^2 = I_yy / m.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gustload {

/// Nondimensional stability derivatives, per rad (Table 3). CLad/CMad are per (alpha-dot cbar /
/// 2 u0), CLq/CMq per (q cbar / 2 u0): the usual body-axis convention.
struct StabilityDerivatives {
  double CL_alpha = 0;
  double CL_alphadot = 0;
  double CL_q = 0;
  double CM_alpha = 0;
  double CM_alphadot = 0;
  double CM_q = 0;
};

struct FlightCondition {
  std::string name;                       ///< e.g. "R191-06"
  std::string description;                ///< e.g. turbulence intensity "Severe"
  std::optional<double> altitude_ft;      ///< geopotential; density from the 1976 atmosphere
  std::optional<double> density_slugft3;  ///< overrides the altitude when given
  double weight_lbf = 0;
  double true_airspeed_ftps = 0;
  double pitch_angle_rad = 0;                   ///< trim theta0 (used only with the gravity option)
  std::optional<double> angle_of_attack_rad;    ///< informational (Table 1)
  std::optional<double> indicated_airspeed_kt;  ///< informational (Table 1)
  std::optional<double> cg_percent_mac;         ///< informational (Table 1)
  std::optional<double> pitch_inertia_slugft2;  ///< overrides the aircraft's value
  StabilityDerivatives derivatives;
};

/// A named fuselage station: d ft from the c.g., positive forward.
struct Station {
  std::string name;
  double d_ft = 0;
};

/// Certification data for the flight profile alleviation factor F_g of CS-25.341(a)(6): the
/// design weights (only their ratios matter) and the maximum operating altitude Z_mo
/// (CS-25.1527). Optional in an aircraft file; the built-in B757-200 carries none.
struct CertificationData {
  double max_takeoff_weight_lbf = 0;     ///< MTOW
  double max_landing_weight_lbf = 0;     ///< MLW
  double max_zero_fuel_weight_lbf = 0;   ///< MZFW
  double max_operating_altitude_ft = 0;  ///< Z_mo

  /// F_g at sea level: 0.5 (F_gz + F_gm), F_gz = 1 - Z_mo/250,000 ft, F_gm = sqrt(R2 tan(pi R1/4)),
  /// R1 = MLW/MTOW, R2 = MZFW/MTOW.
  double fg_sea_level() const;
};

struct Aircraft {
  std::string name;
  std::string source;  ///< "built-in (...)" or the TOML path
  double wing_area_ft2 = 0;
  double mean_aerodynamic_chord_ft = 0;
  std::optional<double> pitch_inertia_slugft2;  ///< either this ...
  std::optional<double> radius_of_gyration_ft;  ///< ... or this (then I_yy = m k_y^2)
  std::vector<Station> stations;
  std::vector<FlightCondition> conditions;
  std::optional<CertificationData> certification;  ///< for F_g (gust_loads.hpp)

  /// Whether this is the built-in B757-200 (boeing_757_200()), not an aircraft read from a file.
  bool built_in() const;
  /// The aircraft as messages name it: "the built-in B757-200 (Buck & Newman 2006, Tables 1 and
  /// 3)" or "aircraft 'NAME' (file 'PATH')".
  std::string description() const;

  /// The condition with this name (an empty name: the first condition, the default everywhere);
  /// InputError listing the known names otherwise.
  const FlightCondition& condition(std::string_view name) const;

  /// A station by name ("cg" always exists, d = 0) or a number of ft ("-52.89"). InputError for
  /// an unknown name, a distance outside the station range (quantity.hpp), or an aircraft with a
  /// station whose name reads as a number (station_name_reads_as_distance).
  double station_ft(std::string_view name_or_ft) const;

  /// The name of the station at d (within 1e-9 ft), or "" when none. InputError as station_ft for
  /// a station whose name reads as a number.
  std::string station_name(double d_ft) const;
};

/// Whether station_ft reads `text` as a distance in ft (the one number syntax,
/// parse_finite_double). No station may be named so: a station "12" at 50 ft would make "12" mean
/// 50 ft. The TOML loader refuses such a name with its line; an aircraft built in code (Python's
/// Station('12', 50)) is refused by every station look-up.
bool station_name_reads_as_distance(std::string_view name);

/// Every number the models need for one aircraft at one flight condition, validated.
struct FlightPoint {
  std::string aircraft_name;
  std::string condition_name;
  double wing_area_ft2;
  double mean_aerodynamic_chord_ft;
  double weight_lbf;
  double mass_slug;
  double pitch_inertia_slugft2;
  double radius_of_gyration_ft;
  double density_slugft3;
  double true_airspeed_ftps;
  double pitch_angle_rad;
  double gravity_ftps2;
  StabilityDerivatives derivatives;
};

/// Resolves density (altitude or given), mass and inertia, and checks every value: InputError
/// naming the aircraft, condition and field for a missing, non-finite or non-physical value.
FlightPoint resolve(const Aircraft& aircraft, const FlightCondition& condition);
FlightPoint resolve(const Aircraft& aircraft, std::string_view condition_name);

/// The Boeing 757-200 of Tables 1 and 3: S = 1951 ft^2, cbar = 16 ft 7.7 in, I_yy = 4,661,000
/// slug ft^2, stations fwd (+65.21 ft), cg (0) and aft (-52.89 ft), six conditions.
const Aircraft& boeing_757_200();

}  // namespace gustload
