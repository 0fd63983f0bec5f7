"""gustload.exceedance against a brute-force NumPy count of the definitions (exactly);
exceedance_files against `gustload exceedance --format json`; gustload.fleet.exceedance locally and
on a dask LocalCluster against one exceedance_files pass over every file (exactly)."""

import json
import math
import os
import pickle
import subprocess
import unittest

import numpy as np

import gustload
from gustload import fleet
from support import TempDir

CLI = os.environ.get("GUSTLOAD_CLI", "")
MODELS = [(1, None), (4, 20.0)]
STATIONS = ["cg", "aft"]
LEVELS = [0.0, 0.05, 0.1, 0.15, 0.2]


def brute_up(x, y):
    """Up-crossings of +y: pairs with x[k] < y <= x[k+1]."""
    return int(np.sum((x[:-1] < y) & (y <= x[1:])))


def brute_down(x, y):
    """Down-crossings of -y: pairs with x[k] > -y >= x[k+1]."""
    return int(np.sum((x[:-1] > -y) & (-y >= x[1:])))


def brute_peaks(x, b):
    """Peaks of the excursions beyond the dead band b (hysteresis about dn = 0)."""
    sign = np.where(x > b, 1, np.where(x < -b, -1, 0))
    pos, neg, state, extreme = [], [], 0, 0.0
    for v, s in zip(x, sign):
        if s != 0 and s != state:
            (pos if state > 0 else neg if state < 0 else []).append(extreme)
            state, extreme = s, v
        elif state > 0:
            extreme = max(extreme, v)
        elif state < 0:
            extreme = min(extreme, v)
    (pos if state > 0 else neg if state < 0 else []).append(extreme)
    return np.array(pos), np.array(neg)


def wind_files(tmp, count=5):
    files = []
    for i in range(count):
        w = gustload.make_wind("vonkarman:6,2500", dt_s=0.02, duration_s=30.0 + 7 * i,
                               true_airspeed_ftps=771.0, seed=30 + i)
        t = 0.02 * np.arange(len(w.wg_ftps))
        text = "t [s], wg [ft/s]\n" + "".join(f"{a!r}, {b!r}\n" for a, b in zip(t, w.wg_ftps))
        files.append(tmp.write(f"w{i}.csv", text))
    return files


class CountsTest(unittest.TestCase):
    def test_counts_equal_a_brute_force_numpy_count_exactly(self):
        rng = np.random.default_rng(5)
        for trial in range(10):
            # Half the samples on the 0.05 g grid, so that samples equal the levels exactly.
            x = np.where(rng.random(3000) < 0.5, rng.integers(-5, 6, 3000) * 0.05,
                         rng.uniform(-0.25, 0.25, 3000))
            for band in (0.0, 0.03):
                c = gustload.exceedance(x, 0.02, LEVELS, count_peaks=True, dead_band_g=band)
                self.assertEqual(list(c.up), [brute_up(x, y) for y in LEVELS])
                self.assertEqual(list(c.down), [brute_down(x, y) for y in LEVELS])
                pos, neg = brute_peaks(x, band)
                self.assertEqual(list(c.positive_peaks), [int(np.sum(pos >= y)) for y in LEVELS])
                self.assertEqual(list(c.negative_peaks), [int(np.sum(neg <= -y)) for y in LEVELS])
                self.assertEqual(c.duration_s, 2999 * 0.02)
                np.testing.assert_allclose(c.up_per_hour, c.up * 3600 / (2999 * 0.02), rtol=1e-15)

    def test_merge_and_pickle_keep_the_counts_exactly(self):
        rng = np.random.default_rng(6)
        records = [rng.normal(0, 0.1, 500 + 13 * i) for i in range(6)]
        one = gustload.LevelCrossings(LEVELS, 0.02, True, 0.02)
        for r in records:
            one.add_record(r)
        a = gustload.exceedance(records[0], 0.02, LEVELS, count_peaks=True, dead_band_g=0.02)
        b = gustload.LevelCrossings(LEVELS, 0.02, True, 0.02)
        for r in records[1:]:
            b.add_record(r)
        a.merge(pickle.loads(pickle.dumps(b)))
        for name in ("up", "down", "positive_peaks", "negative_peaks"):
            np.testing.assert_array_equal(getattr(a, name), getattr(one, name))
        self.assertEqual((a.records, a.intervals, a.max_g, a.min_g),
                         (one.records, one.intervals, one.max_g, one.min_g))
        # No crossing joins two records: the sum of each record's own counts.
        self.assertEqual(int(one.up[0]), sum(brute_up(r, 0.0) for r in records))

    def test_bad_input_raises_input_error(self):
        with self.assertRaisesRegex(gustload.InputError, "strictly ascending"):
            gustload.exceedance([0.0, 0.1], 0.02, [0.1, 0.05])
        with self.assertRaisesRegex(gustload.InputError, "sample 1"):
            gustload.exceedance([0.0, math.nan, 0.1], 0.02, [0.1])
        with self.assertRaises(gustload.InputError):
            gustload.LevelCrossings([0.1], 0.02).merge(gustload.LevelCrossings([0.1], 0.01))


@unittest.skipUnless(CLI, "GUSTLOAD_CLI is not set (ctest sets it)")
class FilesAndFleetTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = TempDir()
        cls.files = wind_files(cls.tmp)
        plane = gustload.boeing_757_200()
        cls.one_pass = gustload.exceedance_files(
            plane, condition="R191-06", models=[gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)],
            stations=STATIONS, inputs=cls.files, step_g=0.01, count_peaks=True)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_exceedance_files_is_the_cli_json(self):
        args = [CLI, "--format", "json", "exceedance", "--condition", "R191-06", "--model", "1",
                "--model", "4", "--lag", "20", "--step-g", "0.01", "--count", "peaks",
                "--no-progress"] + sum((["--station", s] for s in STATIONS), []) + self.files
        out = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
        self.assertEqual(len(out["rows"]), len(self.one_pass.rows))
        for row, got in zip(out["rows"], self.one_pass.rows):
            c = got.counts
            self.assertEqual((row["model"], row["station"]), (got.model, got.station))
            self.assertEqual(row["levels_g"], list(c.levels_g))
            self.assertEqual(row["up_crossings"], list(c.up))
            self.assertEqual(row["down_crossings"], list(c.down))
            self.assertEqual(row["positive_peaks"], list(c.positive_peaks))
            self.assertEqual(row["duration_s"], c.duration_s)
            self.assertIsNone(row["rice_up_per_hour"])  # files: sigma_w unknown
            self.assertIsNone(got.rice_up_per_hour)

    def assert_one_pass(self, frame, dataset):
        rows = [r for r in self.one_pass.rows]
        self.assertEqual(list(frame.columns), fleet.EXCEEDANCE_COLUMNS)
        self.assertEqual(len(frame), sum(len(r.counts.levels_g) for r in rows))
        at = 0
        for r in rows:
            c = r.counts
            part = frame.iloc[at:at + len(c.levels_g)]
            at += len(c.levels_g)
            self.assertEqual(list(part.up_crossings), list(c.up))
            self.assertEqual(list(part.down_crossings), list(c.down))
            self.assertEqual(list(part.positive_peaks), list(c.positive_peaks))
            self.assertEqual(set(part.duration_s), {c.duration_s})
            self.assertEqual(set(part.records), {len(self.files)})
        longest = max(len(r.counts.levels_g) for r in rows)
        self.assertEqual(dataset.up_crossings.shape, (2, 2, longest))
        c = rows[3].counts  # model 4 at aft: padded with its zero counts above its peak
        np.testing.assert_array_equal(dataset.up_crossings.values[1, 1, :len(c.up)], c.up)
        self.assertEqual(int(dataset.up_crossings.values[1, 1, len(c.up):].sum()), 0)

    def test_locally_the_fleet_is_one_pass(self):
        frame, dataset = fleet.exceedance(self.files, "R191-06", MODELS, stations=STATIONS,
                                          step_g=0.01, count_peaks=True)
        self.assert_one_pass(frame, dataset)

    def test_on_a_local_cluster_the_fleet_is_one_pass(self):
        from dask.distributed import Client, LocalCluster
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            frame, dataset = fleet.exceedance(self.files, "R191-06", MODELS, stations=STATIONS,
                                              step_g=0.01, count_peaks=True, client=client,
                                              chunk_size=2)
        self.assert_one_pass(frame, dataset)


if __name__ == "__main__":
    unittest.main()
