"""gustload.fleet: load statistics and exceedance counts of a fleet's wind records on a
dask.distributed cluster.

batch_statistics() runs the library's batch_files (what ``gustload batch`` runs) over many wind
files (CSV or NetCDF, docs/flight-data.md) and returns one pandas DataFrame row per file, model and
station, with the numbers of ``gustload batch``. Given a ``dask.distributed.Client`` it maps chunks
of the files over the cluster's workers (each chunk is one batch_files call in a worker process);
without one it runs in this process on every core. Units: ft, s, g; loads positive down; times in
each record's own time (a file's time stamps). See docs/fleet.md.

exceedance() counts the level crossings of every model and station over the files the same way
(exceedance_files, what ``gustload exceedance`` runs) and merges the chunks' counts with the
library's LevelCrossings.merge: counts and durations add, so the fleet's curve is exactly one pass
over all the records (docs/spectra.md).
"""

from __future__ import annotations

import math
import warnings
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Sequence, Tuple

if TYPE_CHECKING:
    import pandas
    import xarray

    from ._gustload import ModelSpec

Row = Tuple[str, int, float, str, float, float, float, float, float, float, float]

COLUMNS = ["source", "model", "lag_per_s", "station", "d_ft", "max_g", "t_max_s", "min_g",
           "t_min_s", "peak_abs_g", "rms_g"]


def _model_specs(models: Sequence[Any]) -> List[ModelSpec]:
    import gustload
    specs = []
    for item in models:
        try:
            number, lag = item
        except (TypeError, ValueError):
            raise gustload.InputError(
                f"model {item!r}: expected a pair (model, lag_or_None), e.g. (4, 20) or (1, None)")
        if number == 4 and lag is None:
            raise gustload.InputError("model 4 needs an aerodynamic lag L (1/s), e.g. (4, 20)")
        specs.append(gustload.ModelSpec(int(number), 0.0 if lag is None else float(lag)))
    if not specs:
        raise gustload.InputError("batch_statistics needs at least one model, e.g. [(4, 20)]")
    return specs


def _statistics_rows(files: Sequence[str], condition: str, models: Sequence[Any],
                     stations: Sequence[str], dt_s: Optional[float],
                     max_gap_s: Optional[float], aircraft: Optional[str],
                     threads: int) -> Tuple[List[Row], List[str]]:
    """One chunk: batch_files over `files`; rows of COLUMNS and the warnings (not issued here)."""
    import gustload
    plane = gustload.load_aircraft_toml(aircraft) if aircraft else gustload.boeing_757_200()
    # None: batch_files' own default (the library's BatchFilesRequest), not written again here.
    given: Dict[str, Any] = {}  # only what the caller gave (float values)
    if dt_s is not None:
        given["dt_s"] = dt_s
    if max_gap_s is not None:
        given["max_gap_s"] = max_gap_s
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = gustload.batch_files(plane, condition=condition, models=_model_specs(models),
                                 stations=list(stations), inputs=list(files), threads=threads,
                                 **given)
    rows: List[Row] = []
    for i, record in enumerate(r.records):
        for m, spec in enumerate(r.models):
            lag = spec.lag_per_s if spec.number == 4 else math.nan
            for s, d_ft in enumerate(r.stations_ft):
                rows.append((record.source, spec.number, lag, r.station_names[s], float(d_ft),
                             float(r.max_g[i, m, s]), float(r.t_max_s[i, m, s]),
                             float(r.min_g[i, m, s]), float(r.t_min_s[i, m, s]),
                             float(r.peak_abs_g[i, m, s]), float(r.rms_g[i, m, s])))
    return rows, [str(w.message) for w in caught]


def _chunks(items: List[str], size: int) -> List[List[str]]:
    return [items[i:i + size] for i in range(0, len(items), size)]


def batch_statistics(files: Sequence[Any], condition: str, models: Sequence[Any],
                     stations: Sequence[Any] = (), dt_s: Optional[float] = None,
                     client: Any = None, *, aircraft: Optional[str] = None,
                     chunk_size: Optional[int] = None, max_gap_s: Optional[float] = None,
                     threads: Optional[int] = None) -> pandas.DataFrame:
    """Load statistics of every wind file, model and station, as a pandas DataFrame.

    files      wind files (CSV or NetCDF; a directory counts as one input: its *.csv and *.nc)
    condition  flight condition ("" for the aircraft's first)
    models     [(model, lag_or_None), ...]: (1, None), (4, 20) (L in 1/s)
    stations   names ("cg", "fwd", "aft", TOML names) or d in ft; () for every station
    dt_s       time step h, s (files are resampled to it; None: batch_files' default)
    client     a dask.distributed.Client: chunks of files run on its workers; None: locally
    aircraft   a user aircraft TOML file (None: the built-in B757-200); each worker loads it
    chunk_size files per task (default: about four tasks per worker)
    max_gap_s  the largest gap between rows of a wind file, s (None: batch_files' default)
    threads    batch_files threads per task (default: every core locally, 1 per task on a
               cluster, where the workers' own threads run tasks side by side)

    Columns: source, model, lag_per_s (NaN for models 1-3), station ("" for a bare distance),
    d_ft, max_g, t_max_s, min_g, t_min_s, peak_abs_g, rms_g -- the numbers of `gustload batch`.
    Rows: files in the given order, then models, then stations. Warnings of the workers (stability,
    wind files) are issued here as gustload.GustloadWarning. Bad input raises gustload.InputError
    naming the file, line and column.
    """
    import pandas as pd
    import gustload
    paths = [str(f) for f in files]
    if not paths:
        raise gustload.InputError("batch_statistics needs at least one wind file")
    pairs = [tuple(m) if isinstance(m, (list, tuple)) else m for m in models]
    _model_specs(pairs)  # refuse bad models before any work is sent
    names = [str(s) for s in stations]
    if client is None:
        rows, found = _statistics_rows(paths, condition, pairs, names, dt_s, max_gap_s,
                                       aircraft, 0 if threads is None else threads)
    else:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = chunk_size or max(1, math.ceil(len(paths) / (4 * workers)))
        parts = _chunks(paths, size)
        futures = client.map(_statistics_rows, parts, condition=condition, models=pairs,
                             stations=names, dt_s=dt_s, max_gap_s=max_gap_s,
                             aircraft=aircraft, threads=1 if threads is None else threads,
                             pure=False)
        rows, found = [], []
        for part_rows, part_warnings in client.gather(futures):
            rows.extend(part_rows)
            found.extend(part_warnings)
    category = getattr(gustload, "GustloadWarning", UserWarning)
    for message in dict.fromkeys(found):  # once each, in order
        warnings.warn(message, category, stacklevel=2)
    return pd.DataFrame(rows, columns=COLUMNS)


EXCEEDANCE_COLUMNS = ["model", "lag_per_s", "station", "d_ft", "level_g", "up_crossings",
                      "down_crossings", "up_per_hour", "down_per_hour", "positive_peaks",
                      "negative_peaks", "duration_s", "records"]


def _exceedance_counts(files: Sequence[str], condition: str, models: Sequence[Any],
                       stations: Sequence[str], dt_s: Optional[float],
                       max_gap_s: Optional[float], aircraft: Optional[str], threads: int,
                       counting: Dict[str, Any]) -> Tuple[List[Tuple[Any, ...]], List[str]]:
    """One chunk: exceedance_files over `files`; (model, lag, station, d_ft, LevelCrossings) per
    row, and the warnings (not issued here). LevelCrossings pickles, so the counts travel."""
    import gustload
    plane = gustload.load_aircraft_toml(aircraft) if aircraft else gustload.boeing_757_200()
    given: Dict[str, Any] = dict(counting)
    if dt_s is not None:
        given["dt_s"] = dt_s
    if max_gap_s is not None:
        given["max_gap_s"] = max_gap_s
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = gustload.exceedance_files(plane, condition=condition, models=_model_specs(models),
                                      stations=list(stations), inputs=list(files),
                                      threads=threads, **given)
    rows: List[Tuple[Any, ...]] = [
        (row.model, math.nan if row.lag_per_s is None else row.lag_per_s, row.station,
         row.station_ft, row.counts) for row in r.rows]
    return rows, [str(w.message) for w in caught]


def exceedance(files: Sequence[Any], condition: str, models: Sequence[Any],
               stations: Sequence[Any] = (), dt_s: Optional[float] = None, client: Any = None,
               *, levels_g: Optional[Sequence[float]] = None, step_g: Optional[float] = None,
               count_peaks: bool = False, dead_band_g: Optional[float] = None,
               aircraft: Optional[str] = None, chunk_size: Optional[int] = None,
               max_gap_s: Optional[float] = None,
               threads: Optional[int] = None) -> Tuple[pandas.DataFrame, xarray.Dataset]:
    """Exceedance counts of every model and station over the wind files: (DataFrame, Dataset).

    files, condition, models, stations, dt_s, client, aircraft, chunk_size, max_gap_s, threads
               as for batch_statistics
    levels_g   load levels y >= 0, g, ascending (None: step_g)
    step_g     levels 0, S, 2S, ... up to each model and station's largest |dn| over the fleet
               (None: exceedance_files' default)
    count_peaks, dead_band_g  also the peaks between crossings of dn = 0, with the dead band, g

    Each chunk's counts come back as LevelCrossings and are merged in file order with
    LevelCrossings.merge: the fleet's counts equal one exceedance_files pass over every file.
    DataFrame: one row per model, station and level, columns EXCEEDANCE_COLUMNS (rates per flight
    hour from the summed durations; peaks None without count_peaks). Dataset: up_crossings,
    down_crossings, up_per_hour, down_per_hour (and the peaks) over model x station x level
    (levels: the longest list; the shorter lists' further levels lie above their peak, where
    their counts are exactly 0), duration_s and records over model x station.
    """
    import numpy as np
    import pandas as pd
    import xarray as xr
    import gustload
    paths = [str(f) for f in files]
    if not paths:
        raise gustload.InputError("exceedance needs at least one wind file")
    pairs = [tuple(m) if isinstance(m, (list, tuple)) else m for m in models]
    _model_specs(pairs)
    names = [str(s) for s in stations]
    counting: Dict[str, Any] = {"count_peaks": count_peaks}
    if levels_g is not None:
        counting["levels_g"] = [float(y) for y in levels_g]
    if step_g is not None:
        counting["step_g"] = step_g
    if dead_band_g is not None:
        counting["dead_band_g"] = dead_band_g
    if client is None:
        parts = [_exceedance_counts(paths, condition, pairs, names, dt_s, max_gap_s, aircraft,
                                    0 if threads is None else threads, counting)]
    else:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = chunk_size or max(1, math.ceil(len(paths) / (4 * workers)))
        futures = client.map(_exceedance_counts, _chunks(paths, size), condition=condition,
                             models=pairs, stations=names, dt_s=dt_s, max_gap_s=max_gap_s,
                             aircraft=aircraft, threads=1 if threads is None else threads,
                             counting=counting, pure=False)
        parts = client.gather(futures)
    merged = [list(row) for row in parts[0][0]]
    for part_rows, _ in parts[1:]:
        for mine, theirs in zip(merged, part_rows):
            mine[4].merge(theirs[4])
    category = getattr(gustload, "GustloadWarning", UserWarning)
    for message in dict.fromkeys(w for _, found in parts for w in found):
        warnings.warn(message, category, stacklevel=2)
    table = []
    for model, lag, station, d_ft, c in merged:
        up_h, down_h = c.up_per_hour, c.down_per_hour
        pos = c.positive_peaks
        neg = c.negative_peaks
        for i, y in enumerate(c.levels_g):
            table.append((model, lag, station, d_ft, float(y), int(c.up[i]), int(c.down[i]),
                          float(up_h[i]), float(down_h[i]),
                          None if pos is None else int(pos[i]),
                          None if neg is None else int(neg[i]), c.duration_s, c.records))
    frame = pd.DataFrame(table, columns=EXCEEDANCE_COLUMNS)
    # The dataset on the longest level list: each row padded by merging it into empty counts on
    # that list (exact: the further levels lie above its peak).
    longest = max((row[4] for row in merged), key=lambda c: len(c.levels_g)).levels_g
    labels = list(dict.fromkeys(f"model {m}" + ("" if math.isnan(lag) else f", L = {lag:g}")
                                for m, lag, _, _, _ in merged))
    station_names = list(dict.fromkeys(row[2] or f"{row[3]:+g} ft" for row in merged))
    shape = (len(labels), len(station_names), len(longest))
    arrays = {k: np.zeros(shape, dtype=np.int64) for k in ("up_crossings", "down_crossings",
                                                            "positive_peaks", "negative_peaks")}
    duration = np.zeros(shape[:2])
    records = np.zeros(shape[:2], dtype=np.int64)
    for n, (model, lag, station, d_ft, c) in enumerate(merged):
        m, s = divmod(n, len(station_names))
        padded = gustload.LevelCrossings(longest, c.dt_s, c.count_peaks, c.dead_band_g)
        padded.merge(c)
        arrays["up_crossings"][m, s] = padded.up
        arrays["down_crossings"][m, s] = padded.down
        if c.count_peaks:
            arrays["positive_peaks"][m, s] = padded.positive_peaks
            arrays["negative_peaks"][m, s] = padded.negative_peaks
        duration[m, s], records[m, s] = c.duration_s, c.records
    if not count_peaks:
        del arrays["positive_peaks"], arrays["negative_peaks"]
    dims = ("model", "station", "level")
    data = {k: xr.Variable(dims, v, attrs={"units": "1"}) for k, v in arrays.items()}
    hours = duration[:, :, None] / 3600.0
    data["up_per_hour"] = xr.Variable(dims, arrays["up_crossings"] / hours, attrs={"units": "1/h"})
    data["down_per_hour"] = xr.Variable(dims, arrays["down_crossings"] / hours,
                                        attrs={"units": "1/h"})
    data["duration_s"] = xr.Variable(dims[:2], duration, attrs={"units": "s"})
    data["records"] = xr.Variable(dims[:2], records, attrs={"units": "1"})
    dataset = xr.Dataset(data, coords={"model": labels, "station": station_names,
                                       "level": ("level", np.asarray(longest),
                                                 {"units": "g"})},
                         attrs={"condition": condition,
                                "convention": "up-crossings of +y (dn_k < y <= dn_k+1), "
                                              "down-crossings of -y (dn_k > -y >= dn_k+1); "
                                              "dn positive down"})
    return frame, dataset
