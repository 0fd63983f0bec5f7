#!/usr/bin/python3
"""The SciPy half of bench/compare, and its report.

usage: scipy_pipeline.py DIR FORMAT[:JSON_FILE] REPS EMIT_COMMAND...

(FORMAT text or json; with :JSON_FILE the JSON is also written there, whatever FORMAT prints.)

DIR holds what `engine_bench compare` wrote: winds.npy (records x samples, float64), cpp.json
(sizes, model coefficients, the C++ timings, every repetition) and engine_stats.f64. The SciPy
pipelines do the same job as the engine: for every record, model and station the peak and rms of

    y[k] = sum_j b_j u[k+1-j] - sum_i a_i y[k-i]

from rest (y[-1] = b_0 u[0]) with the last sample held (simulation.hpp), i.e. lfilter from zero
state on w = (u[0], ..., u[N-1], u[N-1]), whose output z[m] is y[m-1]: y = z[1:].

* best: what a competent SciPy user writes. Per record (its arrays stay in L2), per model two
  lfilter calls, b_cg and b_per_ft over a (8 calls for 4 models), and every station from them,
  dn(d) = y_cg + d y_per_ft (Eq. 16 is linear in d), all stations of a model in one array.
* 12 filters: one lfilter per model and station with b(d) = b_cg + d b_per_ft (the pipeline
  bench/compare timed before; its numbers keep the old keys comparable).

Both run REPS times, one thread (bench/compare sets OPENBLAS_NUM_THREADS=1 and the like before
numpy loads), and the best and the spread are reported, as for the engine.

EMIT_COMMAND (engine_bench emit --dir DIR) streams the engine's series record by record; each is
compared with SciPy's, outside the timed sections, for the largest difference.
"""
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import scipy
from scipy.signal import lfilter


def load(directory):
    meta = json.load(open(f"{directory}/cpp.json"))
    R, N = meta["records"], meta["samples"]
    winds = np.load(f"{directory}/winds.npy")
    assert winds.shape == (R, N) and winds.dtype == np.dtype("<f8")
    models = [(np.array(m["a"]), np.array(m["b_cg"]), np.array(m["b_per_ft"]))
              for m in meta["models"]]
    return meta, winds, models, np.array(meta["stations_ft"])


def held(u):
    """The input lfilter needs: the record and its last sample once more."""
    w = np.empty(u.size + 1)
    w[:-1] = u
    w[-1] = u[-1]
    return w


def best_pipeline(winds, models, stations, out):
    """Per record, 8 lfilter calls and the linear-in-d stations; out[r, m, s] = max, min, rms."""
    R, N = winds.shape
    d = stations[:, None]
    for r in range(R):
        w = held(winds[r])
        for m, (a, bc, bp) in enumerate(models):
            yc = lfilter(bc, a, w)[1:]
            yp = lfilter(bp, a, w)[1:]
            dn = yc + d * yp  # [station][sample]
            out[r, m, :, 0] = dn.max(axis=1)
            out[r, m, :, 1] = dn.min(axis=1)
            out[r, m, :, 2] = np.sqrt(np.einsum("ij,ij->i", dn, dn) / N)


def twelve_filter_pipeline(winds, models, stations, out):
    """Per record, one lfilter per model and station; returns the seconds spent in lfilter."""
    R, N = winds.shape
    filters = [(bc + d * bp, a) for (a, bc, bp) in models for d in stations]
    S = len(stations)
    t_filters = 0.0
    for r in range(R):
        w = held(winds[r])
        t0 = time.perf_counter()
        ys = [lfilter(b, a, w)[1:] for (b, a) in filters]
        t_filters += time.perf_counter() - t0
        for i, y in enumerate(ys):
            out[r, i // S, i % S] = (y.max(), y.min(), np.sqrt(np.dot(y, y) / N))
    return t_filters


def timed(reps, f):
    """Wall seconds of each of reps runs of f (and f's results of the last)."""
    times, result = [], None
    for _ in range(reps):
        t0 = time.perf_counter()
        result = f()
        times.append(time.perf_counter() - t0)
    return times, result


def scipy_side(directory, reps, emit_command):
    meta, winds, models, stations = load(directory)
    R, N = winds.shape
    M, S = len(models), len(stations)
    best = np.empty((R, M, S, 3))
    twelve = np.empty((R, M, S, 3))
    t_best, cpu_best = [], []
    for _ in range(reps):
        t0, c0 = time.perf_counter(), time.process_time()
        best_pipeline(winds, models, stations, best)
        t_best.append(time.perf_counter() - t0)
        cpu_best.append(time.process_time() - c0)
    t_twelve, t_filters = [], []
    for _ in range(reps):
        t0 = time.perf_counter()
        t_filters.append(twelve_filter_pipeline(winds, models, stations, twelve))
        t_twelve.append(time.perf_counter() - t0)
    # Differences, untimed: every load sample (the engine's series, streamed) and every peak and
    # rms value against the best pipeline's.
    engine_stats = np.fromfile(f"{directory}/engine_stats.f64", dtype="<f8").reshape(R, M, S, 3)
    emitter = subprocess.Popen(emit_command, stdout=subprocess.PIPE)
    max_diff_series = 0.0
    d = stations[:, None]
    for r in range(R):
        raw = emitter.stdout.read(M * S * N * 8)
        if len(raw) != M * S * N * 8:
            raise SystemExit("scipy_pipeline: the engine's series ended early")
        engine = np.frombuffer(raw, dtype="<f8").reshape(M, S, N)
        w = held(winds[r])
        for m, (a, bc, bp) in enumerate(models):
            dn = lfilter(bc, a, w)[1:] + d * lfilter(bp, a, w)[1:]
            max_diff_series = max(max_diff_series, float(np.max(np.abs(engine[m] - dn))))
    emitter.stdout.close()
    if emitter.wait() != 0:
        raise SystemExit("scipy_pipeline: engine_bench emit failed")
    return {
        "scipy_best_reps_s": t_best,
        "scipy_12_filters_reps_s": t_twelve,
        "scipy_12_filters_series_reps_s": t_filters,
        "scipy_best_cpu_s": min(cpu_best),
        "max_abs_diff_series_g": max_diff_series,
        "max_abs_diff_stats_g": float(np.max(np.abs(best - engine_stats))),
        "max_abs_diff_scipy_pipelines_g": float(np.max(np.abs(best - twelve))),
        "versions": f"scipy {scipy.__version__}, numpy {np.__version__}",
    }


def spread(times):
    """best, median and worst of the repetitions."""
    return {"best": min(times), "median": statistics.median(times), "max": max(times)}


def forecast_results(c, latency):
    """Forecasts from radar scans: per scan, per sample against the batch engine, latency."""
    K = c["forecast_samples"]
    batch_1 = c["batch_1_thread_s_per_sample"]
    out = {"forecast_samples": K}
    for key in ("forecast", "forecast_noise", "forecast_cabin"):
        reps = c[f"{key}_scan_reps_s"]
        out[f"{key}_scan_ms"] = min(reps) * 1e3
        out[f"{key}_scan_spread_ms"] = {k: v * 1e3 for k, v in spread(reps).items()}
        out[f"{key}_over_batch_per_sample"] = min(reps) / K / batch_1
    for name, lat in latency.items():
        out[f"latency_{name}"] = lat
    return out


def report(c, s, fmt, json_path=None, latency=None):
    T = c["threads"]
    R, N = c["records"], c["samples"]
    total = R * N
    e1 = c["engine_stats_1_thread_reps_s"]
    sb = s["scipy_best_reps_s"]
    s12 = s["scipy_12_filters_reps_s"]
    med = statistics.median
    # Per core: one thread each side, best of the same number of repetitions.
    best_per_core = min(sb) / min(e1)
    best_per_core_at_medians = med(sb) / med(e1)
    twelve_per_core = min(s12) / min(e1)
    plain_per_core = c["plain_stats_s"] / min(e1)
    fma_rate = c["job_fmas_per_sample"] * total / min(e1)
    fma_fraction = fma_rate / c["fma_peak_per_s"]
    batch_1 = c["batch_1_thread_s_per_sample"]
    short_cost = (c["engine_short_records_1_thread_s"] /
                  (c["short_records"] * c["short_record_samples"]))
    short_ratio = short_cost / batch_1
    stream_per_core = c["streaming_s_per_sample"] / batch_1
    stream_block_per_core = c["streaming_block_s_per_sample"] / batch_1
    # Block pushes of B samples (B samples of latency) over the batch, per core; the smallest B
    # within the 2x target (None if none is).
    stream_sweep = {int(b): t / batch_1
                    for b, t in c.get("streaming_block_sweep_s_per_sample", {}).items()}
    stream_within_2x_samples = min((b for b, r in stream_sweep.items() if r <= 2), default=None)
    csv_mb_s = c["csv_bytes"] / c["csv_s"] / 1e6
    # `gustload batch winds.npy` end to end (batch_files, one thread) over the engine alone.
    npy_ratio = c["npy_batch_1_thread_s"] / min(e1)
    parse_mb_s = c["csv_bytes"] / c["csv_parse_bound_s"] / 1e6
    # The bounds per core, per wind sample: the multiply-adds at the measured peak, and reading
    # the input (8 bytes a sample; read + written counted as STREAM does) at one thread's memcpy.
    fma_bound_s = c["job_fmas_per_sample"] / c["fma_peak_per_s"]
    memory_bound_s = c["memcpy_stats_1_thread_s"] / total
    # The old keys, defined as before (engine on all threads against one-thread SciPy with 12
    # filters; streaming against the batch engine's core-time with all threads).
    speedup_scipy_old = min(s12) / c["engine_stats_s"]
    speedup_plain_old = c["plain_stats_s"] / c["engine_stats_s"]
    bandwidth = c["memcpy_series_s"] / c["engine_series_s"]
    bandwidth_stats = c["memcpy_stats_s"] / c["engine_stats_s"]
    copy_gbps = c["memcpy_series_bytes"] / c["memcpy_series_s"] / 1e9
    cost_100 = c["engine_stats_100_stations_s"] / c["engine_stats_s"]
    stream_ratio_old = c["streaming_s_per_sample"] / c["batch_core_s_per_sample"]
    max_diff = max(s["max_abs_diff_series_g"], s["max_abs_diff_stats_g"])
    # Model 5 (order 7, delta form at h = 0.02 s) over model 4 (L = 20, order 3), per sample, one
    # thread each, the statistics job; the target is the order ratio.
    m4, m5 = c["model4_1_thread_reps_s"], c["model5_1_thread_reps_s"]
    model5_ratio = min(m5) / min(m4)
    order_ratio = c["model5_order"] / c["model4_order"]
    result = {
        "speedup_vs_best_scipy_per_core": best_per_core,
        "speedup_vs_best_scipy_per_core_at_medians": best_per_core_at_medians,
        "speedup_vs_scipy_12_filters_per_core": twelve_per_core,
        "speedup_vs_plain_per_core": plain_per_core,
        "fma_fraction": fma_fraction,
        "fma_per_s": fma_rate,
        "fma_peak_per_s": c["fma_peak_per_s"],
        "job_fmas_per_sample": c["job_fmas_per_sample"],
        "streaming_over_batch_per_core": stream_per_core,
        "streaming_block_over_batch_per_core": stream_block_per_core,
        "streaming_state_chain_ns": c["streaming_state_chain_s"] * 1e9,
        "streaming_block_over_batch_per_core_by_block_samples":
            {str(b): r for b, r in sorted(stream_sweep.items())},
        "streaming_smallest_block_within_2x_samples": stream_within_2x_samples,
        "short_record_cost_ratio": short_ratio,
        "csv_mb_per_s_per_core": csv_mb_s,
        "npy_end_to_end_over_engine": npy_ratio,
        "csv_parse_bound_mb_per_s": parse_mb_s,
        "fma_bound_ns_per_sample": fma_bound_s * 1e9,
        "memory_bound_ns_per_sample_per_core": memory_bound_s * 1e9,
        "batch_ns_per_sample_per_core": batch_1 * 1e9,
        "scaling_all_threads": min(e1) / c["engine_stats_s"],
        "spread_s": {
            "engine_1_thread": spread(e1),
            "engine_all_threads": spread(c["engine_stats_reps_s"]),
            "scipy_best": spread(sb),
            "scipy_12_filters": spread(s12),
            "engine_short_records_1_thread": spread(c["engine_short_records_1_thread_reps_s"]),
            "streaming_per_sample": spread(c["streaming_reps_s_per_sample"]),
            "streaming_block_per_sample": spread(c["streaming_block_reps_s_per_sample"]),
            "streaming_block_sweep_per_sample": {
                b: spread(t) for b, t in sorted(
                    c.get("streaming_block_sweep_reps_s_per_sample", {}).items(),
                    key=lambda item: int(item[0]))},
            "csv": spread(c["csv_reps_s"]),
            "npy_batch_1_thread": spread(c["npy_batch_1_thread_reps_s"]),
        },
        "cpu_time": {  # the same ratios by process CPU time (not inflated by time-slicing)
            "speedup_vs_best_scipy_per_core":
                s["scipy_best_cpu_s"] / c["engine_stats_1_thread_cpu_s"],
            "fma_fraction": c["job_fmas_per_sample"] * total /
                            c["engine_stats_1_thread_cpu_s"] / c["fma_peak_cpu_per_s"],
            "short_record_cost_ratio":
                c["engine_short_records_1_thread_cpu_s"] /
                (c["short_records"] * c["short_record_samples"]) /
                (c["engine_stats_1_thread_cpu_s"] / total),
            "npy_end_to_end_over_engine":
                c["npy_batch_1_thread_cpu_s"] / c["engine_stats_1_thread_cpu_s"],
        },
        "reps": c["reps"],
        "speedup_vs_scipy": speedup_scipy_old,
        "speedup_vs_plain": speedup_plain_old,
        "bandwidth_fraction": bandwidth,
        "bandwidth_fraction_statistics_job": bandwidth_stats,
        "speedup_vs_scipy_series_job":
            min(s["scipy_12_filters_series_reps_s"]) / c["engine_series_s"],
        "jobs": "per_core keys, fma_fraction, short_record_cost_ratio: job 1 (peak and rms), "
                "one thread each side, best of reps; speedup_vs_scipy, speedup_vs_plain, "
                "cost_100_over_3_stations, streaming_over_batch: job 1 with the engine on "
                "all threads (SciPy with 12 filters, one thread), as before; "
                "bandwidth_fraction: job 2 (every load sample written); "
                "csv_mb_per_s_per_core: read_wind_file on a t [s],wg [ft/s] file of "
                "17-digit values; npy_end_to_end_over_engine: batch_files over the same "
                "winds as a .npy file, one thread, over the engine alone",
        "cost_100_over_3_stations": cost_100,
        "streaming_over_batch": stream_ratio_old,
        "streaming_push_only_over_batch":
            c["streaming_push_only_s_per_sample"] / c["batch_core_s_per_sample"],
        "model5_over_model4_per_sample": model5_ratio,
        "model5_over_model4_per_sample_at_medians": med(m5) / med(m4),
        "model5_over_model4_order_ratio": order_ratio,
        "max_abs_diff_g": max_diff,
        "cpu": c["cpu"],
    }
    result.update(forecast_results(c, latency or {}))
    if json_path:
        with open(json_path, "w") as out:
            json.dump(result, out, indent=2)
            out.write("\n")
    if fmt == "json":
        print(json.dumps(result, indent=2))
        return

    def pct(times):
        b = min(times)
        return f"+{100 * (med(times) / b - 1):.0f}%/+{100 * (max(times) / b - 1):.0f}%"

    def row(name, seconds, ratio="", times=None):
        sp = pct(times) if times else ""
        print(f"  {name:<54} {seconds:>9.4f} {seconds / total * 1e9:>9.2f}  {sp:>11}  {ratio}")

    labels = ", ".join(m["label"] for m in c["models"])
    print(f"bench/compare: {R} wind records x {N} samples (h = {c['dt_s']} s), 4 models "
          f"({labels}), stations {c['stations_ft']} ft")
    print(f"CPU: {c['cpu']}; {s['versions']}; best of {c['reps']} repetitions, spread = median "
          f"and slowest over the best")
    print()
    print(f"  {'job 1, per core (one thread each side)':<54} {'time [s]':>9} {'ns/sample':>9}  "
          f"{'spread':>11}  ratio")
    row("gustload batch engine, 1 thread", min(e1), "1", e1)
    row("SciPy best: per record, 8 lfilter + dn linear in d", min(sb),
        f"engine is {best_per_core:.0f}x faster (at medians {best_per_core_at_medians:.0f}x)"
        f"   (target >= 30x)", sb)
    row("SciPy, 12 lfilter (one per model and station)", min(s12),
        f"engine is {twelve_per_core:.0f}x faster", s12)
    row("plain C++ loop, one filter per station (1 run)", c["plain_stats_s"],
        f"engine is {plain_per_core:.0f}x faster")
    row(f"records of {c['short_record_samples']} samples, same samples in all", short_cost * total,
        f"{short_ratio:.2f}x the per-sample cost   (target <= 1.5)",
        c["engine_short_records_1_thread_reps_s"])
    row(f"model 4 (L = 20, order {c['model4_order']}) alone, 1 thread", min(m4), "1", m4)
    row(f"model 5 (3-term Kussner, order {c['model5_order']}) alone, 1 thread", min(m5),
        f"{model5_ratio:.2f}x model 4 (at medians {med(m5) / med(m4):.2f}x); order ratio "
        f"{order_ratio:.2f}   (target <= order ratio)", m5)
    print(f"  {'multiply-adds: ' + str(c['job_fmas_per_sample']) + ' per wind sample':<54} "
          f"{fma_rate / 1e9:>9.1f} G/s of a measured {c['fma_peak_per_s'] / 1e9:.1f} G/s peak "
          f"({c['kernel']}): fma_fraction {fma_fraction:.2f}   (target >= 0.6)")
    print(f"  {'streaming, 1 stream, push + read 12 loads':<54} "
          f"{c['streaming_s_per_sample'] * 1e9:>9.2f} ns/sample: {stream_per_core:.2f}x the "
          f"batch per core   (target <= 2x)")
    print(f"  {'  floor of a single push: state store, load, multiply-add':<54} "
          f"{c['streaming_state_chain_s'] * 1e9:>9.2f} ns/sample: "
          f"{c['streaming_state_chain_s'] / batch_1:.2f}x (the state goes through memory)")
    print(f"  {'streaming, blocks of 64 samples, push + read':<54} "
          f"{c['streaming_block_s_per_sample'] * 1e9:>9.2f} ns/sample: "
          f"{stream_block_per_core:.2f}x")
    if stream_sweep:
        sweep = ", ".join(f"{b}: {r:.2f}x" for b, r in sorted(stream_sweep.items()))
        within = (f"smallest block within 2x: {stream_within_2x_samples} samples "
                  f"(a block spans {stream_within_2x_samples * c['dt_s']:g} s at h = {c['dt_s']} s)"
                  if stream_within_2x_samples else "no block size within 2x")
        print(f"  {'streaming, blocks of B samples, push + read':<54} {sweep}; {within}")
    print(f"  {'streaming, push only (loads not read)':<54} "
          f"{c['streaming_push_only_s_per_sample'] * 1e9:>9.2f} ns/sample")
    print(f"  {'wind CSV file, 17-digit values (read_wind_file)':<54} {csv_mb_s:>9.0f} MB/s "
          f"({c['csv_rows'] / c['csv_s'] / 1e6:.1f} M rows/s, {c['csv_bytes'] / 1e6:.0f} MB)   "
          f"(target >= 600 MB/s)")
    row("gustload batch FILE.npy end to end, 1 thread", c["npy_batch_1_thread_s"],
        f"{npy_ratio:.2f}x the engine alone   (target <= 2x)", c["npy_batch_1_thread_reps_s"])
    print(f"  {'limits per core':<54} FMA {fma_bound_s * 1e9:.2f} ns/sample, memory "
          f"{memory_bound_s * 1e9:.2f} ns/sample (one thread's memcpy), CSV parse "
          f"{parse_mb_s:.0f} MB/s (from_chars alone, file in memory)")
    cpu_fma = (c["job_fmas_per_sample"] * total / c["engine_stats_1_thread_cpu_s"] /
               c["fma_peak_cpu_per_s"])
    print(f"  {'CPU time, one core (not inflated by time-slicing)':<54} engine "
          f"{c['engine_stats_1_thread_cpu_s']:.4f} s, SciPy best {s['scipy_best_cpu_s']:.3f} s "
          f"({s['scipy_best_cpu_s'] / c['engine_stats_1_thread_cpu_s']:.0f}x), plain "
          f"{c['plain_stats_cpu_s']:.3f} s; fma_fraction {cpu_fma:.2f}; .npy end to end "
          f"{c['npy_batch_1_thread_cpu_s'] / c['engine_stats_1_thread_cpu_s']:.2f}x")
    print()
    print(f"  {f'job 1, all cores ({T} threads)':<54} {'time [s]':>9} {'ns/sample':>9}  "
          f"{'spread':>11}  ratio")
    row(f"gustload batch engine, {T} threads", c["engine_stats_s"],
        f"{min(e1) / c['engine_stats_s']:.2f}x one thread", c["engine_stats_reps_s"])
    row("SciPy, 12 lfilter, 1 thread (the old headline)", min(s12),
        f"engine is {speedup_scipy_old:.0f}x faster")
    row(f"gustload batch engine, 100 stations, {T} threads", c["engine_stats_100_stations_s"],
        f"{cost_100:.2f}x the 3-station cost   (target <= 3x)",
        c["engine_stats_100_stations_reps_s"])
    row(f"copy-bandwidth bound for the {c['memcpy_stats_bytes'] / 1e6:.0f} MB read + written",
        c["memcpy_stats_s"], f"engine at {100 * bandwidth_stats:.0f}% of it (compute-bound)")
    print()
    print(f"  {f'job 2: every load sample written (series), {T} threads':<54} {'time [s]':>9} "
          f"{'ns/sample':>9}  {'spread':>11}  ratio")
    row("gustload batch engine", c["engine_series_s"], "1", c["engine_series_reps_s"])
    row("SciPy: lfilter per model and station, 1 thread", min(s["scipy_12_filters_series_reps_s"]),
        f"engine is {min(s['scipy_12_filters_series_reps_s']) / c['engine_series_s']:.0f}x faster")
    row(f"copy-bandwidth bound for the {c['memcpy_series_bytes'] / 1e6:.0f} MB read + written",
        c["memcpy_series_s"], f"engine at {100 * bandwidth:.0f}% of it   (target >= 50%)")
    print(f"  (copy bandwidth: memcpy with {T} threads moves {copy_gbps:.1f} GB/s, read + written "
          f"counted, as STREAM does)")
    print()
    print(f"  largest |engine - SciPy|: {s['max_abs_diff_series_g']:.3g} g over every load sample, "
          f"{s['max_abs_diff_stats_g']:.3g} g over the peaks and rms values (SciPy's two "
          f"pipelines differ by {s['max_abs_diff_scipy_pipelines_g']:.3g} g)")
    f = result
    print()
    print(f"  forecasts from radar scans (gustload predict), 1 thread: {f['forecast_samples']} "
          f"samples a scan (60 s reach), 4 models")
    for key, name in (("forecast", "3 stations"), ("forecast_noise", "3 stations, with noise"),
                      ("forecast_cabin", "the cabin's worst zone")):
        sp = f[f"{key}_scan_spread_ms"]
        print(f"  {'  per scan, ' + name:<54} {sp['best']:>9.3f} ms (median {sp['median']:.3f}, "
              f"max {sp['max']:.3f}): {f[f'{key}_over_batch_per_sample']:.2f}x the batch "
              f"engine per sample   (target <= 1.5x)")
    for name, lat in (latency or {}).items():
        rate = f"{lat['rate_per_s']:g} scans/s" if lat["rate_per_s"] > 0 else "full speed"
        print(f"  {'  latency, line in -> forecast out, ' + rate:<54} p50 {lat['p50_ms']:.3f} ms, "
              f"p99 {lat['p99_ms']:.3f} ms, max {lat['max_ms']:.3f} ms over {lat['scans']} scans"
              f"   (target p99 < 5 ms)")


def main():
    if len(sys.argv) < 5:
        raise SystemExit(__doc__)
    directory, fmt, reps, emit = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
    fmt, _, json_path = fmt.partition(":")
    s = scipy_side(directory, reps, emit)
    c = json.load(open(f"{directory}/cpp.json"))
    json.dump(s, open(f"{directory}/scipy.json", "w"), indent=2)
    latency = {}
    for name in ("full", "rate"):
        path = f"{directory}/latency_{name}.json"
        if os.path.exists(path):
            latency[name] = json.load(open(path))
    report(c, s, fmt, json_path or None, latency)


if __name__ == "__main__":
    main()
