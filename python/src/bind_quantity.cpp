// quantity.hpp: one validated range per quantity a user gives (the table of docs/cli.md).
#include "common.hpp"
#include "gustload/base/quantity.hpp"

namespace gustload::python {

void bind_quantity(py::module_& m) {
  // Every enumerator (tests/test_quantity.py checks that none is missing against quantities()).
  py::enum_<Quantity>(m, "Quantity", "A quantity a user gives, with one range (quantities()).")
      .value("time_step", Quantity::time_step, "h, s")
      .value("duration", Quantity::duration, "length of a synthetic wind, s (0: natural)")
      .value("lag", Quantity::lag, "model 4 aerodynamic lag L, 1/s")
      .value("station", Quantity::station, "d, ft from the c.g., positive forward")
      .value("true_airspeed", Quantity::true_airspeed, "u0, ft/s")
      .value("altitude", Quantity::altitude, "geopotential altitude, ft")
      .value("density", Quantity::density, "air density, slug/ft^3")
      .value("weight", Quantity::weight, "gross weight W, lbf")
      .value("wing_area", Quantity::wing_area, "S, ft^2")
      .value("chord", Quantity::chord, "mean aerodynamic chord, ft")
      .value("pitch_inertia", Quantity::pitch_inertia, "I_yy, slug ft^2")
      .value("radius_of_gyration", Quantity::radius_of_gyration, "k_y, ft")
      .value("attitude_angle", Quantity::attitude_angle, "trim pitch angle or angle of attack, rad")
      .value("derivative", Quantity::derivative, "nondimensional stability derivative, 1/rad")
      .value("lift_curve_slope", Quantity::lift_curve_slope, "CL_alpha, 1/rad")
      .value("cg_position", Quantity::cg_position, "centre of gravity, % mean aerodynamic chord")
      .value("indicated_airspeed", Quantity::indicated_airspeed, "kt")
      .value("max_gap", Quantity::max_gap, "largest time between samples of a record, s")
      .value("time_offset", Quantity::time_offset, "wind time minus flight-record time, s")
      .value("time_stamp", Quantity::time_stamp, "a time in a record or a window bound, s")
      .value("distance_stamp", Quantity::distance_stamp, "a distance index of a wind record, ft")
      .value("gust_velocity", Quantity::gust_velocity, "w_g or a gust amplitude, ft/s")
      .value("turbulence_sigma", Quantity::turbulence_sigma, "sigma_w, ft/s")
      .value("turbulence_scale", Quantity::turbulence_scale, "L_w, ft")
      .value("gust_gradient", Quantity::gust_gradient, "H of a 1-cosine gust, ft")
      .value("frequency", Quantity::frequency, "a sine gust's frequency, Hz")
      .value("acceleration", Quantity::acceleration, "a recorded load increment, g")
      .value("threads", Quantity::threads, "worker threads (0: every core), count")
      .value("lag_grid_density", Quantity::lag_grid_density, "points per decade of a lag scan")
      .value("record_count", Quantity::record_count, "synthetic records of a batch, count")
      .value("vane_offset", Quantity::vane_offset,
             "l, distance of the flow-angle vane ahead of the c.g., ft")
      .value("flow_angle", Quantity::flow_angle, "a recorded angle of attack or of sideslip, rad")
      .value("pitch_attitude", Quantity::pitch_attitude, "a recorded pitch angle theta, rad")
      .value("roll_attitude", Quantity::roll_attitude, "a recorded roll angle phi, rad")
      .value("vertical_speed", Quantity::vertical_speed,
             "a recorded inertial vertical speed hdot, ft/s, positive up")
      .value("body_rate", Quantity::body_rate,
             "a recorded body-axis rotation rate (pitch q, yaw r), rad/s")
      .value("station_step", Quantity::station_step,
             "spacing of a station grid along the cabin, ft")
      .value("hazard_window", Quantity::hazard_window,
             "length of the trailing window of a hazard metric, s")
      .value("load_threshold", Quantity::load_threshold, "a severity threshold on a load metric, g")
      .value("eddy_dissipation", Quantity::eddy_dissipation,
             "EDR = eps^(1/3), m^(2/3)/s (SI, as ICAO reports it)")
      .value("edr_window", Quantity::edr_window, "length of the windows of an EDR estimate, s")
      .value("alleviation_factor", Quantity::alleviation_factor,
             "F_g, flight profile alleviation factor of CS-25.341(a)(6)")
      .value("operating_altitude", Quantity::operating_altitude,
             "Z_mo, maximum operating altitude, ft")
      .value("angular_frequency", Quantity::angular_frequency,
             "omega of a frequency response, rad/s")
      .value("radar_range", Quantity::radar_range, "distance of a radar cell, ft")
      .value("scan_angle", Quantity::scan_angle, "azimuth or elevation of a radar cell, deg")
      .value("load_level", Quantity::load_level,
             "a level of an exceedance count, or its dead band, g")
      .value("filter_order", Quantity::filter_order,
             "order N of a record's Butterworth filter (EDR sampling), count")
      .value("psd_segment", Quantity::psd_segment, "length of a Welch PSD segment, s")
      .value("psd_overlap", Quantity::psd_overlap,
             "overlap of consecutive Welch segments, % of a segment")
      .value("percentile", Quantity::percentile, "a percentile of a distribution, %");

  py::class_<QuantityInfo>(m, "QuantityInfo", "One row of the quantity table.")
      .def_readonly("quantity", &QuantityInfo::quantity)
      .def_readonly("name", &QuantityInfo::name, "'time step h'")
      .def_readonly("unit", &QuantityInfo::unit, "'s' ('' when nondimensional)")
      .def_readonly("min", &QuantityInfo::min, "smallest accepted value (inclusive)")
      .def_readonly("max", &QuantityInfo::max, "largest accepted value (inclusive)")
      .def_readonly("integer", &QuantityInfo::integer, "whole numbers only")
      .def_readonly("reason", &QuantityInfo::reason, "why these bounds")
      .def("__repr__", [](const QuantityInfo& q) {
        return "<QuantityInfo " + std::string(q.name) + " " + range_text(q.quantity) + ">";
      });

  m.def(
      "quantities",
      [] {
        const auto table = quantities();
        return std::vector<QuantityInfo>(table.begin(), table.end());
      },
      "Every quantity's range, in the order of the Quantity enum (docs/cli.md prints this table).");
  m.def("quantity_info", &quantity_info, "quantity"_a, py::return_value_policy::copy);
  m.def("in_range", &in_range, "quantity"_a, "value"_a,
        "True when value is finite, within [min, max] and whole where the quantity is an integer.");
  m.def("check_quantity", &check_quantity, "quantity"_a, "value"_a, "where"_a = "",
        "value if in_range, else InputError 'NAME = VALUE UNIT is out of range: it must be within "
        "[MIN, MAX] UNIT' (or 'must be a finite number' / 'a whole number'), prefixed by where.");
  m.def("range_text", &range_text, "quantity"_a, "The range as text: '[1e-05, 10] s'.");
  m.def("with_unit", &with_unit, "quantity"_a, "value"_a, "A number with its unit: '0.02 s'.");
}

}  // namespace gustload::python
