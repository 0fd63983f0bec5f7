// Exceedance counts over wind records and measured channels
// (include/gustload/analysis/exceedance.hpp).
#include "gustload/analysis/exceedance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "base/parallel.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/engine/batch.hpp"

namespace gustload {
namespace {

// The levels of one series: the request's, or the grid up to the series' own peak |dn| (grids
// of different peaks are prefixes of one another, so their counts merge).
std::vector<double> levels_for(const ExceedanceRequest& q, std::span<const double> dn) {
  if (!q.levels_g.empty()) return q.levels_g;
  double peak = 0;
  for (double x : dn) peak = std::max(peak, std::fabs(x));
  return level_grid(q.step_g, std::isfinite(peak) ? peak : 0.0);
}

LevelCrossings count_series(const ExceedanceRequest& q, std::span<const double> dn, double dt_s) {
  return count_level_crossings(dn, dt_s, levels_for(q, dn), q.counting);
}

void check_level_step(double step_g) {
  check_quantity(Quantity::load_level, step_g, "level step: ");
  if (step_g == 0) throw InputError("level step: 0 g: it must be positive");
}

// The von Karman spectrum of Rice's curve, if the turbulence is one (a note otherwise).
std::optional<TurbulenceSpec> von_karman_only(const TurbulenceSpec& t,
                                              std::vector<std::string>& notes) {
  if (t.form == TurbulenceForm::von_karman) return t;
  notes.push_back(
      "Rice's curve is null: A-bar and N0 (turbulence-loads) are those of the von Karman "
      "spectrum, and the records are Dryden turbulence");
  return std::nullopt;
}

// The von Karman turbulence every record is a realization of, if there is one.
std::optional<TurbulenceSpec> known_turbulence(const BatchFilesRequest& b,
                                               std::vector<std::string>& notes) {
  if (b.synthetic == 0) return std::nullopt;
  if (!b.inputs.empty()) {
    notes.push_back(
        "Rice's curve is null: the wind files' sigma_w and scale are not known (only synthetic "
        "records of one turbulence spec have them)");
    return std::nullopt;
  }
  const auto* t = std::get_if<TurbulenceWind>(&b.synthetic_wind.kind);
  if (!t) {
    notes.push_back(fmt::format("Rice's curve is null: the wind '{}' is not turbulence",
                                b.synthetic_wind.text));
    return std::nullopt;
  }
  return von_karman_only(t->turbulence, notes);
}

// Rice's sigma, N0 and curve, and the CS-25.341(b) design value, into the model rows.
void add_rice(const Aircraft& aircraft, const ExceedanceRequest& q, ExceedanceResult& r,
              std::size_t stations) {
  const BatchFilesRequest& b = q.batch;
  std::vector<std::string> station_texts;
  for (std::size_t s = 0; s < stations; ++s) {
    station_texts.push_back(fmt::format("{}", r.rows[s].station_ft));
  }
  for (std::size_t m = 0; m < b.models.size(); ++m) {
    TurbulenceLoadsRequest t;
    t.condition = b.condition;
    t.models = {b.models[m]};
    t.stations = station_texts;
    t.fg = q.fg;
    t.dt_s = b.dt_s;
    t.max_frequency_hz = 0.5 / b.dt_s;  // the Nyquist frequency: everything the records hold
    if (r.turbulence) t.scale_ft = r.turbulence->scale_ft;
    TurbulenceLoadsResult loads;
    try {
      loads = turbulence_loads(aircraft, t);
    } catch (const InputError& e) {
      r.notes.push_back(fmt::format("{}: Rice's curve and the design value are null: {}",
                                    b.models[m].label(), e.what()));
      continue;
    }
    for (std::size_t s = 0; s < stations; ++s) {
      const TurbulenceLoadsRow& lr = loads.rows[s];
      ExceedanceRow& row = r.rows[m * stations + s];
      row.design_dn_g = lr.design_dn_g;
      if (r.turbulence && lr.sampled_n0_hz) {
        row.sigma_g = lr.a_bar_g_per_ftps * r.turbulence->sigma_ftps;
        row.n0_hz = *lr.sampled_n0_hz;
        row.rice_up_per_hour = rice_up_per_hour(row.counts.levels_g, *row.sigma_g, *row.n0_hz);
        row.sampled_up_per_hour =
            sampled_gaussian_up_per_hour(row.counts.levels_g, *row.sigma_g, *row.n0_hz, b.dt_s);
      }
    }
    if (m == 0 && !loads.u_sigma_ref_tas_ftps) {
      r.notes.push_back(
          "the CS-25.341(b) design value A-bar U_sigma is null: F_g is unknown (give --fg, or "
          "an aircraft file with [certification])");
    }
  }
}

void count_flight(const ExceedanceRequest& q, ExceedanceResult& r) {
  FlightDataOptions options;
  options.dt_s = flight_sample_interval(q.flight);
  options.max_gap_s = q.batch.max_gap_s;
  const FlightRecord f = read_flight_data(q.flight, q.channels, options);
  r.flight = f.path;
  r.warnings.insert(r.warnings.end(), f.warnings.begin(), f.warnings.end());
  for (std::size_t c = 0; c < f.channels.size(); ++c) {
    ExceedanceRow row;
    row.channel = f.channels[c].column;
    row.station_ft = f.channels[c].station_ft;
    row.station_name = f.channels[c].station;
    try {
      row.counts = count_series(q, f.dn_g[c], f.dt_s);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: column '{}': {}", f.path, row.channel, e.what()));
    }
    r.rows.push_back(std::move(row));
  }
}

}  // namespace

ExceedanceResult study_exceedance(const Aircraft& aircraft, const StudyResult& study,
                                  const std::optional<TurbulenceSpec>& turbulence,
                                  const ExceedanceRequest& request) {
  ExceedanceRequest q = request;
  q.batch.condition = study.point.condition_name;
  q.batch.dt_s = study.dt_s;
  q.batch.models.clear();
  for (const ModelCoefficients& c : study.coefficients) q.batch.models.push_back(c.spec);
  GUSTLOAD_ASSERT(study.series.size() % std::max<std::size_t>(q.batch.models.size(), 1) == 0,
                  "study series are spec-major");
  if (q.levels_g.empty()) {
    check_level_step(q.step_g);
    double peak = 0;
    for (const StudySeries& s : study.series) {
      for (double x : s.dn_g) peak = std::max(peak, std::fabs(x));
    }
    q.levels_g = level_grid(q.step_g, std::isfinite(peak) ? peak : 0.0);
  }
  ExceedanceResult r;
  r.point = study.point;
  r.dt_s = study.dt_s;
  r.records = 1;
  r.threads = 1;
  for (const StudySeries& s : study.series) {
    ExceedanceRow row;
    row.spec = s.spec;
    row.station_ft = s.station_ft;
    row.station_name = s.station_name;
    row.counts = count_series(q, s.dn_g, study.dt_s);
    r.rows.push_back(std::move(row));
  }
  if (turbulence) {
    r.turbulence = von_karman_only(*turbulence, r.notes);
  } else {
    r.notes.push_back(fmt::format("Rice's curve is null: the wind '{}' is not turbulence",
                                  study.wind_description));
  }
  if (!q.batch.models.empty())
    add_rice(aircraft, q, r, study.series.size() / q.batch.models.size());
  return r;
}

std::vector<double> rice_up_per_hour(const std::vector<double>& levels_g, double sigma_g,
                                     double n0_hz) {
  if (!(sigma_g > 0 && std::isfinite(sigma_g) && n0_hz >= 0 && std::isfinite(n0_hz))) {
    throw InputError(fmt::format("Rice's curve: sigma = {} g and N0 = {} Hz", sigma_g, n0_hz));
  }
  std::vector<double> out;
  out.reserve(levels_g.size());
  for (double y : levels_g) {
    out.push_back(3600.0 * n0_hz * std::exp(-y * y / (2 * sigma_g * sigma_g)));
  }
  return out;
}

std::vector<double> sampled_gaussian_up_per_hour(const std::vector<double>& levels_g,
                                                 double sigma_g, double n0_hz, double dt_s) {
  (void)rice_up_per_hour(levels_g, sigma_g, n0_hz);  // the same checks
  check_quantity(Quantity::time_step, dt_s, "sampled Gaussian rate: ");
  constexpr double kPi = 3.14159265358979323846;
  const double rho = std::cos(2 * kPi * n0_hz * dt_s);
  if (!(rho > -1 && rho < 1)) {
    throw InputError(
        fmt::format("sampled Gaussian rate: N0 h = {} gives rho_1 = {}", n0_hz * dt_s, rho));
  }
  // P(X0 < u <= X1) = Phi(u) - Phi2(u, u; rho) = (1/2 pi) int_asin(rho)^(pi/2) exp(-u^2/(1 +
  // sin t)) dt (Plackett: d Phi2(u, u; r)/dr = exp(-u^2/(1 + r)) / (2 pi sqrt(1 - r^2)), r = sin t,
  // and Phi2(u, u; 1) = Phi(u)); at u = 0 it is arccos(rho)/(2 pi). The integrand is smooth in t:
  // Simpson's rule on 512 intervals (relative error below 1e-9 at 0-4 sigma).
  const double bottom = std::asin(rho), width = 0.5 * kPi - bottom;
  constexpr int kIntervals = 512;
  std::vector<double> out;
  for (double y : levels_g) {
    const double u = y / sigma_g;
    double sum = 0;
    for (int i = 0; i <= kIntervals; ++i) {
      const double t = bottom + width * i / kIntervals;
      const double w = i == 0 || i == kIntervals ? 1 : (i % 2 ? 4 : 2);
      sum += w * std::exp(-u * u / (1 + std::sin(t)));
    }
    const double p = sum * width / (3 * kIntervals) / (2 * kPi);
    out.push_back(3600.0 * p / dt_s);
  }
  return out;
}

ExceedanceResult exceedance(const Aircraft& aircraft, const ExceedanceRequest& q,
                            const BatchProgress& progress) {
  const BatchFilesRequest& b = q.batch;
  const bool winds = b.synthetic > 0 || !b.inputs.empty();
  if (!winds && q.flight.empty()) {
    throw InputError(
        "no record: give wind files or folders, a wind spec or synthetic records, or a flight "
        "record with its channels");
  }
  if (q.flight.empty() != q.channels.empty()) {
    throw InputError(q.flight.empty() ? "accelerometer channels given without a flight record"
                                      : "a flight record needs at least one channel");
  }
  if (q.levels_g.empty()) {
    check_level_step(q.step_g);
  } else {
    (void)empty_level_crossings(q.levels_g, b.dt_s, q.counting);  // checks levels and options
  }
  ExceedanceResult r;
  r.dt_s = b.dt_s;
  if (winds) {
    BatchFilesStream stream(aircraft, b);
    const BatchFilesResult& setup = stream.setup();
    r.point = setup.point;
    r.threads = setup.threads;
    r.warnings = setup.warnings;
    const std::size_t M = setup.models.size(), S = setup.stations_ft.size();
    for (std::size_t m = 0; m < M; ++m) {
      for (std::size_t s = 0; s < S; ++s) {
        ExceedanceRow row;
        row.spec = setup.models[m];
        row.station_ft = setup.stations_ft[s];
        row.station_name = setup.station_names[s];
        r.rows.push_back(std::move(row));
      }
    }
    std::vector<std::optional<LevelCrossings>> totals(M * S);
    // One record per task: its loads in the task's buffer, counted per model and station.
    const auto count_chunk = [&](const BatchChunk& chunk,
                                 std::span<const std::span<const double>> w,
                                 const BatchEngine& engine) {
      std::vector<std::vector<LevelCrossings>> counted(w.size());
      detail::run_parallel(w.size(), setup.threads, [&](std::size_t i) {
        std::vector<double> loads(w[i].size() * M * S);
        engine.simulate_into(w.subspan(i, 1), loads);
        const std::size_t n = w[i].size();
        for (std::size_t k = 0; k < M * S; ++k) {
          const std::span<const double> dn(loads.data() + k * n, n);
          try {
            counted[i].push_back(count_series(q, dn, b.dt_s));
          } catch (const InputError& e) {
            throw InputError(fmt::format("record {} ({}): {}", chunk.first + i + 1,
                                         chunk.records[i].source, e.what()));
          }
        }
      });
      for (auto& record : counted) {  // in record order
        for (std::size_t k = 0; k < M * S; ++k) {
          if (totals[k]) {
            totals[k]->merge(record[k]);
          } else {
            totals[k] = std::move(record[k]);
          }
        }
      }
    };
    if (progress) progress(0, stream.records());
    BatchChunk chunk;
    while (stream.next(chunk, count_chunk)) {
      r.warnings.insert(r.warnings.end(), chunk.warnings.begin(), chunk.warnings.end());
      if (progress) progress(stream.done(), stream.records());
    }
    r.records = stream.records();
    for (std::size_t k = 0; k < M * S; ++k) r.rows[k].counts = std::move(*totals[k]);
    r.turbulence = known_turbulence(b, r.notes);
    add_rice(aircraft, q, r, S);
  } else {
    r.point = resolve(aircraft, b.condition);
  }
  if (!q.flight.empty()) count_flight(q, r);
  return r;
}

}  // namespace gustload
