// The vertical wind from recorder channels: air data (true airspeed, flow angles) and inertial data
// (attitude, vertical speed, pitch rate), written as a gustload wind file (docs/flight-data.md).
//
// The wind is the aircraft's inertial velocity minus its velocity relative to the air. With the
// flow angles measured by a vane l ft ahead of the c.g. on the body x axis, its upward component is
// (NCAR-RAF: D. H. Lenschow and P. Spyers-Duran, "Measurement Techniques: Air Motion Sensing",
// NCAR Research Aviation Facility Bulletin No. 23, 1989; D. H. Lenschow, "Aircraft measurements in
// the boundary layer", in Probing the Atmospheric Boundary Layer, AMS, 1986, pp. 39-55; the form
// used for the NSF/NCAR aircraft in W. A. Cooper et al., NCAR Technical Note NCAR/TN-528+STR, 2016)
//
// clang-format off
//   full:    w_up = hdot + l theta' cos(theta)
//                   - V D^-1 [sin(theta) - tan(beta) cos(theta) sin(phi) - tan(alpha) cos(theta) cos(phi)]
//            D = sqrt(1 + tan^2(alpha) + tan^2(beta))
//   simple:  w_up = hdot + l q cos(theta) - V sin(theta - alpha)            (beta = phi = 0)
//   w_g = -w_up                                                             (the paper's sign)
// clang-format on
//   V      true airspeed at the vane, ft/s           alpha  angle of attack at the vane (tan = w/u)
//   theta  pitch angle (Euler), rad                  beta   sideslip angle (tan beta = v/u), rad
//   phi    roll angle (Euler), rad                   hdot   inertial vertical speed, ft/s, up
//   q, r   body pitch and yaw rates, rad/s           theta' = q cos(phi) - r sin(phi) (Euler rate)
// The simple form is the full one with beta = phi = 0 exactly (then D^-1 = cos(alpha) and the
// bracket is sin(theta - alpha)/cos(alpha)): it neglects sideslip and roll, errors of order
// V tan(beta) sin(phi) and V tan(alpha) (1 - cos(phi)). The full form is used with whichever of
// beta and phi are given (the other taken as 0). Without r, theta' is taken as q (exact wings
// level; the neglected term is l r sin(phi) cos(theta)). Both forms neglect what no channel here
// measures: the flow distortion (upwash) at the vane, which a calibration removes before the
// channels are recorded; the lever arm between the inertial sensor and the c.g. (hdot is taken at
// the c.g.); the lateral offset of the vane; structural bending of a noseboom.
//
// Time. The vane at time t measures the air the c.g. meets l/V later (a frozen field flown at the
// airspeed): each sample is time-stamped t + l/V(t), at the c.g., where the models apply w_g.
//
// Channels and rates. Units come from the column headers (CSV "name [unit]", NetCDF `units`):
// V in kt, ft/s, m/s or km/h; angles in deg or rad; hdot in ft/min, ft/s or m/s; rates in deg/s
// or rad/s (record_units.hpp). An absent value (an empty CSV cell, a NetCDF fill value or NaN) is
// a sample the channel does not have: recorders sample channels at different rates. Every channel
// is interpolated linearly onto the times of the fastest one (the most samples), within the span
// they all cover; consecutive samples of a channel further apart than the gap limit are refused.
// Every value is checked against its quantity's range (quantity.hpp), naming file, row and column.
// Memory: the samples of the chosen channels (16 bytes each).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gustload/analysis/validation.hpp"

namespace gustload {

/// Which column of the record holds each channel ("" for an optional channel not given).
struct DeriveWindChannels {
  std::string t = "t";  ///< time, s
  std::string tas, alpha, theta, hdot;
  std::string q, beta, phi, r;
};

/// "tas=COLUMN", "alpha=COLUMN", ... (keys t, tas, alpha, theta, hdot, q, beta, phi, r).
/// InputError for an unknown key (the nearest suggested), a key given twice, a missing required
/// channel (tas, alpha, theta, hdot), or r without phi.
DeriveWindChannels parse_derive_wind_channels(const std::vector<std::string>& texts);

struct DeriveWindRequest {
  std::string path;  ///< recorder file (CSV or NetCDF, record.hpp)
  DeriveWindChannels channels;
  double vane_offset_ft = 0;         ///< l, positive ahead of the c.g. (Quantity::vane_offset)
  double max_gap_s = 1.0;            ///< per channel, between consecutive samples
  std::optional<TimeWindow> window;  ///< only rows with start <= t <= end (e.g. airborne)
};

struct DerivedWind {
  std::string source;           ///< the recorder file
  std::vector<double> t_s;      ///< time at the c.g., s, strictly increasing
  std::vector<double> wg_ftps;  ///< w_g, positive DOWN
  /// The header of the wind file, in order: the formula, the channels and their units, which
  /// channels were interpolated, the vane offset, the mean airspeed, "sampling" (the recorder
  /// file's '# sampling:' directive, else "anti-aliased": a recorder's channels are filtered
  /// before sampling, and the wind, a sum of them, is sampled as they are), "wg positive: down".
  std::vector<std::pair<std::string, std::string>> directives;
  std::vector<std::string> interpolated;  ///< the channels (keys) interpolated
  std::string fastest;                    ///< the channel whose times the wind has
  double mean_airspeed_ftps = 0;
  bool full_form = false;             ///< beta or phi given
  bool labelled_synthetic = false;    ///< the recorder file says SYNTHETIC (repeated in the file)
  std::vector<std::string> warnings;  ///< samples dropped at the ends, unknown directives
};

/// Reads the record and derives the wind. InputError naming file, row and column for a missing
/// column, an unknown unit, a value out of range, a non-increasing time, a gap over the limit, no
/// common span of the channels, or a derived w_g out of range.
DerivedWind derive_wind(const DeriveWindRequest& request);

/// The wind file: '#' directives, "t [s],wg [ft/s]", one row per sample in shortest round-trip
/// form. read_wind_file (the file: spec) reads it back bit for bit.
std::string derived_wind_csv(const DerivedWind& wind);

}  // namespace gustload
