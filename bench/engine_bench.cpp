// Benchmarks of the batch and streaming engines (include/gustload/engine/batch.hpp, streaming.hpp).
//
//   engine_bench [google-benchmark flags]     the Google Benchmark suite below
//   engine_bench compare --dir D --records R --samples N [--threads T] [--reps K]
//                          [--csv-rows C]     the C++ half of bench/compare: writes the wind data
//                                             and model coefficients to D, times the engine (one
//                                             thread and all), the plain loop, streaming, memcpy,
//                                             the FMA peak, short records, model 5 alone
//                                             against model 4 alone, the wind CSV reader
//                                             and the batch end to end over D/winds.npy (best
//                                             of K, every repetition kept), writes D/cpp.json
//   engine_bench emit --dir D                 writes the engine's load series of D's winds to
//                                             stdout (float64, [record][model][station][sample])
//                                             for the SciPy comparison's difference
//   engine_bench latency --cli PATH --out F [--scans N] [--rate R]
//                                             the latency of `gustload predict --scans -`: from
//                                             a scan line written to its standard input (60 s
//                                             of reach at 0.02 s) to its JSON line read back,
//                                             every scan timed; R scans a second (0: the next
//                                             line once the previous forecast is back, i.e. at
//                                             full speed); p50, p99, max to F as JSON
//
// The job everywhere: the four models of the paper (model 4 with L = 20 1/s) of the B757-200 at
// its first flight condition, h = 0.02 s, stations fwd, cg, aft (or 100 stations spread over the
// same range), synthetic coloured-noise wind (make_winds below); BM_BatchModel and compare's model
// 5 timing take one model at a time (single_model below).
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "gustload/analysis/batch_files.hpp"
#include "gustload/analysis/forecast.hpp"
#include "gustload/engine/batch.hpp"
#include "gustload/engine/streaming.hpp"
#include "gustload/io/npy.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/wind/turbulence.hpp"
#include "gustload/wind/wind.hpp"

namespace {

using namespace gustload;
using Clock = std::chrono::steady_clock;

constexpr double kDt = 0.02;
const std::vector<double> kThreeStations = {65.21, 0.0, -52.89};

std::vector<double> hundred_stations() {
  std::vector<double> s;
  for (int i = 0; i < 100; ++i) s.push_back(-52.89 + (65.21 + 52.89) * i / 99.0);
  return s;
}

const FlightPoint& flight_point() {
  static const FlightPoint p = resolve(boeing_757_200(), boeing_757_200().conditions.front());
  return p;
}

std::vector<DiscreteModel> family_models() {
  std::vector<DiscreteModel> out;
  for (const ModelSpec& spec :
       {ModelSpec::make(1), ModelSpec::make(2), ModelSpec::make(3), ModelSpec::make(4, 20.0)}) {
    out.push_back(discretize(flight_point(), spec, kDt));
  }
  return out;
}

// Model 4 (L = 20 1/s, its difference equation, order 3) and model 5 (3-term Kussner, order 7:
// at h = 0.02 s its delta form, batch.hpp), one model each: the cost of model 5 per sample
// against model 4's, beside their order ratio (docs/method.md section 5).
std::vector<DiscreteModel> single_model(int model) {
  const ModelSpec spec = model == 5 ? ModelSpec::make(5) : ModelSpec::make(4, 20.0);
  return {discretize(flight_point(), spec, kDt)};
}

// records x samples of wind, contiguous (record r at r * samples): first-order (Dryden-like)
// coloured Gaussian noise, sigma_w = 6 ft/s, correlation length 1750 ft at the condition's
// airspeed, one seed per record (NormalGenerator: the same numbers on every platform). Cheaper
// than turbulence.hpp's exact von Karman field for 1000 records, and the same work for the engines.
std::vector<double> make_winds(std::size_t records, std::size_t samples) {
  const double rho = std::exp(-flight_point().true_airspeed_ftps * kDt / 1750.0);
  const double gain = 6.0 * std::sqrt(1.0 - rho * rho);
  std::vector<double> all(records * samples);
  for (std::size_t r = 0; r < records; ++r) {
    NormalGenerator normal(1000 + r);
    double x = 6.0 * normal();
    for (std::size_t k = 0; k < samples; ++k) all[r * samples + k] = x = rho * x + gain * normal();
  }
  return all;
}

std::vector<std::span<const double>> record_spans(const std::vector<double>& all,
                                                  std::size_t records, std::size_t samples) {
  std::vector<std::span<const double>> out;
  for (std::size_t r = 0; r < records; ++r) out.emplace_back(all.data() + r * samples, samples);
  return out;
}

// ---- the plain baseline: one direct-form filter per model and station, one thread ----------

struct PlainFilter {
  std::vector<double> a, b;  // b(d) = b_cg + d b_per_ft
};

std::vector<PlainFilter> plain_filters(const std::vector<DiscreteModel>& models,
                                       const std::vector<double>& stations) {
  std::vector<PlainFilter> out;
  for (const auto& m : models) {
    for (double d : stations) {
      PlainFilter f{m.a, m.b_cg};
      for (std::size_t j = 0; j < f.b.size(); ++j) f.b[j] += d * m.b_per_ft[j];
      out.push_back(f);
    }
  }
  return out;
}

// y[k] = sum_j b_j u[k+1-j] - sum_i a_i y[k-i], from rest (y[-1] = b_0 u[0]), last sample
// held (simulation.hpp): the textbook direct form over w = (u[0], ..., u[N-1], u[N-1]) from zero
// state, z[m] = y[m-1]. z needs N + 1 values; y = z + 1.
void plain_filter(const PlainFilter& f, std::span<const double> u, double* z) {
  const std::size_t N = u.size();
  const std::size_t nb = f.b.size(), na = f.a.size();
  for (std::size_t m = 0; m <= N; ++m) {
    double acc = 0;
    for (std::size_t j = 0; j < nb && j <= m; ++j) acc += f.b[j] * u[std::min(m - j, N - 1)];
    for (std::size_t i = 1; i < na && i <= m; ++i) acc -= f.a[i] * z[m - i];
    z[m] = acc;
  }
}

// Statistics job the plain way; returns a checksum so nothing is optimised away.
double plain_statistics(const std::vector<PlainFilter>& filters,
                        const std::vector<std::span<const double>>& winds, std::vector<double>& y) {
  double check = 0;
  for (const auto& w : winds) {
    y.resize(w.size() + 1);
    for (const auto& f : filters) {
      plain_filter(f, w, y.data());
      double hi = -INFINITY, lo = INFINITY, ss = 0;
      for (std::size_t k = 1; k <= w.size(); ++k) {
        const double v = y[k];
        hi = std::max(hi, v), lo = std::min(lo, v), ss += v * v;
      }
      check += hi - lo + std::sqrt(ss / static_cast<double>(w.size()));
    }
  }
  return check;
}

// ---- copy-bandwidth bound: the same bytes, split over the same threads ------------------------

// Seconds to move `bytes_moved` bytes (read + written) at the machine's memcpy bandwidth. A copy
// of n bytes reads n and writes n, so it moves 2n (STREAM's convention for Copy): the bound for a
// job that reads + writes B bytes is the time of a memcpy of B / 2.
double copy_bound_seconds(std::size_t bytes_moved, unsigned threads, int repeats) {
  const std::size_t bytes = bytes_moved / 2;
  std::vector<char> src(bytes, 1), dst(bytes, 0);  // touched: no page faults in the timing
  double best = 1e300;
  for (int rep = 0; rep < repeats; ++rep) {
    const auto t0 = Clock::now();
    std::vector<std::thread> pool;
    const std::size_t part = (bytes + threads - 1) / threads;
    for (unsigned t = 0; t < threads; ++t) {
      const std::size_t begin = std::min(bytes, t * part), end = std::min(bytes, begin + part);
      pool.emplace_back(
          [&, begin, end] { std::memcpy(dst.data() + begin, src.data() + begin, end - begin); });
    }
    for (auto& t : pool) t.join();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    benchmark::DoNotOptimize(dst.data());
  }
  return best;
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Process CPU seconds of the fastest of `repeats` runs of a single-threaded f: unlike wall time,
// not inflated by other programs on a shared machine.
template <class F>
double best_cpu_seconds(int repeats, F&& f) {
  double best = 1e300;
  for (int rep = 0; rep < repeats; ++rep) {
    const double t0 = process_cpu_seconds();
    f();
    best = std::min(best, process_cpu_seconds() - t0);
  }
  return best;
}

template <class F>
double best_seconds(int repeats, F&& f) {
  double best = 1e300;
  for (int rep = 0; rep < repeats; ++rep) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

std::string dispatch_level() {
  return to_string(resolve_instruction_set(InstructionSet::automatic, "engine_bench"));
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

// Reads every load (a consumer's minimum): a pairwise sum, so the consumer adds one
// floating-point add per sample to its own dependency chain, not one per load.
// The consumer of the streaming loads: reads every one (a sum with four accumulators in
// registers, so the reader's own cost is a few cycles, not a chain through memory).
inline double read_all(std::span<const double> loads) {
  const double* l = loads.data();
  const std::size_t n = loads.size();
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) s0 += l[i], s1 += l[i + 1], s2 += l[i + 2], s3 += l[i + 3];
  for (; i < n; ++i) s0 += l[i];
  return (s0 + s1) + (s2 + s3);
}

// Wall seconds of every one of `repeats` runs of f (the bench reports the best and the spread).
template <class F>
std::vector<double> rep_seconds(int repeats, F&& f) {
  std::vector<double> out;
  for (int rep = 0; rep < repeats; ++rep) {
    const auto t0 = Clock::now();
    f();
    out.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return out;
}

double best_of(const std::vector<double>& t) { return *std::min_element(t.begin(), t.end()); }

// ---- the CPU's multiply-add peak, measured in the same run -----------------------------------

// 16 independent chains of a = a b + c (16 > the 2 pipes x 4 cycles of latency of current x86
// cores, so the loop runs at the FMA pipes' throughput), in vectors of the kernel's width. With
// SSE2 (no FMA instruction) each "multiply-add" is a multiply and an add, as in the kernel.
// Returns multiply-adds (lanes) per second, best of `repeats` (by process CPU time if cpu).
#define GUSTLOAD_FMA_PEAK(name, target_attribute, lanes)                                \
  target_attribute __attribute__((noinline)) double name(int repeats, bool cpu) {       \
    typedef double Vec __attribute__((vector_size(8 * (lanes))));                       \
    constexpr int kChains = 16;                                                         \
    constexpr long kIterations = 2'000'000;                                             \
    Vec a[kChains];                                                                     \
    const Vec b = Vec{} + 0.999999, c = Vec{} + 1e-9;                                   \
    for (int i = 0; i < kChains; ++i) a[i] = Vec{} + i;                                 \
    double best = 1e300;                                                                \
    for (int rep = 0; rep < repeats; ++rep) {                                           \
      const auto t0 = Clock::now();                                                     \
      const double c0 = process_cpu_seconds();                                          \
      for (long k = 0; k < kIterations; ++k) {                                          \
        _Pragma("GCC unroll 16") for (int i = 0; i < kChains; ++i) a[i] = a[i] * b + c; \
      }                                                                                 \
      const double t = cpu ? process_cpu_seconds() - c0                                 \
                           : std::chrono::duration<double>(Clock::now() - t0).count();  \
      best = std::min(best, t);                                                         \
    }                                                                                   \
    Vec sum{};                                                                          \
    for (int i = 0; i < kChains; ++i) sum += a[i];                                      \
    benchmark::DoNotOptimize(sum);                                                      \
    return static_cast<double>(kIterations) * kChains * (lanes) / best;                 \
  }
GUSTLOAD_FMA_PEAK(fma_peak_v4, __attribute__((target("arch=x86-64-v4"))), 8)
GUSTLOAD_FMA_PEAK(fma_peak_v3, __attribute__((target("arch=x86-64-v3"))), 4)
GUSTLOAD_FMA_PEAK(fma_peak_baseline, , 2)
#undef GUSTLOAD_FMA_PEAK

double fma_peak_per_s(InstructionSet isa, int repeats, bool cpu = false) {
  switch (isa) {
    case InstructionSet::x86_64_v4:
      return fma_peak_v4(repeats, cpu);
    case InstructionSet::x86_64_v3:
      return fma_peak_v3(repeats, cpu);
    default:
      return fma_peak_baseline(repeats, cpu);
  }
}

// The floor of a single streaming push: its recursion state goes through memory between pushes,
// so consecutive pushes are chained by a store, a load of it and one multiply-add (y[n-1] ->
// y[n]). Seconds per link of that chain (the 8-lane state vector, the kernel's instruction set),
// best of `repeats`.
#define GUSTLOAD_STATE_CHAIN(name, target_attribute)                                   \
  target_attribute __attribute__((noinline)) double name(int repeats) {                \
    typedef double Vec __attribute__((vector_size(64)));                               \
    constexpr long kLinks = 2'000'000;                                                 \
    alignas(64) static double state[8] = {};                                           \
    const Vec a = Vec{} + 0.999, b = Vec{} + 1e-3;                                     \
    double best = 1e300;                                                               \
    for (int rep = 0; rep < repeats; ++rep) {                                          \
      const auto t0 = Clock::now();                                                    \
      for (long k = 0; k < kLinks; ++k) {                                              \
        Vec y;                                                                         \
        std::memcpy(&y, state, sizeof y);                                              \
        y = y * a + b;                                                                 \
        std::memcpy(state, &y, sizeof y);                                              \
        __asm__ volatile("" ::: "memory");                                             \
      }                                                                                \
      best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count()); \
    }                                                                                  \
    return best / kLinks;                                                              \
  }
GUSTLOAD_STATE_CHAIN(state_chain_v4, __attribute__((target("arch=x86-64-v4"))))
GUSTLOAD_STATE_CHAIN(state_chain_v3, __attribute__((target("arch=x86-64-v3"))))
GUSTLOAD_STATE_CHAIN(state_chain_baseline, )
#undef GUSTLOAD_STATE_CHAIN

double state_chain_s(InstructionSet isa, int repeats) {
  switch (isa) {
    case InstructionSet::x86_64_v4:
      return state_chain_v4(repeats);
    case InstructionSet::x86_64_v3:
      return state_chain_v3(repeats);
    default:
      return state_chain_baseline(repeats);
  }
}

// Multiply-adds per wind sample of the statistics job as the difference equation states it
// (Eq. 19, direct form): per model and numerator one per tap and one per feedback coefficient,
// per model and station one for the load and one for its square. 76 for the paper's family at 3
// stations. (The engine executes these, plus a few adds; it skips none.)
std::size_t job_fmas_per_sample(const std::vector<DiscreteModel>& models, std::size_t stations) {
  std::size_t n = 0;
  for (const auto& m : models) n += m.b_cg.size() + m.b_per_ft.size() + 2 * (m.a.size() - 1);
  return n + 2 * models.size() * stations;
}

// ---- the wind CSV reader ---------------------------------------------------------------------

// A wind file as recorders and scripts write it: "t [s],wg [ft/s]" and 17 significant digits
// (round-trip precision), h = 0.02 s. Returns its size in bytes.
std::size_t write_wind_csv(const std::string& path, std::size_t rows) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write " + path);
  std::string chunk = "t [s],wg [ft/s]\n";
  std::size_t bytes = 0;
  NormalGenerator normal(7);
  double x = 0;
  for (std::size_t k = 0; k < rows; ++k) {
    x = 0.99 * x + 0.85 * normal();
    fmt::format_to(std::back_inserter(chunk), "{:.17g},{:.17g}\n", 0.02 * static_cast<double>(k),
                   x);
    if (chunk.size() > (1u << 20) || k + 1 == rows) {
      bytes += std::fwrite(chunk.data(), 1, chunk.size(), f);
      chunk.clear();
    }
  }
  std::fclose(f);
  return bytes;
}

// The parse bound of a CSV file of numbers: the file already in memory, each field found and
// converted by std::from_chars (what the reader must do at least), no checks, no output.
// Seconds, every repetition.
std::vector<double> parse_bound_seconds(const std::string& path, int repeats) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const char* begin = text.data() + text.find('\n') + 1;  // past the header
  const char* end = text.data() + text.size();
  double sum = 0;
  auto t = rep_seconds(repeats, [&] {
    for (const char* p = begin; p < end;) {
      double v = 0;
      const auto r = std::from_chars(p, end, v);
      sum += v;
      p = r.ptr + 1;  // past ',' or '\n'
    }
  });
  benchmark::DoNotOptimize(sum);
  return t;
}

// ---- streaming -------------------------------------------------------------------------------

// The streaming engine on every sample of the first records (reset between records), one thread:
// single pushes, each followed by reading its 12 loads (read_loads), or block pushes of `block`
// samples, each followed by reading every row. Seconds per sample, every repetition.
std::vector<double> streaming_seconds(const std::vector<DiscreteModel>& models,
                                      const std::vector<std::span<const double>>& winds,
                                      std::size_t records, int repeats, bool read_loads,
                                      std::size_t block = 0) {
  StreamingEngine e(models, kThreeStations);
  std::size_t samples = 0;
  for (std::size_t r = 0; r < records; ++r) samples += winds[r].size();
  std::vector<double> rows(std::max<std::size_t>(block, 1) * e.models() * e.stations());
  double sink = 0;
  auto t = rep_seconds(repeats, [&] {
    for (std::size_t r = 0; r < records; ++r) {
      e.reset();
      const auto w = winds[r];
      if (block == 0) {
        for (double x : w) {
          if (!e.push(x)) std::abort();
          if (read_loads) sink += read_all(e.loads_g());
        }
      } else {
        for (std::size_t k = 0; k < w.size(); k += block) {
          const std::size_t n = std::min(block, w.size() - k);
          if (e.push(w.subspan(k, n), rows) != n) std::abort();
          sink += read_all(std::span<const double>(rows).first(n * e.models() * e.stations()));
        }
      }
      sink += e.loads_g()[0];
    }
  });
  benchmark::DoNotOptimize(sink);
  for (double& x : t) x /= static_cast<double>(samples);
  return t;
}

// The winds as NumPy's np.save writes a C-order float64 array [records, samples] (format 1.0,
// header padded to 64 bytes): the input of SciPy's side (np.load) and of the .npy batch run.
bool write_npy(const std::string& path, const std::vector<double>& all, std::size_t records,
               std::size_t samples) {
  std::string header = fmt::format(
      "{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}", records, samples);
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  const auto len = static_cast<std::uint16_t>(header.size());
  const char prefix[10] = {'\x93',
                           'N',
                           'U',
                           'M',
                           'P',
                           'Y',
                           1,
                           0,
                           static_cast<char>(len & 0xff),
                           static_cast<char>(len >> 8)};
  out.write(prefix, 10);
  out << header;
  out.write(reinterpret_cast<const char*>(all.data()),
            static_cast<std::streamsize>(all.size() * sizeof(double)));
  return static_cast<bool>(out);
}

// ---- forecasts from radar scans (analysis/forecast.hpp) -------------------------------------

// The forecast job: the four models at fwd, cg and aft (or the cabin's worst zone), scans of a
// 60 s reach at h = 0.02 s (3001 bins, one per sample) every 0.1 s (5 samples flown between).
constexpr std::size_t kForecastBins = 3001;
constexpr std::size_t kScanStepSamples = 5;

ForecastRequest forecast_request(bool cabin, double noise_ftps) {
  ForecastRequest q;
  q.models = {ModelSpec::make(1), ModelSpec::make(2), ModelSpec::make(3), ModelSpec::make(4, 20.0)};
  q.stations = {"fwd", "cg", "aft"};
  if (cabin) {
    q.stations.clear();
    q.cabin = aircraft_cabin_grid(boeing_757_200());
  }
  q.noise_ftps = noise_ftps;
  return q;
}

// Seconds per scan of every one of `repeats` runs of `scans` updates (after 10 to fill the
// window's past), one thread.
std::vector<double> forecast_scan_seconds(bool cabin, double noise_ftps, int repeats,
                                          std::size_t scans = 40) {
  const std::size_t warm = 10;
  const std::vector<double> wind =
      make_winds(1, kForecastBins + (warm + scans + 1) * kScanStepSamples);
  const double V = flight_point().true_airspeed_ftps;
  std::vector<double> range(kForecastBins);
  for (std::size_t j = 0; j < kForecastBins; ++j) range[j] = V * kDt * static_cast<double>(j);
  std::vector<double> out;
  for (int rep = 0; rep < repeats; ++rep) {
    Predictor p(boeing_757_200(), forecast_request(cabin, noise_ftps));
    const auto scan = [&](std::size_t n) {
      const std::size_t k = n * kScanStepSamples;
      const Forecast f =
          p.update(kDt * static_cast<double>(k), range, std::span(wind).subspan(k, kForecastBins));
      benchmark::DoNotOptimize(f.rows.data());
    };
    for (std::size_t n = 0; n < warm; ++n) scan(n);
    const auto t0 = Clock::now();
    for (std::size_t n = warm; n < warm + scans; ++n) scan(n);
    out.push_back(std::chrono::duration<double>(Clock::now() - t0).count() /
                  static_cast<double>(scans));
  }
  return out;
}

// The latency of `gustload predict --scans -` behind pipes (see the top of this file).
int latency_main(int argc, char** argv) {
  std::string cli, out_path;
  std::size_t scans = 10000;
  double rate = 10;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--cli")
      cli = value;
    else if (key == "--out")
      out_path = value;
    else if (key == "--scans")
      scans = std::stoull(value);
    else if (key == "--rate")
      rate = std::stod(value);
    else {
      std::fprintf(stderr, "engine_bench latency: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (cli.empty() || out_path.empty() || scans < 2 || !(rate >= 0)) {
    std::fprintf(stderr,
                 "usage: engine_bench latency --cli PATH --out FILE [--scans N] [--rate R]\n");
    return 2;
  }
  // The scan lines (the grid in the first only), made before the clock starts.
  const std::vector<double> wind = make_winds(1, kForecastBins + scans * kScanStepSamples);
  const double V = flight_point().true_airspeed_ftps;
  std::vector<std::string> lines(scans);
  for (std::size_t n = 0; n < scans; ++n) {
    nlohmann::json j;
    j["t_s"] = kDt * static_cast<double>(n * kScanStepSamples);
    if (n == 0) {
      std::vector<double> range(kForecastBins);
      for (std::size_t b = 0; b < kForecastBins; ++b) range[b] = V * kDt * static_cast<double>(b);
      j["range_ft"] = range;
    }
    j["wg_ftps"] = std::vector<double>(
        wind.begin() + static_cast<std::ptrdiff_t>(n * kScanStepSamples),
        wind.begin() + static_cast<std::ptrdiff_t>(n * kScanStepSamples + kForecastBins));
    lines[n] = j.dump() + "\n";
  }
  int to_child[2], from_child[2];
  if (pipe(to_child) != 0 || pipe(from_child) != 0) return 1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(to_child[0], 0);
    dup2(from_child[1], 1);
    close(to_child[1]);
    close(from_child[0]);
    execl(cli.c_str(), cli.c_str(), "--format", "json", "predict", "--scans", "-", "--condition",
          boeing_757_200().conditions.front().name.c_str(), "--model", "1", "--model", "2",
          "--model", "3", "--model", "4", "--lag", "20", "--station", "fwd", "--station", "cg",
          "--station", "aft", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(to_child[0]);
  close(from_child[1]);
  std::vector<Clock::time_point> sent(scans), received(scans);
  std::size_t got = 0;
  std::string pending;
  char buffer[1 << 16];
  // Reads what the child has written, timestamping each complete line; waits up to timeout_ms.
  const auto read_some = [&](int timeout_ms) {
    pollfd fd{from_child[0], POLLIN, 0};
    if (poll(&fd, 1, timeout_ms) <= 0) return true;
    const ssize_t n = read(from_child[0], buffer, sizeof buffer);
    if (n <= 0) return false;
    const auto now = Clock::now();
    for (ssize_t i = 0; i < n; ++i) {
      if (buffer[i] == '\n') {
        if (got < scans) received[got] = now;
        ++got;
      }
    }
    return true;
  };
  const auto start = Clock::now();
  for (std::size_t n = 0; n < scans; ++n) {
    if (rate > 0) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(static_cast<double>(n) / rate));
      while (Clock::now() < due) {
        const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now());
        if (!read_some(static_cast<int>(std::max<long long>(0, ms.count())))) break;
      }
    }
    sent[n] = Clock::now();
    const char* p = lines[n].data();
    std::size_t left = lines[n].size();
    while (left > 0) {
      const ssize_t w = write(to_child[1], p, left);
      if (w <= 0) return 1;
      p += w;
      left -= static_cast<std::size_t>(w);
      read_some(0);
    }
    if (rate == 0) {
      while (got <= n) {
        if (!read_some(1000)) break;
      }
    }
  }
  close(to_child[1]);
  while (got < scans && read_some(5000)) {
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (got != scans || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "engine_bench latency: %zu of %zu forecasts back, exit status %d\n", got,
                 scans, status);
    return 1;
  }
  std::vector<double> ms(scans);
  for (std::size_t n = 0; n < scans; ++n) {
    ms[n] = std::chrono::duration<double, std::milli>(received[n] - sent[n]).count();
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  const auto pct = [&](double q) {
    return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * (sorted.size() - 1)))];
  };
  nlohmann::json j;
  j["scans"] = scans;
  j["rate_per_s"] = rate;
  j["bins"] = kForecastBins;
  j["p50_ms"] = pct(0.50);
  j["p90_ms"] = pct(0.90);
  j["p99_ms"] = pct(0.99);
  j["max_ms"] = sorted.back();
  j["min_ms"] = sorted.front();
  j["wall_s"] = std::chrono::duration<double>(Clock::now() - start).count();
  std::ofstream(out_path) << j.dump(2) << "\n";
  std::fprintf(stderr, "latency: %zu scans at %s: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n", scans,
               rate > 0 ? fmt::format("{} scans/s", rate).c_str() : "full speed", pct(0.5),
               pct(0.99), sorted.back());
  return 0;
}

int compare_main(int argc, char** argv) {
  std::string dir;
  std::size_t records = 1000, samples = 30000, csv_rows = 2'000'000;
  unsigned threads = 0;
  int reps = 5;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--dir")
      dir = value;
    else if (key == "--records")
      records = std::stoull(value);
    else if (key == "--samples")
      samples = std::stoull(value);
    else if (key == "--threads")
      threads = static_cast<unsigned>(std::stoul(value));
    else if (key == "--reps")
      reps = std::stoi(value);
    else if (key == "--csv-rows")
      csv_rows = std::stoull(value);
    else {
      std::fprintf(stderr, "engine_bench compare: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (dir.empty() || records == 0 || samples < 2 || reps < 1 || csv_rows < 2) {
    std::fprintf(stderr,
                 "usage: engine_bench compare --dir D [--records R] [--samples N] [--threads T] "
                 "[--reps K] [--csv-rows C]\n");
    return 2;
  }
  const auto models = family_models();
  const auto t_gen = Clock::now();
  const std::vector<double> all = make_winds(records, samples);
  std::fprintf(stderr, "compare: %zu records x %zu samples of wind generated in %.1f s\n", records,
               samples, std::chrono::duration<double>(Clock::now() - t_gen).count());
  const std::string npy_path = dir + "/winds.npy";
  if (!write_npy(npy_path, all, records, samples)) {
    std::fprintf(stderr, "compare: cannot write %s\n", npy_path.c_str());
    return 1;
  }
  const auto winds = record_spans(all, records, samples);
  const BatchEngine engine3(models, kThreeStations, {threads});
  const BatchEngine engine100(models, hundred_stations(), {threads});
  const BatchEngine engine3_single(models, kThreeStations, {1});
  const unsigned T = engine3.threads();
  const std::size_t total_samples = records * samples;

  // Statistics job (the headline): peak and rms per record, model and station. One thread (per
  // core, against one-thread SciPy) and all threads.
  std::vector<LoadStatistics> stats;
  const auto t_stats_1 = rep_seconds(reps, [&] { stats = engine3_single.statistics(winds); });
  const auto t_stats = rep_seconds(reps, [&] { stats = engine3.statistics(winds); });
  const auto t_stats100 =
      rep_seconds(reps, [&] { benchmark::DoNotOptimize(engine100.statistics(winds)); });
  // End to end over the same numbers as a .npy file (page cache): batch_files, one thread, the
  // same models and stations (`gustload batch winds.npy --dt 0.02 --threads 1` without printing).
  BatchFilesRequest npy_request;
  npy_request.models = {ModelSpec::make(1), ModelSpec::make(2), ModelSpec::make(3),
                        ModelSpec::make(4, 20.0)};
  for (double d : kThreeStations) npy_request.stations.push_back(fmt::format("{}", d));
  npy_request.dt_s = kDt;
  npy_request.inputs = {npy_path};
  npy_request.threads = 1;
  double npy_check = 0;
  const auto t_npy_1 = rep_seconds(reps, [&] {
    const BatchFilesResult r = batch_files(boeing_757_200(), npy_request);
    npy_check = r.statistics.back().rms_g;
  });
  const double cpu_npy_1 = best_cpu_seconds(
      reps, [&] { benchmark::DoNotOptimize(batch_files(boeing_757_200(), npy_request)); });
  if (npy_check != stats.back().rms_g) {
    std::fprintf(stderr, "compare: the .npy batch gave other statistics than the engine\n");
    return 1;
  }
  const double cpu_stats_1thread =
      best_cpu_seconds(reps, [&] { benchmark::DoNotOptimize(engine3_single.statistics(winds)); });
  const std::size_t stats_bytes =
      all.size() * sizeof(double) + stats.size() * 3 * sizeof(double);  // in + (max, min, rms)
  const double t_copy_stats = copy_bound_seconds(stats_bytes, T, reps);
  const double t_copy_stats_1 = copy_bound_seconds(stats_bytes, 1, reps);

  // Model 5 against model 4, one model each, the statistics job, one thread.
  const BatchEngine engine_m4(single_model(4), kThreeStations, {1});
  const BatchEngine engine_m5(single_model(5), kThreeStations, {1});
  const auto t_m4_1 =
      rep_seconds(reps, [&] { benchmark::DoNotOptimize(engine_m4.statistics(winds)); });
  const auto t_m5_1 =
      rep_seconds(reps, [&] { benchmark::DoNotOptimize(engine_m5.statistics(winds)); });

  // The same number of wind samples in records of 1024 (the fixed cost per record shows).
  const std::size_t short_n = 1024;
  const std::size_t short_records = std::max<std::size_t>(1, total_samples / short_n);
  const std::vector<double> all_short = make_winds(short_records, short_n);
  const auto winds_short = record_spans(all_short, short_records, short_n);
  const auto t_short_1 =
      rep_seconds(reps, [&] { benchmark::DoNotOptimize(engine3_single.statistics(winds_short)); });
  const double cpu_short_1 = best_cpu_seconds(
      reps, [&] { benchmark::DoNotOptimize(engine3_single.statistics(winds_short)); });

  // The FMA peak of the engine's kernel (one thread; the best of many short runs, measured again
  // at the end, so a moment of load from other programs does not lower it), and the FMAs the job
  // needs.
  const int peak_reps = std::max(20, 4 * reps);
  double fma_peak = fma_peak_per_s(engine3_single.kernel(), peak_reps);
  double fma_peak_cpu = fma_peak_per_s(engine3_single.kernel(), peak_reps, true);
  const std::size_t job_fmas = job_fmas_per_sample(models, kThreeStations.size());

  // Series job: every load sample written, in chunks of records so memory stays bounded.
  const std::size_t M = models.size(), S = kThreeStations.size();
  const std::size_t chunk = std::min<std::size_t>(records, 64);
  // A cache-line-aligned output buffer (docs/performance.md: the engine then writes whole lines
  // with non-temporal stores; a misaligned one costs a partial line per record, model, station
  // and block of 128 samples).
  const std::size_t series_count = chunk * samples * M * S;
  std::unique_ptr<double, decltype(&std::free)> series_buffer(
      static_cast<double*>(std::aligned_alloc(64, (series_count * sizeof(double) + 63) / 64 * 64)),
      &std::free);
  if (!series_buffer) return 1;
  const std::span<double> series(series_buffer.get(), series_count);
  std::fill(series.begin(), series.end(), 0.0);
  auto run_series = [&] {
    for (std::size_t r0 = 0; r0 < records; r0 += chunk) {
      const std::size_t n = std::min(chunk, records - r0);
      engine3.simulate_into(std::span(winds).subspan(r0, n), series.first(n * samples * M * S));
    }
  };
  const auto t_series = rep_seconds(reps, run_series);
  const std::size_t series_bytes_chunk = chunk * samples * (1 + M * S) * sizeof(double);
  const double t_copy_series = copy_bound_seconds(series_bytes_chunk, T, reps) *
                               static_cast<double>(records) / static_cast<double>(chunk);

  // Plain loop (one thread, one run: it is 30x slower) on the statistics job.
  const auto filters = plain_filters(models, kThreeStations);
  std::vector<double> scratch;
  double plain_check = 0;
  const double cpu0 = process_cpu_seconds();
  const double t_plain =
      best_seconds(1, [&] { plain_check = plain_statistics(filters, winds, scratch); });
  const double cpu_plain = process_cpu_seconds() - cpu0;
  benchmark::DoNotOptimize(plain_check);

  // Streaming, one thread: single pushes (the real-time path) and blocks of 64 samples.
  const std::size_t stream_records = std::min<std::size_t>(records, 20);
  const auto stream_s = streaming_seconds(models, winds, stream_records, reps, true);
  const auto stream_push_s = streaming_seconds(models, winds, stream_records, reps, false);
  const auto stream_block_s = streaming_seconds(models, winds, stream_records, reps, true, 64);
  // Smaller blocks: what a real-time user trades between latency (B samples) and cost.
  std::vector<std::pair<std::size_t, std::vector<double>>> stream_sweep;
  for (std::size_t block_samples : {2, 4, 8, 16, 32}) {
    stream_sweep.emplace_back(
        block_samples, streaming_seconds(models, winds, stream_records, reps, true, block_samples));
  }
  const double stream_floor_s =
      state_chain_s(StreamingEngine(models, kThreeStations).kernel(), std::max(20, 4 * reps));

  // The wind CSV reader (read_wind_file: parse, checks, resampling onto h), one thread, the file
  // in the page cache (just written).
  const std::string csv_path = dir + "/wind17.csv";
  const std::size_t csv_bytes = write_wind_csv(csv_path, csv_rows);
  WindContext csv_context;
  csv_context.dt_s = 0.02;
  std::size_t csv_samples = 0;
  const auto t_csv = rep_seconds(reps, [&] {
    const WindSeries w = read_wind_file(csv_path, csv_context);
    csv_samples = w.wg_ftps.size();
    benchmark::DoNotOptimize(w.wg_ftps.data());
  });
  const auto t_parse = parse_bound_seconds(csv_path, reps);
  if (csv_samples != csv_rows) {
    std::fprintf(stderr, "compare: the wind file read as %zu samples, not %zu\n", csv_samples,
                 csv_rows);
    return 1;
  }

  // Forecasts per scan (the job of forecast_request), one thread.
  const auto t_forecast = forecast_scan_seconds(false, 0, reps);
  const auto t_forecast_noise = forecast_scan_seconds(false, 1.0, reps);
  const auto t_forecast_cabin = forecast_scan_seconds(true, 0, reps);

  fma_peak = std::max(fma_peak, fma_peak_per_s(engine3_single.kernel(), peak_reps));
  fma_peak_cpu = std::max(fma_peak_cpu, fma_peak_per_s(engine3_single.kernel(), peak_reps, true));
  const double batch_core_s = best_of(t_stats) * T / static_cast<double>(total_samples);
  const double batch_1_s = best_of(t_stats_1) / static_cast<double>(total_samples);

  // Engine results for the SciPy difference: [record][model][station][max, min, rms].
  {
    std::vector<double> flat;
    for (const auto& s : stats) flat.insert(flat.end(), {s.max_g, s.min_g, s.rms_g});
    std::ofstream out(dir + "/engine_stats.f64", std::ios::binary);
    out.write(reinterpret_cast<const char*>(flat.data()),
              static_cast<std::streamsize>(flat.size() * sizeof(double)));
  }
  nlohmann::json j;
  j["records"] = records;
  j["samples"] = samples;
  j["reps"] = reps;
  j["dt_s"] = kDt;
  j["threads"] = T;
  j["stations_ft"] = kThreeStations;
  j["kernel"] = to_string(engine3_single.kernel());
  j["cpu"] = fmt::format("{}, {} threads, kernel {}", cpu_model(),
                         std::thread::hardware_concurrency(), dispatch_level());
  for (const auto& m : models) {
    j["models"].push_back(
        {{"label", m.spec.label()}, {"a", m.a}, {"b_cg", m.b_cg}, {"b_per_ft", m.b_per_ft}});
  }
  // Every repetition of each timing (seconds; streaming: seconds per sample).
  j["engine_stats_1_thread_reps_s"] = t_stats_1;
  j["engine_stats_reps_s"] = t_stats;
  j["engine_stats_100_stations_reps_s"] = t_stats100;
  j["engine_short_records_1_thread_reps_s"] = t_short_1;
  j["engine_series_reps_s"] = t_series;
  j["streaming_reps_s_per_sample"] = stream_s;
  j["streaming_push_only_reps_s_per_sample"] = stream_push_s;
  j["streaming_block_reps_s_per_sample"] = stream_block_s;
  j["csv_reps_s"] = t_csv;
  j["forecast_scan_reps_s"] = t_forecast;
  j["forecast_noise_scan_reps_s"] = t_forecast_noise;
  j["forecast_cabin_scan_reps_s"] = t_forecast_cabin;
  j["forecast_scan_s"] = best_of(t_forecast);
  j["forecast_noise_scan_s"] = best_of(t_forecast_noise);
  j["forecast_cabin_scan_s"] = best_of(t_forecast_cabin);
  j["forecast_samples"] = kForecastBins;
  j["npy_batch_1_thread_reps_s"] = t_npy_1;
  // Best of each (the report's figures).
  j["engine_stats_s"] = best_of(t_stats);
  j["engine_stats_100_stations_s"] = best_of(t_stats100);
  j["engine_stats_1_thread_s"] = best_of(t_stats_1);
  j["engine_stats_1_thread_cpu_s"] = cpu_stats_1thread;
  j["short_records"] = short_records;
  j["short_record_samples"] = short_n;
  j["engine_short_records_1_thread_s"] = best_of(t_short_1);
  j["fma_peak_per_s"] = fma_peak;
  j["fma_peak_cpu_per_s"] = fma_peak_cpu;
  j["engine_short_records_1_thread_cpu_s"] = cpu_short_1;
  j["job_fmas_per_sample"] = job_fmas;
  j["memcpy_stats_bytes"] = stats_bytes;
  j["memcpy_stats_s"] = t_copy_stats;
  j["memcpy_stats_1_thread_s"] = t_copy_stats_1;
  j["engine_series_s"] = best_of(t_series);
  j["memcpy_series_bytes"] = series_bytes_chunk * records / chunk;
  j["memcpy_series_s"] = t_copy_series;
  j["plain_stats_s"] = t_plain;
  j["plain_stats_cpu_s"] = cpu_plain;
  j["streaming_s_per_sample"] = best_of(stream_s);
  j["streaming_push_only_s_per_sample"] = best_of(stream_push_s);
  j["streaming_block_s_per_sample"] = best_of(stream_block_s);
  j["streaming_block_samples"] = 64;
  for (const auto& [block_samples, t] : stream_sweep) {
    j["streaming_block_sweep_s_per_sample"][std::to_string(block_samples)] = best_of(t);
    j["streaming_block_sweep_reps_s_per_sample"][std::to_string(block_samples)] = t;
  }
  j["streaming_block_sweep_s_per_sample"]["64"] = best_of(stream_block_s);
  j["streaming_block_sweep_reps_s_per_sample"]["64"] = stream_block_s;
  j["streaming_state_chain_s"] = stream_floor_s;
  j["streaming_samples"] = stream_records * samples;
  j["batch_core_s_per_sample"] = batch_core_s;
  j["batch_1_thread_s_per_sample"] = batch_1_s;
  j["model4_1_thread_reps_s"] = t_m4_1;
  j["model5_1_thread_reps_s"] = t_m5_1;
  j["model4_order"] = engine_m4.models().front().a.size() - 1;
  j["model5_order"] = engine_m5.models().front().a.size() - 1;
  j["csv_bytes"] = csv_bytes;
  j["csv_rows"] = csv_rows;
  j["csv_s"] = best_of(t_csv);
  j["csv_parse_bound_s"] = best_of(t_parse);
  j["npy_batch_1_thread_s"] = best_of(t_npy_1);
  j["npy_batch_1_thread_cpu_s"] = cpu_npy_1;
  std::ofstream(dir + "/cpp.json") << j.dump(2) << "\n";
  return 0;
}

// Series of the winds in dir (as written by compare) to stdout, record by record.
int emit_main(int argc, char** argv) {
  std::string dir;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--dir") dir = argv[i + 1];
  }
  std::ifstream meta(dir + "/cpp.json");
  if (!meta) {
    std::fprintf(stderr, "engine_bench emit: no %s/cpp.json\n", dir.c_str());
    return 1;
  }
  const nlohmann::json j = nlohmann::json::parse(meta);
  const std::size_t records = j["records"], samples = j["samples"];
  const NpyArray array(dir + "/winds.npy");
  if (array.records() != records || array.samples() != samples) return 1;
  std::vector<std::span<const double>> winds;
  for (std::size_t r = 0; r < records; ++r) winds.push_back(array.record(r));
  const BatchEngine engine(family_models(), kThreeStations);
  const std::size_t chunk = 16;
  std::vector<double> series;
  for (std::size_t r0 = 0; r0 < records; r0 += chunk) {
    const std::size_t n = std::min(chunk, records - r0);
    series.resize(n * samples * engine.models().size() * kThreeStations.size());
    engine.simulate_into(std::span(winds).subspan(r0, n), series);
    if (std::fwrite(series.data(), sizeof(double), series.size(), stdout) != series.size())
      return 1;
  }
  std::fflush(stdout);
  return 0;
}

// ---- Google Benchmark suite ------------------------------------------------------------------

struct Fixture {
  std::vector<DiscreteModel> models = family_models();
  std::size_t records = 64, samples = 30000;
  std::vector<double> all = make_winds(records, samples);
  std::vector<std::span<const double>> winds = record_spans(all, records, samples);
  static const Fixture& get() {
    static const Fixture f;
    return f;
  }
};

void BM_BatchStatistics(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const std::vector<double> stations = state.range(0) == 3 ? kThreeStations : hundred_stations();
  const BatchEngine engine(f.models, stations, {static_cast<unsigned>(state.range(1))});
  for (auto _ : state) benchmark::DoNotOptimize(engine.statistics(f.winds));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * f.records * f.samples));
  state.SetLabel("items = wind samples (x 4 models x stations)");
}
BENCHMARK(BM_BatchStatistics)
    ->ArgNames({"stations", "threads"})
    ->Args({3, 1})
    ->Args({3, 0})
    ->Args({100, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_BatchSeries(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const BatchEngine engine(f.models, kThreeStations, {static_cast<unsigned>(state.range(0))});
  std::vector<double> out(f.records * f.samples * f.models.size() * kThreeStations.size(), 0.0);
  for (auto _ : state) {
    engine.simulate_into(f.winds, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * f.records * f.samples));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.records * f.samples *
                                                    (1 + out.size() / f.all.size()) * 8));
}
BENCHMARK(BM_BatchSeries)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One model per engine, one thread, the three stations: model 4 (L = 20, order 3, difference
// equation) or model 5 (3-term Kussner, order 7, delta form at h = 0.02 s), statistics or series.
void BM_BatchModel(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const BatchEngine engine(single_model(static_cast<int>(state.range(0))), kThreeStations, {1});
  std::vector<double> out;
  if (state.range(1) != 0) out.assign(f.records * f.samples * kThreeStations.size(), 0.0);
  for (auto _ : state) {
    if (state.range(1) != 0) {
      engine.simulate_into(f.winds, out);
      benchmark::DoNotOptimize(out.data());
    } else {
      benchmark::DoNotOptimize(engine.statistics(f.winds));
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * f.records * f.samples));
  state.SetLabel("items = wind samples (x 1 model x 3 stations)");
}
BENCHMARK(BM_BatchModel)
    ->ArgNames({"model", "series"})
    ->Args({4, 0})
    ->Args({5, 0})
    ->Args({4, 1})
    ->Args({5, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PlainLoopStatistics(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const auto filters = plain_filters(f.models, kThreeStations);
  const std::vector<std::span<const double>> winds(f.winds.begin(), f.winds.begin() + 8);
  std::vector<double> y;
  for (auto _ : state) benchmark::DoNotOptimize(plain_statistics(filters, winds, y));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 8 * f.samples));
}
BENCHMARK(BM_PlainLoopStatistics)->Unit(benchmark::kMillisecond);

// The streaming loops every streaming benchmark times, over the fixture's first wind: one sample
// pushed and all loads read per iteration, or blocks of B samples.
void time_streaming_pushes(benchmark::State& state, StreamingEngine& e) {
  const auto& w = Fixture::get().winds[0];
  std::size_t k = 0;
  double sink = 0;
  for (auto _ : state) {
    if (!e.push(w[k])) state.SkipWithError("push refused");
    sink += read_all(e.loads_g());
    if (++k == w.size()) k = 0, e.reset();
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
void time_streaming_blocks(benchmark::State& state, StreamingEngine& e, std::size_t B) {
  const Fixture& f = Fixture::get();
  std::vector<double> rows(B * f.models.size() * kThreeStations.size());
  const auto& w = f.winds[0];
  std::size_t k = 0;
  for (auto _ : state) {
    if (k + B > w.size()) k = 0, e.reset();
    benchmark::DoNotOptimize(e.push(w.subspan(k, B), rows));
    k += B;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * B));
}

// One forecast per iteration (the job of forecast_request: 3 stations, arg 1 = 1 ft/s of radar
// noise, arg 2 = 1 for the cabin's worst zone), after 10 scans that fill the window's past.
void BM_ForecastScan(benchmark::State& state) {
  const bool cabin = state.range(1) != 0;
  const double noise_ftps = static_cast<double>(state.range(0));
  const std::size_t scans = 200;
  const std::vector<double> wind = make_winds(1, kForecastBins + (scans + 1) * kScanStepSamples);
  const double V = flight_point().true_airspeed_ftps;
  std::vector<double> range(kForecastBins);
  for (std::size_t j = 0; j < kForecastBins; ++j) range[j] = V * kDt * static_cast<double>(j);
  Predictor p(boeing_757_200(), forecast_request(cabin, noise_ftps));
  std::size_t n = 0;
  const auto scan = [&] {
    if (n == scans) n = 0, p = Predictor(boeing_757_200(), forecast_request(cabin, noise_ftps));
    const std::size_t k = n++ * kScanStepSamples;
    const Forecast f =
        p.update(kDt * static_cast<double>(k), range, std::span(wind).subspan(k, kForecastBins));
    benchmark::DoNotOptimize(f.rows.data());
  };
  for (int i = 0; i < 10; ++i) scan();
  for (auto _ : state) scan();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kForecastBins));
}
BENCHMARK(BM_ForecastScan)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMicrosecond);

// Per-sample latency of the real-time path: push one sample, read all 12 loads.
void BM_StreamingPush(benchmark::State& state) {
  StreamingEngine e(Fixture::get().models, kThreeStations);
  time_streaming_pushes(state, e);
}
BENCHMARK(BM_StreamingPush);

void BM_StreamingBlock(benchmark::State& state) {
  StreamingEngine e(Fixture::get().models, kThreeStations);
  time_streaming_blocks(state, e, static_cast<std::size_t>(state.range(0)));
}
BENCHMARK(BM_StreamingBlock)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(1024);

// Every kernel this build and CPU run, one thread each (the portable one against the x86-64
// ones): the statistics job at 3 and 100 stations, the series, and the streaming pushes.
void BM_BatchStatisticsKernel(benchmark::State& state, InstructionSet isa) {
  if (!cpu_supports(isa)) return state.SkipWithError("this build or CPU lacks the kernel");
  const Fixture& f = Fixture::get();
  const std::vector<double> stations = state.range(0) == 3 ? kThreeStations : hundred_stations();
  const BatchEngine engine(f.models, stations, {1, isa});
  for (auto _ : state) benchmark::DoNotOptimize(engine.statistics(f.winds));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * f.records * f.samples));
}
void BM_BatchSeriesKernel(benchmark::State& state, InstructionSet isa) {
  if (!cpu_supports(isa)) return state.SkipWithError("this build or CPU lacks the kernel");
  const Fixture& f = Fixture::get();
  const BatchEngine engine(f.models, kThreeStations, {1, isa});
  std::vector<double> out(f.records * f.samples * f.models.size() * kThreeStations.size(), 0.0);
  for (auto _ : state) {
    engine.simulate_into(f.winds, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * f.records * f.samples));
}
void BM_StreamingPushKernel(benchmark::State& state, InstructionSet isa) {
  if (!cpu_supports(isa)) return state.SkipWithError("this build or CPU lacks the kernel");
  StreamingEngine e(Fixture::get().models, kThreeStations, StreamingEngine::Alignment::common, isa);
  time_streaming_pushes(state, e);
}
void BM_StreamingBlockKernel(benchmark::State& state, InstructionSet isa) {
  if (!cpu_supports(isa)) return state.SkipWithError("this build or CPU lacks the kernel");
  StreamingEngine e(Fixture::get().models, kThreeStations, StreamingEngine::Alignment::common, isa);
  time_streaming_blocks(state, e, 64);
}
#define GUSTLOAD_EVERY_KERNEL(bench, ...)                                  \
  BENCHMARK_CAPTURE(bench, avx512, InstructionSet::x86_64_v4) __VA_ARGS__; \
  BENCHMARK_CAPTURE(bench, avx2, InstructionSet::x86_64_v3) __VA_ARGS__;   \
  BENCHMARK_CAPTURE(bench, sse2, InstructionSet::baseline) __VA_ARGS__;    \
  BENCHMARK_CAPTURE(bench, portable, InstructionSet::portable) __VA_ARGS__
GUSTLOAD_EVERY_KERNEL(BM_BatchStatisticsKernel, ->ArgName("stations")
                                                    ->Arg(3)
                                                    ->Arg(100)
                                                    ->Unit(benchmark::kMillisecond));
GUSTLOAD_EVERY_KERNEL(BM_BatchSeriesKernel, ->Unit(benchmark::kMillisecond));
GUSTLOAD_EVERY_KERNEL(BM_StreamingPushKernel, );
GUSTLOAD_EVERY_KERNEL(BM_StreamingBlockKernel, );
#undef GUSTLOAD_EVERY_KERNEL

void BM_Memcpy(benchmark::State& state) {
  const std::size_t bytes = static_cast<std::size_t>(state.range(0)) << 20;
  std::vector<char> src(bytes, 1), dst(bytes, 0);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::DoNotOptimize(dst.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_Memcpy)->Arg(256)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::string(argv[1]) == "compare") return compare_main(argc, argv);
    if (argc > 1 && std::string(argv[1]) == "emit") return emit_main(argc, argv);
    if (argc > 1 && std::string(argv[1]) == "latency") return latency_main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "engine_bench: %s\n", e.what());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
