// Vertical (transverse) atmospheric turbulence: Dryden and von Karman forms of MIL-HDBK-1797 /
// MIL-F-8785C, frozen field flown through at true airspeed V (Taylor), so t = x / V.
//
// Spatial PSD, one-sided in Omega [rad/ft], integral over [0, inf) = sigma_w^2:
// clang-format off
//   Dryden:      Phi_w(Omega) = sigma^2 (L/pi) (1 + 3 (L Omega)^2) / (1 + (L Omega)^2)^2
//   von Karman:  Phi_w(Omega) = sigma^2 (L/pi) (1 + (8/3)(a L Omega)^2) / (1 + (a L Omega)^2)^(11/6)
// clang-format on
// with a = Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.33898 (printed as 1.339 in the standards).
// Temporal PSD, one-sided in omega [rad/s]: Phi_w(omega) = Phi_w(Omega = omega / V) / V.
//
// Autocorrelation at separation xi [ft] (the Fourier pair of the above):
// clang-format off
//   Dryden:      R(xi) = sigma^2 (1 - xi / (2L)) exp(-xi / L)
//   von Karman:  R(xi) = sigma^2 (2^(2/3) / Gamma(1/3)) z^(1/3) [K_1/3(z) - (z/2) K_2/3(z)],  z = xi / (a L)
// clang-format on
//
// Generation (exact at any h): samples w_k = w(k h) of the stationary Gaussian process are drawn by
// circulant embedding of the autocorrelation R(k h V) (Dietrich & Newsam 1997): the sample
// covariance is exactly R at every lag, so the variance is sigma^2 and the spectrum is the sampled
// (aliased) spectrum S_h(f) = 2 h sum_k R(k h V) cos(2 pi f k h) whatever h is -- no loss of the
// variance above the Nyquist frequency as with a truncated spectral sum. Gaussian draws come from a
// portable generator (splitmix64 + xoshiro256**, Box-Muller) so a seed gives the same field on
// every platform.
//
// Band-limited (spec.band_limited, as a recorder with an anti-alias filter delivers a record):
// the same FFT synthesis with the eigenvalues replaced by the continuous spectrum at the
// embedding's frequencies, lambda_j = S(f_j) / (2h) for f_j = min(j, M - j) / (M h) <= 1/(2h), S
// the one-sided spectrum in Hz: a frequency-domain synthesis (Gaussian amplitudes, uniform phases)
// of the spectrum cut at the Nyquist frequency, nothing folded. Its covariance is the band-limited
// one, R_N(tau) = int_0^(1/2h) S(f) cos(2 pi f tau) df, wrapped with period M h (M >= 2n, and
// the correlation span where cheap, as below); its variance is sigma^2 less the power above 1/(2h).
//
// Embedding size M (a power of two): any M >= 2(n - 1) whose circulant is nonnegative-definite
// gives n samples of exactly the covariance R. M covers the record, and also the correlation span
// 2 x 60 L / (V h) (there the eigenvalues are the sampled spectrum, positive) when that costs at
// most kTurbulenceSpanEmbeddingLimit frequencies; otherwise (L far longer than the record flies, or
// h tiny) it covers the record only: memory O(n), not O(L / (V h)). Either way the eigenvalues are
// checked, round-off negatives (>= -1e-9 of the largest) clipped, and M doubled while one is more
// negative -- never needed by the record-bounded embedding of either form for h V / L from 1e-8 to
// 30 and 2^4 to 2^20 frequencies (tests/wind/turbulence_test.cpp); InputError beyond 2^28.
// Peak memory: kTurbulenceBytesPerFrequency bytes a frequency plus the 8 bytes a sample returned.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace gustload {

enum class TurbulenceForm { dryden, von_karman };

struct TurbulenceSpec {
  TurbulenceForm form = TurbulenceForm::von_karman;
  double sigma_ftps = 0;  ///< sigma_w, rms vertical gust velocity
  double scale_ft = 0;    ///< L_w (e.g. 1750 ft at and above 2000 ft altitude)
  /// Sampled anti-aliased: the record's spectrum is the continuous one cut at the Nyquist
  /// frequency 1/(2h) (the `sampling=anti-aliased` of a wind spec), not the folded one.
  bool band_limited = false;
  /// Validated constructor: InputError unless sigma >= 0 and L > 0, both finite.
  static TurbulenceSpec make(TurbulenceForm form, double sigma_ftps, double scale_ft);
  std::string label() const;  ///< "von Karman (sigma_w = 5 ft/s, L_w = 1750 ft)"
};

/// a = Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.33898, the von Karman scale factor.
double von_karman_a();

// EDR and sigma_w (the derivation: edr.hpp's header and docs/turbulence.md). EDR = eps^(1/3) in
// m^(2/3)/s; sigma_w^2 = K eps^(2/3) L^(2/3) in SI (m/s, m).
inline constexpr double kKolmogorovConstant = 1.5;  ///< C_K of E(k) = C_K eps^(2/3) k^(-5/3)

/// C_T = (4/3)(18/55) C_K: the transverse 1-D inertial-range coefficient.
double transverse_inertial_coefficient();
/// K of sigma_w^2 = K eps^(2/3) L^(2/3) (SI), computed from C_T and the von Karman a.
double von_karman_edr_constant();

/// sigma_w [ft/s] of a field of this EDR [m^(2/3)/s] and scale L_w [ft]; InputError for an EDR
/// outside its quantity range.
double sigma_from_edr_ftps(double edr_m23_per_s, double scale_ft);
/// EDR [m^(2/3)/s] of sigma_w [ft/s] and L_w [ft].
double edr_from_sigma(double sigma_ftps, double scale_ft);

/// One-sided spatial PSD Phi_w(Omega), (ft/s)^2 / (rad/ft).
double spatial_psd(const TurbulenceSpec& spec, double Omega_rad_per_ft);
/// One-sided temporal PSD Phi_w(omega), (ft/s)^2 / (rad/s), at true airspeed V.
double temporal_psd(const TurbulenceSpec& spec, double omega_rad_per_s, double true_airspeed_ftps);
/// Autocorrelation R(xi), (ft/s)^2, at separation xi ft (even in xi).
double autocorrelation(const TurbulenceSpec& spec, double separation_ft);

/// One-sided PSD of the sampled sequence w(k h), (ft/s)^2/Hz, at 0 <= f <= 1/(2h): the aliased
/// continuous spectrum, computed from the autocorrelation sum (R decays exponentially for both
/// forms; the sum stops at 60 L, where |R| < 1e-20 sigma^2); for a band-limited spec the
/// continuous spectrum 2 pi Phi_w(2 pi f) itself.
double sampled_psd(const TurbulenceSpec& spec, double true_airspeed_ftps, double dt_s, double f_hz);

/// Largest embedding that also covers the correlation span (2^20 frequencies, ~56 MiB at the peak).
inline constexpr std::size_t kTurbulenceSpanEmbeddingLimit = std::size_t{1} << 20;
/// Peak bytes of generate_turbulence per frequency of its embedding (measured: the spectrum, the
/// FFT's input, output and twiddles, the amplitudes).
inline constexpr std::size_t kTurbulenceBytesPerFrequency = 56;

/// The embedding size M generate_turbulence uses for n samples (the rule above; a larger M only
/// if a negative eigenvalue made it double). InputError for V <= 0, h <= 0 or n > 2^27.
std::size_t turbulence_embedding_size(const TurbulenceSpec& spec, double true_airspeed_ftps,
                                      double dt_s, std::size_t n);
/// Peak bytes generate_turbulence takes for n samples: kTurbulenceBytesPerFrequency M + 8 n.
std::uint64_t turbulence_memory_bytes(const TurbulenceSpec& spec, double true_airspeed_ftps,
                                      double dt_s, std::size_t n);

/// n samples at t_k = k h of the stationary field. InputError for V <= 0, h <= 0 or an n too big.
/// The seed-independent part (the embedding's spectrum sqrt(lambda / M)) is cached per (form,
/// sigma, L, V, h, embedding size): repeated realizations with other seeds reuse it, with the same
/// samples as without the cache. The cache keeps the last 4 spectra (least recently used dropped;
/// one of more than 2^22 frequencies, 32 MiB, is not kept): at most 128 MiB. Thread-safe.
std::vector<double> generate_turbulence(const TurbulenceSpec& spec, double true_airspeed_ftps,
                                        double dt_s, std::size_t n, std::uint64_t seed);

// Welch PSD estimate (Welch 1967; the scaling of scipy.signal.welch's 'density'): the record x_k
// (k = 0 .. n-1, interval h) is cut into K segments of N samples, each starting D = N - O samples
// after the last (O = floor(overlap N) samples shared); each segment is detrended (none, its mean,
// or its least-squares line), multiplied by the periodic window w_i (i = 0 .. N-1)
//   hann      w_i = 0.5 - 0.5 cos(2 pi i / N)
//   hamming   w_i = 0.54 - 0.46 cos(2 pi i / N)
//   blackman  w_i = 0.42 - 0.5 cos(2 pi i / N) + 0.08 cos(4 pi i / N)
//   rectangular w_i = 1
// and its DFT X_j taken; the one-sided density, (units of x)^2 / Hz, is
//   P(f_j) = 2 h / (K sum_i w_i^2) sum over segments |X_j|^2,   f_j = j / (N h),  j = 1 .. N/2 - 1
// (j = 0 and j = N/2 are left out: the first is what the detrending removes, the second, Nyquist
// for an even N, is not doubled). Its integral sum_j P(f_j) / (N h) is the variance of x within
// the band, as Parseval gives it for the windowed segments.
// Equivalent degrees of freedom (Percival & Walden 1993, Eq. 292b): for a Gaussian process whose
// spectrum is smooth over a bin, P(f) / S(f) ~ chi^2_nu / nu with
//   nu = 2 K / (1 + 2 sum_{m=1}^{K-1} (1 - m / K) rho(m D)^2),  rho(s) = sum_i w_i w_{i+s} / sum_i
//   w_i^2
// so that var P / S^2 = 2 / nu. Neighbouring bins are correlated by the window (for white noise
// the squared correlation at m bins is |sum_i w_i^2 e^{-2 pi i m i/N}|^2 / (sum_i w_i^2)^2); the
// mean of B >> 1 adjacent bins has about nu B / c degrees of freedom, c = N sum w^4 / (sum w^2)^2
// (the sum of those squared correlations over m, by Parseval: 35/18 for hann, 1 for rectangular).
enum class WelchWindow { hann, hamming, blackman, rectangular };
enum class Detrend { none, mean, linear };

/// "hann", "hamming", "blackman", "rectangular"; parse_welch_window also takes "boxcar" (scipy's
/// name). InputError naming the choices otherwise.
std::string welch_window_name(WelchWindow window);
WelchWindow parse_welch_window(const std::string& name);
/// "none", "mean", "linear"; parse_detrend also takes scipy's "constant" for "mean".
std::string detrend_name(Detrend detrend);
Detrend parse_detrend(const std::string& name);

struct WelchOptions {
  std::size_t segment = 0;  ///< N, samples a segment (>= 8, <= the record)
  double overlap = 0.5;     ///< O / N, in [0, 1): O = floor(overlap N) samples shared
  WelchWindow window = WelchWindow::hann;
  Detrend detrend = Detrend::mean;
};

struct PsdEstimate {
  std::vector<double> frequency_hz;  ///< f_j, j = 1 .. N/2 - 1
  std::vector<double> psd;           ///< P(f_j), (units of x)^2 / Hz
  std::size_t segments = 0;          ///< K
  std::size_t segment = 0;           ///< N
  std::size_t overlap_samples = 0;   ///< O
  WelchWindow window = WelchWindow::hann;
  Detrend detrend = Detrend::mean;
  double degrees_of_freedom = 0;  ///< nu of a bin (above)
  double bin_correlation = 1;     ///< c = N sum w^4 / (sum w^2)^2 (above)
  double enbw_hz = 0;  ///< equivalent noise bandwidth: N sum w^2 / (sum w)^2 bins of 1 / (N h)
};

/// InputError (naming the field: segment, overlap) for a segment of fewer than 8 samples or longer
/// than x, an overlap outside [0, 1), a dt_s <= 0, or an x with a non-finite sample.
PsdEstimate welch_psd(std::span<const double> x, double dt_s, const WelchOptions& options);
/// Hann, 50 % overlap, mean removed: welch_psd(x, dt_s, {segment}).
PsdEstimate welch_psd(std::span<const double> x, double dt_s, std::size_t segment);

/// sampled_psd at each frequency (the autocorrelation computed once for all of them).
std::vector<double> sampled_psd(const TurbulenceSpec& spec, double true_airspeed_ftps, double dt_s,
                                std::span<const double> f_hz);

/// A portable normal(0, 1) generator (xoshiro256** seeded by splitmix64, Box-Muller).
class NormalGenerator {
 public:
  explicit NormalGenerator(std::uint64_t seed);
  double operator()();
  double uniform();  ///< in (0, 1)

 private:
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace gustload
