// Exceedance curves: level-crossing counts (level_crossings.hpp) of the loads dn [g] of every
// model and station over wind records (the records of batch_files.hpp: files, folders, .npy
// arrays, N synthetic realizations, or one wind spec), and of measured accelerometer channels
// (flight_data.hpp, read with the record's sign and reference directives), per flight hour and
// per nautical mile. What `gustload exceedance` and Python's exceedance_files run; definitions and
// sources: docs/spectra.md.
//
// Streaming: each chunk of records (BatchFilesStream) is counted record by record, one record per
// worker thread: a worker holds one record's loads (its samples x models x stations doubles) at a
// time, never a whole batch's. The counts of the records merge exactly (they add), so the result
// is one pass over every record, each counted on its own.
//
// Rice's curve (S. O. Rice, "Mathematical analysis of random noise", Bell System Technical Journal
// 23 (1944) and 24 (1945)): a stationary Gaussian process of rms sigma up-crosses the level y
//   N(y) = N0 exp(-y^2 / (2 sigma^2))                          [per unit time]
// times, N0 its rate of up-crossing its mean. For a load dn = H * w_g with w_g von Karman
// turbulence of rms sigma_w and scale L: sigma = A-bar sigma_w and N0 from turbulence_loads
// (gust_loads.hpp) at the same model, station and condition, for the triangle-hold model at the
// records' h against the aliased spectrum up to the Nyquist frequency (what a simulation at h
// has), given per flight hour (3600 N0 exp(...)). N0 is the sampled sequence's (sampled_n0_hz:
// arccos(rho_1) / (2 pi h), exact for a Gaussian sequence at y = 0), since the counts are over
// samples: turbulence-loads' N0 (the continuous w^2 moment) is 17-22 % higher at h = 0.02 s for
// R191-06 (docs/spectra.md), the crossings the samples cannot see. Defined only where the input is
// von Karman turbulence of known sigma_w and L (synthetic records of one vonkarman spec; null for
// files, Dryden, measured channels, and models turbulence_loads refuses, e.g. --gravity).
// CS-25.341(b) gives the design value A-bar U_sigma (design_dn_g, where F_g is known), not an
// exceedance curve: the curve of the mission analysis (14 CFR 25 Appendix G, pre-2014) is not
// part of the regulation gustload implements (docs/gust-loads.md), so there is none.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gustload/analysis/batch_files.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/io/flight_data.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/numerics/level_crossings.hpp"
#include "gustload/wind/turbulence.hpp"

namespace gustload {

struct ExceedanceRequest {
  /// The wind records, models, stations and h (no record: measured channels only).
  BatchFilesRequest batch;
  std::vector<double> levels_g;  ///< the levels; empty: level_grid(step_g, each row's peak)
  double step_g = 0.05;          ///< of the level grid when no levels are given, g
  LevelCrossingOptions counting;
  std::optional<double> fg;             ///< F_g for the design value (else the aircraft file's)
  std::string flight;                   ///< measured accelerometer record ("" none)
  std::vector<FlightChannel> channels;  ///< its channels (required with it)
};

struct ExceedanceRow {
  std::optional<ModelSpec> spec;  ///< the model; nullopt for a measured channel
  std::string channel;            ///< the file column of a measured channel ("" for a model)
  double station_ft = 0;
  std::string station_name;
  LevelCrossings counts;
  std::optional<double> sigma_g;         ///< Rice's sigma = A-bar sigma_w
  std::optional<double> n0_hz;           ///< Rice's N0
  std::vector<double> rice_up_per_hour;  ///< 3600 N0 exp(-y^2/(2 sigma^2)); empty: not defined
  /// The exact expected rate of the sampled Gaussian sequence (sampled_gaussian_up_per_hour);
  /// empty where Rice's curve is.
  std::vector<double> sampled_up_per_hour;
  std::optional<double> design_dn_g;  ///< CS-25.341(b) A-bar U_sigma where F_g is known
};

struct ExceedanceResult {
  FlightPoint point;
  double dt_s = 0;                           ///< h of the wind records
  std::size_t records = 0;                   ///< wind records counted
  std::optional<TurbulenceSpec> turbulence;  ///< the records' known turbulence (Rice)
  std::string flight;                        ///< the measured record read ("" none)
  std::vector<ExceedanceRow> rows;  ///< models x stations (model-major), then measured channels
  std::vector<std::string> warnings;
  std::vector<std::string> notes;  ///< why Rice's curve or the design value is null
  unsigned threads = 0;
};

/// InputError for every bad input (as batch_files, read_flight_data, level_crossings), for no
/// record and no flight record, and for channels without a flight record or the converse.
ExceedanceResult exceedance(const Aircraft& aircraft, const ExceedanceRequest& request,
                            const BatchProgress& progress = {});

/// The counts of a study's loads, each series one record (as exceedance counts a record), with
/// Rice's curve where `turbulence` is the von Karman spectrum the study's wind realizes (what the
/// report's spectra section shows). Of `request` only the levels (empty: level_grid(step_g, the
/// largest |dn| of every series), one grid shared by every row), step_g, counting and fg are
/// used; the condition, models, stations and h are the study's. InputError as exceedance.
ExceedanceResult study_exceedance(const Aircraft& aircraft, const StudyResult& study,
                                  const std::optional<TurbulenceSpec>& turbulence,
                                  const ExceedanceRequest& request);

/// Rice's up-crossing rate per flight hour at each level: 3600 n0 exp(-y^2 / (2 sigma^2)).
std::vector<double> rice_up_per_hour(const std::vector<double>& levels_g, double sigma_g,
                                     double n0_hz);
/// The expected up-crossing rate per flight hour of a stationary Gaussian sequence sampled at h
/// (rms sigma, lag-1 correlation rho_1 = cos(2 pi n0 h), n0 its rate at y = 0): 3600 P(X_0 < y
/// <= X_1) / h, exact; Rice's curve leaves out that a pair of samples misses crossings between
/// them, which lowers the rate at 2-3 sigma by a few percent at N0 h ~ 0.07 (docs/spectra.md).
std::vector<double> sampled_gaussian_up_per_hour(const std::vector<double>& levels_g,
                                                 double sigma_g, double n0_hz, double dt_s);

}  // namespace gustload
