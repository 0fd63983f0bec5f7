"""gustload.results: the typed results of gustload's functions (docs/python.md).

Each class is a frozen dataclass filled by the extension from the library's C++ result struct
(python/src/bind_*.cpp, through make_result), not from JSON text. Attributes carry their unit in
their name (t_s, dn_max_g, station_ft, lag_per_s); per-sample and per-item numbers are float64
NumPy arrays (indices int64). A number that is not defined (the rms of a window not yet full,
the correlation of a constant signal) is NaN; a value that is absent (model 1-3's lag, F_g not
given) is None.

Every result has to_dict(): the dict the function returned before these classes (for the
results of the CLI's JSON, that JSON's keys and layout, NaN written as None), and r["key"] reads
one entry of it, so code written against the dicts keeps working. New code uses the attributes.
The batch and study results also have to_xarray(): the same arrays as an xarray.Dataset with the
record, model, station and time axes labelled (xarray is needed only for that call).

Units: ft, ft/s, s, g; d positive forward; w_g and dn positive down (the paper's).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar, Dict, List, Optional, Tuple

import numpy as np

if TYPE_CHECKING:  # the extension's classes, for the annotations only
    import xarray

    from ._gustload import (DiscreteModel, FlightCondition, FlightPoint, ModelCoefficients,
                            ModelSpec, ValidationProblem, WindSeries)

Array = np.ndarray  # float64 unless stated (sample and count arrays are int64)


def _extra(default: Any = dataclasses.MISSING) -> Any:
    """A field that is not in to_dict() (a typed addition to the old dict)."""
    return field(default=default, metadata={"in_dict": False})


def _omit_none() -> Any:
    """A field in to_dict() only when it is not None (the old dict had no such key then)."""
    return field(default=None, metadata={"omit_none": True})


def _plain(value: Any) -> Any:
    if isinstance(value, Result):
        return value.to_dict()
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


class Result:
    """Base of the result classes: to_dict(), r[key], key in r, r.keys()."""

    # Results of the CLI's JSON: an undefined number (NaN) is None in to_dict, as that JSON's null.
    _none_for_nan: ClassVar[bool] = False
    # Keys of to_dict() computed by a method _dict_<key>() (where the old dict had another layout).
    _derived: ClassVar[Tuple[str, ...]] = ()

    def keys(self) -> List[str]:
        """The keys of to_dict(), in order."""
        names = []
        for f in dataclasses.fields(self):
            if not f.metadata.get("in_dict", True):
                continue
            if f.metadata.get("omit_none") and getattr(self, f.name) is None:
                continue
            names.append(f.name)
        return names + list(self._derived)

    def _value(self, key: str) -> Any:
        if key in self._derived:
            value = getattr(self, "_dict_" + key)()
        else:
            value = _plain(getattr(self, key))
        if self._none_for_nan and isinstance(value, float) and math.isnan(value):
            return None
        return value

    def to_dict(self) -> Dict[str, Any]:
        """The result as the dict gustload returned before the typed results (docs/python.md)."""
        return {key: self._value(key) for key in self.keys()}

    def __getitem__(self, key: str) -> Any:
        if key not in self.keys():
            raise KeyError(key)
        return self._value(key)

    def __contains__(self, key: object) -> bool:
        return key in self.keys()


def _model_label(spec: ModelSpec) -> str:
    return str(spec.label)


_Variables = Dict[str, Tuple[Tuple[str, ...], Array, str]]  # name: (dims, values, unit)


def _dataset(variables: _Variables, coords: Dict[str, Any],
             attrs: Dict[str, Any]) -> xarray.Dataset:
    """An xarray.Dataset of (dims, values, unit) variables."""
    import xarray as xr  # optional: only this method needs it
    data = {name: xr.Variable(dims, values, attrs={"units": unit})
            for name, (dims, values, unit) in variables.items()}
    return xr.Dataset(data, coords=coords, attrs=attrs)


# ---- study (run_study, StudyStream) -----------------------------------------------------------

@dataclass(frozen=True, eq=False)
class StudyResult(Result):
    """run_study: loads dn [g] of every model at every station, [model, station, sample]."""

    point: FlightPoint
    dt_s: float
    t_s: Array                        # the wind's own times t0 + k h, s
    wg_ftps: Array                    # w_g, ft/s, positive down
    wind_description: str
    models: List[ModelSpec]
    stations_ft: Array                # d, ft, positive forward
    station_names: List[str]          # "" for a bare distance
    coefficients: List[ModelCoefficients]
    discrete: List[DiscreteModel]
    forms: List[str]                  # 'direct' or 'delta' per model: the realization that ran
    loads_g: Array                    # [model, station, sample], g, positive down
    warnings: List[str]

    def to_xarray(self) -> xarray.Dataset:
        """loads_g (model x station x time) and wg_ftps (time) as an xarray.Dataset."""
        return _dataset(
            {"loads_g": (("model", "station", "time"), self.loads_g, "g"),
             "wg_ftps": (("time",), self.wg_ftps, "ft/s")},
            {"time": ("time", self.t_s, {"units": "s"}),
             "model": [_model_label(s) for s in self.models],
             "station": ("station", self.stations_ft, {"units": "ft"}),
             "station_name": ("station", self.station_names)},
            {"aircraft": self.point.aircraft_name, "condition": self.point.condition_name,
             "wind": self.wind_description, "dt_s": self.dt_s,
             "convention": "d positive forward; w_g and dn positive down"})


@dataclass(frozen=True, eq=False)
class StudyBlock(Result):
    """One block of a StudyStream: samples first_sample .. first_sample + len(t_s) - 1."""

    first_sample: int
    t_s: Array
    wg_ftps: Array
    loads_g: Array                    # [model, station, sample], g


# ---- batch (BatchEngine.statistics, batch_files) ----------------------------------------------

def _statistics_variables(r: Any) -> _Variables:
    """The statistics arrays [record, model, station] of a batch result, with their units."""
    dims = ("record", "model", "station")
    return {name: (dims, getattr(r, name), unit)
            for name, unit in (("max_g", "g"), ("min_g", "g"), ("rms_g", "g"),
                               ("peak_abs_g", "g"), ("max_sample", "1"), ("min_sample", "1"),
                               ("samples", "1"))}


@dataclass(frozen=True, eq=False)
class BatchStatistics(Result):
    """BatchEngine.statistics: arrays [record, model, station]."""

    max_g: Array
    min_g: Array
    max_sample: Array                 # int64: k of max_g (t = k h), first on ties
    min_sample: Array                 # int64
    rms_g: Array                      # about zero
    peak_abs_g: Array
    samples: Array                    # int64
    models: List[ModelSpec] = _extra()  # the engine's, for the labels
    stations_ft: Array = _extra()

    def to_xarray(self) -> xarray.Dataset:
        """The arrays as an xarray.Dataset over record x model x station."""
        return _dataset(_statistics_variables(self),
                        {"record": np.arange(self.max_g.shape[0]),
                         "model": [_model_label(s) for s in self.models],
                         "station": ("station", self.stations_ft, {"units": "ft"})},
                        {"convention": "d positive forward; dn positive down; max_sample and "
                                       "min_sample are sample indices k (t = k h)"})


@dataclass(frozen=True, eq=False)
class BatchRecord(Result):
    """One record of a batch_files run."""

    source: str                       # the file, "PATH[r]" for a row of an array, or the spec
    seed: Optional[int]               # synthetic records
    samples: int
    t0_s: float                       # time of sample 0


@dataclass(frozen=True, eq=False)
class BatchSummary(Result):
    """batch_files(percentiles=...): across records, for each model and station, arrays
    [model, station, column] of the percentiles (Hyndman & Fan type 7, numpy.percentile's
    default) then the extreme ('max'). peak_abs_g and rms_g read upward; min_g downward: its
    column pP is numpy.percentile(min_g, 100 - P), its 'max' the most negative minimum."""

    percentiles: Array
    columns: List[str]                # 'p50', ..., 'max'
    peak_abs_g: Array
    min_g: Array
    rms_g: Array
    records: Array                    # [model, station], int64


@dataclass(frozen=True, eq=False)
class BatchFilesResult(Result):
    """batch_files: arrays [record, model, station]; times in each record's own time."""

    max_g: Array
    min_g: Array
    max_sample: Array
    min_sample: Array
    rms_g: Array
    peak_abs_g: Array
    samples: Array
    t_max_s: Array                    # t0 + k h of max_g, in the record's own time
    t_min_s: Array
    point: FlightPoint
    models: List[ModelSpec]
    stations_ft: Array
    station_names: List[str]
    dt_s: float
    records: List[BatchRecord]
    warnings: List[str]
    threads: int
    summary: Optional[BatchSummary] = _extra(None)  # with percentiles=...

    def to_xarray(self) -> xarray.Dataset:
        """The arrays as an xarray.Dataset over record x model x station (records labelled by
        their source)."""
        variables = _statistics_variables(self)
        variables["t_max_s"] = (("record", "model", "station"), self.t_max_s, "s")
        variables["t_min_s"] = (("record", "model", "station"), self.t_min_s, "s")
        return _dataset(variables,
                        {"record": [r.source for r in self.records],
                         "t0_s": ("record", np.array([r.t0_s for r in self.records]),
                                  {"units": "s"}),
                         "model": [_model_label(s) for s in self.models],
                         "station": ("station", self.stations_ft, {"units": "ft"}),
                         "station_name": ("station", self.station_names)},
                        {"aircraft": self.point.aircraft_name,
                         "condition": self.point.condition_name, "dt_s": self.dt_s,
                         "convention": "d positive forward; dn positive down; times in each "
                                       "record's own time"})


# ---- rows shared by the certification and turbulence results ----------------------------------

@dataclass(frozen=True, eq=False)
class TunedGustRow(Result):
    """tuned_gust: the critical gust of one model at one station (CS-25.341(a))."""

    _none_for_nan = True
    model: int                        # 1-5
    lag_per_s: Optional[float]        # L for model 4, None otherwise
    station_ft: float
    station: str
    critical_h_ft: float              # the gradient H of the largest peak |dn|
    u_ds_tas_ftps: float              # design gust velocity at that H, true airspeed
    peak_abs_g: float
    dn_max_g: float
    dn_min_g: float
    t_peak_s: float
    n_max_g: float                    # 1 + peak
    n_min_g: float                    # 1 - peak
    pratt_walker_dn_g: float          # K_g rho V a U_ds / (2 W/S) for the same U_ds
    spec: ModelSpec = _extra()
    kussner_terms: Optional[int] = _omit_none()  # model 5: 3 or 2
    dof: Optional[str] = _omit_none()  # 'plunge' (pitch frozen); absent: pitch-plunge


@dataclass(frozen=True, eq=False)
class TunedGustCurve(Result):
    """tuned_gust: peak |dn| over the scanned gradients of one model at one station."""

    _none_for_nan = True
    model: int
    lag_per_s: Optional[float]
    station_ft: float
    h_ft: Array
    peak_abs_g: Array
    spec: ModelSpec = _extra()
    kussner_terms: Optional[int] = _omit_none()  # model 5: 3 or 2
    dof: Optional[str] = _omit_none()  # 'plunge' (pitch frozen); absent: pitch-plunge


@dataclass(frozen=True, eq=False)
class PrattWalkerLoad(Result):
    """tuned_gust: the Pratt-Walker formula at its own gust, H = 12.5 cbar (NACA TR 1206)."""

    mu: float                         # mass ratio 2 (W/S) / (rho cbar a g), Eq. 10
    k_g: float                        # alleviation factor 0.88 mu / (5.3 + mu)
    h_ft: float                       # 12.5 cbar
    u_ds_tas_ftps: float              # the design gust velocity at that H, true airspeed
    dn_g: float                       # K_g rho V a U_ds / (2 W/S)


@dataclass(frozen=True, eq=False)
class TunedGustResult(Result):
    """tuned_gust: the CS-25.341(a) tuned 1-cosine gust (`gustload tuned-gust`)."""

    _none_for_nan = True
    aircraft: str
    condition: str
    altitude_ft: float
    true_airspeed_ftps: float
    speed: str                        # 'vc', 'vb' or 'vd'
    u_ref_eas_ftps: float
    fg: float
    fg_source: str
    sigma: float                      # density ratio rho / rho_0
    rows: List[TunedGustRow]
    curves: List[TunedGustCurve]
    pratt_walker: PrattWalkerLoad
    notes: List[str]


@dataclass(frozen=True, eq=False)
class TurbulenceLoadsRow(Result):
    """turbulence_loads: A-bar and the design load of one model at one station."""

    _none_for_nan = True
    model: int
    lag_per_s: Optional[float]
    station_ft: float
    station: str
    a_bar_g_per_ftps: float
    n0_hz: Optional[float]
    u_sigma_tas_ftps: Optional[float]
    design_dn_g: Optional[float]      # None without F_g
    a_bar_at_twice_cutoff_g_per_ftps: Optional[float]
    spec: ModelSpec = _extra()
    high_frequency_power: int = _extra()  # how |H|^2 behaves as w -> inf (gust_loads.hpp)
    kussner_terms: Optional[int] = _omit_none()  # model 5: 3 or 2
    dof: Optional[str] = _omit_none()  # 'plunge' (pitch frozen); absent: pitch-plunge


@dataclass(frozen=True, eq=False)
class TurbulenceLoadsResult(Result):
    """turbulence_loads: CS-25.341(b) continuous turbulence (`gustload turbulence-loads`)."""

    _none_for_nan = True
    aircraft: str
    condition: str
    altitude_ft: float
    speed: str
    fg: Optional[float]
    fg_source: str
    scale_ft: float
    max_frequency_hz: Optional[float]  # None: integrated to infinity
    dt_s: Optional[float]
    u_sigma_ref_tas_ftps: Optional[float]
    rows: List[TurbulenceLoadsRow]
    notes: List[str]


# ---- hazard map -------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ScanAxis(Result):
    """hazard_map: one dimension of the scan grid, its coordinates as the file gives them."""

    role: str                         # 'range', 'azimuth', 'elevation' or 'time'
    name: str                         # the file's dimension or column name
    units: str                        # as written
    to_library: float                 # factor to ft (range), deg (angles) or s (time)
    values: Array                     # in `units`


@dataclass(frozen=True, eq=False)
class HazardMapZone(Result):
    """hazard_map: the map of one (model, station): sigma_dn = A-bar sigma_w, shaped as the grid."""

    _none_for_nan = True
    model: int
    lag_per_s: Optional[float]
    station_ft: float
    station: str
    a_bar_g_per_ftps: float
    sigma_dn_g: Array                 # grid-shaped, g, NaN: missing cell
    spec: ModelSpec = _extra()
    kussner_terms: Optional[int] = _omit_none()
    dof: Optional[str] = _omit_none()


@dataclass(frozen=True, eq=False)
class HazardMapResult(Result):
    """hazard_map: the rms cabin load per cell of a radar turbulence field
    (`gustload hazard-map`). Grid arrays are shaped as the axes (the last fastest)."""

    source: str
    variable: str
    sigma_w_units: str
    factors: TurbulenceLoadsResult    # the A-bar table, once per model and station
    axes: List[ScanAxis]
    zones: List[HazardMapZone]        # every row of factors; along a cabin each model's worst
    worst_row: int                    # index into factors.rows of the largest A-bar
    worst_a_bar_g_per_ftps: float
    cells: int
    missing_cells: int
    sigma_w_ftps: Array               # grid-shaped, ft/s TAS, NaN: missing
    worst_sigma_dn_g: Array           # grid-shaped, g, the worst zone's
    class_names: List[str]            # 'none', then the thresholds' (empty without)
    class_thresholds_g: Array
    class_counts: Array               # int64, present cells per class
    class_index: Array                # int8, grid-shaped, -1: missing (empty without thresholds)
    worst_cell: Optional[int]         # flat index of the largest sigma_w
# ---- exceedance (exceedance_files) ------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class ExceedanceRow(Result):
    """exceedance_files: the counts of one model at one station, or of one measured channel."""

    model: Optional[int]              # None for a measured channel
    lag_per_s: Optional[float]
    channel: Optional[str]            # the flight record's column; None for a model
    station_ft: float
    station: str
    counts: Any                       # a LevelCrossings (levels_g, up, down, ..., merge())
    sigma_g: Optional[float]          # Rice's sigma = A-bar sigma_w; None where not defined
    n0_hz: Optional[float]            # Rice's N0
    rice_up_per_hour: Optional[Array]  # 3600 N0 exp(-y^2 / (2 sigma^2)) per level
    sampled_up_per_hour: Optional[Array]  # the exact rate of the sampled Gaussian sequence
    design_dn_g: Optional[float]      # CS-25.341(b) A-bar U_sigma; None without F_g
    spec: Optional[ModelSpec] = _extra()
    kussner_terms: Optional[int] = _omit_none()  # model 5: 3 or 2
    dof: Optional[str] = _omit_none()  # 'plunge' (pitch frozen); absent: pitch-plunge


@dataclass(frozen=True, eq=False)
class ExceedanceResult(Result):
    """exceedance_files: level-crossing counts per model and station (`gustload exceedance`)."""

    point: FlightPoint
    dt_s: float
    records: int                      # wind records counted
    turbulence: Any                   # the records' TurbulenceSpec (Rice), or None
    flight: Optional[str]             # the measured record read
    rows: List[ExceedanceRow]         # models x stations (model-major), then measured channels
    warnings: List[str]
    notes: List[str]                  # why Rice's curve or the design value is None


# ---- cabin envelope ---------------------------------------------------------------------------

_ENVELOPE_COLUMNS = ("station_ft", "dn_max_g", "t_max_s", "dn_min_g", "t_min_s", "rms_g",
                     "breakpoint")


@dataclass(frozen=True, eq=False)
class CabinEnvelope(Result):
    """One model's exact load envelope along the cabin: one array element per listed station
    (the grid and every corner of the envelopes, sorted). dn_max and dn_min are exactly linear
    between listed stations, so numpy.interp(d, station_ft, dn_max_g) is the envelope."""

    _none_for_nan = True
    _derived = ("stations",)
    model: int
    lag_per_s: Optional[float]
    gravity: bool
    samples: int
    rms_quadratic_g2: Array           # c0, c1, c2: rms(d)^2 = c0 + c1 d + c2 d^2
    station_ft: Array = _extra()
    dn_max_g: Array = _extra()
    t_max_s: Array = _extra()
    dn_min_g: Array = _extra()
    t_min_s: Array = _extra()
    rms_g: Array = _extra()
    breakpoint: Array = _extra()      # bool: a corner of an envelope, not a grid station
    spec: ModelSpec = _extra()
    kussner_terms: Optional[int] = _omit_none()  # model 5: 3 or 2
    dof: Optional[str] = _omit_none()  # 'plunge' (pitch frozen); absent: pitch-plunge

    def _dict_stations(self) -> List[Dict[str, Any]]:
        columns = [getattr(self, name).tolist() for name in _ENVELOPE_COLUMNS]
        return [dict(zip(_ENVELOPE_COLUMNS, values)) for values in zip(*columns)]


@dataclass(frozen=True, eq=False)
class CabinEnvelopeResult(Result):
    """cabin_envelope of a study (`gustload cabin`): one CabinEnvelope per model."""

    _none_for_nan = True
    aircraft: str
    condition: str
    wind: str
    dt_s: float
    rows: List[CabinEnvelope]


# ---- hazard -----------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class HazardRow(Result):
    """Trailing-window hazard metrics of one load series (one model at one station)."""

    _none_for_nan = True
    model: int
    lag_per_s: Optional[float]
    station_ft: float
    station: str
    rms_max_g: float                  # NaN when the record is shorter than the window
    t_rms_max_s: float                # NaN then
    window_max_g: float               # max dn in the window of rms_max (NaN then)
    window_min_g: float
    peak_abs_g: float                 # over the record
    t_peak_s: float
    severity: Optional[str] = _omit_none()  # only with thresholds
    rolling_rms_g: Optional[Array] = _omit_none()  # hazard(t_s, dn_g) only: NaN until full
    spec: Optional[ModelSpec] = _extra(default=None)
    kussner_terms: Optional[int] = _omit_none()  # model 5: 3 or 2
    dof: Optional[str] = _omit_none()  # 'plunge' (pitch frozen); absent: pitch-plunge


@dataclass(frozen=True, eq=False)
class ForecastRow(Result):
    """One model at one station (or the cabin's worst zone) over a scan's forecast (Predictor)."""

    _none_for_nan = True
    model: int
    lag_per_s: Optional[float]
    station_ft: float
    station: str
    peak_abs_g: float
    t_peak_s: float
    lead_time_s: float                # t_peak_s - the scan's time
    dn_max_g: float
    dn_min_g: float
    rms_max_g: float                  # NaN while fewer loads than the window exist
    sigma_noise_g: float              # 0 without noise_ftps
    severity: Optional[str] = _omit_none()  # only with thresholds
    dn_g: Optional[Array] = _omit_none()    # keep_series only
    spec: Optional[ModelSpec] = _extra(default=None)
    kussner_terms: Optional[int] = _omit_none()
    dof: Optional[str] = _omit_none()


@dataclass(frozen=True, eq=False)
class ForecastAlert(Result):
    """The highest alert level a row's trailing rms reaches, first at t_s (lead_time_s ahead)."""

    model: int
    lag_per_s: Optional[float]
    station_ft: float
    station: str
    level: str
    threshold_g: float
    t_s: float
    lead_time_s: float
    spec: Optional[ModelSpec] = _extra(default=None)
    kussner_terms: Optional[int] = _omit_none()
    dof: Optional[str] = _omit_none()


@dataclass(frozen=True, eq=False)
class Forecast(Result):
    """Predictor.update: one scan's forecast (a JSON line of `gustload predict --format json`)."""

    t_s: float
    t_first_s: float
    horizon_s: float
    samples: int
    rows: List[ForecastRow]
    alerts: List[ForecastAlert]
    notes: List[str]


@dataclass(frozen=True, eq=False)
class HazardResult(Result):
    """hazard of a study (`gustload hazard`): one row per model and station, and their rolling
    rms as one array [row, sample] (NaN until the window is full)."""

    _none_for_nan = True
    _derived = ("rolling_rms_g",)
    aircraft: str
    condition: str
    dt_s: float
    window_s: float                   # n h, the window actually used
    window_samples: int
    rows: List[HazardRow]
    t_s: Array
    rolling_rms_g: Array = _extra()   # [row, sample], g (to_dict: a list of one array per row)

    def _dict_rolling_rms_g(self) -> List[Array]:
        return list(self.rolling_rms_g)


@dataclass(frozen=True, eq=False)
class CabinSpan(Result):
    """The stations of a cabin mode: from_ft to to_ft every step_ft."""

    from_ft: float
    to_ft: float
    step_ft: float


@dataclass(frozen=True, eq=False)
class CabinHazardResult(Result):
    """hazard along the cabin: rows along the grid per model and the worst station per model."""

    _none_for_nan = True
    aircraft: str
    condition: str
    dt_s: float
    window_s: float
    window_samples: int
    cabin: CabinSpan
    rows: List[HazardRow]
    worst: List[HazardRow]            # one per model


# ---- EDR --------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class EdrEstimate(Result):
    """An EDR estimate (`gustload edr`): one value per consecutive window, EDR in m^(2/3)/s."""

    _none_for_nan = True
    _derived = ("windows",)
    method: str                       # 'wind' or 'acceleration'
    window_s: float
    noise_floor: bool
    sampling: str                     # the sampling model fitted, e.g. 'anti-aliased'
    band_hz: Array                    # [low, high] of the fitted band
    median_edr_m23_per_s: float
    peak_edr_m23_per_s: float
    mean_edr_m23_per_s: float
    icao_category: str                # of the peak
    t_start_s: Array = _extra()       # per window: time of its first sample
    t_end_s: Array = _extra()         # time of its last sample
    edr_m23_per_s: Array = _extra()
    window_samples: int = _extra()
    ordinates: int = _extra()         # periodogram ordinates per window in the band

    def _dict_windows(self) -> List[Dict[str, float]]:
        return [{"t_start_s": a, "t_end_s": b, "edr_m23_per_s": e}
                for a, b, e in zip(self.t_start_s.tolist(), self.t_end_s.tolist(),
                                   self.edr_m23_per_s.tolist())]


# ---- PSD --------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class PsdEstimate(Result):
    """psd: a one-sided Welch PSD (docs/spectra.md), frequency in frequency_unit ('Hz' or
    'rad/s'), psd in units^2 per frequency_unit."""

    frequency: Array                  # bins 1 .. N/2 - 1
    psd: Array
    frequency_unit: str
    window: str                       # 'hann', 'hamming', 'blackman', 'rectangular'
    detrend: str                      # 'none', 'mean', 'linear'
    overlap_percent: float
    dt_s: float
    samples: int
    segment_samples: int              # N
    segment_s: float
    overlap_samples: int
    segments: int                     # K
    degrees_of_freedom: float         # of a bin: psd / S ~ chi^2_nu / nu
    bin_correlation: float            # c: the mean of B bins has about nu B / c dof
    enbw: float                       # equivalent noise bandwidth, in frequency_unit
    band_variance: float              # the psd's integral over the bins, units^2


# ---- validation -------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class ErrorMetrics(Result):
    """Metrics of e = predicted - measured (Table 4): population moments (1/N)."""

    rms_g: float
    sigma_g: float                    # sigma(dn_model - dn_flight)
    peak_g: float                     # max |e|
    corr: float                       # Pearson; NaN for a constant signal
    bias_g: float                     # mean e
    samples: int


@dataclass(frozen=True, eq=False)
class ValidationRow(Result):
    """One model x channel x window of a validation (`gustload validate`)."""

    _none_for_nan = True
    model: int
    lag_per_s: Optional[float]
    gravity: bool
    station: str
    station_ft: float
    column: str
    window_s: Array                   # [start, end], flight-record time
    samples: int
    rms_g: float
    sigma_g: float
    peak_g: float
    corr: float                       # NaN for a constant signal (None in to_dict)
    bias_g: float
    spec: ModelSpec = _extra()
    kussner_terms: Optional[int] = _omit_none()  # model 5: 3 or 2
    dof: Optional[str] = _omit_none()  # 'plunge' (pitch frozen); absent: pitch-plunge


@dataclass(frozen=True, eq=False)
class FlightTrace(Result):
    """compute_report_study: one flight channel on the study's grid."""

    station: int                      # index into stations_ft
    column: str
    dn_g: Array                       # NaN where the record has no sample


@dataclass(frozen=True, eq=False)
class ReportStudy(Result):
    """compute_report_study: what `gustload report` and `plot` draw."""

    condition: FlightCondition
    stations_ft: Array
    station_names: List[str]
    wind: WindSeries
    study: StudyResult                # t_s in flight-record time with flight data
    time_axis: str
    problem: Optional[ValidationProblem]
    flight: List[FlightTrace]
    validation: List[ValidationRow]
    warnings: List[str]


# ---- derive_wind ------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class DerivedWind(Result):
    """derive_wind: the vertical wind at the c.g. from recorder channels."""

    source: str
    directives: List[Tuple[str, str]]
    interpolated: List[str]           # channels put on the fastest channel's times
    fastest: str
    mean_airspeed_ftps: float
    full_form: bool
    labelled_synthetic: bool
    csv: str                          # the wind file `gustload derive-wind` writes
    t_s: Array                        # times at the c.g.
    wg_ftps: Array                    # positive down
    warnings: List[str] = _extra()
