"""hazard_map (hazard_map.hpp): the factor against scipy, the grid arrays, the same numbers as
`gustload hazard-map --format json`, and the errors."""

import math
import os
import unittest

import numpy as np
from scipy import integrate

import gustload
from support import SOURCE_DIR, TempDir, cli_json, requires_cli

SCAN = os.path.join(SOURCE_DIR, "examples", "radar", "storm_scan.nc")
SPECS = [gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)]
STATIONS = ["fwd", "cg", "aft"]
A_VK = math.gamma(1 / 3) / (math.sqrt(math.pi) * math.gamma(5 / 6))  # 1.33898


class HazardMap(unittest.TestCase):
    def setUp(self):
        self.aircraft = gustload.boeing_757_200()

    def test_factor_is_scipys_integral_and_the_map_is_it_times_sigma_w(self):
        r = gustload.hazard_map(self.aircraft, field=SCAN, models=SPECS, stations=STATIONS)
        self.assertIsInstance(r, gustload.HazardMapResult)
        point = gustload.resolve(self.aircraft, "")
        v, L = point.true_airspeed_ftps, 2500.0

        def phi(w):
            x = A_VK * L * w / v
            return (L / math.pi) * (1 + 8 / 3 * x * x) / (1 + x * x) ** (11 / 6) / v

        wc = 2 * math.pi * 25.0
        for zone, spec in zip(r.zones, [s for s in SPECS for _ in STATIONS]):
            h = gustload.model_transfer_function(point, spec).at(zone.station_ft)
            f = lambda w: abs(h(np.array([1j * w]))[0]) ** 2 * phi(w)  # noqa: E731
            m0 = sum(integrate.quad(f, a, b, limit=400, epsrel=1e-10)[0]
                     for a, b in [(0, 0.01), (0.01, 1), (1, 10), (10, 100), (100, wc)])
            self.assertLess(abs(zone.a_bar_g_per_ftps / math.sqrt(m0) - 1), 1e-6)
            # sigma_dn = A-bar sigma_w, cell by cell, NaN where the scan has no value.
            expected = zone.a_bar_g_per_ftps * r.sigma_w_ftps
            np.testing.assert_array_equal(zone.sigma_dn_g, expected)
        self.assertEqual(r.sigma_w_ftps.shape, (30, 33))  # range x azimuth, as the file
        self.assertEqual([a.role for a in r.axes], ["range", "azimuth"])
        self.assertEqual(int(np.isnan(r.sigma_w_ftps).sum()), r.missing_cells)
        self.assertEqual(r.missing_cells, 35)
        # m/s in the file: sigma_w in ft/s is the file's value / 0.3048.
        self.assertEqual(r.sigma_w_units, "m s-1")
        self.assertAlmostEqual(r.axes[0].to_library, 1 / 0.3048, places=12)

    def test_arrays_give_the_same_map_as_the_file(self):
        from_file = gustload.hazard_map(self.aircraft, field=SCAN, models=SPECS[:1])
        range_ft = from_file.axes[0].values * from_file.axes[0].to_library
        from_arrays = gustload.hazard_map(self.aircraft, range_ft=range_ft,
                                          azimuth_deg=from_file.axes[1].values,
                                          sigma_w_ftps=from_file.sigma_w_ftps, models=SPECS[:1])
        np.testing.assert_array_equal(from_arrays.worst_sigma_dn_g, from_file.worst_sigma_dn_g)

    def test_classes_and_missing_cells(self):
        r = gustload.hazard_map(self.aircraft, field=SCAN, models=SPECS,
                                thresholds="light=0.05,moderate=0.1")
        self.assertEqual(r.class_names, ["none", "light", "moderate"])
        self.assertEqual(int(r.class_counts.sum()) + r.missing_cells, r.cells)
        self.assertTrue(np.all(r.class_index[np.isnan(r.worst_sigma_dn_g)] == -1))
        worst = np.unravel_index(r.worst_cell, r.sigma_w_ftps.shape)
        self.assertEqual(r.sigma_w_ftps[worst], np.nanmax(r.sigma_w_ftps))

    def test_bad_requests_name_the_problem(self):
        with self.assertRaisesRegex(gustload.InputError, "not both"):
            gustload.hazard_map(self.aircraft, field=SCAN, range_ft=[1.0], models=SPECS)
        with self.assertRaisesRegex(gustload.InputError, r"\[range, azimuth\] = \[2, 1\]"):
            gustload.hazard_map(self.aircraft, range_ft=[1.0, 2.0], azimuth_deg=[0.0],
                                sigma_w_ftps=[1.0, 2.0], models=SPECS)
        tmp = TempDir()
        try:
            path = tmp.write("s.csv", "range [m], azimuth [deg], sigma_w\n1, 0, 1\n")
            with self.assertRaisesRegex(gustload.InputError, "column 3 ..sigma_w..: no unit"):
                gustload.hazard_map(self.aircraft, field=path, models=SPECS)
        finally:
            tmp.cleanup()


@requires_cli
class HazardMapCli(unittest.TestCase):
    def test_same_numbers_as_the_cli(self):
        printed = cli_json("hazard-map", "--field", SCAN, "--model", "1", "--model", "4", "--lag",
                           "20", "--station", "fwd", "--station", "aft", "--thresholds",
                           "light=0.05")
        r = gustload.hazard_map(gustload.boeing_757_200(), field=SCAN, models=SPECS,
                                stations=["fwd", "aft"], thresholds="light=0.05")
        self.assertEqual(len(printed["zones"]), len(r.zones))
        for p, z in zip(printed["zones"], r.zones):
            self.assertEqual(p["a_bar_g_per_ftps"], z.a_bar_g_per_ftps)
            self.assertEqual(p["station_ft"], z.station_ft)
            got = [None if math.isnan(x) else x for x in z.sigma_dn_g.ravel()]
            self.assertEqual(p["sigma_dn_g"], got)
        self.assertEqual(printed["missing_cells"], r.missing_cells)
        self.assertEqual([c["cells"] for c in printed["classes"]], list(r.class_counts))
        self.assertEqual(printed["worst_cell"]["cell"], r.worst_cell)
        self.assertEqual(printed["factors"]["scale_ft"], r.factors.scale_ft)

    def test_netcdf_reads_back_in_scipy_with_the_map_and_the_fill_values(self):
        from scipy.io import netcdf_file  # an independent NetCDF reader
        tmp = TempDir()
        try:
            path = os.path.join(os.path.dirname(tmp.write("x", "")), "map.nc")
            cli_json("hazard-map", "--field", SCAN, "--model", "1", "--station", "cg",
                     "--station", "aft", "--netcdf", path)
            r = gustload.hazard_map(gustload.boeing_757_200(), field=SCAN,
                                    models=[gustload.ModelSpec(1)], stations=["cg", "aft"])
            with netcdf_file(path, "r", mmap=False) as f:
                self.assertEqual(f.Conventions, b"CF-1.8")
                self.assertEqual(f.variables["sigma_dn"].dimensions, ("zone", "range", "azimuth"))
                self.assertEqual(f.variables["sigma_dn"].units, b"9.80665 m s-2")
                fill = f.variables["sigma_dn"]._FillValue
                dn = f.variables["sigma_dn"][:].copy()
                np.testing.assert_array_equal(f.variables["range"][:], r.axes[0].values)
        finally:
            tmp.cleanup()
        for z, zone in enumerate(r.zones):
            missing = np.isnan(zone.sigma_dn_g)
            self.assertEqual(int(missing.sum()), 35)
            np.testing.assert_array_equal(dn[z][missing], fill)
            np.testing.assert_array_equal(dn[z][~missing], zone.sigma_dn_g[~missing])


if __name__ == "__main__":
    unittest.main()
