// The NetCDF helpers shared by the records component's readers and writers (netcdf_common.hpp).
#include "io/netcdf_common.hpp"

#include <dlfcn.h>

#include <cstdint>

#include "gustload/base/text.hpp"
#include "gustload/io/record_units.hpp"

namespace gustload::detail {
namespace {

// HDF5 (under netCDF-4 files) prints its error stack to stderr unless told not to, and netCDF-C
// probes optional attributes whose absence is an HDF5 error it expects and handles (reporting
// real failures by its own status codes). netCDF-C turns the printing off when it initialises,
// but a thread-safe HDF5 (Debian's) keeps that setting per thread: on every other thread (batch
// reads records in parallel) each probe printed an "HDF5-DIAG" stack trace. So each thread turns
// it off for itself before its first netCDF call. H5Eset_auto2 is looked up in the HDF5 library
// netCDF-C has loaded, so gustload does not link HDF5 itself; without one nothing prints.
void silence_hdf5_errors_on_this_thread() {
  thread_local bool done = false;
  if (done) return;
  done = true;
  // herr_t H5Eset_auto2(hid_t estack_id, H5E_auto2_t func, void* client_data); hid_t is 64-bit
  // since HDF5 1.10, and H5E_DEFAULT, the thread's default stack, is 0.
  using SetAuto = int (*)(std::int64_t, void*, void*);
  static const auto set_auto = reinterpret_cast<SetAuto>(::dlsym(RTLD_DEFAULT, "H5Eset_auto2"));
  if (set_auto != nullptr) set_auto(0, nullptr, nullptr);
}

}  // namespace

NetcdfLock::NetcdfLock() : lock_(mutex()) { silence_hdf5_errors_on_this_thread(); }

std::mutex& NetcdfLock::mutex() {
  static std::mutex m;
  return m;
}

std::optional<std::string> text_attribute(int ncid, int varid, const char* name) {
  nc_type type = 0;
  std::size_t length = 0;
  if (nc_inq_att(ncid, varid, name, &type, &length) != NC_NOERR || type != NC_CHAR) {
    return std::nullopt;
  }
  std::string value(length, '\0');
  if (length > 0 && nc_get_att_text(ncid, varid, name, value.data()) != NC_NOERR) {
    return std::nullopt;
  }
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return std::string(trim(value));
}

std::vector<double> number_attribute(int ncid, int varid, const char* name) {
  nc_type type = 0;
  std::size_t length = 0;
  if (nc_inq_att(ncid, varid, name, &type, &length) != NC_NOERR || type == NC_CHAR ||
      type == NC_STRING || length == 0 || length > 64) {
    return {};
  }
  std::vector<double> values(length);
  if (nc_get_att_double(ncid, varid, name, values.data()) != NC_NOERR) return {};
  return values;
}

bool numeric(nc_type type) {
  switch (type) {
    case NC_BYTE:
    case NC_UBYTE:
    case NC_SHORT:
    case NC_USHORT:
    case NC_INT:
    case NC_UINT:
    case NC_INT64:
    case NC_UINT64:
    case NC_FLOAT:
    case NC_DOUBLE:
      return true;
    default:
      return false;
  }
}

double default_fill(nc_type type) {
  switch (type) {
    case NC_BYTE:
      return NC_FILL_BYTE;
    case NC_UBYTE:
      return NC_FILL_UBYTE;
    case NC_SHORT:
      return NC_FILL_SHORT;
    case NC_USHORT:
      return NC_FILL_USHORT;
    case NC_INT:
      return NC_FILL_INT;
    case NC_UINT:
      return NC_FILL_UINT;
    case NC_INT64:
      return static_cast<double>(NC_FILL_INT64);
    case NC_UINT64:
      return static_cast<double>(NC_FILL_UINT64);
    case NC_FLOAT:
      return static_cast<double>(NC_FILL_FLOAT);
    default:
      return NC_FILL_DOUBLE;
  }
}

std::optional<double> time_factor(const std::string& units) {
  const std::string u = ascii_lower(units);
  const std::size_t since = u.find(" since ");
  return unit_factor(UnitKind::time, since == std::string::npos ? u : u.substr(0, since));
}

std::string variable_name(int ncid, int varid) {
  char name[NC_MAX_NAME + 1] = {};
  nc_inq_varname(ncid, varid, name);
  return name;
}

}  // namespace gustload::detail
