// Private header of the Python module (python/src/*.cpp): the NumPy conversions, the argument
// conversions every component shares, the warning channel, and one bind_<component>() per library
// component (include/gustload/<component>.hpp), called in order by module.cpp.
//
// The bindings only bind: every check of a number goes through the library (quantity.hpp and the
// components' own InputErrors); what is here converts Python objects to the library's types and
// back (float64 arrays, lists of names, spec strings, the library's result structs as the typed
// results of python/gustload/results.py), checks what only Python can get wrong (an index below
// 0, a NUL byte in a path, a transfer function evaluated where it is not finite) and names the
// Python argument in a message only where the library takes a bare value.
#pragma once

#include <fmt/format.h>
#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/model/triangle_hold.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/numerics/polynomial.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {
struct StudyResult;
struct TurbulenceLoadsResult;
struct StudyRequest;
struct ModelSpec;
struct ValidationRow;
struct TimeWindow;
}  // namespace gustload

namespace gustload::python {

namespace py = pybind11;
using namespace pybind11::literals;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using ComplexArray = py::array_t<Complex, py::array::c_style | py::array::forcecast>;

// ---- NumPy arrays ----------------------------------------------------------------------------

/// Samples of a block when a StudyStream or a BasisStepper is iterated: the CLI's block
/// (apps/study_options.cpp).
inline constexpr std::size_t kIterationSamples = std::size_t{1} << 16;

/// A contiguous float64 view (or converted copy) of an array-like of any shape. InputError naming
/// `name` when it is not real numbers (a complex array is refused, not cast).
DoubleArray real_array_arg(const py::handle& object, const char* name);
/// real_array_arg of a 1-D array-like (a scalar counts as one element). InputError naming `name`
/// when it is not real numbers or not 1-D.
DoubleArray vector_arg(const py::handle& object, const char* name);
std::span<const double> span_of(const DoubleArray& a);
std::vector<double> to_vector(const DoubleArray& a);
/// vector_arg + to_vector.
std::vector<double> vector_of(const py::handle& object, const char* name);

/// A NumPy array that owns a moved-in std::vector (no copy of the data).
py::array_t<double> owning_array(std::vector<double>&& v, std::vector<py::ssize_t> shape);
py::array_t<double> copy_array(const std::vector<double>& v);
py::array_t<Complex> complex_array(const std::vector<Complex>& v);
/// Rows of equal length as one 2-D array [row, column].
py::array_t<double> matrix_array(const std::vector<std::vector<double>>& rows);
/// Rows of a 2-D array-like [row, column] (a 1-D one is one row). InputError naming `name`.
std::vector<std::vector<double>> matrix_arg(const py::handle& object, const char* name);

/// f (a transfer function) applied to every element of a complex array of any shape. InputError
/// naming `what` and the argument where a value is not finite: a non-finite argument, a pole, or
/// an argument so large that the polynomials overflow.
template <class F>
py::array_t<Complex> map_complex(const ComplexArray& in, F f, const char* what) {
  py::array_t<Complex> out(std::vector<py::ssize_t>(in.shape(), in.shape() + in.ndim()));
  const Complex* src = in.data();
  Complex* dst = out.mutable_data();
  for (py::ssize_t i = 0; i < in.size(); ++i) {
    dst[i] = f(src[i]);
    if (!std::isfinite(dst[i].real()) || !std::isfinite(dst[i].imag())) {
      throw InputError(
          fmt::format("{} at {}{:+}j is not finite (a pole, or beyond what a double "
                      "holds)",
                      what, src[i].real(), src[i].imag()));
    }
  }
  return out;
}

// ---- typed results (python/gustload/results.py) ----------------------------------------------

/// gustload.results.<name>(**fields): the frozen dataclass of one result, filled from the C++
/// struct by the binding that returns it (field names as in results.py).
py::object make_result(const char* name, const py::dict& fields);
/// The fields "model" (1-5), "lag_per_s" (L for model 4, None otherwise), "kussner_terms" (model
/// 5 only), "dof" (plunge only) and "spec" of a row, as result_json.cpp writes them.
void put_model(py::dict& fields, const ModelSpec& spec);

/// Load statistics [record, model, station] as the fields of a dict of arrays: max_g, min_g,
/// rms_g, peak_abs_g [g] and max_sample, min_sample, samples (int64).
py::dict statistics_arrays(const std::vector<LoadStatistics>& stats, std::size_t records,
                           std::size_t models, std::size_t stations);

// ---- arguments shared by several components -------------------------------------------------

/// A 0-based index into something of `size` items: IndexError naming `name` unless
/// 0 <= index < size (a negative index counts from 0 here, not from the end).
std::size_t index_arg(py::ssize_t index, std::size_t size, const char* name);

/// A file path: InputError naming `name` when it holds a NUL byte (the C library would cut it
/// there and open another file).
std::string path_arg(std::string path, const char* name);
/// path_arg of each.
std::vector<std::string> paths_arg(std::vector<std::string> paths, const char* name);

/// run_study's keywords (condition, models, stations by name or ft, wind spec, dt_s, duration_s,
/// seed, max_gap_s) as a StudyRequest; the checks are the library's.
StudyRequest make_request(std::string condition, std::vector<ModelSpec> models,
                          const py::handle& stations, const py::handle& wind, double dt_s,
                          double duration_s, std::uint64_t seed, double max_gap_s);

/// Time windows given as TimeWindows, "START:END" strings (parse_window) or (start_s, end_s)
/// pairs (make_window), or one string; None: none. InputError for anything else.
std::vector<TimeWindow> windows_arg(const py::handle& object);

/// Station distances d [ft] given as numbers: each checked by Quantity::station (the message
/// names stations_ft[i]); at least one.
std::vector<double> stations_ft_arg(const py::handle& object);

/// Stations given by name or distance ("fwd", "cg", 65.21): the strings Aircraft::station_ft
/// reads (a number becomes its shortest round-trip text, so it reads back exactly).
std::vector<std::string> station_names_arg(const py::handle& object);

/// WindSpec::parse of a spec string, refusing a NUL byte (a file: spec holds a path).
WindSpec parse_wind_spec(const std::string& text);
/// A wind spec given as a string (parse_wind_spec) or a WindSpec.
WindSpec wind_spec_arg(const py::handle& object);

/// One DiscreteModel or a sequence of them; `single` says which it was.
std::vector<DiscreteModel> models_arg(const py::handle& object, bool& single);

/// run_study's result as a results.StudyResult (bind_study.cpp; compute_report_study's too).
py::object study_result(const StudyResult& r);
/// Validation rows as a list of results.ValidationRow (bind_validation.cpp).
py::list validation_rows(const std::vector<ValidationRow>& rows);

// ---- warnings --------------------------------------------------------------------------------

/// gustload.GustloadWarning (a UserWarning subclass), created by module.cpp.
void create_warning_type(py::module_& m);
/// Issues each message through Python's warnings.warn(message, GustloadWarning), attributed to
/// the Python line that called into gustload. Raises (error_already_set) when a warnings filter
/// turns them into errors.
void warn(const std::vector<std::string>& messages);

// ---- the components, in registration order ---------------------------------------------------

void bind_quantity(py::module_& m);
void bind_aircraft(py::module_& m);
void bind_coefficients(py::module_& m);
void bind_triangle_hold(py::module_& m);
void bind_model_summary(py::module_& m);
void bind_frequency_response(py::module_& m);
void bind_load_statistics(py::module_& m);
void bind_simulation(py::module_& m);
void bind_wind(py::module_& m);
void bind_study(py::module_& m);
void bind_flight_data(py::module_& m);
void bind_validation(py::module_& m);
void bind_report_study(py::module_& m);
void bind_batch(py::module_& m);
void bind_batch_files(py::module_& m);
void bind_streaming(py::module_& m);
void bind_output_file(py::module_& m);
void bind_cabin_envelope(py::module_& m);
void bind_hazard(py::module_& m);
void bind_forecast(py::module_& m);
void bind_edr(py::module_& m);
void bind_derive_wind(py::module_& m);
void bind_gust_loads(py::module_& m);
void bind_hazard_map(py::module_& m);

/// results.TurbulenceLoadsResult of the library's (bind_gust_loads.cpp; also the factors of a
/// hazard map, bind_hazard_map.cpp).
py::object turbulence_loads_result(const TurbulenceLoadsResult& r);
void bind_exceedance(py::module_& m);
void bind_psd(py::module_& m);

}  // namespace gustload::python
