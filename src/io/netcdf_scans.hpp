// The NetCDF scan reader (io/scan_reader.hpp), defined beside the NetCDF record reader whose lock
// and attribute helpers it shares (netcdf_record.cpp).
#pragma once

#include <memory>
#include <string>

#include "gustload/io/scan_reader.hpp"

namespace gustload {

/// time(time), range(range), wg(time, range) (scan_reader.hpp). InputError naming the file and
/// variable for a missing variable, a wrong shape or units that are not time, length or speed.
std::unique_ptr<ScanReader> netcdf_scan_reader(const std::string& path);

}  // namespace gustload
