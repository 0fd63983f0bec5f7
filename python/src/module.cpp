// Python interface of gustload (pybind11 + NumPy): the module gustload._gustload, re-exported by
// the package gustload (python/gustload/__init__.py). docs/python.md is the user's guide.
//
// Conventions kept from the C++ API: the paper's units (ft, ft/s, s, g, slug, rad), station d
// positive FORWARD of the c.g., w_g and loads dn positive DOWN. Arrays go in and out as float64
// NumPy arrays, results as the typed results of gustload.results (python/gustload/results.py,
// filled from the library's structs; the type stubs are python/gustload/_gustload.pyi); every
// per-sample loop runs in C++. gustload::InputError becomes the Python exception
// gustload.InputError (a ValueError) with the library's message, std::out_of_range an IndexError;
// the library's non-fatal findings are returned in warnings lists and issued as
// gustload.GustloadWarning (common.hpp).
//
// One bind_<component>.cpp per library component (include/gustload/<component>.hpp).
#include "common.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/units.hpp"

PYBIND11_MODULE(_gustload, m) {
  namespace gp = gustload::python;
  m.doc() =
      "gustload: aircraft normal-acceleration prediction due to vertical gusts (Buck & Newman "
      "2006). Units: ft, ft/s, s, g; d positive forward; w_g and dn positive down.";
  gp::py::register_exception<gustload::InternalError>(m, "InternalError", PyExc_RuntimeError);
  gp::py::register_exception<gustload::InputError>(m, "InputError", PyExc_ValueError);
  gp::create_warning_type(m);
  gp::bind_quantity(m);
  gp::bind_aircraft(m);
  gp::bind_coefficients(m);
  gp::bind_triangle_hold(m);
  gp::bind_model_summary(m);
  gp::bind_frequency_response(m);
  gp::bind_load_statistics(m);
  gp::bind_simulation(m);
  gp::bind_wind(m);
  gp::bind_study(m);
  gp::bind_flight_data(m);
  gp::bind_validation(m);
  gp::bind_report_study(m);
  gp::bind_batch(m);
  gp::bind_batch_files(m);
  gp::bind_streaming(m);
  gp::bind_output_file(m);
  gp::bind_cabin_envelope(m);
  gp::bind_hazard(m);
  gp::bind_forecast(m);
  gp::bind_edr(m);
  gp::bind_derive_wind(m);
  gp::bind_gust_loads(m);
  gp::bind_hazard_map(m);
  gp::bind_exceedance(m);
  gp::bind_psd(m);
  m.attr("G0_FTPS2") = gustload::units::kStandardGravity_ftps2;
  m.attr("__version__") = GUSTLOAD_VERSION;
}
