// Turbulence hazard metrics of the cabin loads: trailing-window rms and peaks, offline and in
// real time.
//
// For a load series dn_k [g] (k = 0 .. N-1, t_k = t0 + k h) and a window of n = round(T / h)
// samples (T the window length, s):
// clang-format off
//   rms_k   = sqrt((1/n) sum_{i=k-n+1}^{k} dn_i^2)      defined for k >= n - 1 (window full)  [g]
//   max_k   = max over the same samples,  min_k = min,  peak_k = max(max_k, -min_k)           [g]
//   rms_max = max_k rms_k, at t_rms_max = t_k (the time of the window's last sample)
//   peak |dn| = max_k |dn_k| over the record, at t_peak
// clang-format on
// rms is about zero (dn is an increment from 1 g), as in load_statistics.hpp.
//
// Numerics. TrailingWindow keeps the window's sum of squares as a running sum (add the new
// square, subtract the one leaving) with Neumaier compensation, and refreshes it from a second
// compensated sum that has added the last n squares afresh (no subtraction) every n samples: the
// error never accumulates beyond one window's compensated sum, whatever the record's length (tested
// against direct sums over 2e6-sample records with large bursts). max and min come from monotone
// queues (each sample enters and leaves once: amortised O(1), at most n held). All storage is
// allocated at construction; push() allocates nothing.
//
// Stewart's metric. Stewart (E. C. Stewart, "A Sensor-Independent Gust Hazard Metric", AIAA
// 2001-4135, NASA Langley, 2001) describes a pilot-oriented metric of three numbers over a
// computational interval tau: the average airplane response, the positive peak response and the
// negative peak response, estimated from a measured gust time history through the gust amplitude
// A_tau that would produce a 1 g response. The stored sources give only the abstract and the
// nomenclature, not how A_tau and the "average" are computed, so gustload does not compute
// Stewart's estimate. It reports the three response quantities that metric stands for, computed
// exactly from the model's loads: the window rms (average response), max dn and min dn (positive
// and negative peaks), over the same trailing window.
//
// Severity classes. No source found gives thresholds on these load metrics for transport aircraft,
// so there is no default: classes exist only when the caller gives thresholds
// (SeverityThresholds), applied to rms_max.
//
// Look-ahead (the paper's purpose: cabin loads predicted from the wind measured ahead, e.g. by a
// radar). Push into a StreamingEngine each wind sample as soon as it is measured, M samples (M h
// seconds, the look-ahead distance over the true airspeed) before the aircraft reaches it; feed the
// engine's loads to a StreamingHazard after each push. The engine's loads are then those the
// aircraft will feel M samples from now, and the hazard's trailing window holds the predicted
// loads of [now + (M - n + 1) h, now + M h]: with M = n, the predicted rms and peaks over the next
// window at every station. The model is linear and the engine's state comes from the same wind
// history, so the prediction is exactly the offline computation over that window, only earlier.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/engine/streaming.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/numerics/compensated_sum.hpp"

namespace gustload {

/// Trailing-window rms, max and min of one stream (see the top of this file).
class TrailingWindow {
 public:
  /// 1 <= n <= kMaxHazardWindowSamples samples (InputError otherwise). Without `extremes` the
  /// window keeps the rms only (max() and min() are NaN): a forecast's rms per sample costs a
  /// third.
  explicit TrailingWindow(std::size_t samples, bool extremes = true);

  /// Adds one sample (finite: the caller checks). No allocation.
  void push(double x) noexcept;
  void reset() noexcept;

  std::size_t window() const noexcept { return n_; }
  std::uint64_t pushed() const noexcept { return pushed_; }
  bool full() const noexcept { return pushed_ >= n_; }
  /// rms of the last n samples; NaN until the window is full.
  double rms() const noexcept;
  /// rms() squared, without the square root (a maximum over samples needs one root at the end).
  double mean_square() const noexcept;
  /// Extremes of the last min(n, pushed) samples; NaN before any push.
  double max() const noexcept;
  double min() const noexcept;
  double peak_abs() const noexcept;

 private:
  struct MonotoneQueue {  // ring of (value, sample) with values decreasing (max) from the front
    std::vector<double> value;
    std::vector<std::uint64_t> sample;
    std::size_t head = 0, count = 0;
  };
  void push_queue(MonotoneQueue& q, double x, bool for_max) noexcept;

  std::size_t n_;
  bool extremes_ = true;
  std::vector<double> ring_;  // the last n samples
  std::size_t next_ = 0;      // ring_ slot of the next sample
  std::uint64_t pushed_ = 0;
  CompensatedSum running_, fresh_;
  std::size_t fresh_count_ = 0;
  MonotoneQueue max_q_, min_q_;
};

/// Largest trailing window, samples (memory: 40 bytes a sample and load).
inline constexpr std::size_t kMaxHazardWindowSamples = 10000000;

/// n = round(window_s / h): InputError naming the quantities unless window_s is in the hazard
/// window range and 2 <= n <= kMaxHazardWindowSamples.
std::size_t hazard_window_samples(double window_s, double dt_s);

/// Severity classes: ascending thresholds, "light=0.1,moderate=0.2,severe=0.3" (names and g). A
/// value gets the last class whose threshold it reaches, or "none" below the first.
struct SeverityThresholds {
  std::vector<std::pair<std::string, double>> classes;
  /// InputError naming the item for a bad name, value (load threshold range) or order.
  static SeverityThresholds parse(std::string_view text);
  std::string classify(double value_g) const;
};

struct HazardOptions {
  double window_s = 5;
  std::optional<SeverityThresholds> thresholds;
  bool keep_series = true;  ///< rolling rms per row (the cabin mode keeps none)
};

struct HazardRow {
  ModelSpec spec;
  double station_ft = 0;
  std::string station_name;
  double rms_max_g = 0;  ///< NaN when the record is shorter than the window
  double t_rms_max_s = 0;
  double window_max_g = 0;  ///< max dn in the window of rms_max (positive peak)
  double window_min_g = 0;  ///< min dn in that window (negative peak)
  double peak_abs_g = 0;    ///< over the record
  double t_peak_s = 0;
  std::optional<std::string> severity;
  std::vector<double> rolling_rms_g;  ///< per sample, NaN until the window is full
};

struct HazardResult {
  double window_s = 0;  ///< n h, the window actually used
  std::size_t window_samples = 0;
  std::vector<double> t_s;
  std::vector<HazardRow> rows;  ///< the study's series order (spec-major, then station)
};

/// The metrics of every series of a study.
HazardResult hazard(const StudyResult& study, const HazardOptions& options);

/// One series (t_s and dn_g of one length).
HazardRow hazard_row(std::span<const double> t_s, std::span<const double> dn_g,
                     std::size_t window_samples, const HazardOptions& options);

/// Along the cabin: the metrics at every station of the grid for every model of the study (rows
/// model-major, without rolling series) and, per model, the worst station (largest rms_max; ties:
/// the larger peak). Both metrics are convex in d (a maximum over k of norms of affine functions of
/// d), so the worst station is an end of [D1, D2] unless the profile is flat.
struct CabinHazard {
  HazardResult result;
  std::vector<HazardRow> worst;  ///< one per model
};
CabinHazard cabin_hazard(const StudyResult& study, const CabinGrid& grid,
                         const HazardOptions& options);

/// The hazard metrics of every load of a StreamingEngine, updated sample by sample: compose it
/// with the engine and call update(engine) after each push (and after finish()). O(1) per load
/// and sample (amortised for the extremes), no allocation after construction (tested with a
/// counting operator new). Loads of sample -1 (an anticipating model's response before the record)
/// are skipped, so the stream equals hazard() over the record sample for sample.
/// It belongs to the engine it was made with (that object, at that address: do not move the
/// engine while the hazard is in use).
class StreamingHazard {
 public:
  StreamingHazard(const StreamingEngine& engine, double window_s);

  /// Takes the engine's current loads of every model whose sample index advanced. No allocation.
  /// InputError for another engine than the one the hazard was made with.
  void update(const StreamingEngine& engine);
  void reset() noexcept;

  std::size_t window_samples() const noexcept { return n_; }
  std::size_t models() const noexcept { return newest_.size(); }  ///< the engine's
  std::size_t stations() const noexcept { return stations_; }     ///< the engine's
  /// The trailing window of (model, station): rms (NaN until full), max, min, peak |dn| [g].
  /// std::out_of_range unless model < the engine's models() and station < its stations().
  const TrailingWindow& window(std::size_t model, std::size_t station) const;
  /// Sample index of the newest load taken for model m (-1: none yet); std::out_of_range unless
  /// model < the engine's models().
  std::int64_t newest_sample(std::size_t model) const;

 private:
  const StreamingEngine* engine_;  // identity only (compared, never dereferenced)
  std::size_t n_;
  std::size_t stations_;
  std::vector<TrailingWindow> windows_;
  std::vector<std::int64_t> newest_;
};

}  // namespace gustload
