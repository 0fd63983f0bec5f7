#!/usr/bin/python3
"""SYNTHETIC radar turbulence field for `gustload hazard-map` (docs/turbulence.md, "Hazard maps
from radar turbulence fields"): writes storm_scan.nc beside this script.

One forward sweep of an airborne weather radar, as a turbulence product gives it: sigma_w(range,
azimuth), the rms vertical gust velocity of each cell in m/s, ranges 2-60 km every 2 km, azimuths
-80 to +80 deg (0 ahead, positive to the right) every 5 deg. Content (no measured data):
  * a background of light turbulence, 0.4 m/s;
  * a convective cell centred 34 km ahead, 12 deg right, 9 km across (Gaussian, 1/e radius
    4.5 km), peak 5.5 m/s, with a patchy texture: the Gaussian times 1 + 0.25 n, n a smoothed
    standard normal field (numpy seed 22) -- so it is not a perfect circle;
  * beyond 46 km and left of -55 deg the beam is blocked: those cells are missing (_FillValue).
NetCDF classic (CDF-1, written by scipy.io.netcdf_file), CF-style units on every variable.

Run from the repository: /usr/bin/python3 examples/radar/make_storm_scan.py
"""

import os

import numpy as np
from scipy import ndimage
from scipy.io import netcdf_file

FILL = -9999.0


def storm_field():
    range_m = np.arange(2000.0, 60001.0, 2000.0)
    azimuth_deg = np.arange(-80.0, 80.1, 5.0)
    r, a = np.meshgrid(range_m, azimuth_deg, indexing="ij")
    x = r * np.sin(np.radians(a))  # right of track, m
    y = r * np.cos(np.radians(a))  # ahead, m
    cx, cy = 34000 * np.sin(np.radians(12)), 34000 * np.cos(np.radians(12))
    core = np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / 4500.0 ** 2)
    rng = np.random.default_rng(22)
    texture = ndimage.gaussian_filter(rng.standard_normal(r.shape), 1.0)
    texture /= texture.std()
    sigma = 0.4 + 5.5 * core * (1 + 0.25 * texture)
    sigma = np.maximum(sigma, 0.05)
    blocked = (r > 46000) & (a < -55)
    sigma[blocked] = FILL
    return range_m, azimuth_deg, sigma


def main():
    range_m, azimuth_deg, sigma = storm_field()
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "storm_scan.nc")
    with netcdf_file(path, "w") as f:
        f.title = "SYNTHETIC airborne radar turbulence sweep (examples/radar/make_storm_scan.py)"
        f.Conventions = "CF-1.8"
        f.createDimension("range", len(range_m))
        f.createDimension("azimuth", len(azimuth_deg))
        r = f.createVariable("range", "d", ("range",))
        r[:] = range_m
        r.units = "m"
        r.long_name = "distance from the aircraft along the beam"
        az = f.createVariable("azimuth", "d", ("azimuth",))
        az[:] = azimuth_deg
        az.units = "degree"
        az.long_name = "azimuth from the aircraft's heading, positive to the right"
        s = f.createVariable("sigma_w", "d", ("range", "azimuth"))
        s._FillValue = FILL
        s[:] = sigma
        s.units = "m s-1"
        s.long_name = "rms vertical gust velocity (SYNTHETIC)"
    print(f"wrote {path}: {sigma.shape[0]} ranges x {sigma.shape[1]} azimuths, "
          f"{int((sigma == FILL).sum())} missing cells, peak {sigma.max():.3f} m/s")


if __name__ == "__main__":
    main()
