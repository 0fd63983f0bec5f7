// Batch runs over wind files, directories and seeds (include/gustload/analysis/batch_files.hpp).
#include "gustload/analysis/batch_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "base/parallel.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/engine/batch.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/io/npy.hpp"
#include "gustload/model/state_space.hpp"

namespace gustload {

// One wind file (a .npy array: its rows, mapped once for the whole run), or the synthetic records.
struct BatchFilesStream::Source {
  std::string file;                 // "" for the synthetic records
  std::unique_ptr<NpyArray> array;  // a .npy file
  std::size_t records = 1;
};

std::vector<std::string> batch_input_files(const BatchFilesRequest& q) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& input : q.inputs) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      std::vector<std::string> files;
      for (const auto& entry : fs::directory_iterator(input, ec)) {
        const auto extension = entry.path().extension();
        if (entry.is_regular_file() &&
            (extension == ".csv" || extension == ".nc" || extension == ".npy")) {
          files.push_back(entry.path().string());
        }
      }
      if (ec) throw InputError(fmt::format("cannot list directory '{}': {}", input, ec.message()));
      if (files.empty()) {
        throw InputError(
            fmt::format("directory '{}' holds no *.csv, *.nc or *.npy wind file", input));
      }
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(input, ec)) {
      out.push_back(input);
    } else {
      throw InputError(fmt::format("wind input '{}' is neither a file nor a directory", input));
    }
  }
  return out;
}

BatchFilesStream::BatchFilesStream(const Aircraft& aircraft, const BatchFilesRequest& q)
    : request_(q) {
  if (q.models.empty()) throw InputError("a batch needs at least one model (1-4)");
  check_quantity(Quantity::threads, q.threads);
  check_quantity(Quantity::time_step, q.dt_s);
  check_quantity(Quantity::duration, q.duration_s);
  check_quantity(Quantity::max_gap, q.max_gap_s);
  check_quantity(Quantity::record_count, static_cast<double>(q.synthetic));
  BatchFilesResult& r = setup_;
  r.point = resolve(aircraft, q.condition);
  r.warnings = check_stability(r.point).warnings;
  r.models = q.models;
  r.dt_s = q.dt_s;
  if (q.stations.empty()) {
    for (const Station& s : aircraft.stations) r.stations_ft.push_back(s.d_ft);
    if (r.stations_ft.empty()) r.stations_ft.push_back(0.0);
  } else {
    r.stations_ft = resolve_stations(aircraft, q.stations);
  }
  for (double d : r.stations_ft) r.station_names.push_back(aircraft.station_name(d));
  for (const ModelSpec& spec : q.models) discrete_.push_back(discretize(r.point, spec, q.dt_s));
  BatchOptions options;
  options.threads = q.threads;
  engine_ = std::make_unique<BatchEngine>(discrete_, r.stations_ft, options);
  r.threads = engine_->threads();
  for (std::string& file : batch_input_files(q)) {
    Source source{std::move(file), nullptr, 1};
    if (is_npy_file(source.file)) {
      source.array = std::make_unique<NpyArray>(source.file);
      source.records = source.array->records();
    }
    total_ += source.records;
    sources_.push_back(std::move(source));
  }
  wind_context_.true_airspeed_ftps = r.point.true_airspeed_ftps;
  wind_context_.dt_s = q.dt_s;
  wind_context_.duration_s = q.duration_s;
  wind_context_.max_gap_s = q.max_gap_s;
  if (q.synthetic > 0) {
    synthetic_ = wind_footprint(q.synthetic_wind, wind_context_);
    sources_.push_back({"", nullptr, q.synthetic});
    total_ += q.synthetic;
  }
  if (total_ == 0) {
    throw InputError(
        "no wind record: give wind files or directories, or a number of synthetic "
        "records");
  }
}

BatchFilesStream::~BatchFilesStream() = default;

BatchRecordInfo BatchFilesStream::info(std::size_t record, const NpyArray*& array) const {
  // Records are visited in order: record lies in sources_[source_] or a later source.
  std::size_t s = source_, first = source_first_;
  while (record >= first + sources_[s].records) first += sources_[s++].records;
  const Source& source = sources_[s];
  const std::size_t row = record - first;
  array = source.array.get();
  if (source.file.empty()) return {request_.synthetic_wind.text, request_.seed + row, 0, 0};
  if (array) return {array->record_name(row), std::nullopt, 0, 0, source.file, row};
  return {source.file, std::nullopt, 0, 0, source.file};
}

bool BatchFilesStream::next(BatchChunk& chunk) { return next(chunk, {}); }

bool BatchFilesStream::next(BatchChunk& chunk, const BatchChunkVisitor& visit) {
  const BatchFilesRequest& q = request_;
  chunk.first = done_;
  chunk.records.clear();
  chunk.statistics.clear();
  chunk.warnings.clear();
  if (done_ == total_) return false;
  const unsigned threads = engine_->threads();
  const std::size_t max_records = std::max<std::size_t>(64, 16 * threads);
  std::vector<const NpyArray*> arrays;
  std::vector<WindSeries> winds;
  std::vector<std::span<const double>> spans;
  // The chunk in rounds of consecutive records loaded in parallel. A record whose size is known
  // before it is made (a synthetic one) joins a round while the chunk's samples stay within
  // kBatchChunkSamples; one whose size is known only once read (a file) joins while the round has
  // fewer than one per thread; an array's row costs nothing (a view into the mapping).
  std::size_t held = 0;  // samples of the chunk's winds in memory
  std::size_t end = done_;
  while (end < total_ && end - done_ < max_records && held < kBatchChunkSamples) {
    const std::size_t begin = end;
    std::size_t unknown = 0;
    while (end < total_ && end - done_ < max_records) {
      const NpyArray* array = nullptr;
      BatchRecordInfo record = info(end, array);
      if (record.seed && synthetic_) {
        if (held + synthetic_->samples > kBatchChunkSamples && end - done_ >= threads) break;
        held += synthetic_->samples;
      } else if (!array) {
        if (unknown == threads) break;
        ++unknown;
      }
      chunk.records.push_back(std::move(record));
      arrays.push_back(array);
      ++end;
    }
    if (end == begin) break;
    winds.resize(end - done_);
    spans.resize(end - done_);
    detail::run_parallel(end - begin, threads, [&](std::size_t k) {
      const std::size_t i = begin - done_ + k;
      BatchRecordInfo& info = chunk.records[i];
      if (arrays[i]) {
        const NpyArray& array = *arrays[i];
        array.check_record(*info.array_record);
        spans[i] = array.record(*info.array_record);
        if (q.duration_s > 0) {
          const std::size_t keep = wind_sample_count(info.source, q.duration_s, q.dt_s);
          if (keep < spans[i].size()) {
            spans[i] = spans[i].first(keep);
          } else if (keep > spans[i].size()) {
            winds[i].warnings.push_back(fmt::format(
                "{}: the duration {} s is longer than the record's {} s: the wind ends with it",
                info.source, q.duration_s, static_cast<double>(spans[i].size() - 1) * q.dt_s));
          }
        }
        info.samples = spans[i].size();
        info.t0_s = 0;
        return;
      }
      WindContext local = wind_context_;
      if (info.seed) local.seed = *info.seed;
      winds[i] = info.seed ? make_wind(q.synthetic_wind, local)
                           : make_wind(WindSpec{FileWind{info.file}, "file:" + info.file}, local);
      spans[i] = winds[i].wg_ftps;
      info.samples = winds[i].wg_ftps.size();
      info.t0_s = winds[i].t0_s;
    });
    for (std::size_t i = begin - done_; i < end - done_; ++i) {
      if (!arrays[i] && !(chunk.records[i].seed && synthetic_)) held += spans[i].size();
    }
  }
  const std::size_t n = end - done_;
  for (std::size_t i = 0; i < n; ++i) {
    chunk.warnings.insert(chunk.warnings.end(), winds[i].warnings.begin(), winds[i].warnings.end());
    if (auto w = airspeed_mismatch_warning(winds[i], setup_.point)) chunk.warnings.push_back(*w);
    // A divergence grows with the length: the longest record so far is checked.
    const BatchRecordInfo& info = chunk.records[i];
    if (info.samples > longest_.samples) {
      for (const DiscreteModel& m : discrete_) {
        try {
          (void)check_divergence(m, info.samples, q.force);
        } catch (const InputError& e) {
          throw InputError(fmt::format("record {} ({}): {}", done_ + i + 1, info.source, e.what()));
        }
      }
      longest_ = info;
    }
  }
  try {
    chunk.statistics = engine_->statistics(spans);
  } catch (const InputError& e) {
    throw InputError(fmt::format("records {}..{}: {}", done_ + 1, done_ + n, e.what()));
  }
  if (visit) visit(chunk, spans, *engine_);
  done_ = end;
  if (done_ == total_) {
    for (const DiscreteModel& m : discrete_) {
      if (auto w = check_divergence(m, longest_.samples, q.force)) {
        chunk.warnings.push_back(fmt::format("{} (the longest record): {}", longest_.source, *w));
      }
    }
  }
  while (source_ < sources_.size() && done_ >= source_first_ + sources_[source_].records) {
    source_first_ += sources_[source_++].records;
  }
  return true;
}

BatchSummaryBuilder::BatchSummaryBuilder(const BatchFilesResult& setup,
                                         std::vector<double> percentiles)
    : loads_(setup.models.size() * setup.stations_ft.size()),
      stations_(setup.stations_ft.size()),
      percentiles_(std::move(percentiles)),
      peak_(loads_),
      min_(loads_),
      rms_(loads_) {
  for (double p : percentiles_) check_quantity(Quantity::percentile, p, "summary percentiles: ");
}

void BatchSummaryBuilder::add(const LoadStatistics* st, std::size_t records) {
  for (std::size_t r = 0; r < records; ++r) {
    for (std::size_t l = 0; l < loads_; ++l) {
      const LoadStatistics& s = st[r * loads_ + l];
      peak_[l].push_back(s.peak_abs_g());
      min_[l].push_back(s.min_g);
      rms_[l].push_back(s.rms_g);
    }
  }
}

void BatchSummaryBuilder::add(const BatchChunk& chunk) {
  add(chunk.statistics.data(), chunk.records.size());
}

void BatchSummaryBuilder::add(const BatchFilesResult& result) {
  add(result.statistics.data(), result.records.size());
}

BatchSummary BatchSummaryBuilder::summary() const {
  if (loads_ == 0 || peak_[0].empty()) throw InputError("batch summary of no record");
  BatchSummary out;
  out.percentiles = percentiles_;
  for (std::size_t l = 0; l < loads_; ++l) {
    BatchSummaryRow row;
    row.model = l / stations_;
    row.station = l % stations_;
    row.records = peak_[l].size();
    std::vector<double> peak = peak_[l], min = min_[l], rms = rms_[l];
    std::sort(peak.begin(), peak.end());
    std::sort(min.begin(), min.end());
    std::sort(rms.begin(), rms.end());
    for (double p : percentiles_) {
      row.peak_abs_g.push_back(sorted_percentile(peak, p));
      row.min_g.push_back(sorted_percentile(min, 100 - p));  // read downward (the header)
      row.rms_g.push_back(sorted_percentile(rms, p));
    }
    row.peak_abs_g.push_back(peak.back());
    row.min_g.push_back(min.front());
    row.rms_g.push_back(rms.back());
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string summary_column_label(const BatchSummary& summary, std::size_t column) {
  return column < summary.percentiles.size() ? fmt::format("p{}", summary.percentiles[column])
                                             : "max";
}

BatchFilesResult batch_files(const Aircraft& aircraft, const BatchFilesRequest& q,
                             const BatchProgress& progress) {
  BatchFilesStream stream(aircraft, q);
  BatchFilesResult r = stream.setup();
  const std::size_t total = stream.records();
  r.records.reserve(total);
  r.statistics.reserve(total * r.models.size() * r.stations_ft.size());
  if (progress) progress(0, total);
  BatchChunk chunk;
  while (stream.next(chunk)) {
    r.records.insert(r.records.end(), chunk.records.begin(), chunk.records.end());
    r.statistics.insert(r.statistics.end(), chunk.statistics.begin(), chunk.statistics.end());
    r.warnings.insert(r.warnings.end(), chunk.warnings.begin(), chunk.warnings.end());
    if (progress) progress(stream.done(), total);
  }
  return r;
}

}  // namespace gustload
