"""gustload.psd against scipy.signal.welch on the same data with the same settings (to round-off),
its rad/s conversion, and batch_files(percentiles=...) against numpy.percentile (exactly)."""

import math
import unittest

import numpy as np
import scipy.signal

import gustload

B757 = gustload.boeing_757_200()


class WelchAgainstScipy(unittest.TestCase):
    def test_every_window_overlap_and_detrending_equals_scipy_welch(self):
        rng = np.random.default_rng(5)
        # A coloured record with a trend: every detrending has something to remove.
        x = np.cumsum(rng.standard_normal(6000)) * 0.1 + rng.standard_normal(6000) + 0.002 * \
            np.arange(6000)
        h = 0.02
        windows = {"hann": "hann", "hamming": "hamming", "blackman": "blackman",
                   "rectangular": "boxcar"}
        detrends = {"none": False, "mean": "constant", "linear": "linear"}
        for window, scipy_window in windows.items():
            for detrend, scipy_detrend in detrends.items():
                for n, overlap in ((512, 50.0), (300, 25.0), (1000, 0.0), (257, 75.0)):
                    with self.subTest(window=window, detrend=detrend, n=n, overlap=overlap):
                        r = gustload.psd(x, h, window=window, segment_samples=n,
                                         overlap_percent=overlap, detrend=detrend)
                        f, p = scipy.signal.welch(x, fs=1 / h, window=scipy_window, nperseg=n,
                                                  noverlap=int(math.floor(overlap / 100 * n)),
                                                  detrend=scipy_detrend, scaling="density")
                        # Our bins are scipy's 1 .. N/2 - 1 (no DC, no Nyquist).
                        top = n // 2
                        self.assertEqual(len(r.frequency), top - 1)
                        np.testing.assert_allclose(r.frequency, f[1:top], rtol=1e-14, atol=0)
                        # Measured: 2.5e-14 at worst.
                        np.testing.assert_allclose(r.psd, p[1:top], rtol=1e-12, atol=0)
                        self.assertEqual(r.segment_samples, n)
                        self.assertEqual(r.window, window)
                        self.assertEqual(r.detrend, detrend)

    def test_rad_per_second_is_the_hz_estimate_converted(self):
        x = np.random.default_rng(2).standard_normal(4096)
        hz = gustload.psd(x, 0.01, segment_s=2.56)
        rad = gustload.psd(x, 0.01, segment_s=2.56, frequency_unit="rad/s")
        self.assertEqual(rad.frequency_unit, "rad/s")
        np.testing.assert_allclose(rad.frequency, 2 * np.pi * hz.frequency, rtol=1e-15)
        np.testing.assert_allclose(rad.psd, hz.psd / (2 * np.pi), rtol=1e-15)
        # The same variance either way: sum P df = sum P d omega.
        self.assertAlmostEqual(np.sum(rad.psd) * 2 * np.pi / 2.56, hz.band_variance, places=12)

    def test_bad_settings_name_the_option(self):
        x = np.zeros(100)
        with self.assertRaisesRegex(gustload.InputError, "segment_samples: a segment of 200"):
            gustload.psd(x, 0.1, segment_samples=200)
        with self.assertRaisesRegex(gustload.InputError, "overlap_percent: Welch overlap"):
            gustload.psd(x, 0.1, overlap_percent=100)
        with self.assertRaisesRegex(gustload.InputError, "window 'kaiser'"):
            gustload.psd(x, 0.1, window="kaiser")


class BatchSummaryAgainstNumpy(unittest.TestCase):
    def test_percentiles_equal_numpy_percentile_exactly(self):
        percentiles = [50, 90, 99, 12.5, 0, 100, 33.3]
        r = gustload.batch_files(B757, condition="R191-06",
                                 models=[gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)],
                                 stations=["cg", "fwd"], synthetic=23, duration_s=15.0,
                                 threads=1, percentiles=percentiles)
        s = r.summary
        self.assertIsInstance(s, gustload.BatchSummary)
        self.assertEqual(s.columns, [f"p{p:g}" for p in percentiles] + ["max"])
        for m in range(2):
            for st in range(2):
                self.assertEqual(s.records[m, st], 23)
                peak, low, rms = (r.peak_abs_g[:, m, st], r.min_g[:, m, st], r.rms_g[:, m, st])
                for c, p in enumerate(percentiles):
                    self.assertEqual(s.peak_abs_g[m, st, c], np.percentile(peak, p))
                    self.assertEqual(s.rms_g[m, st, c], np.percentile(rms, p))
                    # The minima read downward: pP is the (100 - P)th percentile.
                    self.assertEqual(s.min_g[m, st, c], np.percentile(low, 100 - p))
                self.assertEqual(s.peak_abs_g[m, st, -1], peak.max())
                self.assertEqual(s.min_g[m, st, -1], low.min())
                self.assertEqual(s.rms_g[m, st, -1], rms.max())
        plain = gustload.batch_files(B757, condition="R191-06", models=[gustload.ModelSpec(1)],
                                     synthetic=2, duration_s=5.0)
        self.assertIsNone(plain.summary)


if __name__ == "__main__":
    unittest.main()
