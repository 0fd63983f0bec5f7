#!/usr/bin/python3
"""The SciPy half of bench/compare, and its report.

usage: scipy_pipeline.py DIR FORMAT EMIT_COMMAND...

DIR holds what `engine_bench compare` wrote: winds.f64 (records x samples, float64), cpp.json
(sizes, model coefficients, the C++ timings) and engine_stats.f64. The SciPy pipeline does the
same job as the engine: for every record, model and station, scipy.signal.lfilter with
b(d) = b_cg + d b_per_ft over a, then peak and rms. The difference equation is the one of
simulation.hpp, y[k] = sum_j b_j u[k+1-j] - sum_i a_i y[k-i] from rest (y[-1] = b_0 u[0]) with the
last sample held, i.e. lfilter from zero state on w = (u[0], ..., u[N-1], u[N-1]), whose output
z[m] is y[m-1]: y = z[1:].

EMIT_COMMAND (engine_bench emit --dir DIR) streams the engine's series record by record; each is
compared with SciPy's, outside the timed sections, for the largest difference.
"""
import json
import subprocess
import sys
import time

import numpy as np
import scipy
from scipy.signal import lfilter


def scipy_pipeline(directory, emit_command):
    meta = json.load(open(f"{directory}/cpp.json"))
    R, N = meta["records"], meta["samples"]
    winds = np.fromfile(f"{directory}/winds.f64", dtype="<f8").reshape(R, N)
    stations = meta["stations_ft"]
    filters = []
    for m in meta["models"]:
        a = np.array(m["a"])
        bc, bp = np.array(m["b_cg"]), np.array(m["b_per_ft"])
        for d in stations:
            filters.append((bc + d * bp, a))
    F = len(filters)
    stats = np.empty((R, F, 3))
    engine_stats = np.fromfile(f"{directory}/engine_stats.f64", dtype="<f8").reshape(R, F, 3)
    emitter = subprocess.Popen(emit_command, stdout=subprocess.PIPE)
    t_series = 0.0   # producing every load series
    t_stats = 0.0    # ... and reducing them to peak and rms
    max_diff_series = 0.0
    cpu_stats = 0.0  # process CPU time of the statistics job (robust on a shared machine)
    ys = np.empty((F, N))
    for r in range(R):
        c0 = time.process_time()
        t0 = time.perf_counter()
        u = winds[r]
        w = np.empty(N + 1)
        w[:-1] = u
        w[-1] = u[-1]
        for i, (b, a) in enumerate(filters):
            ys[i] = lfilter(b, a, w)[1:]
        t1 = time.perf_counter()
        for i in range(F):
            y = ys[i]
            stats[r, i, 0] = y.max()
            stats[r, i, 1] = y.min()
            stats[r, i, 2] = np.sqrt(np.dot(y, y) / N)
        t2 = time.perf_counter()
        cpu_stats += time.process_time() - c0
        t_series += t1 - t0
        t_stats += t2 - t0
        raw = emitter.stdout.read(F * N * 8)
        if len(raw) != F * N * 8:
            raise SystemExit("scipy_pipeline: the engine's series ended early")
        engine = np.frombuffer(raw, dtype="<f8").reshape(F, N)
        max_diff_series = max(max_diff_series, float(np.max(np.abs(engine - ys))))
    emitter.stdout.close()
    if emitter.wait() != 0:
        raise SystemExit("scipy_pipeline: engine_bench emit failed")
    return {
        "scipy_stats_s": t_stats,
        "scipy_series_s": t_series,
        "scipy_stats_cpu_s": cpu_stats,
        "max_abs_diff_series_g": max_diff_series,
        "max_abs_diff_stats_g": float(np.max(np.abs(stats - engine_stats))),
        "versions": f"scipy {scipy.__version__}, numpy {np.__version__}",
    }


def report(c, s, fmt):
    T = c["threads"]
    speedup_scipy = s["scipy_stats_s"] / c["engine_stats_s"]
    speedup_plain = c["plain_stats_s"] / c["engine_stats_s"]
    # Bandwidth: the series job is the one that reads and writes (240 MB in, 2880 MB out at full
    # size); the statistics job writes almost nothing and trades traffic for arithmetic.
    bandwidth = c["memcpy_series_s"] / c["engine_series_s"]
    bandwidth_stats = c["memcpy_stats_s"] / c["engine_stats_s"]
    copy_gbps = c["memcpy_series_bytes"] / c["memcpy_series_s"] / 1e9
    cost_100 = c["engine_stats_100_stations_s"] / c["engine_stats_s"]
    stream_ratio = c["streaming_s_per_sample"] / c["batch_core_s_per_sample"]
    max_diff = max(s["max_abs_diff_series_g"], s["max_abs_diff_stats_g"])
    if fmt == "json":
        print(json.dumps({
            "speedup_vs_scipy": speedup_scipy,
            "speedup_vs_plain": speedup_plain,
            "bandwidth_fraction": bandwidth,
            "bandwidth_fraction_statistics_job": bandwidth_stats,
            "speedup_vs_scipy_series_job": s["scipy_series_s"] / c["engine_series_s"],
            "jobs": "speedups, 100/3 stations and streaming: job 1 (peak and rms); "
                    "bandwidth_fraction: job 2 (every load sample written)",
            "cost_100_over_3_stations": cost_100,
            "streaming_over_batch": stream_ratio,
            "streaming_push_only_over_batch":
                c["streaming_push_only_s_per_sample"] / c["batch_core_s_per_sample"],
            "max_abs_diff_g": max_diff,
            "cpu": c["cpu"],
        }, indent=2))
        return
    R, N = c["records"], c["samples"]
    total = R * N
    mb = lambda b: f"{b / 1e6:.0f} MB"

    def row(name, seconds, ratio=""):
        print(f"  {name:<56} {seconds:>10.4f} {total / seconds:>11.3g}  {ratio}")

    labels = ", ".join(m["label"] for m in c["models"])
    print(f"bench/compare: {R} wind records x {N} samples (h = {c['dt_s']} s), 4 models "
          f"({labels}), stations {c['stations_ft']} ft")
    print(f"CPU: {c['cpu']}; {s['versions']}")
    print()
    print(f"  {'job 1: peak and rms per record, model and station':<56} {'time [s]':>10} "
          f"{'samples/s':>11}  ratio")
    row(f"gustload batch engine, {T} threads", c["engine_stats_s"], "1")
    row("gustload batch engine, 1 thread", c["engine_stats_1_thread_s"],
        f"{c['engine_stats_1_thread_s'] / c['engine_stats_s']:.2f}x the time")
    row("SciPy: lfilter per model and station + max/min/rms", s["scipy_stats_s"],
        f"engine is {speedup_scipy:.0f}x faster   (target >= 40x)")
    row("plain C++ loop, one filter per station, 1 thread", c["plain_stats_s"],
        f"engine is {speedup_plain:.1f}x faster")
    row(f"copy-bandwidth bound for the {mb(c['memcpy_stats_bytes'])} read + written",
        c["memcpy_stats_s"], f"engine at {100 * bandwidth_stats:.0f}% of it (compute-bound)")
    row("gustload batch engine, 100 stations", c["engine_stats_100_stations_s"],
        f"{cost_100:.2f}x the 3-station cost   (target <= 3x)")
    print(f"  {'streaming engine, 1 stream, push + read 12 loads':<56} "
          f"{c['streaming_s_per_sample'] * 1e9:>8.2f} ns/sample; batch "
          f"{c['batch_core_s_per_sample'] * 1e9:.2f} core-ns/sample: "
          f"{stream_ratio:.2f}x   (target <= 2x)")
    print(f"  {'streaming engine, push only (loads not read)':<56} "
          f"{c['streaming_push_only_s_per_sample'] * 1e9:>8.2f} ns/sample: "
          f"{c['streaming_push_only_s_per_sample'] / c['batch_core_s_per_sample']:.2f}x")
    e1 = c["engine_stats_1_thread_cpu_s"]
    print(f"  {'CPU time, one core each (not inflated by other load)':<56} engine {e1:.4f} s, "
          f"SciPy {s['scipy_stats_cpu_s']:.3f} s ({s['scipy_stats_cpu_s'] / e1:.0f}x), "
          f"plain {c['plain_stats_cpu_s']:.3f} s ({c['plain_stats_cpu_s'] / e1:.1f}x)")
    print()
    print(f"  {'job 2: every load sample written (series)':<56} {'time [s]':>10} {'samples/s':>11}  ratio")
    row(f"gustload batch engine, {T} threads", c["engine_series_s"], "1")
    row("SciPy: lfilter per model and station", s["scipy_series_s"],
        f"engine is {s['scipy_series_s'] / c['engine_series_s']:.0f}x faster")
    row(f"copy-bandwidth bound for the {mb(c['memcpy_series_bytes'])} read + written",
        c["memcpy_series_s"], f"engine at {100 * bandwidth:.0f}% of it   (target >= 50%)")
    print(f"  (copy bandwidth: memcpy with {T} threads moves {copy_gbps:.1f} GB/s, read + written "
          f"counted, as STREAM does)")
    print()
    print(f"  largest |engine - SciPy|: {s['max_abs_diff_series_g']:.3g} g over every load sample, "
          f"{s['max_abs_diff_stats_g']:.3g} g over the peaks and rms values")


def main():
    if len(sys.argv) < 4:
        raise SystemExit(__doc__)
    directory, fmt, emit = sys.argv[1], sys.argv[2], sys.argv[3:]
    s = scipy_pipeline(directory, emit)
    c = json.load(open(f"{directory}/cpp.json"))
    json.dump(s, open(f"{directory}/scipy.json", "w"), indent=2)
    report(c, s, fmt)


if __name__ == "__main__":
    main()
