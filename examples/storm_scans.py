#!/usr/bin/env python3
"""A synthetic storm crossing as radar scans (JSON lines) for `gustload predict`.

Reads a unit-intensity turbulence wind, CSV "t [s],wg [ft/s]" as `gustload wind` writes it (e.g.
`gustload wind vonkarman:sigma=1,L=2500 --duration 140 --condition R240-09`), and shapes it into a
patch of rising intensity: sigma_w(t) = 0 before T0, rising linearly to SIGMA at T1, SIGMA to T2,
then 0 (the storm's core is crossed at T1..T2). Every PERIOD seconds it writes the scan a perfect
radar would see: the shaped wind of the next REACH seconds, at the ranges V (t_k - t) ahead of the
c.g. (frozen turbulence at the true airspeed V), one JSON object per line, flushed per line; with
--noise S a white N(0, S^2) per bin; with --rate R lines are written at R per second of wall
time (a live feed), else at once. Standard library only. SYNTHETIC: not measured data.
"""

import argparse
import json
import random
import sys
import time


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("wind_csv", help="unit-intensity wind: t [s], wg [ft/s] (gustload wind)")
    p.add_argument("--airspeed", type=float, default=705.26, help="V, ft/s (R240-09's)")
    p.add_argument("--sigma", type=float, default=12.0, help="peak sigma_w of the patch, ft/s")
    p.add_argument("--t0", type=float, default=30.0, help="the patch begins, s")
    p.add_argument("--t1", type=float, default=80.0, help="full intensity from, s")
    p.add_argument("--t2", type=float, default=100.0, help="full intensity to, s")
    p.add_argument("--period", type=float, default=1.0, help="time between scans, s")
    p.add_argument("--reach", type=float, default=20.0, help="reach of a scan, s of flight")
    p.add_argument("--noise", type=float, default=0.0, help="radar noise per bin, ft/s")
    p.add_argument("--rate", type=float, default=0.0, help="scans per second of wall time")
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()

    t, w = [], []
    with open(a.wind_csv) as f:
        for line in f:
            if line.startswith("#") or line.startswith("t ") or not line.strip():
                continue
            ts, ws = line.split(",")
            t.append(float(ts))
            w.append(float(ws))
    h = t[1] - t[0]

    def gain(x: float) -> float:
        if x < a.t0 or x > a.t2:
            return 0.0
        return a.sigma * min(1.0, (x - a.t0) / (a.t1 - a.t0))

    shaped = [gain(x) * v for x, v in zip(t, w)]
    rng = random.Random(a.seed)
    step = max(1, round(a.period / h))
    bins = round(a.reach / h) + 1
    for k0 in range(0, len(t) - bins, step):
        scan = {"t_s": t[k0]}
        if k0 == 0:  # the grid repeats: given once
            scan["range_ft"] = [a.airspeed * j * h for j in range(bins)]
        scan["wg_ftps"] = [shaped[k0 + j] + (rng.gauss(0, a.noise) if a.noise else 0.0)
                           for j in range(bins)]
        sys.stdout.write(json.dumps(scan) + "\n")
        sys.stdout.flush()
        if a.rate > 0:
            time.sleep(1.0 / a.rate)


if __name__ == "__main__":
    main()
