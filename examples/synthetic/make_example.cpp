// SYNTHETIC example data for `gustload validate` and `gustload fit-lag`
// (examples/synthetic/README.md).
//
// NOT flight data: the NASA B-757-200 records of the paper are not public. This program makes
//   wind.csv    a von Karman vertical turbulence field (sigma_w = 8 ft/s, L_w = 1750 ft, seed 2006)
//               sampled at h = 0.02 s for 60 s at the R240-09 true airspeed, w_g positive down;
//   flight.csv  "accelerometer" records at fwd, cg and aft made from it by model 4 with the known
//               lag L = 20 1/s (the paper's value), plus a lightly damped 12 rad/s oscillation
//               (zeta = 0.02, driven by the gust gradient; the structural mode the paper sees) and
//               white sensor noise (0.01 g rms), written like a real accelerometer: total load
//               factor, positive up (level flight reads 1 g).
// Usage: make_example OUTPUT_DIR  (tests/analysis/validation_test.cpp regenerates the files and
// compares).
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/model/triangle_hold.hpp"
#include "gustload/wind/turbulence.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload::examples {

struct SyntheticExample {
  std::string condition = "R240-09";
  double dt_s = 0.02;
  double duration_s = 60.0;
  double sigma_w_ftps = 8.0;
  double scale_ft = 1750.0;
  std::uint64_t wind_seed = 2006;
  std::uint64_t noise_seed = 757;
  double true_lag_per_s = 20.0;
  double mode_rad_per_s = 12.0;
  double mode_damping = 0.02;
  double noise_g = 0.01;
};

/// Writes wind.csv and flight.csv into dir; returns their contents (wind, flight).
inline std::pair<std::string, std::string> synthetic_example_files(const SyntheticExample& e = {}) {
  const Aircraft& aircraft = boeing_757_200();
  const FlightPoint point = resolve(aircraft, e.condition);
  WindContext wc;
  wc.true_airspeed_ftps = point.true_airspeed_ftps;
  wc.dt_s = e.dt_s;
  wc.duration_s = e.duration_s;
  wc.seed = e.wind_seed;
  const std::string spec = fmt::format("vonkarman:{},{}", e.sigma_w_ftps, e.scale_ft);
  const WindSeries wind = make_wind(spec, wc);

  std::string w;
  w += "# SYNTHETIC wind field for the gustload example -- NOT flight data.\n";
  w += fmt::format(
      "# von Karman vertical turbulence (MIL-HDBK-1797), sigma_w = {} ft/s, L_w = {} ft,\n",
      e.sigma_w_ftps, e.scale_ft);
  w += fmt::format(
      "# flown at {} ft/s (B757-200 condition {}), seed {}; made by "
      "examples/synthetic/make_example.cpp\n",
      point.true_airspeed_ftps, e.condition, e.wind_seed);
  w += "# wg positive: down\n";
  w += "# sampling: point\n";  // point samples of the field (docs/turbulence.md)
  w += "t [s], wg [ft/s]\n";
  for (std::size_t k = 0; k < wind.wg_ftps.size(); ++k) {
    w += fmt::format("{:.2f}, {:.6f}\n", wind.time_s(k), wind.wg_ftps[k]);
  }

  // The "true" aircraft: model 4 at the known lag, from rest, on the rounded wind as written.
  std::vector<double> wg(wind.wg_ftps.size());
  for (std::size_t k = 0; k < wg.size(); ++k) wg[k] = std::round(wind.wg_ftps[k] * 1e6) / 1e6;
  const ModelSpec spec4 = ModelSpec::make(4, e.true_lag_per_s);
  const DiscreteModel model =
      discretize(closed_form_transfer_function(model_coefficients(point, spec4)), spec4, e.dt_s);
  const std::vector<double> stations{aircraft.station_ft("fwd"), 0.0, aircraft.station_ft("aft")};
  const auto dn = simulate(model, wg, stations);  // positive down, g

  // Structural mode: y'' + 2 zeta omega y' + omega^2 y = omega * dwg/dt * gain, discretised as a
  // resonator with poles r exp(+-i omega h); mode-shape factors per station.
  const double r = std::exp(-e.mode_damping * e.mode_rad_per_s * e.dt_s);
  const double c1 = 2 * r * std::cos(e.mode_rad_per_s * e.dt_s), c2 = -r * r;
  const double gain =
      0.0009;  // g per (ft/s) of gust increment: mode rms ~ 0.03 g at the fwd station
  const double shape[3] = {1.0, 0.35, -0.8};
  std::vector<double> mode(wg.size(), 0.0);
  for (std::size_t k = 2; k < wg.size(); ++k) {
    mode[k] = c1 * mode[k - 1] + c2 * mode[k - 2] + gain * (wg[k - 1] - wg[k - 2]);
  }
  NormalGenerator noise(e.noise_seed);
  std::string f;
  f += "# SYNTHETIC accelerometer records for the gustload example -- NOT flight data.\n";
  f += fmt::format(
      "# Made from wind.csv by model 4 with L = {} 1/s (condition {}), plus a {} rad/s\n",
      e.true_lag_per_s, e.condition, e.mode_rad_per_s);
  f += fmt::format(
      "# oscillation (zeta = {}) and {} g rms white sensor noise; "
      "examples/synthetic/make_example.cpp\n",
      e.mode_damping, e.noise_g);
  f += "# Stations: nz_fwd at fwd (+65.21 ft), nz_cg at cg, nz_aft at aft (-52.89 ft).\n";
  f += "# acceleration: total\n";
  f += "# acceleration positive: up\n";
  f += "# sampling: point\n";  // the model's response to the wind's point samples
  f += "t [s], nz_fwd [g], nz_cg [g], nz_aft [g]\n";
  for (std::size_t k = 0; k < wg.size(); ++k) {
    f += fmt::format("{:.2f}", wind.time_s(k));
    for (std::size_t s = 0; s < 3; ++s) {
      const double dn_down = dn[s][k] + shape[s] * mode[k] + e.noise_g * noise();
      f += fmt::format(", {:.6f}", 1.0 - dn_down);  // total, positive up
    }
    f += "\n";
  }
  return {w, f};
}

}  // namespace gustload::examples

#ifndef GUSTLOAD_EXAMPLE_NO_MAIN
int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_example OUTPUT_DIR\n");
    return 2;
  }
  try {
    const auto [w, f] = gustload::examples::synthetic_example_files();
    for (const auto& [name, text] : {std::pair{"wind.csv", &w}, std::pair{"flight.csv", &f}}) {
      const std::string path = std::string(argv[1]) + "/" + name;
      std::FILE* out = std::fopen(path.c_str(), "wb");
      if (out == nullptr || std::fwrite(text->data(), 1, text->size(), out) != text->size()) {
        std::fprintf(stderr, "make_example: cannot write %s\n", path.c_str());
        return 1;
      }
      std::fclose(out);
      std::printf("wrote %s (%zu bytes)\n", path.c_str(), text->size());
    }
  } catch (const gustload::Error& e) {
    std::fprintf(stderr, "make_example: %s\n", e.what());
    return 1;
  }
  return 0;
}
#endif
