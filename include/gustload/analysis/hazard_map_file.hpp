// Radar turbulence fields read from files, and hazard maps written as CF NetCDF (hazard_map.hpp).
//
// NetCDF input (classic or netCDF-4): a numeric variable (default "sigma_w") over two to four
// dimensions in any order, each named for what it is (case-insensitive): "range", "azimuth" (or
// "az"), "elevation" (or "el"), "time"; range and azimuth required. Each dimension needs its
// coordinate variable (the variable named as the dimension), and every one of these variables a
// `units` attribute: sigma_w a speed ("m/s", "m s-1", "ft/s", "kt"), range a length ("m", "km",
// "ft"), azimuth and elevation an angle ("degree", "degrees", "rad"), time a time ("s" or CF
// "seconds since 2024-06-01"; times are kept in seconds since that date). Packed values are
// unpacked (scale_factor, add_offset); a NaN, the `_FillValue` (or the type's default fill value)
// and any `missing_value` mark a missing cell.
//
// CSV input (csv.hpp's format): one row per cell, columns "range [unit]", "azimuth [unit]",
// optionally "elevation [unit]" and "time [unit]", and the sigma_w column (same name as the NetCDF
// variable) with its unit; an empty sigma_w field is a missing cell, and so is a cell of the grid
// (every combination of the coordinates that occur) that no row gives. The axes are time,
// elevation, range, azimuth (those present), each the sorted distinct values of its column.
// A cell given twice is an InputError naming both lines.
//
// Messages name the file and the variable (NetCDF) or the line and column (CSV).
//
// Output: write_hazard_map_netcdf writes the classic 64-bit-offset format (readable by every
// NetCDF library, SciPy's included) through an OutputFile (atomic): the input's dimensions and
// coordinate variables (values and attributes as read), sigma_w [ft s-1], a dimension "zone" (the
// kept (model, station) pairs) with zone_model (text), zone_station_ft and zone_a_bar,
// sigma_dn(zone, grid...) and worst_sigma_dn(grid...) in units "9.80665 m s-2" (one standard
// gravity, g: UDUNITS reads a bare "g" as the gram), hazard_class(grid...) with CF flag_values
// and flag_meanings (with thresholds), _FillValue on every data variable, and global attributes:
// Conventions, title, history (the command line, with the gustload version), source, the
// condition, the scale, the cut-off, the worst zone and the A-bar table as text.
#pragma once

#include <string>
#include <vector>

#include "gustload/analysis/hazard_map.hpp"

namespace gustload {

/// The field in `path` (NetCDF by its signature, CSV otherwise); `variable` names the sigma_w
/// variable or column. InputError (file, variable/line and field named) for anything the rules
/// above refuse, and TurbulenceField::check()'s errors.
TurbulenceField read_turbulence_field(const std::string& path,
                                      const std::string& variable = "sigma_w");

/// The map as CF NetCDF at `path` (atomically; never onto one of `inputs`). `history` is the
/// command line (or what made the map).
void write_hazard_map_netcdf(const std::string& path, const TurbulenceField& field,
                             const HazardMapResult& result, const std::string& history,
                             const std::vector<std::string>& inputs = {});

/// The bytes write_hazard_map_netcdf writes (for tests and Python).
std::string hazard_map_netcdf_bytes(const TurbulenceField& field, const HazardMapResult& result,
                                    const std::string& history);

}  // namespace gustload
