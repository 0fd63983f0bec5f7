// Dryden and von Karman vertical turbulence (include/gustload/wind/turbulence.hpp).
#include "gustload/wind/turbulence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/units.hpp"
#include "wind/turbulence_cache.hpp"
#include "wind/turbulence_embedding.hpp"

namespace gustload {
namespace {

using units::kPi;

// Separation beyond which R is negligible for both forms (|R| < 1e-19 sigma^2).
constexpr double kCorrelationSpanScales = 60.0;

// Largest embedding (2^28 frequencies, 15 GB at the peak): 2^27 samples a record.
constexpr std::size_t kMaxEmbedding = std::size_t{1} << 28;

std::size_t next_power_of_two(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

void check_flight(double V, double h) {
  if (!(std::isfinite(V) && V > 0)) {
    throw InputError(
        fmt::format("turbulence: the true airspeed {} ft/s must be finite and > 0", V));
  }
  if (!(std::isfinite(h) && h > 0)) {
    throw InputError(
        fmt::format("turbulence: the sample interval h = {} s must be finite and > 0", h));
  }
}

}  // namespace

TurbulenceSpec TurbulenceSpec::make(TurbulenceForm form, double sigma_ftps, double scale_ft) {
  if (!(std::isfinite(sigma_ftps) && sigma_ftps >= 0)) {
    throw InputError(
        fmt::format("turbulence: sigma_w = {} ft/s must be finite and >= 0", sigma_ftps));
  }
  if (!(std::isfinite(scale_ft) && scale_ft > 0)) {
    throw InputError(
        fmt::format("turbulence: the scale L_w = {} ft must be finite and > 0", scale_ft));
  }
  return {form, sigma_ftps, scale_ft, false};
}

std::string TurbulenceSpec::label() const {
  return fmt::format("{} (sigma_w = {} ft/s, L_w = {} ft{})",
                     form == TurbulenceForm::dryden ? "Dryden" : "von Karman", sigma_ftps, scale_ft,
                     band_limited ? ", band-limited at the Nyquist frequency" : "");
}

double spatial_psd(const TurbulenceSpec& s, double Omega) {
  const double L = s.scale_ft;
  const double var = s.sigma_ftps * s.sigma_ftps;
  if (s.form == TurbulenceForm::dryden) {
    const double u2 = (L * Omega) * (L * Omega);
    return var * (L / kPi) * (1 + 3 * u2) / ((1 + u2) * (1 + u2));
  }
  const double u2 = (von_karman_a() * L * Omega) * (von_karman_a() * L * Omega);
  return var * (L / kPi) * (1 + (8.0 / 3.0) * u2) / std::pow(1 + u2, 11.0 / 6.0);
}

double temporal_psd(const TurbulenceSpec& s, double omega, double V) {
  return spatial_psd(s, omega / V) / V;
}

double autocorrelation(const TurbulenceSpec& s, double xi) {
  xi = std::abs(xi);
  const double L = s.scale_ft;
  const double var = s.sigma_ftps * s.sigma_ftps;
  if (s.form == TurbulenceForm::dryden) return var * (1 - xi / (2 * L)) * std::exp(-xi / L);
  const double z = xi / (von_karman_a() * L);
  if (z < 1e-12) return var;
  if (z > 700) return 0.0;  // K_nu underflows; R ~ exp(-z)
  static const double c0 = std::pow(2.0, 2.0 / 3.0) / std::tgamma(1.0 / 3.0);
  return var * c0 * std::cbrt(z) *
         (std::cyl_bessel_k(1.0 / 3.0, z) - 0.5 * z * std::cyl_bessel_k(2.0 / 3.0, z));
}

double sampled_psd(const TurbulenceSpec& s, double V, double h, double f_hz) {
  return sampled_psd(s, V, h, std::span<const double>(&f_hz, 1))[0];
}

// All of the generator that does not depend on the seed (turbulence_embedding.hpp).
std::vector<double> detail::embedding_amplitudes(const TurbulenceSpec& s, double V, double h,
                                                 std::size_t M) {
  if (s.band_limited) {  // lambda_j = S(f_j) / (2h), S(f) = 2 pi Phi_w(2 pi f) one-sided in Hz
    std::vector<double> amplitude(M);
    const double inv_m = 1.0 / static_cast<double>(M);
    for (std::size_t j = 0; j < M; ++j) {
      const double f = static_cast<double>(std::min(j, M - j)) * inv_m / h;
      amplitude[j] = std::sqrt(kPi * temporal_psd(s, 2 * kPi * f, V) / h * inv_m);
    }
    return amplitude;
  }
  // Circulant embedding: c_j = R(min(j, M - j) h V), eigenvalues lambda = DFT(c) must be >= 0.
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> c, lambda;
  for (;;) {
    c.assign(M, 0.0);
    for (std::size_t j = 0; j <= M / 2; ++j) {
      const double r = autocorrelation(s, V * h * static_cast<double>(j));
      c[j] = r;
      if (j > 0 && j < M / 2) c[M - j] = r;
    }
    fft.fwd(lambda, c);
    c = {};  // not needed any more: the amplitudes take its place
    double max_l = 0, min_l = 0;
    for (const auto& l : lambda) {
      max_l = std::max(max_l, l.real());
      min_l = std::min(min_l, l.real());
    }
    // Truncated R makes tiny negative eigenvalues at round-off level; clip those, grow otherwise.
    if (min_l >= -1e-9 * max_l) break;
    if (M >= kMaxEmbedding) {
      throw InputError(fmt::format(
          "turbulence: {}: the circulant embedding of {} frequencies is not nonnegative-definite "
          "(smallest eigenvalue {:.3g} of the largest) and cannot grow further: the samples could "
          "not have the exact covariance",
          s.label(), M, min_l / max_l));
    }
    M *= 2;
  }
  std::vector<double> amplitude(M);
  const double inv_m = 1.0 / static_cast<double>(M);
  for (std::size_t j = 0; j < M; ++j)
    amplitude[j] = std::sqrt(std::max(lambda[j].real(), 0.0) * inv_m);
  return amplitude;
}

namespace {

// The amplitudes cost the autocorrelation (Bessel K for von Karman) at M/2 + 1 lags and an FFT:
// ~0.1 s for a 30,000-sample record, against ~0.01 s for the seed's draws and FFT. A batch of
// realizations with one spec and many seeds reuses them: the last few are kept (most recently used
// first) under a mutex. An entry being computed is a shared_future, so concurrent requests for it
// wait for the one computation instead of repeating it.
struct EmbeddingKey {
  TurbulenceForm form;
  double sigma_ftps, scale_ft, V, h;
  bool band_limited;
  std::size_t initial_size;
  bool operator==(const EmbeddingKey&) const = default;
};
using Amplitudes = std::shared_ptr<const std::vector<double>>;

// Entries above 2^22 frequencies (32 MiB) are not kept: the cache holds at most capacity x 32 MiB.
constexpr std::size_t kMaxCachedEmbedding = std::size_t{1} << 22;

struct EmbeddingCache {
  std::mutex mutex;
  std::size_t capacity = kTurbulenceCacheCapacity;
  std::list<std::pair<EmbeddingKey, std::shared_future<Amplitudes>>> entries;
  std::size_t hits = 0, misses = 0;
};

EmbeddingCache& embedding_cache() {
  static EmbeddingCache cache;
  return cache;
}

Amplitudes cached_amplitudes(const TurbulenceSpec& s, double V, double h, std::size_t M) {
  const auto compute = [&] {
    return std::make_shared<const std::vector<double>>(detail::embedding_amplitudes(s, V, h, M));
  };
  const EmbeddingKey key{s.form, s.sigma_ftps, s.scale_ft, V, h, s.band_limited, M};
  EmbeddingCache& cache = embedding_cache();
  std::promise<Amplitudes> promise;
  {
    std::unique_lock lock(cache.mutex);
    for (auto it = cache.entries.begin(); it != cache.entries.end(); ++it) {
      if (it->first == key) {
        cache.entries.splice(cache.entries.begin(), cache.entries, it);
        ++cache.hits;
        const std::shared_future<Amplitudes> ready = it->second;
        lock.unlock();
        return ready.get();
      }
    }
    ++cache.misses;
    if (cache.capacity == 0 || M > kMaxCachedEmbedding) {
      lock.unlock();
      return compute();
    }
    cache.entries.emplace_front(key, promise.get_future().share());
    while (cache.entries.size() > cache.capacity) cache.entries.pop_back();
  }
  try {
    Amplitudes amplitudes = compute();
    promise.set_value(amplitudes);
    return amplitudes;
  } catch (...) {
    promise.set_exception(std::current_exception());  // for the requests already waiting
    const std::lock_guard lock(cache.mutex);
    cache.entries.remove_if([&](const auto& entry) { return entry.first == key; });
    throw;
  }
}

}  // namespace

TurbulenceCacheStats turbulence_cache_stats() {
  EmbeddingCache& cache = embedding_cache();
  const std::lock_guard lock(cache.mutex);
  return {cache.hits, cache.misses, cache.entries.size(), cache.capacity};
}

void reset_turbulence_cache(std::size_t capacity) {
  EmbeddingCache& cache = embedding_cache();
  const std::lock_guard lock(cache.mutex);
  cache.entries.clear();
  cache.capacity = capacity;
  cache.hits = cache.misses = 0;
}

std::size_t turbulence_embedding_size(const TurbulenceSpec& s, double V, double h, std::size_t n) {
  check_flight(V, h);
  if (n > kMaxEmbedding / 2) {
    throw InputError(
        fmt::format("turbulence: {} samples is too many to generate (at most {} samples a record)",
                    n, kMaxEmbedding / 2));
  }
  const std::size_t record =
      next_power_of_two(std::max<std::size_t>(2 * (std::max<std::size_t>(n, 1) - 1), 16));
  // Covering the correlation span too makes the eigenvalues the sampled spectrum (positive), and
  // is what every seed's field was made with before the record-bounded embedding existed: kept
  // wherever it is cheap, so that those fields stay the same.
  const double span = 2 * std::ceil(kCorrelationSpanScales * s.scale_ft / (V * h));
  if (!(span <= static_cast<double>(std::max(record, kTurbulenceSpanEmbeddingLimit)))) {
    return record;
  }
  return std::max(record, next_power_of_two(static_cast<std::size_t>(span)));
}

std::uint64_t turbulence_memory_bytes(const TurbulenceSpec& s, double V, double h, std::size_t n) {
  return std::uint64_t{kTurbulenceBytesPerFrequency} * turbulence_embedding_size(s, V, h, n) +
         std::uint64_t{sizeof(double)} * n;
}

std::vector<double> generate_turbulence(const TurbulenceSpec& s, double V, double h, std::size_t n,
                                        std::uint64_t seed) {
  check_flight(V, h);
  if (n == 0) return {};
  const Amplitudes amplitudes = cached_amplitudes(s, V, h, turbulence_embedding_size(s, V, h, n));
  const std::vector<double>& a = *amplitudes;
  const std::size_t M = a.size();
  NormalGenerator normal(seed);
  std::vector<std::complex<double>> xi(M), X;
  for (std::size_t j = 0; j < M; ++j) {
    const double z1 = normal();
    const double z2 = normal();
    xi[j] = {a[j] * z1, a[j] * z2};
  }
  Eigen::FFT<double> fft;
  fft.fwd(X, xi);
  xi = {};
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n; ++k) w[k] = X[k].real();
  return w;
}

std::string welch_window_name(WelchWindow window) {
  switch (window) {
    case WelchWindow::hann:
      return "hann";
    case WelchWindow::hamming:
      return "hamming";
    case WelchWindow::blackman:
      return "blackman";
    case WelchWindow::rectangular:
      return "rectangular";
  }
  return "?";
}

WelchWindow parse_welch_window(const std::string& name) {
  for (auto w :
       {WelchWindow::hann, WelchWindow::hamming, WelchWindow::blackman, WelchWindow::rectangular}) {
    if (name == welch_window_name(w)) return w;
  }
  if (name == "boxcar") return WelchWindow::rectangular;
  throw InputError(fmt::format(
      "window '{}' is not known: it must be hann, hamming, blackman or rectangular", name));
}

std::string detrend_name(Detrend detrend) {
  switch (detrend) {
    case Detrend::none:
      return "none";
    case Detrend::mean:
      return "mean";
    case Detrend::linear:
      return "linear";
  }
  return "?";
}

Detrend parse_detrend(const std::string& name) {
  for (auto d : {Detrend::none, Detrend::mean, Detrend::linear}) {
    if (name == detrend_name(d)) return d;
  }
  if (name == "constant") return Detrend::mean;
  throw InputError(fmt::format("detrend '{}' is not known: it must be none, mean or linear", name));
}

namespace {

std::vector<double> welch_window(WelchWindow kind, std::size_t n) {
  std::vector<double> w(n, 1.0);
  const double N = static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * kPi * static_cast<double>(i) / N;
    switch (kind) {
      case WelchWindow::hann:
        w[i] = 0.5 * (1 - std::cos(a));
        break;
      case WelchWindow::hamming:
        w[i] = 0.54 - 0.46 * std::cos(a);
        break;
      case WelchWindow::blackman:
        w[i] = 0.42 - 0.5 * std::cos(a) + 0.08 * std::cos(2 * a);
        break;
      case WelchWindow::rectangular:
        break;
    }
  }
  return w;
}

// The segment, detrended, times the window, into `out`.
void detrended_segment(std::span<const double> x, Detrend detrend,
                       const std::vector<double>& window, std::vector<std::complex<double>>& out) {
  const std::size_t n = x.size();
  double mean = 0, slope = 0, centre = 0;
  if (detrend != Detrend::none) {
    for (std::size_t i = 0; i < n; ++i) mean += x[i];
    mean /= static_cast<double>(n);
  }
  if (detrend == Detrend::linear) {  // least squares: slope about the centre (n - 1) / 2
    centre = 0.5 * static_cast<double>(n - 1);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) - centre;
      sxy += u * (x[i] - mean);
      sxx += u * u;
    }
    slope = sxy / sxx;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double trend =
        detrend == Detrend::linear ? mean + slope * (static_cast<double>(i) - centre) : mean;
    out[i] = (x[i] - trend) * window[i];
  }
}

}  // namespace

PsdEstimate welch_psd(std::span<const double> x, double h, const WelchOptions& o) {
  const std::size_t segment = o.segment;
  if (segment < 8 || x.size() < segment) {
    throw InputError(fmt::format(
        "Welch segment of {} samples: it must hold at least 8 samples and at most the record's {}",
        segment, x.size()));
  }
  if (!(std::isfinite(o.overlap) && o.overlap >= 0 && o.overlap < 1)) {
    throw InputError(fmt::format(
        "Welch overlap {} of a segment: it must be at least 0 and less than 1 (100 %)", o.overlap));
  }
  // overlap < 1: at most N - 1 samples shared, a step of at least one.
  const auto overlap_samples =
      static_cast<std::size_t>(std::floor(o.overlap * static_cast<double>(segment)));
  if (!(std::isfinite(h) && h > 0)) {
    throw InputError(fmt::format("Welch estimate: sample interval {} s must be > 0", h));
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) {
      throw InputError(fmt::format("Welch estimate: sample {} is not a finite number", k));
    }
  }
  const std::vector<double> window = welch_window(o.window, segment);
  double w1 = 0, w2 = 0, w4 = 0;
  for (double w : window) {
    w1 += w;
    w2 += w * w;
    w4 += w * w * w * w;
  }
  PsdEstimate out;
  out.segment = segment;
  out.overlap_samples = overlap_samples;
  out.window = o.window;
  out.detrend = o.detrend;
  const std::size_t bins = segment / 2;
  out.psd.assign(bins - 1, 0.0);
  out.frequency_hz.resize(bins - 1);
  for (std::size_t j = 1; j < bins; ++j) {
    out.frequency_hz[j - 1] = static_cast<double>(j) / (static_cast<double>(segment) * h);
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> in(segment), spec;
  const std::size_t step = segment - overlap_samples;
  for (std::size_t start = 0; start + segment <= x.size(); start += step) {
    detrended_segment(x.subspan(start, segment), o.detrend, window, in);
    fft.fwd(spec, in);
    for (std::size_t j = 1; j < bins; ++j) out.psd[j - 1] += std::norm(spec[j]);
    ++out.segments;
  }
  const double scale = 2 * h / (w2 * static_cast<double>(out.segments));
  for (auto& p : out.psd) p *= scale;
  // Equivalent degrees of freedom and the bin correlation (the header).
  const auto K = static_cast<double>(out.segments);
  double sum = 0;
  for (std::size_t m = 1; m < out.segments && m * step < segment; ++m) {
    double rho = 0;
    for (std::size_t i = 0; i + m * step < segment; ++i) rho += window[i] * window[i + m * step];
    rho /= w2;
    sum += (1 - static_cast<double>(m) / K) * rho * rho;
  }
  out.degrees_of_freedom = 2 * K / (1 + 2 * sum);
  out.bin_correlation = static_cast<double>(segment) * w4 / (w2 * w2);
  out.enbw_hz = w2 / (w1 * w1 * h);  // N sum w^2 / (sum w)^2 bins of 1 / (N h)
  return out;
}

PsdEstimate welch_psd(std::span<const double> x, double h, std::size_t segment) {
  WelchOptions o;
  o.segment = segment;
  return welch_psd(x, h, o);
}

std::vector<double> sampled_psd(const TurbulenceSpec& s, double V, double h,
                                std::span<const double> f_hz) {
  check_flight(V, h);
  std::vector<double> out;
  out.reserve(f_hz.size());
  if (s.band_limited) {  // no folded power: the spectrum itself below the Nyquist frequency
    for (double f : f_hz) out.push_back(2 * kPi * temporal_psd(s, 2 * kPi * f, V));
    return out;
  }
  const auto lags =
      static_cast<std::size_t>(std::ceil(kCorrelationSpanScales * s.scale_ft / (V * h)));
  std::vector<double> R(lags + 1);
  for (std::size_t k = 0; k <= lags; ++k)
    R[k] = autocorrelation(s, V * (static_cast<double>(k) * h));
  for (double f : f_hz) {
    double sum = R[0];
    for (std::size_t k = 1; k <= lags; ++k) {
      sum += 2 * R[k] * std::cos(2 * kPi * f * (static_cast<double>(k) * h));
    }
    out.push_back(2 * h * sum);
  }
  return out;
}

namespace {
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

NormalGenerator::NormalGenerator(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (auto& word : s_) word = splitmix64(state);
}

double NormalGenerator::uniform() {
  // xoshiro256** (Blackman & Vigna), top 53 bits, shifted off zero.
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return (static_cast<double>(result >> 11) + 0.5) * 0x1.0p-53;
}

double NormalGenerator::operator()() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2 * std::log(uniform()));
  const double theta = 2 * kPi * uniform();
  spare_ = r * std::sin(theta);
  has_spare_ = true;
  return r * std::cos(theta);
}

double von_karman_a() {
  static const double a = std::tgamma(1.0 / 3.0) / (std::sqrt(kPi) * std::tgamma(5.0 / 6.0));
  return a;
}

double transverse_inertial_coefficient() { return (4.0 / 3) * (18.0 / 55) * kKolmogorovConstant; }

double von_karman_edr_constant() {
  return 3 * kPi / 8 * std::pow(von_karman_a(), 5.0 / 3) * transverse_inertial_coefficient();
}

double sigma_from_edr_ftps(double edr, double scale_ft) {
  check_quantity(Quantity::eddy_dissipation, edr);
  check_quantity(Quantity::turbulence_scale, scale_ft);
  const double L_m = scale_ft * units::kMetersPerFoot;
  return std::sqrt(von_karman_edr_constant()) * edr * std::cbrt(L_m) / units::kMetersPerFoot;
}

double edr_from_sigma(double sigma_ftps, double scale_ft) {
  check_quantity(Quantity::turbulence_sigma, sigma_ftps);
  check_quantity(Quantity::turbulence_scale, scale_ft);
  return sigma_ftps * units::kMetersPerFoot /
         (std::sqrt(von_karman_edr_constant()) * std::cbrt(scale_ft * units::kMetersPerFoot));
}

}  // namespace gustload
