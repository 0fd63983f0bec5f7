"""Python and the CLI give the same numbers for the same request (ctest labels python and cli).

Each test runs `gustload --format json ...` and the Python call the command is made of, and
compares every number the command prints. JSON carries doubles in round-trip form, so they must be
equal (a NaN is printed as null)."""

import math
import os
import unittest

import numpy as np

import gustload
from support import SOURCE_DIR, cli_json, requires_cli

EXAMPLE = os.path.join(SOURCE_DIR, "examples", "synthetic")


def same(json_value, value):
    # Results from the library's JSON (result_json.hpp) carry None where the value is undefined.
    if json_value is None:
        return value is None or math.isnan(value)
    return json_value == value


@requires_cli
class CliAgreement(unittest.TestCase):
    def test_conditions_table(self):
        printed = cli_json("conditions")["conditions"]
        rows = gustload.condition_summary()
        flat = gustload.conditions()
        self.assertEqual([c["name"] for c in printed], [r.condition.name for r in rows])
        for c, r, f in zip(printed, rows, flat):
            self.assertEqual(c["density_slugft3"], r.point.density_slugft3)
            self.assertEqual(c["mass_slug"], r.point.mass_slug)
            self.assertEqual(c["pitch_inertia_slugft2"], r.point.pitch_inertia_slugft2)
            self.assertEqual(c["radius_of_gyration_ft"], r.point.radius_of_gyration_ft)
            self.assertEqual(c["K_g_s_per_ft"], r.K_g_s_per_ft)
            self.assertEqual(c["mu"], r.mu)
            self.assertTrue(same(c["short_period_natural_frequency_rad_per_s"],
                                 r.short_period.natural_frequency_rad_per_s))
            self.assertTrue(same(c["short_period_damping_ratio"], r.short_period.damping_ratio))
            # gustload.conditions() uses the CLI's names, with the derivatives flattened.
            for key, value in c.items():
                if key == "derivatives_per_rad":
                    for name, d in value.items():
                        self.assertEqual(f[name + "_per_rad"], d, name)
                elif key.startswith("short_period_") and value is None:
                    self.assertTrue(math.isnan(f[key]), key)
                else:
                    self.assertEqual(f[key], value, key)

    def test_model_summary(self):
        printed = cli_json("model", "--condition", "R191-06", "--model", "4", "--lag", "20",
                           "--station", "fwd", "--dt", "0.02")
        point = gustload.resolve(gustload.boeing_757_200(), "R191-06")
        s = gustload.describe_model(point, gustload.ModelSpec(4, 20.0), 65.21, 0.02)
        self.assertEqual(printed["continuous"]["K_g_s_per_ft"], s.coefficients.K_g_s_per_ft)
        self.assertEqual(printed["continuous"]["eta_units"], list(s.eta_units))
        self.assertEqual(printed["transfer_function"]["numerator_ascending_g_per_ftps"],
                         list(s.transfer_function.numerator))
        self.assertEqual(printed["discrete"]["gamma"], list(s.gamma))
        self.assertEqual(printed["discrete"]["beta_g_per_ftps"], list(s.beta_g_per_ftps))
        self.assertEqual(printed["discrete"]["poles"],
                         [[z.real, z.imag] for z in s.discrete_poles])
        self.assertEqual(printed["discrete"]["anticipation_samples"], s.anticipation_samples)

    def test_simulate(self):
        printed = cli_json("simulate", "--condition", "R191-06", "--model", "1", "--model", "3",
                           "--station", "cg", "--station", "aft", "--wind", "1-cos:30,350@1",
                           "--dt", "0.01", "--duration", "4")
        r = gustload.run_study(gustload.boeing_757_200(), condition="R191-06",
                               models=[gustload.ModelSpec(1), gustload.ModelSpec(3)],
                               stations=["cg", "aft"], wind="1-cos:30,350@1", dt_s=0.01,
                               duration_s=4.0)
        self.assertEqual(printed["t_s"], list(r["t_s"]))
        self.assertEqual(printed["wg_ftps"], list(r["wg_ftps"]))
        loads = r["loads_g"].reshape(-1, len(r["t_s"]))  # spec-major, then station
        self.assertEqual(len(printed["series"]), len(loads))
        for series, dn in zip(printed["series"], loads):
            self.assertEqual(series["dn_g"], list(dn))

    def test_validate(self):
        wind = os.path.join(EXAMPLE, "wind.csv")
        flight = os.path.join(EXAMPLE, "flight.csv")
        printed = cli_json("validate", "--condition", "R240-09", "--wind", "file:" + wind,
                           "--flight", flight, "--channel", "fwd=nz_fwd", "--channel", "cg=nz_cg",
                           "--channel", "aft=nz_aft", "--window", "20:30", "--window", "40:50",
                           "--model", "1", "--model", "3", "--model", "4", "--lag", "20")
        study = gustload.ValidationStudy(flight_path=flight, wind="file:" + wind,
                                         condition="R240-09",
                                         channels=["fwd=nz_fwd", "cg=nz_cg", "aft=nz_aft"],
                                         windows=["20:30", "40:50"])
        problem = study.build(gustload.boeing_757_200())
        self.assertEqual(printed["dt_s"], problem.wind.dt_s)
        self.assertEqual(printed["synthetic_data"], problem.synthetic_data)
        rows = gustload.validate(problem, [gustload.ModelSpec(1), gustload.ModelSpec(3),
                                           gustload.ModelSpec(4, 20.0)])
        self.assertEqual(len(printed["rows"]), len(rows))
        for p, r in zip(printed["rows"], rows):
            self.assertEqual((p["model"], p["station"], p["column"], tuple(p["window_s"])),
                             (r["model"], r["station"], r["column"], tuple(r["window_s"])))
            for key in ("rms_g", "sigma_g", "peak_g", "corr", "bias_g", "samples"):
                self.assertTrue(same(p[key], r[key]), key)

    def test_batch(self):
        printed = cli_json("batch", "--condition", "R191-06", "--model", "1", "--model", "4",
                           "--lag", "20", "--station", "cg", "--station", "fwd", "--synthetic",
                           "3", "--wind", "dryden:5,1750", "--duration", "15", "--seed", "4",
                           "--no-progress")
        r = gustload.batch_files(gustload.boeing_757_200(), condition="R191-06",
                                 models=[gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)],
                                 stations=["cg", "fwd"], synthetic=3, synthetic_wind="dryden:5,1750",
                                 duration_s=15.0, seed=4)
        self.assertEqual(len(printed["records"]), 3)
        for i, record in enumerate(printed["records"]):
            self.assertEqual(record["seed"], r["records"][i]["seed"])
            self.assertEqual(record["samples"], r["records"][i]["samples"])
            loads = record["loads"]  # model-major, then station
            for j, load in enumerate(loads):
                m, s = divmod(j, 2)
                for key in ("max_g", "min_g", "rms_g", "peak_abs_g", "t_max_s", "t_min_s"):
                    self.assertEqual(load[key], r[key][i, m, s], key)
        self.assertTrue(np.all(r["samples"] == 751))  # 15 s at 0.02 s, both ends


if __name__ == "__main__":
    unittest.main()
