// Hazard maps: a radar's turbulence field sigma_w on its scan grid turned into the rms cabin load
// of each cell (what `gustload hazard-map` and Python's hazard_map run).
//
// clang-format off
// For every cell c of the grid (range x azimuth, optionally x elevation x time) and every model m
// and station d asked for:
//   sigma_dn(c, m, d) = A-bar(m, d) sigma_w(c)                                             [g]
// A-bar(m, d) = sqrt(int_0^w_c |H_m(j w, d)|^2 Phi(w) dw) [g per ft/s TAS], the CS-25.341(b)
// factor of gust_loads.hpp (von Karman, unit variance, scale L, cut-off f_c), computed once per
// (model, station) by turbulence_loads() at the condition: the rms load of a stationary von
// Karman field of rms sigma_w flown through at the condition's true airspeed (the load is linear
// in the wind). sigma_w [ft/s TAS] is the cell's rms vertical gust velocity, the radar's
// turbulence moment (e.g. derived from the spectrum width).
// clang-format on
// The worst zone is the (model, station) of the largest A-bar; as sigma_w is one number per cell,
// it is the worst in every cell, and a cell's worst load is A-bar_max sigma_w(c). Along a cabin
// (CabinGrid) A-bar(d)^2 is a quadratic in d with a positive leading coefficient (the load is
// affine in d, Eq. 16), so each model's worst station is an end of the cabin unless A-bar is flat.
// Classes: SeverityThresholds (hazard.hpp) applied to the cell's worst load.
//
// Missing cells (NaN in sigma_w_ftps: a _FillValue, missing_value or an empty CSV field of the
// file) stay missing: their loads are NaN, their class is kMissingClass, and they are counted.
// Present values must be in Quantity::turbulence_sigma's range (InputError naming the cell).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"

namespace gustload {

/// What a dimension of the scan grid is.
enum class ScanAxisRole { range, azimuth, elevation, time };
/// "range", "azimuth", "elevation", "time".
const char* scan_axis_role_name(ScanAxisRole role);

/// One dimension of the grid with its coordinate values as the file gives them.
struct ScanAxis {
  ScanAxisRole role = ScanAxisRole::range;
  std::string name;             ///< the file's dimension name ("range", "az", ...)
  std::string units;            ///< as written ("m", "km", "degrees", "seconds since ...")
  std::vector<double> values;   ///< in `units`
  double to_library = 1;        ///< factor to ft (range), deg (azimuth, elevation) or s (time)
  std::string standard_name{};  ///< CF standard_name of the coordinate, if it had one
};

/// A turbulence field on a scan grid. sigma_w_ftps is row-major over `axes` (the file's order:
/// the last axis varies fastest), NaN for a missing cell.
struct TurbulenceField {
  std::string source;    ///< the file (or "" when built in memory)
  std::string variable;  ///< the variable or column read ("sigma_w")
  std::string units;     ///< sigma_w's units as written ("m/s", "m s-1", "ft/s")
  std::vector<ScanAxis> axes;
  std::vector<double> sigma_w_ftps;

  std::size_t cells() const;
  /// The axis of a role, or nullptr.
  const ScanAxis* axis(ScanAxisRole role) const;
  /// A polar field range x azimuth (ranges in ft, azimuths in deg, sigma_w [ft/s] row-major with
  /// azimuth fastest). InputError as check().
  static TurbulenceField polar(std::vector<double> range_ft, std::vector<double> azimuth_deg,
                               std::vector<double> sigma_w_ftps);
  /// InputError unless there is one range and one azimuth axis (and at most one of each other
  /// role), every coordinate is finite, in its quantity's range (Quantity::radar_range,
  /// Quantity::scan_angle, Quantity::time_stamp) and strictly increasing, the values fill the
  /// grid, and every present sigma_w is in Quantity::turbulence_sigma's range.
  void check() const;
};

struct HazardMapRequest {
  std::string condition;                    ///< "" for the aircraft's first
  std::vector<ModelSpec> models;            ///< at least one
  std::vector<std::string> stations{"cg"};  ///< names or ft; ignored with `cabin`
  /// Along the cabin instead of `stations`: A-bar at every grid station, and each model's map at
  /// its worst station.
  std::optional<CabinGrid> cabin;
  double scale_ft = TurbulenceLoadsRequest{}.scale_ft;  ///< L (Quantity::turbulence_scale)
  std::optional<double> max_frequency_hz = TurbulenceLoadsRequest{}.max_frequency_hz;
  std::optional<SeverityThresholds> thresholds;
};

/// A cell's class: the index into HazardMapResult::class_names, or kMissingClass.
inline constexpr std::int8_t kMissingClass = -1;

struct HazardMapResult {
  /// The A-bar table (turbulence_loads at the request's condition, models, stations or cabin
  /// grid, scale and cut-off): spec-major, then station.
  TurbulenceLoadsResult factors;
  /// The rows of `factors` whose maps are kept: every row for stations, each model's worst
  /// station (largest A-bar) along a cabin.
  std::vector<std::size_t> zones;
  std::size_t worst_row = 0;  ///< the row of `factors` with the largest A-bar: the worst zone
  /// sigma_dn [g] per kept zone, zone-major: sigma_dn_g[z * cells + c] (NaN: missing cell).
  std::vector<double> sigma_dn_g;
  std::vector<double> worst_sigma_dn_g;    ///< per cell, the worst zone's [g] (NaN: missing)
  std::vector<std::string> class_names;    ///< "none" then the thresholds' names; empty without
  std::vector<double> class_thresholds_g;  ///< the thresholds (class_names[k + 1] from [k])
  std::vector<std::int8_t> class_index;    ///< per cell (empty without thresholds)
  std::vector<std::size_t> class_counts;   ///< present cells per class
  std::size_t cells = 0;
  std::size_t missing_cells = 0;
  std::optional<std::size_t> worst_cell;  ///< the cell of the largest sigma_w (first of ties)

  double worst_a_bar_g_per_ftps() const { return factors.rows[worst_row].a_bar_g_per_ftps; }
};

/// The map of `field` (checked first). InputError for a bad field or request (turbulence_loads'
/// errors: no model, a divergent A-bar without a cut-off, out-of-range inputs).
HazardMapResult hazard_map(const Aircraft& aircraft, const TurbulenceField& field,
                           const HazardMapRequest& request);

/// The coordinates of cell c in library units, one per axis (ft, deg, s).
std::vector<double> cell_coordinates(const TurbulenceField& field, std::size_t cell);

}  // namespace gustload
