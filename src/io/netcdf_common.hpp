// Internal, for the NetCDF readers and writers of the records component (netcdf_record.cpp,
// src/analysis/hazard_map_file.cpp): the process-wide lock around netCDF-C and the attribute
// helpers every reader needs.
#pragma once

#include <netcdf.h>

#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace gustload::detail {

// netCDF-C is not thread-safe: one lock for every call into it (and HDF5's error printing off on
// the thread that holds it, netcdf_common.cpp).
class NetcdfLock {
 public:
  NetcdfLock();

 private:
  static std::mutex& mutex();
  std::lock_guard<std::mutex> lock_;
};

// Callers hold the lock.
/// A text attribute, trimmed; none when absent or not text.
std::optional<std::string> text_attribute(int ncid, int varid, const char* name);
/// A numeric attribute's values (at most 64); empty when absent or not numeric.
std::vector<double> number_attribute(int ncid, int varid, const char* name);
bool numeric(nc_type type);
/// The type's default fill value (NC_FILL_DOUBLE, ...).
double default_fill(nc_type type);
/// "seconds since 2019-01-01 00:00:00" -> 1; "hours since ..." -> 3600; "s" -> 1.
std::optional<double> time_factor(const std::string& units);
std::string variable_name(int ncid, int varid);

}  // namespace gustload::detail
