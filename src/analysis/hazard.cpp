// Turbulence hazard metrics (include/gustload/analysis/hazard.hpp).
#include "gustload/analysis/hazard.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/text.hpp"
#include "gustload/engine/simulation.hpp"

namespace gustload {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// ---- TrailingWindow ----

TrailingWindow::TrailingWindow(std::size_t samples, bool extremes)
    : n_(samples), extremes_(extremes) {
  if (samples < 1 || samples > kMaxHazardWindowSamples) {
    throw InputError(fmt::format("a trailing window of {} samples: it needs 1 to {}", samples,
                                 kMaxHazardWindowSamples));
  }
  ring_.assign(n_, 0.0);
  if (!extremes_) return;
  for (MonotoneQueue* q : {&max_q_, &min_q_}) {
    q->value.assign(n_, 0.0);
    q->sample.assign(n_, 0);
  }
}

void TrailingWindow::reset() noexcept {
  next_ = 0;
  pushed_ = 0;
  running_ = fresh_ = CompensatedSum{};
  fresh_count_ = 0;
  max_q_.head = max_q_.count = 0;
  min_q_.head = min_q_.count = 0;
}

void TrailingWindow::push_queue(MonotoneQueue& q, double x, bool for_max) noexcept {
  const std::uint64_t k = pushed_;
  while (q.count > 0 && q.sample[q.head] + n_ <= k) {  // left the window
    q.head = q.head + 1 == n_ ? 0 : q.head + 1;
    --q.count;
  }
  while (q.count > 0) {  // dominated by x: never an extreme again
    const std::size_t back = (q.head + q.count - 1) % n_;
    if (for_max ? q.value[back] <= x : q.value[back] >= x) {
      --q.count;
    } else {
      break;
    }
  }
  const std::size_t at = (q.head + q.count) % n_;
  q.value[at] = x;
  q.sample[at] = k;
  ++q.count;
}

void TrailingWindow::push(double x) noexcept {
  if (pushed_ >= n_) {
    const double old = ring_[next_];
    running_.add(-old * old);
  }
  ring_[next_] = x;
  next_ = next_ + 1 == n_ ? 0 : next_ + 1;
  const double x2 = x * x;
  running_.add(x2);
  fresh_.add(x2);
  if (++fresh_count_ == n_) {  // fresh_ holds exactly the last n squares: no subtraction in it
    running_ = fresh_;
    fresh_ = CompensatedSum{};
    fresh_count_ = 0;
  }
  if (extremes_) {
    push_queue(max_q_, x, true);
    push_queue(min_q_, x, false);
  }
  ++pushed_;
}

double TrailingWindow::mean_square() const noexcept {
  if (!full()) return kNaN;
  return std::max(0.0, running_.value()) / static_cast<double>(n_);
}

double TrailingWindow::rms() const noexcept { return std::sqrt(mean_square()); }

double TrailingWindow::max() const noexcept {
  return max_q_.count > 0 ? max_q_.value[max_q_.head] : kNaN;
}

double TrailingWindow::min() const noexcept {
  return min_q_.count > 0 ? min_q_.value[min_q_.head] : kNaN;
}

double TrailingWindow::peak_abs() const noexcept { return std::max(max(), -min()); }

// ---- offline ----

std::size_t hazard_window_samples(double window_s, double dt_s) {
  check_quantity(Quantity::hazard_window, window_s, "hazard: ");
  check_quantity(Quantity::time_step, dt_s, "hazard: ");
  const double n = std::round(window_s / dt_s);
  if (!(n >= 2)) {
    throw InputError(
        fmt::format("hazard: a window of {} s holds {} sample(s) of h = {} s; it needs at least 2",
                    window_s, n, dt_s));
  }
  if (!(n <= static_cast<double>(kMaxHazardWindowSamples))) {
    throw InputError(fmt::format(
        "hazard: a window of {} s at h = {} s is {:.3g} samples, more than {} (40 bytes a sample "
        "and load): use a shorter window or a larger time step",
        window_s, dt_s, n, kMaxHazardWindowSamples));
  }
  return static_cast<std::size_t>(n);
}

SeverityThresholds SeverityThresholds::parse(std::string_view text) {
  SeverityThresholds out;
  std::size_t start = 0;
  const std::string all(trim(text));
  if (all.empty()) throw InputError("severity thresholds: empty (give NAME=G,NAME=G,...)");
  while (start <= all.size()) {
    std::size_t comma = all.find(',', start);
    if (comma == std::string::npos) comma = all.size();
    const std::string_view item = trim(std::string_view(all).substr(start, comma - start));
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      throw InputError(fmt::format(
          "severity thresholds '{}': '{}' is not NAME=VALUE (e.g. light=0.1,moderate=0.2)", all,
          item));
    }
    const std::string name(trim(item.substr(0, eq)));
    if (name.empty() || name == "none") {
      throw InputError(fmt::format(
          "severity thresholds '{}': '{}' needs a class name (not empty, not 'none')", all, item));
    }
    const auto v = parse_finite_double(item.substr(eq + 1));
    if (!v) {
      throw InputError(
          fmt::format("severity thresholds '{}': the value of '{}' is not a number", all, name));
    }
    check_quantity(Quantity::load_threshold, *v,
                   fmt::format("severity thresholds '{}', class '{}': ", all, name));
    for (const auto& [n, t] : out.classes) {
      if (n == name) {
        throw InputError(
            fmt::format("severity thresholds '{}': class '{}' given twice", all, name));
      }
    }
    if (!out.classes.empty() && !(*v > out.classes.back().second)) {
      throw InputError(fmt::format(
          "severity thresholds '{}': class '{}' ({} g) must have a larger threshold than '{}' "
          "({} g): give the classes in increasing order",
          all, name, *v, out.classes.back().first, out.classes.back().second));
    }
    out.classes.emplace_back(name, *v);
    start = comma + 1;
  }
  return out;
}

std::string SeverityThresholds::classify(double value) const {
  std::string out = "none";
  for (const auto& [name, threshold] : classes) {
    if (value >= threshold) out = name;
  }
  return out;
}

HazardRow hazard_row(std::span<const double> t, std::span<const double> dn, std::size_t n,
                     const HazardOptions& options) {
  if (dn.empty() || t.size() != dn.size()) {
    throw InputError(fmt::format("hazard: a series of {} loads and {} times", dn.size(), t.size()));
  }
  HazardRow row;
  // A window longer than the record never fills: only the record's peak (no window storage).
  TrailingWindow w(std::min(n, dn.size()));
  const bool fills = n <= dn.size();
  row.rms_max_g = kNaN;
  row.window_max_g = row.window_min_g = kNaN;
  if (options.keep_series) row.rolling_rms_g.resize(dn.size());
  for (std::size_t k = 0; k < dn.size(); ++k) {
    const double x = dn[k];
    if (!std::isfinite(x)) throw InputError(fmt::format("hazard: load sample {} is not finite", k));
    w.push(x);
    const double r = fills ? w.rms() : kNaN;
    if (options.keep_series) row.rolling_rms_g[k] = r;
    if (r > row.rms_max_g || (std::isnan(row.rms_max_g) && !std::isnan(r))) {
      row.rms_max_g = r;
      row.t_rms_max_s = t[k];
      row.window_max_g = w.max();
      row.window_min_g = w.min();
    }
    if (std::abs(x) > row.peak_abs_g || k == 0) {
      row.peak_abs_g = std::abs(x);
      row.t_peak_s = t[k];
    }
  }
  if (options.thresholds && !std::isnan(row.rms_max_g)) {
    row.severity = options.thresholds->classify(row.rms_max_g);
  }
  return row;
}

HazardResult hazard(const StudyResult& study, const HazardOptions& options) {
  HazardResult out;
  out.window_samples = hazard_window_samples(options.window_s, study.dt_s);
  out.window_s = static_cast<double>(out.window_samples) * study.dt_s;
  out.t_s = study.t_s;
  for (const StudySeries& s : study.series) {
    HazardRow row = hazard_row(study.t_s, s.dn_g, out.window_samples, options);
    row.spec = s.spec;
    row.station_ft = s.station_ft;
    row.station_name = s.station_name;
    out.rows.push_back(std::move(row));
  }
  return out;
}

CabinHazard cabin_hazard(const StudyResult& study, const CabinGrid& grid,
                         const HazardOptions& options) {
  const std::vector<double> stations = grid.stations();
  CabinHazard out;
  out.result.window_samples = hazard_window_samples(options.window_s, study.dt_s);
  out.result.window_s = static_cast<double>(out.result.window_samples) * study.dt_s;
  out.result.t_s = study.t_s;
  HazardOptions no_series = options;
  no_series.keep_series = false;
  for (const DiscreteModel& m : study.discrete) {
    const BasisResponse basis = simulate_basis(m, study.wg_ftps);
    std::optional<HazardRow> worst;
    for (double d : stations) {
      HazardRow row = hazard_row(study.t_s, basis.at(d), out.result.window_samples, no_series);
      row.spec = m.spec;
      row.station_ft = d;
      row.station_name = grid.name_at(d);
      const bool better =
          !worst || row.rms_max_g > worst->rms_max_g ||
          (row.rms_max_g == worst->rms_max_g && row.peak_abs_g > worst->peak_abs_g) ||
          (std::isnan(worst->rms_max_g) && row.peak_abs_g > worst->peak_abs_g);
      if (better) worst = row;
      out.result.rows.push_back(std::move(row));
    }
    out.worst.push_back(*worst);
  }
  return out;
}

// ---- streaming ----

StreamingHazard::StreamingHazard(const StreamingEngine& engine, double window_s)
    : engine_(&engine),
      n_(hazard_window_samples(window_s, engine.dt_s())),
      stations_(engine.stations()) {
  const std::size_t loads = engine.models() * engine.stations();
  windows_.reserve(loads);
  for (std::size_t i = 0; i < loads; ++i) windows_.emplace_back(n_);
  newest_.assign(engine.models(), -1);
}

void StreamingHazard::update(const StreamingEngine& engine) {
  if (&engine != engine_) {
    throw InputError(
        "streaming hazard: update() with another engine than the one the hazard was made with");
  }
  const std::size_t models = newest_.size();
  for (std::size_t m = 0; m < models; ++m) {
    const std::int64_t k = engine.sample_index(m);
    if (k < 0 || k <= newest_[m]) continue;
    for (std::size_t s = 0; s < stations_; ++s)
      windows_[m * stations_ + s].push(engine.load_g(m, s));
    newest_[m] = k;
  }
}

const TrailingWindow& StreamingHazard::window(std::size_t model, std::size_t station) const {
  if (model >= newest_.size() || station >= stations_) {
    throw std::out_of_range(
        fmt::format("streaming hazard: model {} (of {}), station {} (of {}): index out of range",
                    model, newest_.size(), station, stations_));
  }
  return windows_[model * stations_ + station];
}

std::int64_t StreamingHazard::newest_sample(std::size_t model) const {
  if (model >= newest_.size()) {
    throw std::out_of_range(fmt::format("streaming hazard: model {} (of {}): index out of range",
                                        model, newest_.size()));
  }
  return newest_[model];
}

void StreamingHazard::reset() noexcept {
  for (auto& w : windows_) w.reset();
  std::fill(newest_.begin(), newest_.end(), -1);
}

}  // namespace gustload
