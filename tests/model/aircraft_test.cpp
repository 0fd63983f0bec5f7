// The built-in Boeing 757-200 against the paper (Buck & Newman 2006: text p. 2, Table 1, Table 3,
// Results section), resolve() validation, and condition/station lookup.
#include "gustload/model/aircraft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <string>

#include "gustload/base/errors.hpp"
#include "gustload/model/atmosphere.hpp"

namespace {

using gustload::Aircraft;
using gustload::FlightCondition;
using gustload::InputError;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(BuiltInB757, GeometryAndInertiaAreThePapers) {
  const Aircraft& a = gustload::boeing_757_200();
  EXPECT_EQ(a.name, "B757-200");
  // Text: "mean aerodynamic chord (mac) of 16 ft 7.7 in., ... gross wing area of 1,951 ft^2".
  EXPECT_EQ(a.wing_area_ft2, 1951.0);
  EXPECT_DOUBLE_EQ(a.mean_aerodynamic_chord_ft, 199.7 / 12.0);
  // Table 1: pitch inertia 4,661,000 slug ft^2 for every condition (given once, no override).
  ASSERT_TRUE(a.pitch_inertia_slugft2.has_value());
  EXPECT_EQ(*a.pitch_inertia_slugft2, 4.661e6);
  EXPECT_FALSE(a.radius_of_gyration_ft.has_value());
  for (const auto& c : a.conditions) EXPECT_FALSE(c.pitch_inertia_slugft2.has_value()) << c.name;
}

TEST(BuiltInB757, StationsAreTheAccelerometerStationsOfTheResults) {
  // Results: "center of gravity at d ~ 0 ft, forward station at d ~ +65.21 ft, and aft station
  // at d ~ -52.89 ft".
  const Aircraft& a = gustload::boeing_757_200();
  EXPECT_EQ(a.station_ft("fwd"), 65.21);
  EXPECT_EQ(a.station_ft("cg"), 0.0);
  EXPECT_EQ(a.station_ft("aft"), -52.89);
  EXPECT_EQ(a.stations.size(), 3u);
}

struct Table1And3Row {
  const char* name;
  const char* turbulence;
  double altitude_ft, weight_lbf, cg_percent_mac, ias_kt, tas_ftps, alpha_deg, theta_deg;
  double CLa, CLad, CLq, CMa, CMad, CMq;
};

// Transcribed from the paper's Table 1 (test conditions) and Table 3 (derivatives, per rad),
// independently of src/model/aircraft.cpp.
constexpr Table1And3Row kPaperRows[] = {
    {"R191-06", "Severe", 33000, 177600, 19.27, 279.0, 771.00, 2.0200, 2.0200, 6.970, -7.360, 12.06,
     -2.361, -16.23, -37.88},
    {"R233-01", "Severe", 30000, 190000, 18.00, 290.0, 761.89, 2.0876, 2.0876, 6.775, -7.222, 11.64,
     -2.260, -15.21, -36.94},
    {"R233-04", "Moderate and low altitude", 15000, 180000, 18.00, 290.0, 606.60, 2.187, 2.187,
     5.564, -6.291, 9.617, -2.033, -11.52, -32.65},
    {"R235-02", "Moderate", 25000, 180000, 18.00, 290.0, 705.26, 2.0463, 2.0463, 6.005, -6.720,
     10.52, -2.129, -13.21, -34.75},
    {"R235-05", "Moderate", 20000, 170000, 18.00, 290.0, 653.62, 1.9556, 1.9556, 5.757, -6.465,
     9.99, -2.068, -12.20, -33.56},
    {"R240-09", "Extreme", 25000, 180000, 18.00, 290.0, 705.26, 2.0463, 2.0463, 6.005, -6.720,
     10.52, -2.129, -13.21, -34.75},
};

TEST(BuiltInB757, ConditionsAreTable1AndDerivativesAreTable3) {
  const Aircraft& a = gustload::boeing_757_200();
  ASSERT_EQ(a.conditions.size(), std::size(kPaperRows));
  for (std::size_t i = 0; i < std::size(kPaperRows); ++i) {
    const Table1And3Row& r = kPaperRows[i];
    const FlightCondition& c = a.conditions[i];
    SCOPED_TRACE(r.name);
    EXPECT_EQ(c.name, r.name);
    EXPECT_EQ(c.description, r.turbulence);
    ASSERT_TRUE(c.altitude_ft.has_value());
    EXPECT_EQ(*c.altitude_ft, r.altitude_ft);
    EXPECT_FALSE(c.density_slugft3.has_value());  // from the standard atmosphere
    EXPECT_EQ(c.weight_lbf, r.weight_lbf);
    EXPECT_EQ(*c.cg_percent_mac, r.cg_percent_mac);
    EXPECT_EQ(*c.indicated_airspeed_kt, r.ias_kt);
    EXPECT_EQ(c.true_airspeed_ftps, r.tas_ftps);
    EXPECT_DOUBLE_EQ(*c.angle_of_attack_rad, r.alpha_deg * kDeg);
    EXPECT_DOUBLE_EQ(c.pitch_angle_rad, r.theta_deg * kDeg);
    EXPECT_EQ(c.derivatives.CL_alpha, r.CLa);
    EXPECT_EQ(c.derivatives.CL_alphadot, r.CLad);
    EXPECT_EQ(c.derivatives.CL_q, r.CLq);
    EXPECT_EQ(c.derivatives.CM_alpha, r.CMa);
    EXPECT_EQ(c.derivatives.CM_alphadot, r.CMad);
    EXPECT_EQ(c.derivatives.CM_q, r.CMq);
  }
}

TEST(Resolve, R19106GivesMassInertiaAndDensity) {
  const auto p = gustload::resolve(gustload::boeing_757_200(), "R191-06");
  EXPECT_EQ(p.aircraft_name, "B757-200");
  EXPECT_EQ(p.condition_name, "R191-06");
  // g0 = 9.80665 m/s^2 / 0.3048 m/ft = 32.17404855643044 ft/s^2; m = W/g (Eq. 10) and
  // k_y = sqrt(I_yy/m): /usr/bin/python3 gives 5519.976750470345 slug and 29.05834844623806 ft.
  EXPECT_NEAR(p.gravity_ftps2, 32.17404855643044, 1e-13);
  EXPECT_NEAR(p.mass_slug, 5519.976750470345, 1e-9);
  EXPECT_NEAR(p.radius_of_gyration_ft, 29.05834844623806, 1e-11);
  EXPECT_EQ(p.pitch_inertia_slugft2, 4.661e6);
  // Density at 33,000 ft geopotential from the 1976 atmosphere (tested in atmosphere_test).
  EXPECT_EQ(p.density_slugft3, gustload::standard_density_slugft3(33000.0));
  EXPECT_NEAR(p.density_slugft3, 7.95001e-4, 1e-9);  // independent python evaluation, 6 digits
  EXPECT_EQ(p.true_airspeed_ftps, 771.0);
  EXPECT_EQ(p.wing_area_ft2, 1951.0);
}

TEST(Resolve, GivenDensityOverridesTheAltitude) {
  Aircraft a = gustload::boeing_757_200();
  a.conditions[0].density_slugft3 = 0.0008;
  EXPECT_EQ(gustload::resolve(a, a.conditions[0]).density_slugft3, 0.0008);
  a.conditions[0].altitude_ft.reset();
  EXPECT_EQ(gustload::resolve(a, a.conditions[0]).density_slugft3, 0.0008);
}

TEST(Resolve, RadiusOfGyrationGivesTheInertia) {
  Aircraft a = gustload::boeing_757_200();
  a.pitch_inertia_slugft2.reset();
  a.radius_of_gyration_ft = 29.0;
  const auto p = gustload::resolve(a, "R191-06");
  EXPECT_DOUBLE_EQ(p.pitch_inertia_slugft2, p.mass_slug * 29.0 * 29.0);  // Eq. 10
}

/// resolve() on a copy of the built-in aircraft, edited by `edit`, throws an InputError whose
/// message contains every fragment.
void expect_resolve_error(const std::function<void(Aircraft&, FlightCondition&)>& edit,
                          std::initializer_list<std::string> fragments) {
  Aircraft a = gustload::boeing_757_200();
  FlightCondition c = a.conditions.at(0);
  edit(a, c);
  try {
    (void)gustload::resolve(a, c);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const auto& f : fragments) {
      EXPECT_NE(message.find(f), std::string::npos) << "missing '" << f << "' in: " << message;
    }
  }
}

TEST(Resolve, RejectsNonFiniteAndNonPositiveWeight) {
  for (double w : {kNaN, kInf, 0.0, -177600.0}) {
    SCOPED_TRACE(w);
    expect_resolve_error([w](Aircraft&, FlightCondition& c) { c.weight_lbf = w; },
                         {"R191-06", "weight", "lbf"});
  }
}

TEST(Resolve, RejectsNonFiniteAndNonPositiveWingAreaAndChord) {
  for (double v : {kNaN, 0.0, -1951.0}) {
    SCOPED_TRACE(v);
    expect_resolve_error([v](Aircraft& a, FlightCondition&) { a.wing_area_ft2 = v; },
                         {"B757-200", "wing_area", "ft^2"});
    expect_resolve_error([v](Aircraft& a, FlightCondition&) { a.mean_aerodynamic_chord_ft = v; },
                         {"mean_aerodynamic_chord"});
  }
}

TEST(Resolve, RejectsNonFiniteAndNonPositiveSpeed) {
  for (double v : {kNaN, -kInf, 0.0, -771.0}) {
    SCOPED_TRACE(v);
    expect_resolve_error([v](Aircraft&, FlightCondition& c) { c.true_airspeed_ftps = v; },
                         {"true_airspeed", "ft/s"});
  }
}

TEST(Resolve, RejectsBadDensityAltitudeAndMissingBoth) {
  for (double v : {kNaN, 0.0, -0.0008}) {
    SCOPED_TRACE(v);
    expect_resolve_error([v](Aircraft&, FlightCondition& c) { c.density_slugft3 = v; },
                         {"density"});
  }
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.altitude_ft = kNaN; }, {"altitude"});
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.altitude_ft = 1e6; },
                       {"geopotential altitude = 1000000 ft is out of range", "232939"});
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.altitude_ft.reset(); },
                       {"R191-06", "altitude", "density"});
}

TEST(Resolve, RejectsMissingOrBadInertia) {
  expect_resolve_error([](Aircraft& a, FlightCondition&) { a.pitch_inertia_slugft2.reset(); },
                       {"pitch_inertia", "radius_of_gyration"});
  expect_resolve_error([](Aircraft& a, FlightCondition&) { a.pitch_inertia_slugft2 = 0.0; },
                       {"pitch_inertia"});
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.pitch_inertia_slugft2 = kNaN; },
                       {"pitch_inertia"});
  expect_resolve_error(
      [](Aircraft& a, FlightCondition&) {
        a.pitch_inertia_slugft2.reset();
        a.radius_of_gyration_ft = -29.0;
      },
      {"radius_of_gyration"});
}

TEST(Resolve, RejectsBadDerivativesAndPitchAngle) {
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.derivatives.CL_alpha = 0.0; },
                       {"CLa"});
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.derivatives.CM_q = kNaN; }, {"CMq"});
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.derivatives.CL_alphadot = kInf; },
                       {"CLad"});
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.pitch_angle_rad = kNaN; },
                       {"pitch_angle"});
  expect_resolve_error([](Aircraft&, FlightCondition& c) { c.pitch_angle_rad = 2.0; },
                       {"pitch_angle"});
}

TEST(Lookup, ConditionByNameAndUnknownConditionListsTheKnownOnes) {
  const Aircraft& a = gustload::boeing_757_200();
  EXPECT_EQ(a.condition("R235-05").weight_lbf, 170000.0);  // Table 1
  try {
    (void)a.condition("R999-99");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("R999-99"), std::string::npos) << message;
    EXPECT_NE(message.find("R191-06"), std::string::npos) << message;
    EXPECT_NE(message.find("R240-09"), std::string::npos) << message;
  }
  EXPECT_THROW((void)gustload::resolve(a, "r191-06"), InputError);  // names are exact
}

TEST(Lookup, StationByNameOrNumber) {
  const Aircraft& a = gustload::boeing_757_200();
  EXPECT_EQ(a.station_ft("fwd"), 65.21);
  EXPECT_EQ(a.station_ft("-52.89"), -52.89);
  EXPECT_EQ(a.station_ft("+12.5"), 12.5);
  EXPECT_EQ(a.station_ft("0"), 0.0);
  EXPECT_EQ(a.station_ft("1e1"), 10.0);
  // Found by fuzz/station_channel_window_fuzz: a distance is read as every other number
  // (parse_finite_double: spaces or tabs around it allowed), not by a stricter copy of its own.
  EXPECT_EQ(a.station_ft("\t5.9"), 5.9);
  EXPECT_EQ(a.station_ft(" -52.89 "), -52.89);
  EXPECT_EQ(a.station_name(65.21), "fwd");
  EXPECT_EQ(a.station_name(-52.89), "aft");
  EXPECT_EQ(a.station_name(0.0), "cg");
  EXPECT_EQ(a.station_name(12.5), "");
}

TEST(Lookup, AStationNamedLikeANumberIsRefusedByEveryLookup) {
  // Issue 26: an aircraft built in code (Python's Station('12', 50)) made "12" mean 50 ft; the
  // TOML loader refuses such a name, and now every look-up refuses such an aircraft.
  Aircraft a = gustload::boeing_757_200();
  a.stations.push_back({"12", 50.0});
  const std::string expected =
      "the built-in B757-200 (Buck & Newman 2006, Tables 1 and 3): station '12' (d = 50 ft): a "
      "station name must not be a number";
  for (const std::function<void()>& lookup : std::initializer_list<std::function<void()>>{
           [&] { (void)a.station_ft("12"); }, [&] { (void)a.station_ft("fwd"); },
           [&] { (void)a.station_name(50.0); }}) {
    try {
      lookup();
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
    }
  }
  EXPECT_TRUE(gustload::station_name_reads_as_distance(" -5e1"));
  EXPECT_FALSE(gustload::station_name_reads_as_distance("galley"));
}

TEST(Lookup, UnknownOrNonFiniteStationIsAnError) {
  const Aircraft& a = gustload::boeing_757_200();
  for (const char* bad : {"nose", "", "nan", "inf", "-inf", "12ft", "FWD", "fwd "}) {
    SCOPED_TRACE(bad);
    try {
      (void)a.station_ft(bad);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(std::string("'") + bad + "'"), std::string::npos) << message;
      EXPECT_NE(message.find("fwd"), std::string::npos) << message;  // the known names
      EXPECT_NE(message.find("aft"), std::string::npos) << message;
    }
  }
}

}  // namespace
