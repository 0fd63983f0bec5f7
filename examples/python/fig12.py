#!/usr/bin/python3
"""The paper's Fig. 12 step study from Python (Buck & Newman 2006).

B757-200 at condition R191-06, a step gust w_g = +9.84 ft/s (positive down) from t = 0.06 s,
sampled at h = 0.02 s; models 1, 2, 3 and model 4 with L = 200 and 20 1/s, at the centre (c.g.),
forward (+65.21 ft) and aft (-52.89 ft) stations. Prints each model's first response at the
centre station next to the value the paper reads off its figure, and the extremes per station.

Run from the repository after building (docs/python.md):
    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig12.py
"""

import numpy as np

import gustload

H_S = 0.02
SPECS = [gustload.ModelSpec(1), gustload.ModelSpec(2), gustload.ModelSpec(3),
         gustload.ModelSpec(4, 200.0), gustload.ModelSpec(4, 20.0)]
PAPER = ["+0.23 g at 0.06 s", "+0.23 g at 0.06 s", "-0.35 g at 0.04 s", "-0.10 g at 0.06 s",
         "+0.12 g at 0.06 s"]  # the paper's text on Fig. 12 (centre station)

aircraft = gustload.boeing_757_200()
point = gustload.resolve(aircraft, "R191-06")
stations = {name: aircraft.station_ft(name) for name in ("cg", "fwd", "aft")}
wind = gustload.make_wind("step:9.84@0.06", dt_s=H_S, duration_s=5.0)
models = [gustload.discretize(point, spec, H_S) for spec in SPECS]
loads = gustload.simulate(models, wind, list(stations.values()))  # [model, station, sample], g

K = gustload.model_coefficients(point, SPECS[0]).K_g_s_per_ft
print(f"Fig. 12 step study: {point.aircraft_name} {point.condition_name}, "
      f"w_g = +9.84 ft/s (down) from t = 0.06 s, h = {H_S:g} s, {len(wind)} samples")
print(f"  density {point.density_slugft3:.4e} slug/ft^3, u0 = {point.true_airspeed_ftps:g} ft/s, "
      f"K = {K:.5f} g s/ft (K w_g = {K * 9.84:+.4f} g)\n")
print(f"  {'model':<22} {'first response (centre)':<26} {'paper':<19} "
      + " ".join(f"{name + ' max/min [g]':>22}" for name in stations))
t_s = wind.t_s
for m, spec in enumerate(SPECS):
    centre = loads[m, 0]
    k = int(np.flatnonzero(centre)[0])  # first sample that responds
    extremes = " ".join(f"{loads[m, s].max():>+10.4f} /{loads[m, s].min():>+10.4f}"
                        for s in range(len(stations)))
    print(f"  {spec.label:<22} {centre[k]:+.4f} g at {t_s[k]:.2f} s{'':<7} {PAPER[m]:<19} {extremes}")
