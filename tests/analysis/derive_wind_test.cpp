// The vertical wind from recorder channels (derive_wind.hpp): the formula against an independent
// 3-D kinematic construction, and the closed loop: the models' own state response to a known gust,
// turned into recorder channels, gives the gust back.
#include "gustload/analysis/derive_wind.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "analysis/derive_wind_internal.hpp"
#include "cli_support.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/units.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/wind/wind.hpp"
#include "recorder_support.hpp"

namespace gustload {
namespace {

using testing::error_of;
using testing::write_temp;

using testing::kDeg;
using testing::kKt;

// The air-relative velocity at a vane l ft ahead of the c.g., built here with rotation matrices
// (body -> NED = Rz(psi) Ry(theta) Rx(phi)) instead of the formula's closed form: the wind is the
// inertial velocity minus the velocity relative to the air, at the vane.
struct Kinematics {
  double phi, theta, psi;     // rad
  Eigen::Vector3d v_cg_ned;   // inertial velocity of the c.g., ft/s (north, east, down)
  Eigen::Vector3d wind_ned;   // ft/s (down positive)
  Eigen::Vector3d rate_body;  // p, q, r, rad/s
  double l_ft;
};

Eigen::Matrix3d body_to_ned(double phi, double theta, double psi) {
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return Rz * Ry * Rx;
}

AirDataSample channels_of(const Kinematics& k) {
  const Eigen::Matrix3d R = body_to_ned(k.phi, k.theta, k.psi);
  const Eigen::Vector3d vane_offset(k.l_ft, 0, 0);
  const Eigen::Vector3d v_vane_ned = k.v_cg_ned + R * k.rate_body.cross(vane_offset);
  const Eigen::Vector3d rel = R.transpose() * (v_vane_ned - k.wind_ned);  // u, v, w at the vane
  AirDataSample s;
  s.true_airspeed_ftps = rel.norm();
  s.alpha_rad = std::atan(rel.z() / rel.x());
  s.beta_rad = std::atan(rel.y() / rel.x());  // the vane angle: tan(beta) = v/u
  s.theta_rad = k.theta;
  s.phi_rad = k.phi;
  s.hdot_ftps = -k.v_cg_ned.z();
  s.q_radps = k.rate_body.y();
  s.r_radps = k.rate_body.z();
  return s;
}

TEST(VerticalWind, TheFullFormIsTheWindOfAnIndependentThreeDimensionalConstruction) {
  // Random attitudes, flow angles, rates and winds: w_up must be -wind_down to round-off
  // (V ~ 700 ft/s: 1e-9 ft/s is ~1e4 ulps of the airspeed).
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    Kinematics k;
    k.phi = 40 * kDeg * u(rng);
    k.theta = 15 * kDeg * u(rng);
    k.psi = 180 * kDeg * u(rng);
    const Eigen::Matrix3d R = body_to_ned(k.phi, k.theta, k.psi);
    // Fly at ~700 ft/s relative to the air with alpha, beta up to 10 deg.
    const Eigen::Vector3d rel_body(700, 700 * std::tan(10 * kDeg * u(rng)),
                                   700 * std::tan(10 * kDeg * u(rng)));
    k.wind_ned = Eigen::Vector3d(30 * u(rng), 30 * u(rng), 20 * u(rng));
    k.rate_body = Eigen::Vector3d(0.3 * u(rng), 0.2 * u(rng), 0.2 * u(rng));
    k.l_ft = 30;
    // v_cg chosen so that the vane's relative velocity is rel_body.
    k.v_cg_ned = R * rel_body + k.wind_ned - R * k.rate_body.cross(Eigen::Vector3d(k.l_ft, 0, 0));
    const AirDataSample s = channels_of(k);
    EXPECT_NEAR(vertical_wind_up_ftps(s, k.l_ft), -k.wind_ned.z(), 1e-9) << i;
  }
}

TEST(VerticalWind, TheSimpleFormIsExactWingsLevelWithoutSideslip) {
  // phi = beta = 0 (the simple form's branch), any pitch, flow angle and pitch rate.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    Kinematics k{0,
                 20 * kDeg * u(rng),
                 0,
                 {},
                 Eigen::Vector3d(0, 0, 25 * u(rng)),
                 Eigen::Vector3d(0, 0.5 * u(rng), 0),
                 20};
    const Eigen::Matrix3d R = body_to_ned(0, k.theta, 0);
    const Eigen::Vector3d rel_body(600, 0, 600 * std::tan(12 * kDeg * u(rng)));
    k.v_cg_ned = R * rel_body + k.wind_ned - R * k.rate_body.cross(Eigen::Vector3d(k.l_ft, 0, 0));
    AirDataSample s = channels_of(k);
    ASSERT_EQ(s.beta_rad, 0.0);
    s.r_radps = 0;
    EXPECT_NEAR(vertical_wind_up_ftps(s, k.l_ft), -k.wind_ned.z(), 1e-9) << i;
  }
  // By hand: level flight (theta = alpha), no vertical speed: no wind. A 10 ft/s updraft seen
  // as alpha = theta + asin(10/V) exactly when hdot = 0 and V sin(theta - alpha) = -10.
  AirDataSample s{700, 2 * kDeg, 2 * kDeg, 0, 0, 0, 0, 0};
  EXPECT_EQ(vertical_wind_up_ftps(s, 0), 0.0);
  s.alpha_rad = s.theta_rad + std::asin(10.0 / 700);
  EXPECT_NEAR(vertical_wind_up_ftps(s, 0), 10.0, 1e-12);
}

// Closed loop: the recorder channels of model 4's response to a 1-cosine gust
// (recorder_support.hpp).
using testing::Channels;
using testing::channels_at;
using testing::gust;
using testing::kU;
using testing::model_response;
using testing::Response;

TEST(DeriveWind, ClosedLoopOneRateFullPrecisionGivesTheGustToRoundOff) {
  // Every channel at 50 Hz in recorder units (kt, deg, ft/min, deg/s), printed in shortest
  // round-trip form: nothing is interpolated, so the gust must come back to round-off of the unit
  // conversions and trigonometry (1e-9 ft/s, ~1e-12 of the airspeed).
  const Response r = model_response(20, 4);
  std::string csv =
      "# a recorder file\nt [s],TAS [kt],AOA [deg],PITCH [deg],VS [ft/min],Q [deg/s]\n";
  for (std::size_t m = 0; m < r.w.size(); m += 20) {
    const Channels c = channels_at(r, m);
    csv += fmt::format("{},{},{},{},{},{}\n", r.t(m), c.tas_ftps / kKt, c.alpha_rad / kDeg,
                       c.theta_rad / kDeg, c.hdot_ftps * 60, c.q_radps / kDeg);
  }
  DeriveWindRequest q;
  q.path = write_temp("recorder_50hz.csv", csv);
  q.channels =
      parse_derive_wind_channels({"tas=TAS", "alpha=AOA", "theta=PITCH", "hdot=VS", "q=Q"});
  q.vane_offset_ft = 20;
  const DerivedWind w = derive_wind(q);
  ASSERT_EQ(w.t_s.size(), 201u);
  EXPECT_TRUE(w.interpolated.empty());
  double worst = 0;
  for (std::size_t k = 0; k < w.t_s.size(); ++k) {
    const Channels c = channels_at(r, 20 * k);
    EXPECT_NEAR(w.t_s[k], c.vane_time_s, 1e-12) << k;
    worst = std::max(worst, std::abs(w.wg_ftps[k] - gust(r.u0, w.t_s[k])));
  }
  EXPECT_LT(worst, 1e-9);
  RecordProperty("max_error_ftps", fmt::format("{:.3g}", worst));
}

TEST(DeriveWind, ClosedLoopMixedRatesGivesTheGustWithinTheInterpolationBound) {
  // The same response recorded as a flight recorder does: alpha and q at 50 Hz, theta at 25 Hz,
  // hdot at 20 Hz (sampled 5 ms after the others), tas at 10 Hz (30 ms after); empty cells where a
  // channel has no sample, one theta sample lost. derive_wind interpolates theta, hdot and tas
  // linearly onto the 50 Hz times. Tolerance: the linear-interpolation bound, per channel c with
  // sample spacing d_c, |e_c| <= d_c^2/8 max|c''| (max|c''| from the 1 ms response by central
  // differences), times the formula's sensitivity to c (1 for hdot, V + l|q| for theta,
  // |sin(theta - alpha)| for V, plus l |e_V| / V^2 |w_g'| through the time shift l/V), summed over
  // the channels; the lost theta sample doubles theta's spacing there.
  const double l = 20;
  const Response r = model_response(l, 4);
  const std::size_t n = r.w.size();
  std::vector<Channels> all(n);
  for (std::size_t m = 0; m < n; ++m) all[m] = channels_at(r, m);
  struct Rate {
    std::size_t every_ms, offset_ms;
  };
  const Rate tas{100, 30}, alpha{20, 0}, theta{40, 0}, hdot{50, 5}, q{20, 0};
  const std::size_t lost_theta_ms = 2000;
  auto sampled = [](const Rate& rate, std::size_t m) {
    return m >= rate.offset_ms && (m - rate.offset_ms) % rate.every_ms == 0;
  };
  std::string csv = "t [s], TAS [kt], AOA [deg], PITCH [deg], VS [ft/min], Q [deg/s]\n";
  for (std::size_t m = 0; m < n; ++m) {
    const bool any = sampled(tas, m) || sampled(alpha, m) || sampled(theta, m) ||
                     sampled(hdot, m) || sampled(q, m);
    if (!any) continue;
    const Channels& c = all[m];
    auto cell = [&](const Rate& rate, double value) {
      return sampled(rate, m) ? fmt::format("{}", value) : std::string();
    };
    csv += fmt::format("{},{},{},{},{},{}\n", r.t(m), cell(tas, c.tas_ftps / kKt),
                       cell(alpha, c.alpha_rad / kDeg),
                       m == lost_theta_ms ? std::string() : cell(theta, c.theta_rad / kDeg),
                       cell(hdot, c.hdot_ftps * 60), cell(q, c.q_radps / kDeg));
  }
  DeriveWindRequest request;
  request.path = write_temp("recorder_mixed.csv", csv);
  request.channels =
      parse_derive_wind_channels({"tas=TAS", "alpha=AOA", "theta=PITCH", "hdot=VS", "q=Q"});
  request.vane_offset_ft = l;
  const DerivedWind w = derive_wind(request);

  // The bound.
  auto max_second_difference = [&](const std::function<double(const Channels&)>& f) {
    double worst = 0;
    for (std::size_t m = 1; m + 1 < n; ++m) {
      worst = std::max(worst, std::abs(f(all[m + 1]) - 2 * f(all[m]) + f(all[m - 1])) / 1e-6);
    }
    return worst;
  };
  double V_max = 0, q_max = 0, slope_max = 0, sin_max = 0;
  for (std::size_t m = 0; m < n; ++m) {
    V_max = std::max(V_max, all[m].tas_ftps);
    q_max = std::max(q_max, std::abs(all[m].q_radps));
    sin_max = std::max(sin_max, std::abs(std::sin(all[m].theta_rad - all[m].alpha_rad)));
    if (m + 1 < n) {
      slope_max = std::max(slope_max, std::abs(gust(r.u0, r.t(m + 1)) - gust(r.u0, r.t(m))) / 1e-3);
    }
  }
  const double V_min = r.u0 - 2 * kU;
  auto interpolation = [](double spacing_s, double second_derivative) {
    return spacing_s * spacing_s / 8 * second_derivative;
  };
  const double e_theta = interpolation(
      2 * 0.040, max_second_difference([](const Channels& c) { return c.theta_rad; }));
  const double e_hdot =
      interpolation(0.050, max_second_difference([](const Channels& c) { return c.hdot_ftps; }));
  const double e_V =
      interpolation(0.100, max_second_difference([](const Channels& c) { return c.tas_ftps; }));
  const double bound = (V_max + l * q_max) * e_theta + e_hdot + sin_max * e_V +
                       l * e_V / (V_min * V_min) * slope_max + 1e-9;

  EXPECT_EQ(w.fastest, "alpha");
  EXPECT_EQ(w.interpolated, (std::vector<std::string>{"tas", "theta", "hdot"}));
  // The output: the 50 Hz times within the span every channel covers (tas: 0.03 .. 3.93 s).
  // (The shift uses the interpolated airspeed: off by l e_V / V^2 ~ 1e-8 s.)
  EXPECT_NEAR(w.t_s.front(), 0.04 + l / all[40].tas_ftps, 1e-6);
  double worst = 0;
  for (std::size_t k = 0; k < w.t_s.size(); ++k) {
    worst = std::max(worst, std::abs(w.wg_ftps[k] - gust(r.u0, w.t_s[k])));
  }
  EXPECT_LE(worst, bound);
  // The bound is a claim about the method, not a loose allowance: a small fraction of the gust
  // (sample-and-hold instead of linear interpolation would be off by d |c'|, ~1 ft/s here).
  EXPECT_LT(bound, 0.01 * kU);
  RecordProperty("max_error_ftps", fmt::format("{:.3g}", worst));
  RecordProperty("bound_ftps", fmt::format("{:.3g}", bound));
  std::printf("mixed-rate closed loop: max |w_g error| = %.3g ft/s, bound %.3g ft/s\n", worst,
              bound);

  // The file it writes reads back as a wind (file: spec) with these samples, resampled.
  const std::string wind_path = write_temp("derived.csv", derived_wind_csv(w));
  WindContext ctx;
  ctx.dt_s = 0.02;
  const WindSeries back = make_wind("file:" + wind_path, ctx);
  EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();
  EXPECT_EQ(back.t0_s, w.t_s.front());
  EXPECT_EQ(back.wg_ftps.front(), w.wg_ftps.front());
}

TEST(DeriveWind, APitchRateWithoutAVaneOffsetIsNamedAfterTheFile) {
  // Issue 26: the warning ran the path into its text ("d/rec.csvthe pitch rate ...").
  const auto path = write_temp("q_no_offset.csv",
                               "t [s],V [m/s],a [rad],th [rad],vs [m/s],q [rad/s]\n"
                               "0,200,0.05,0.05,0,0\n0.1,200,0.05,0.05,0,0\n");
  DeriveWindRequest q;
  q.path = path;
  q.channels = parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=vs", "q=q"});
  const DerivedWind w = derive_wind(q);
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_EQ(w.warnings[0],
            path + ": the pitch rate q is read but has no effect: the vane offset is 0 ft");
}

TEST(DeriveWind, TheWindHasTheRecordersSamplingDirective) {
  // A sum of the recorder's channels is sampled as they are: the directive passes on; a value
  // that does not read is an error naming the file and line.
  const std::string rows =
      "t [s],V [m/s],a [rad],th [rad],vs [m/s]\n0,200,0.05,0.05,0\n"
      "0.1,200,0.05,0.05,0\n";
  DeriveWindRequest q;
  q.channels = parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=vs"});
  q.path = write_temp("sampled_rec.csv", "# sampling: point, butterworth:4,10\n" + rows);
  EXPECT_NE(derived_wind_csv(derive_wind(q)).find("\n# sampling: point, butterworth:4,10\n"),
            std::string::npos);
  q.path = write_temp("bad_sampling_rec.csv", "# sampling: sampled\n" + rows);
  const std::string e = error_of([&] { derive_wind(q); });
  EXPECT_NE(e.find(q.path + ", line 1, directive 'sampling: sampled'"), std::string::npos) << e;
}

TEST(DeriveWind, TheHeaderRecordsSourceChannelsFormulaAndInterpolation) {
  const auto path = write_temp("hdr.csv",
                               "t [s],V [m/s],a [rad],th [rad],vs [m/s]\n"
                               "0,200,0.05,0.05,0\n0.1,200,,0.05,0\n0.2,200,0.05,0.05,0\n");
  DeriveWindRequest q;
  q.path = path;
  q.channels = parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=vs"});
  const DerivedWind w = derive_wind(q);
  const std::string text = derived_wind_csv(w);
  EXPECT_NE(text.find("# source: " + path + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# formula: w_up = hdot + l q cos(theta) - V sin(theta - alpha) (sideslip "
                      "and roll neglected); w_g = -w_up"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("# channels: t=t [s], tas=V [m/s] (3 samples), alpha=a [rad] (2 samples), "
                      "theta=th [rad] (3 samples), hdot=vs [m/s] (3 samples)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("# interpolated: alpha (linearly, onto the times of tas)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("# wg positive: down\nt [s],wg [ft/s]\n0,-0\n"), std::string::npos) << text;
  // The recorder file says nothing of its sampling: a recorder's (edr.hpp's default).
  EXPECT_NE(text.find("\n# sampling: anti-aliased\n"), std::string::npos) << text;
  // 200 m/s = 656.17... ft/s exactly converted.
  EXPECT_NE(text.find(fmt::format("# mean true airspeed: {} ft/s", 200 / 0.3048)),
            std::string::npos);
}

TEST(DeriveWind, BadInputNamesFileLineAndColumn) {
  const std::string header = "t [s],V [kt],a [deg],th [deg],vs [ft/min]\n";
  struct Case {
    const char* name;
    std::string body;
    const char* expected;
  };
  const Case cases[] = {
      {"unit.csv", "t [s],V [kt],a [m],th [deg],vs [ft/min]\n0,400,2,2,0\n",
       "column 3 ('a [m]'): unit 'm' not accepted for alpha: write e.g. 'AOA [deg]' (deg or rad)"},
      {"nounit.csv", "t [s],V [kt],a,th [deg],vs [ft/min]\n0,400,2,2,0\n",
       "column 3 ('a'): no unit for alpha"},
      {"hdot.csv", "t [s],V [kt],a [deg],th [deg],vs [ft/s]\n0,400,2,2,3000\n",
       "line 2, column 5 (vs [ft/s]): hdot: vertical speed hdot = 3000 ft/s is out of range"},
      {"rad.csv", "t [s],V [kt],a [rad],th [deg],vs [ft/min]\n0,400,2,2,0\n",
       "line 2, column 3 (a [rad]): alpha: flow angle = 2 rad is out of range"},
      {"back.csv", header + "0,400,2,2,0\n0.2,400,2,2,0\n0.1,400,2,2,0\n",
       "line 4, column 1 (t [s]): time 0.1 s does not increase"},
      {"notime.csv", header + "0,400,2,2,0\n,400,2,2,0\n",
       "line 3, column 1 (t [s]): no time in this row"},
      {"text.csv", header + "0,400,2,2,0\n0.1,400,nan,2,0\n",
       "line 3, column 3 (a [deg]): 'nan' is not a finite number"},
      {"gap.csv", header + "0,400,2,2,0\n0.5,400,,2,0\n1.5,400,2,2,0\n",
       "line 4, column 3 (a [deg]): alpha has no sample for 1.5 s (since t = 0 s): longer than "
       "the gap limit of 1 s"},
      {"one.csv", header + "0,400,2,2,0\n0.1,400,,2,0\n",
       "1 sample(s) of alpha (a [deg]); it needs at least 2"},
      {"missing.csv", "t [s],V [kt],th [deg],vs [ft/min]\n0,400,2,0\n",
       "no column named 'a' (columns: 't [s]', 'V [kt]', 'th [deg]', 'vs [ft/min]')"},
  };
  for (const auto& c : cases) {
    const auto path = write_temp(c.name, c.body);
    DeriveWindRequest q;
    q.path = path;
    q.channels = parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=vs"});
    const std::string msg = error_of([&] { derive_wind(q); });
    EXPECT_NE(msg.find(path), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
  }
  // Channel specs.
  EXPECT_NE(error_of([] {
              parse_derive_wind_channels({"tas=V", "thta=a"});
            }).find("unknown channel 'thta' (did you mean 'theta'?)"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th"});
            }).find("needs the channel hdot"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=h", "tas=W"});
            }).find("channel 'tas' given twice"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=h", "r=R"});
            }).find("give phi too"),
            std::string::npos);
  // A vane offset without the pitch rate, and one out of range.
  DeriveWindRequest q;
  q.path = write_temp("ok.csv", header + "0,400,2,2,0\n0.1,400,2,2,0\n");
  q.channels = parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=vs"});
  q.vane_offset_ft = 20;
  EXPECT_NE(error_of([&] { derive_wind(q); }).find("needs the pitch rate"), std::string::npos);
  q.vane_offset_ft = 5000;
  EXPECT_NE(error_of([&] { derive_wind(q); }).find("vane offset l = 5000 ft is out of range"),
            std::string::npos);
}

TEST(DeriveWind, AWindowKeepsTheAirborneRowsOnly) {
  // On the ground the airspeed reads 0 (out of the airspeed range): a window leaves it out.
  const auto path = write_temp("ground.csv",
                               "t [s],V [kt],a [deg],th [deg],vs [ft/min]\n0,0,0,0,0\n"
                               "10,400,2,2,0\n10.1,400,2,2,0\n10.2,400,2,2,0\n");
  DeriveWindRequest q;
  q.path = path;
  q.channels = parse_derive_wind_channels({"tas=V", "alpha=a", "theta=th", "hdot=vs"});
  EXPECT_NE(error_of([&] { derive_wind(q); }).find("true airspeed = 0 ft/s is out of range"),
            std::string::npos);
  q.window = TimeWindow{10, 10.2};
  const DerivedWind w = derive_wind(q);
  EXPECT_EQ(w.t_s, (std::vector<double>{10, 10.1, 10.2}));
}

}  // namespace
}  // namespace gustload
