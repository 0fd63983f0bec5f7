// gustload/io: Record readers (CSV, NetCDF, .npy), flight data, user aircraft files, atomic output
// files. Uses base, numerics and model.
#pragma once

#include "gustload/io/aircraft_toml.hpp"
#include "gustload/io/csv.hpp"
#include "gustload/io/flight_data.hpp"
#include "gustload/io/netcdf_record.hpp"
#include "gustload/io/npy.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/io/record.hpp"
#include "gustload/io/record_units.hpp"
#include "gustload/io/scan_reader.hpp"
