// Batch runs over many wind records: files, directories of files, the rows of .npy arrays
// [records, samples] (npy.hpp: memory-mapped, no copy), and N synthetic turbulence realizations
// with consecutive seeds, for every model and station, through the batch engine
// (batch.hpp) on all cores. What `gustload batch` and Python's batch_files run.
//
// Records are loaded (read and resampled, or generated) in parallel, in chunks, and each chunk
// goes through one engine call (BatchFilesStream), so memory is bounded by a chunk whatever the
// number of records: a chunk holds at most max(64, 16 x threads) records and kBatchChunkSamples
// samples of wind (8 bytes each), or one record per worker thread when records are longer, plus a
// turbulence embedding per thread generating (turbulence.hpp). Records are never listed one by
// one: the input files are, a .npy array's rows and the synthetic seeds are counted.
// Per record r, model m and station s the result holds the load statistics of load_statistics.hpp
// (max, min, their sample, rms of dn [g]); sample k of record r is at t = t0_r + k h, t0_r the
// record's own first time (a file's first time stamp, 0 for a synthetic record or an array's).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/model/triangle_hold.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {

class BatchEngine;
class NpyArray;

struct BatchFilesRequest {
  std::string condition;              ///< "" for the aircraft's first condition
  std::vector<ModelSpec> models;      ///< at least one
  std::vector<std::string> stations;  ///< names or ft; empty: every station of the aircraft
  double dt_s = 0.02;                 ///< h; files are resampled to it
  /// Wind files (CSV, NetCDF, .npy at dt_s), or directories (their *.csv, *.nc, *.npy, sorted).
  std::vector<std::string> inputs;
  std::size_t synthetic = 0;  ///< synthetic records of `synthetic_wind`
  WindSpec synthetic_wind = WindSpec::parse("vonkarman:6,2500");
  double duration_s = 0;   ///< synthetic length (0: natural), file truncation (0: none)
  std::uint64_t seed = 1;  ///< of the first synthetic record; then seed + 1, ...
  unsigned threads = 0;    ///< 0: every core (Quantity::threads)
  double max_gap_s = 1.0;  ///< file winds
  bool force = false;      ///< run models check_divergence would refuse (simulation.hpp)
};

struct BatchRecordInfo {
  std::string source;                 ///< the file path, "PATH[r]" for an array's, or the spec
  std::optional<std::uint64_t> seed;  ///< synthetic records
  std::size_t samples = 0;
  double t0_s = 0;                               ///< time of sample 0
  std::string file = {};                         ///< the file read ("" for a synthetic record)
  std::optional<std::size_t> array_record = {};  ///< row r of a .npy array (0-based)
};

struct BatchFilesResult {
  FlightPoint point;
  std::vector<ModelSpec> models;
  std::vector<double> stations_ft;
  std::vector<std::string> station_names;  ///< "" for a bare distance
  double dt_s = 0;
  std::vector<BatchRecordInfo> records;
  std::vector<LoadStatistics> statistics;  ///< [record][model][station] flattened
  std::vector<std::string> warnings;       ///< stability and wind-file findings
  unsigned threads = 0;                    ///< worker threads used

  const LoadStatistics& at(std::size_t record, std::size_t model, std::size_t station) const {
    return statistics[(record * models.size() + model) * stations_ft.size() + station];
  }
  /// Time of sample k of record r, s.
  double time_s(std::size_t record, std::size_t sample) const {
    return records[record].t0_s + static_cast<double>(sample) * dt_s;
  }
};

/// Records done so far and in all, called after each chunk (from the calling thread).
using BatchProgress = std::function<void(std::size_t done, std::size_t total)>;

/// The wind files a request names, in order (a directory's *.csv, *.nc and *.npy files, sorted).
/// InputError for a missing input or a directory with no wind file.
std::vector<std::string> batch_input_files(const BatchFilesRequest& request);

inline constexpr std::size_t kBatchChunkSamples = std::size_t{1} << 24;  ///< 128 MiB of wind

/// The records first .. first + records.size() - 1 of a batch and their statistics.
struct BatchChunk {
  std::size_t first = 0;
  std::vector<BatchRecordInfo> records;
  std::vector<LoadStatistics> statistics;  ///< [record of the chunk][model][station] flattened
  std::vector<std::string> warnings;       ///< wind-file findings of these records
};

/// What BatchFilesStream::next may pass a chunk to before its winds are released: the chunk, its
/// winds at h (as the engine ran them, [record of the chunk]) and the engine, for callers that
/// need more than the statistics (exceedance.hpp counts each record's loads).
using BatchChunkVisitor =
    std::function<void(const BatchChunk& chunk, std::span<const std::span<const double>> winds_ftps,
                       const BatchEngine& engine)>;

/// A batch computed chunk by chunk in record order: what `gustload batch` writes as it goes, in
/// memory bounded by a chunk (above) and the list of input files.
class BatchFilesStream {
 public:
  /// Checks the request, resolves the condition and stations, lists the files and opens every
  /// .npy header. InputError for every bad input (as batch_files).
  BatchFilesStream(const Aircraft& aircraft, const BatchFilesRequest& request);
  ~BatchFilesStream();
  BatchFilesStream(const BatchFilesStream&) = delete;
  BatchFilesStream& operator=(const BatchFilesStream&) = delete;

  /// Everything batch_files returns but the records and their statistics (warnings: stability).
  const BatchFilesResult& setup() const { return setup_; }
  std::size_t records() const { return total_; }  ///< in all
  std::size_t done() const { return done_; }
  /// Each synthetic record's samples and peak memory (wind.hpp), nullopt without synthetic
  /// records or for a file spec.
  const std::optional<WindFootprint>& synthetic_footprint() const { return synthetic_; }
  /// The next chunk (its vectors replaced); false, with an empty chunk, once every record is done.
  /// InputError naming the record (file, line, column) or the chunk's records.
  bool next(BatchChunk& chunk);
  /// The same, passing the chunk to `visit` (when set) once its statistics are done.
  bool next(BatchChunk& chunk, const BatchChunkVisitor& visit);

 private:
  struct Source;  // a wind file (a .npy array: its rows), or the synthetic records
  BatchRecordInfo info(std::size_t record, const NpyArray*& array) const;
  BatchFilesRequest request_;
  BatchFilesResult setup_;
  std::vector<DiscreteModel> discrete_;  // the models, for the divergence check
  std::unique_ptr<BatchEngine> engine_;
  BatchRecordInfo longest_;   // the longest record so far (check_divergence)
  WindContext wind_context_;  // of every record (a synthetic one's seed set per record)
  std::vector<Source> sources_;
  std::optional<WindFootprint> synthetic_;
  std::size_t total_ = 0, done_ = 0;
  std::size_t source_ = 0, source_first_ = 0;  // the source of record done_ and its first record
};

// ---- the summary across records (`batch --summary`) ----
// For each model and station, percentiles across the records of three statistics: peak |dn|,
// rms and min dn, by percentile() (load_statistics.hpp: Hyndman & Fan type 7, numpy.percentile's
// default). Peak and rms are read upward: p90 is numpy.percentile(values, 90), "max" the greatest.
// The minima are read downward, by severity: p90 of min_dn is numpy.percentile(min_dn, 10), the
// level 90 % of the records' minima stay above, and "max" is the most negative minimum.

/// The percentiles a summary gives by default (the greatest value is always given too, as "max").
inline const std::vector<double> kDefaultSummaryPercentiles{50, 90, 99};

struct BatchSummaryRow {
  std::size_t model = 0, station = 0;  ///< indices into BatchFilesResult's models and stations
  std::size_t records = 0;
  /// One per percentile, then the extreme ("max"), g.
  std::vector<double> peak_abs_g, min_g, rms_g;
};

struct BatchSummary {
  std::vector<double> percentiles;    ///< as requested, each within Quantity::percentile
  std::vector<BatchSummaryRow> rows;  ///< model-major, then station
};

/// Collects the statistics of a batch's chunks (three doubles a record, model and station) and
/// summarizes them.
class BatchSummaryBuilder {
 public:
  /// InputError for a percentile outside Quantity::percentile (naming it).
  BatchSummaryBuilder(const BatchFilesResult& setup, std::vector<double> percentiles);
  void add(const BatchChunk& chunk);
  void add(const BatchFilesResult& result);  ///< every record of a finished batch
  /// InputError when no record was added.
  BatchSummary summary() const;

 private:
  void add(const LoadStatistics* statistics, std::size_t records);
  std::size_t loads_ = 0, stations_ = 0;
  std::vector<double> percentiles_;
  std::vector<std::vector<double>> peak_, min_, rms_;  // per load: one per record
};

/// The label of a summary column: "p50", "p99.9", and "max" for the extreme.
std::string summary_column_label(const BatchSummary& summary, std::size_t column);

/// Runs the batch: a BatchFilesStream collected. InputError for every bad input, naming the record
/// (file, line, column).
BatchFilesResult batch_files(const Aircraft& aircraft, const BatchFilesRequest& request,
                             const BatchProgress& progress = {});

}  // namespace gustload
