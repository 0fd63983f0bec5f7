// hazard_map.hpp: a radar turbulence field (a file, or range/azimuth/sigma_w arrays) to the rms
// cabin load per cell, as results.HazardMapResult with the grid arrays shaped as the grid (the
// numbers of `gustload hazard-map --format json`, whose flat lists are these arrays raveled).
#include "common.hpp"
#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/hazard_map_file.hpp"

namespace gustload::python {
namespace {

py::array_t<double> grid_array(const std::vector<double>& v, const std::vector<py::ssize_t>& shape,
                               std::size_t offset = 0) {
  py::array_t<double> out(shape);
  std::copy(v.begin() + static_cast<long>(offset),
            v.begin() + static_cast<long>(offset + static_cast<std::size_t>(out.size())),
            out.mutable_data());
  return out;
}

py::object hazard_map_result(const TurbulenceField& field, const HazardMapResult& r) {
  std::vector<py::ssize_t> shape;
  py::list axes;
  for (const ScanAxis& a : field.axes) {
    shape.push_back(static_cast<py::ssize_t>(a.values.size()));
    py::dict d;
    d["role"] = scan_axis_role_name(a.role);
    d["name"] = a.name;
    d["units"] = a.units;
    d["to_library"] = a.to_library;
    d["values"] = copy_array(a.values);
    axes.append(make_result("ScanAxis", d));
  }
  py::list zones;
  for (std::size_t z = 0; z < r.zones.size(); ++z) {
    const TurbulenceLoadsRow& row = r.factors.rows[r.zones[z]];
    py::dict d;
    put_model(d, row.spec);
    d["station_ft"] = row.station_ft;
    d["station"] = row.station_name;
    d["a_bar_g_per_ftps"] = row.a_bar_g_per_ftps;
    d["sigma_dn_g"] = grid_array(r.sigma_dn_g, shape, z * r.cells);
    zones.append(make_result("HazardMapZone", d));
  }
  py::dict d;
  d["source"] = field.source;
  d["variable"] = field.variable;
  d["sigma_w_units"] = field.units;
  d["factors"] = turbulence_loads_result(r.factors);
  d["axes"] = axes;
  d["zones"] = zones;
  d["worst_row"] = r.worst_row;
  d["worst_a_bar_g_per_ftps"] = r.worst_a_bar_g_per_ftps();
  d["cells"] = r.cells;
  d["missing_cells"] = r.missing_cells;
  d["sigma_w_ftps"] = grid_array(field.sigma_w_ftps, shape);
  d["worst_sigma_dn_g"] = grid_array(r.worst_sigma_dn_g, shape);
  d["class_names"] = r.class_names;
  d["class_thresholds_g"] = copy_array(r.class_thresholds_g);
  py::array_t<std::int64_t> counts(static_cast<py::ssize_t>(r.class_counts.size()));
  std::copy(r.class_counts.begin(), r.class_counts.end(), counts.mutable_data());
  d["class_counts"] = counts;
  py::array_t<std::int8_t> classes(r.class_index.empty() ? std::vector<py::ssize_t>{0} : shape);
  std::copy(r.class_index.begin(), r.class_index.end(), classes.mutable_data());
  d["class_index"] = classes;
  d["worst_cell"] = r.worst_cell ? py::cast(*r.worst_cell) : py::none();
  return make_result("HazardMapResult", d);
}

}  // namespace

void bind_hazard_map(py::module_& m) {
  const HazardMapRequest defaults;
  m.def(
      "hazard_map",
      [](const Aircraft& aircraft, std::optional<std::string> field, const std::string& variable,
         const py::handle& range_ft, const py::handle& azimuth_deg, const py::handle& sigma_w_ftps,
         std::string condition, std::vector<ModelSpec> models, const py::handle& stations,
         std::optional<double> from_ft, std::optional<double> to_ft, double step_ft,
         double scale_ft, std::optional<double> max_frequency_hz,
         std::optional<std::string> thresholds) {
        const bool arrays =
            !range_ft.is_none() || !azimuth_deg.is_none() || !sigma_w_ftps.is_none();
        if (field.has_value() == arrays) {
          throw InputError(
              "hazard_map: give field (a NetCDF or CSV file) or range_ft, azimuth_deg and "
              "sigma_w_ftps (arrays), not both");
        }
        TurbulenceField f;
        if (field) {
          f = read_turbulence_field(path_arg(*field, "field"), variable);
        } else {
          const std::vector<double> r = vector_of(range_ft, "range_ft");
          const std::vector<double> a = vector_of(azimuth_deg, "azimuth_deg");
          const DoubleArray s = real_array_arg(sigma_w_ftps, "sigma_w_ftps");
          if (s.ndim() != 2 || static_cast<std::size_t>(s.shape(0)) != r.size() ||
              static_cast<std::size_t>(s.shape(1)) != a.size()) {
            throw InputError(fmt::format(
                "hazard_map: sigma_w_ftps must be [range, azimuth] = [{}, {}] (NaN: missing)",
                r.size(), a.size()));
          }
          f = TurbulenceField::polar(r, a, to_vector(s));
        }
        HazardMapRequest request;
        request.condition = std::move(condition);
        request.models = std::move(models);
        if (from_ft.has_value() != to_ft.has_value()) {
          throw InputError("hazard_map: give both from_ft and to_ft (the cabin mode) or neither");
        }
        if (from_ft) {
          request.cabin = CabinGrid{*from_ft, *to_ft, step_ft};
        } else {
          request.stations = station_names_arg(stations);
        }
        request.scale_ft = scale_ft;
        request.max_frequency_hz = max_frequency_hz;
        if (thresholds) request.thresholds = SeverityThresholds::parse(*thresholds);
        return hazard_map_result(f, hazard_map(aircraft, f, request));
      },
      "aircraft"_a, py::kw_only(), "field"_a = py::none(), "variable"_a = "sigma_w",
      "range_ft"_a = py::none(), "azimuth_deg"_a = py::none(), "sigma_w_ftps"_a = py::none(),
      "condition"_a = "", "models"_a, "stations"_a = defaults.stations, "from_ft"_a = py::none(),
      "to_ft"_a = py::none(), "step_ft"_a = CabinGrid{}.step_ft, "scale_ft"_a = defaults.scale_ft,
      "max_frequency_hz"_a = defaults.max_frequency_hz, "thresholds"_a = py::none(),
      "The rms cabin load per cell of a radar turbulence field (`gustload hazard-map`): "
      "sigma_dn = A-bar sigma_w, A-bar of turbulence_loads once per model and station. The "
      "field is a file (NetCDF or CSV, docs/turbulence.md) or arrays range_ft, azimuth_deg and "
      "sigma_w_ftps [range, azimuth] (NaN: missing). from_ft/to_ft/step_ft: along the cabin "
      "(each model's worst station kept). A HazardMapResult: factors (the A-bar table), axes, "
      "zones (sigma_dn_g shaped as the grid), worst_row, sigma_w_ftps, worst_sigma_dn_g, "
      "class_names, class_counts, class_index (-1: missing), missing_cells, worst_cell.");
}

}  // namespace gustload::python
