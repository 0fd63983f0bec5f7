// User aircraft from a TOML file (schema: docs/aircraft-toml.md).
//
// The file declares its unit system (`units = "imperial"` or `"si"`); every number is converted
// here, once, to the paper's units (ft, ft^2, slug ft^2, lbf, ft/s, slug/ft^3, rad) with the exact
// factors of units.hpp. Every error names the file, line, column and key, and unknown keys are
// errors, so a typo never silently falls back to a default.
#include "gustload/io/aircraft_toml.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "base/suggest_internal.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/suggest.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/atmosphere.hpp"
#include "gustload/model/coefficients.hpp"

namespace gustload {
namespace {

enum class UnitSystem { kImperial, kSI };

// The physical dimensions a file may contain; each converts to one paper unit.
enum class Dimension { kLength, kArea, kInertia, kSpeed, kDensity, kWeightOrMass };

struct DimensionInfo {
  const char* imperial_unit;
  const char* si_unit;
  double si_to_paper;  // multiply an SI number by this to get the paper's unit
};

constexpr double kSquareFeetPerSquareMeter = units::kFeetPerMeter * units::kFeetPerMeter;

// SI mass m [kg] -> weight W = m g0 [N] -> [lbf].
constexpr double kPoundsForcePerKilogramOfMass =
    units::kStandardGravity_mps2 / units::kNewtonsPerPoundForce;

DimensionInfo info(Dimension q) {
  switch (q) {
    case Dimension::kLength:
      return {"ft", "m", units::kFeetPerMeter};
    case Dimension::kArea:
      return {"ft^2", "m^2", kSquareFeetPerSquareMeter};
    case Dimension::kInertia:
      return {"slug ft^2", "kg m^2", kSquareFeetPerSquareMeter / units::kKilogramsPerSlug};
    case Dimension::kSpeed:
      return {"ft/s", "m/s", units::kFeetPerMeter};
    case Dimension::kDensity:
      return {"slug/ft^3", "kg/m^3", 1.0 / units::kKilogramsPerCubicMeterPerSlugPerCubicFoot};
    case Dimension::kWeightOrMass:
      return {"lbf", "kg", kPoundsForcePerKilogramOfMass};
  }
  return {"?", "?", 1.0};
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

/// One TOML table being read: where it is, how to name it in messages, which keys it may have.
struct Section {
  const toml::table* table;
  std::string label;  // e.g. "[aircraft]", "[[condition]] #2 'R233-01'"
};

class Loader {
 public:
  explicit Loader(std::string path) : path_(std::move(path)) {}

  Aircraft load();

 private:
  std::string path_;
  UnitSystem system_ = UnitSystem::kImperial;

  std::string location(const toml::source_region& where) const {
    if (where.begin.line == 0) return path_;
    return fmt::format("{}:{}:{}", path_, where.begin.line, where.begin.column);
  }

  [[noreturn]] void fail(const toml::source_region& where, std::string_view message) const {
    throw InputError(fmt::format("{}: {}", location(where), message));
  }

  const char* unit(Dimension q) const {
    const DimensionInfo i = info(q);
    return system_ == UnitSystem::kSI ? i.si_unit : i.imperial_unit;
  }

  double to_paper(Dimension q, double value) const {
    return system_ == UnitSystem::kSI ? value * info(q).si_to_paper : value;
  }

  const char* system_name() const { return system_ == UnitSystem::kSI ? "si" : "imperial"; }

  void check_keys(const Section& s, std::initializer_list<std::string_view> allowed) const;
  const toml::node* find(const Section& s, std::string_view key) const { return s.table->get(key); }
  const toml::node& require(const Section& s, std::string_view key, std::string_view what) const;
  std::string string_value(const Section& s, std::string_view key, const toml::node& node) const;
  std::string name_value(const Section& s, const toml::node& node) const;
  double number_value(const Section& s, std::string_view key, const toml::node& node,
                      std::string_view unit, std::optional<Quantity> range) const;
  double converted(const Section& s, std::string_view key, const toml::node& node, Dimension d,
                   Quantity range) const;
  double physical(const Section& s, std::string_view key, Dimension d, Quantity range) const;
  std::optional<double> optional_physical(const Section& s, std::string_view key, Dimension d,
                                          Quantity range) const;
  double angle_rad(const Section& s, std::string_view key, const toml::node& node) const;
  void in_range_or_fail(const Section& s, std::string_view key, const toml::node& node,
                        Quantity range, double paper_value, double file_value,
                        std::string_view file_unit) const;
  const toml::array* array_of_tables(const toml::table& root, std::string_view key) const;

  void read_aircraft(const toml::table& root, Aircraft& a) const;
  void read_stations(const toml::table& root, Aircraft& a) const;
  void read_conditions(const toml::table& root, Aircraft& a) const;
  void read_certification(const toml::table& root, Aircraft& a) const;
  FlightCondition read_condition(const Section& s) const;
};

void Loader::check_keys(const Section& s, std::initializer_list<std::string_view> allowed) const {
  for (auto&& [key, node] : *s.table) {
    const std::string_view name = key.str();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string hint;
    if (system_ == UnitSystem::kSI && name == "weight" &&
        std::find(allowed.begin(), allowed.end(), "mass") != allowed.end()) {
      hint = " (SI files give the aircraft mass in kg as 'mass', not a weight)";
    } else if (system_ == UnitSystem::kImperial && name == "mass" &&
               std::find(allowed.begin(), allowed.end(), "weight") != allowed.end()) {
      hint = " (imperial files give the gross weight in lbf as 'weight', not a mass)";
    } else {
      std::string_view best;
      std::size_t best_distance = 3;  // suggest only close matches
      for (std::string_view candidate : allowed) {
        // A missing or extra unit suffix ("pitch_angle", "altitude_ft") counts as close.
        const bool suffix = (candidate.size() > name.size() && candidate.starts_with(name) &&
                             candidate[name.size()] == '_') ||
                            (name.size() > candidate.size() && name.starts_with(candidate) &&
                             name[candidate.size()] == '_');
        const std::size_t d = suffix ? 1 : edit_distance(name, candidate);
        if (d < best_distance) {
          best_distance = d;
          best = candidate;
        }
      }
      if (!best.empty()) hint = fmt::format(" (did you mean '{}'?)", best);
    }
    std::string list;
    for (std::string_view candidate : allowed) {
      list += fmt::format("{}{}", list.empty() ? "" : ", ", candidate);
    }
    const toml::source_region& where = key.source().begin.line != 0 ? key.source() : node.source();
    fail(where, fmt::format("{}: unknown key '{}'{}; allowed keys: {}", s.label, name, hint, list));
  }
}

const toml::node& Loader::require(const Section& s, std::string_view key,
                                  std::string_view what) const {
  const toml::node* node = find(s, key);
  if (node == nullptr) {
    fail(s.table->source(), fmt::format("{}: missing key '{}' ({})", s.label, key, what));
  }
  return *node;
}

std::string Loader::string_value(const Section& s, std::string_view key,
                                 const toml::node& node) const {
  const auto* text = node.as_string();
  if (text == nullptr) {
    fail(node.source(),
         fmt::format("{}: key '{}' must be a string, got {}", s.label, key, type_name(node)));
  }
  return text->get();
}

// A name (the aircraft's, a station's, a condition's): a non-empty string without control
// characters, which would end a line of a CSV header, a comment line or a gnuplot script.
std::string Loader::name_value(const Section& s, const toml::node& node) const {
  std::string name = string_value(s, "name", node);
  if (name.empty()) fail(node.source(), s.label + ": key 'name' must not be empty");
  require_no_control_characters(
      name, fmt::format("{}: {}: key 'name'", location(node.source()), s.label));
  return name;
}

double Loader::number_value(const Section& s, std::string_view key, const toml::node& node,
                            std::string_view unit_text, std::optional<Quantity> range) const {
  double value = 0;
  if (const auto* i = node.as_integer()) {
    value = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    value = f->get();
  } else {
    fail(node.source(), fmt::format("{}: key '{}' must be a number ({}), got {}", s.label, key,
                                    unit_text, type_name(node)));
  }
  if (!std::isfinite(value)) {
    fail(node.source(), fmt::format("{}: key '{}' must be a finite number ({}), got {}", s.label,
                                    key, unit_text, value));
  }
  if (range) in_range_or_fail(s, key, node, *range, value, value, unit_text);
  return value;
}

void Loader::in_range_or_fail(const Section& s, std::string_view key, const toml::node& node,
                              Quantity range, double paper_value, double file_value,
                              std::string_view file_unit) const {
  if (in_range(range, paper_value)) return;
  const QuantityInfo& q = quantity_info(range);
  std::string also;
  // The range in the file's unit too, when it is not the paper's (SI files, angles in deg).
  if (file_unit != q.unit && std::isfinite(paper_value) && paper_value != 0 && file_value != 0) {
    const double per_file_unit = paper_value / file_value;
    also = fmt::format(" = [{:.6g}, {:.6g}] {}", q.min / per_file_unit, q.max / per_file_unit,
                       file_unit);
  }
  fail(node.source(),
       fmt::format("{}: key '{}' = {} {} is out of range: {} must be within {}{}", s.label, key,
                   file_value, file_unit, q.name, range_text(range), also));
}

double Loader::converted(const Section& s, std::string_view key, const toml::node& node,
                         Dimension d, Quantity range) const {
  const double value = number_value(s, key, node, unit(d), std::nullopt);
  const double paper = to_paper(d, value);
  in_range_or_fail(s, key, node, range, paper, value, unit(d));
  return paper;
}

double Loader::physical(const Section& s, std::string_view key, Dimension d, Quantity range) const {
  const std::string what = fmt::format("{}, {} units", unit(d), system_name());
  return converted(s, key, require(s, key, what), d, range);
}

std::optional<double> Loader::optional_physical(const Section& s, std::string_view key, Dimension d,
                                                Quantity range) const {
  const toml::node* node = find(s, key);
  if (node == nullptr) return std::nullopt;
  return converted(s, key, *node, d, range);
}

double Loader::angle_rad(const Section& s, std::string_view key, const toml::node& node) const {
  const double deg = number_value(s, key, node, "deg", std::nullopt);
  const double rad = deg * units::kRadiansPerDegree;
  in_range_or_fail(s, key, node, Quantity::attitude_angle, rad, deg, "deg");
  return rad;
}

const toml::array* Loader::array_of_tables(const toml::table& root, std::string_view key) const {
  const toml::node* node = root.get(key);
  if (node == nullptr) return nullptr;
  const toml::array* array = node->as_array();
  if (array == nullptr || !array->is_array_of_tables()) {
    // An empty inline array is an empty list; anything else is the wrong shape.
    if (array != nullptr && array->empty()) return array;
    fail(node->source(),
         fmt::format("key '{}' must be an array of tables, each written [[{}]], got {}", key, key,
                     type_name(*node)));
  }
  return array;
}

void Loader::read_aircraft(const toml::table& root, Aircraft& a) const {
  const toml::node* node = root.get("aircraft");
  if (node == nullptr) {
    fail(root.source(),
         "missing table [aircraft] (name, wing_area, mean_aerodynamic_chord, "
         "pitch_inertia or radius_of_gyration)");
  }
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    fail(node->source(),
         fmt::format("'aircraft' must be a table [aircraft], got {}", type_name(*node)));
  }
  const Section s{table, "[aircraft]"};
  check_keys(
      s, {"name", "wing_area", "mean_aerodynamic_chord", "pitch_inertia", "radius_of_gyration"});
  a.name = name_value(s, require(s, "name", "the aircraft's name, a string"));
  a.wing_area_ft2 = physical(s, "wing_area", Dimension::kArea, Quantity::wing_area);
  a.mean_aerodynamic_chord_ft =
      physical(s, "mean_aerodynamic_chord", Dimension::kLength, Quantity::chord);
  a.pitch_inertia_slugft2 =
      optional_physical(s, "pitch_inertia", Dimension::kInertia, Quantity::pitch_inertia);
  a.radius_of_gyration_ft =
      optional_physical(s, "radius_of_gyration", Dimension::kLength, Quantity::radius_of_gyration);
  if (!a.pitch_inertia_slugft2 && !a.radius_of_gyration_ft) {
    fail(table->source(),
         fmt::format("[aircraft]: missing key 'pitch_inertia' ({}) or 'radius_of_gyration' ({})",
                     unit(Dimension::kInertia), unit(Dimension::kLength)));
  }
  if (a.pitch_inertia_slugft2 && a.radius_of_gyration_ft) {
    fail(find(s, "radius_of_gyration")->source(),
         "[aircraft]: give either 'pitch_inertia' or 'radius_of_gyration', not both (they would "
         "disagree at all but one weight)");
  }
}

void Loader::read_stations(const toml::table& root, Aircraft& a) const {
  const toml::array* array = array_of_tables(root, "station");
  if (array == nullptr) return;
  std::vector<const toml::node*> name_nodes;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& table = *array->get(i)->as_table();
    Section s{&table, fmt::format("[[station]] #{}", i + 1)};
    check_keys(s, {"name", "d"});
    const toml::node& name_node = require(s, "name", "the station's name, a string");
    Station station;
    station.name = name_value(s, name_node);
    s.label = fmt::format("[[station]] #{} '{}'", i + 1, station.name);
    if (station_name_reads_as_distance(station.name)) {
      fail(name_node.source(),
           fmt::format("{}: a station name must not be a number (a number given as a station "
                       "means d in ft)",
                       s.label));
    }
    for (std::size_t j = 0; j < a.stations.size(); ++j) {
      if (a.stations[j].name == station.name) {
        fail(name_node.source(),
             fmt::format("{}: duplicate station name (first defined at line {})", s.label,
                         name_nodes[j]->source().begin.line));
      }
    }
    station.d_ft = physical(s, "d", Dimension::kLength, Quantity::station);
    if (station.name == "cg" && station.d_ft != 0.0) {
      fail(find(s, "d")->source(),
           fmt::format("{}: the station 'cg' is the centre of gravity, d = 0; got {}", s.label,
                       station.d_ft));
    }
    name_nodes.push_back(&name_node);
    a.stations.push_back(station);
  }
}

FlightCondition Loader::read_condition(const Section& s) const {
  FlightCondition c;
  const bool si = system_ == UnitSystem::kSI;
  const char* weight_key = si ? "mass" : "weight";
  check_keys(s, {"name", "description", "altitude", "density", weight_key, "true_airspeed",
                 "pitch_angle_deg", "angle_of_attack_deg", "cg_percent_mac",
                 "indicated_airspeed_kt", "pitch_inertia", "derivatives"});
  c.name = string_value(s, "name", *find(s, "name"));  // presence checked by the caller
  if (const toml::node* d = find(s, "description"))
    c.description = string_value(s, "description", *d);

  const toml::node* altitude = find(s, "altitude");
  const toml::node* density = find(s, "density");
  if (altitude == nullptr && density == nullptr) {
    fail(s.table->source(),
         fmt::format("{}: missing key 'altitude' ({}, geopotential, for the 1976 U.S. Standard "
                     "Atmosphere) or 'density' ({})",
                     s.label, unit(Dimension::kLength), unit(Dimension::kDensity)));
  }
  if (density != nullptr) {
    c.density_slugft3 = converted(s, "density", *density, Dimension::kDensity, Quantity::density);
  }
  if (altitude != nullptr) {
    c.altitude_ft = converted(s, "altitude", *altitude, Dimension::kLength, Quantity::altitude);
  }
  if (si) {
    c.weight_lbf = physical(s, "mass", Dimension::kWeightOrMass, Quantity::weight);
  } else {
    c.weight_lbf = physical(s, "weight", Dimension::kWeightOrMass, Quantity::weight);
  }
  c.true_airspeed_ftps = physical(s, "true_airspeed", Dimension::kSpeed, Quantity::true_airspeed);
  c.pitch_angle_rad =
      angle_rad(s, "pitch_angle_deg", require(s, "pitch_angle_deg", "trim pitch angle, deg"));
  if (const toml::node* n = find(s, "angle_of_attack_deg")) {
    c.angle_of_attack_rad = angle_rad(s, "angle_of_attack_deg", *n);
  }
  if (const toml::node* n = find(s, "cg_percent_mac")) {
    c.cg_percent_mac = number_value(s, "cg_percent_mac", *n, "% of the mean aerodynamic chord",
                                    Quantity::cg_position);
  }
  if (const toml::node* n = find(s, "indicated_airspeed_kt")) {
    c.indicated_airspeed_kt =
        number_value(s, "indicated_airspeed_kt", *n, "kt", Quantity::indicated_airspeed);
  }
  c.pitch_inertia_slugft2 =
      optional_physical(s, "pitch_inertia", Dimension::kInertia, Quantity::pitch_inertia);

  const toml::node& dnode =
      require(s, "derivatives", "a table with CLa, CLad, CLq, CMa, CMad, CMq, per rad");
  const toml::table* dtable = dnode.as_table();
  if (dtable == nullptr) {
    fail(dnode.source(),
         fmt::format("{}: key 'derivatives' must be a table, got {}", s.label, type_name(dnode)));
  }
  const Section ds{dtable, s.label + " derivatives"};
  check_keys(ds, {"CLa", "CLad", "CLq", "CMa", "CMad", "CMq"});
  auto derivative = [&](std::string_view key) {
    return number_value(ds, key, require(ds, key, "nondimensional derivative, per rad"), "1/rad",
                        Quantity::derivative);
  };
  c.derivatives.CL_alpha = number_value(ds, "CLa", require(ds, "CLa", "lift-curve slope, per rad"),
                                        "1/rad", Quantity::lift_curve_slope);
  c.derivatives.CL_alphadot = derivative("CLad");
  c.derivatives.CL_q = derivative("CLq");
  c.derivatives.CM_alpha = derivative("CMa");
  c.derivatives.CM_alphadot = derivative("CMad");
  c.derivatives.CM_q = derivative("CMq");
  return c;
}

void Loader::read_conditions(const toml::table& root, Aircraft& a) const {
  const toml::array* array = array_of_tables(root, "condition");
  if (array == nullptr || array->empty()) {
    fail(root.source(), "no flight condition: add at least one [[condition]] table");
  }
  std::vector<const toml::node*> name_nodes;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& table = *array->get(i)->as_table();
    Section s{&table, fmt::format("[[condition]] #{}", i + 1)};
    const toml::node& name_node = require(s, "name", "the condition's name, a string");
    const std::string name = name_value(s, name_node);
    s.label = fmt::format("[[condition]] #{} '{}'", i + 1, name);
    for (std::size_t j = 0; j < a.conditions.size(); ++j) {
      if (a.conditions[j].name == name) {
        fail(name_node.source(),
             fmt::format("{}: duplicate condition name (first defined at line {})", s.label,
                         name_nodes[j]->source().begin.line));
      }
    }
    FlightCondition c = read_condition(s);
    // The models' own validation, so anything it rejects fails now, with the file named.
    try {
      (void)check_stability(resolve(a, c));
    } catch (const InputError& e) {
      fail(table.source(), fmt::format("{}: {}", s.label, e.what()));
    }
    name_nodes.push_back(&name_node);
    a.conditions.push_back(std::move(c));
  }
}

// [certification]: the design weights (imperial, lbf) or masses (SI, kg) and Z_mo of the flight
// profile alleviation factor F_g (CS-25.341(a)(6)); all four keys or none.
void Loader::read_certification(const toml::table& root, Aircraft& a) const {
  const toml::node* node = root.get("certification");
  if (node == nullptr) return;
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    fail(node->source(),
         fmt::format("'certification' must be a table [certification], got {}", type_name(*node)));
  }
  const Section s{table, "[certification]"};
  const bool si = system_ == UnitSystem::kSI;
  const char* mtow = si ? "max_takeoff_mass" : "max_takeoff_weight";
  const char* mlw = si ? "max_landing_mass" : "max_landing_weight";
  const char* mzfw = si ? "max_zero_fuel_mass" : "max_zero_fuel_weight";
  check_keys(s, {mtow, mlw, mzfw, "max_operating_altitude"});
  CertificationData d;
  d.max_takeoff_weight_lbf = physical(s, mtow, Dimension::kWeightOrMass, Quantity::weight);
  d.max_landing_weight_lbf = physical(s, mlw, Dimension::kWeightOrMass, Quantity::weight);
  d.max_zero_fuel_weight_lbf = physical(s, mzfw, Dimension::kWeightOrMass, Quantity::weight);
  d.max_operating_altitude_ft =
      physical(s, "max_operating_altitude", Dimension::kLength, Quantity::operating_altitude);
  if (d.max_landing_weight_lbf > d.max_takeoff_weight_lbf) {
    fail(find(s, mlw)->source(),
         fmt::format("[certification]: '{}' must not exceed '{}' (R1 = MLW/MTOW <= 1)", mlw, mtow));
  }
  if (d.max_zero_fuel_weight_lbf > d.max_landing_weight_lbf) {
    fail(find(s, mzfw)->source(),
         fmt::format("[certification]: '{}' must not exceed '{}' (fuel cannot be negative)", mzfw,
                     mlw));
  }
  a.certification = d;
}

// toml++ 3.3 (Debian 12) reaches TOML_UNREACHABLE -- undefined behaviour in the release library --
// in is_non_ascii_horizontal_whitespace() for the code points U+00A1..U+0499, U+2C5E..U+3057
// except U+3000, and U+FB26..U+FEFE: the blocks 0, 11 and 63 of 0x3FA code points from U+00A0 that
// its lookup table leaves to a switch without their case (found by fuzz/aircraft_toml). They are
// refused before the parser sees them, naming line and column; outside them the text goes through.
void refuse_parser_defect_characters(const std::string& path, const std::string& text) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    std::size_t n = b < 0x80           ? 1
                    : (b >> 5) == 0x6  ? 2
                    : (b >> 4) == 0xE  ? 3
                    : (b >> 3) == 0x1E ? 4
                                       : 1;
    if (i + n > text.size()) n = 1;
    char32_t c = n == 1 ? b : n == 2 ? (b & 0x1F) : n == 3 ? (b & 0x0F) : (b & 0x07);
    for (std::size_t k = 1; k < n; ++k)
      c = (c << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    if ((c >= 0xA1 && c <= 0x499) || (c >= 0x2C5E && c <= 0x3057 && c != 0x3000) ||
        (c >= 0xFB26 && c <= 0xFEFE)) {
      throw InputError(fmt::format(
          "{}:{}:{}: the character U+{:04X} is not accepted in an aircraft file (the TOML parser "
          "mishandles it); remove it or write it as \\u{:04X} inside a string",
          path, line, column, static_cast<unsigned>(c), static_cast<unsigned>(c)));
    }
    if (b == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

Aircraft Loader::load() {
  errno = 0;
  std::ifstream in(path_, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("{}: cannot open the aircraft file for reading{}", path_,
                                 errno != 0 ? fmt::format(": {}", std::strerror(errno)) : ""));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read the aircraft file", path_));
  const std::string text = buffer.str();

  refuse_parser_defect_characters(path_, text);
  toml::table root;
  try {
    root = toml::parse(text, path_);
  } catch (const toml::parse_error& e) {
    fail(e.source(), fmt::format("TOML syntax error: {}", e.description()));
  }

  const Section top{&root, "top level"};
  check_keys(top, {"units", "aircraft", "station", "condition", "certification"});
  const toml::node& units_node =
      require(top, "units", "the file's unit system: units = \"imperial\" or units = \"si\"");
  const std::string system = ascii_lower(string_value(top, "units", units_node));
  if (system == "imperial") {
    system_ = UnitSystem::kImperial;
  } else if (system == "si") {
    system_ = UnitSystem::kSI;
  } else {
    fail(units_node.source(),
         fmt::format("key 'units': unknown unit system '{}' (use \"imperial\" or \"si\")",
                     units_node.as_string()->get()));
  }

  Aircraft a;
  a.source = path_;
  read_aircraft(root, a);
  read_stations(root, a);
  read_conditions(root, a);
  read_certification(root, a);
  return a;
}

}  // namespace

Aircraft load_aircraft_toml(const std::string& path) { return Loader(path).load(); }

}  // namespace gustload
