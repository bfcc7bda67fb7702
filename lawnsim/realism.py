"""The real mower's experiments (notebook 08): levels of the lawn a body lets the cutter reach, the edge
band, effects with intervals, and the comparisons with Husqvarna's timer table and Sportelli et al. 2022.

A mower with a body never cuts the strip along walls and the corners its body keeps the cutter
from (:func:`lawnsim.body.cuttable_lawn`). Its times to 90 or 99 % of the *whole* lawn may then be
infinite, so notebook 08 measures them on the lawn it can cut: the **ceiling** of a (map, body) is
the cuttable share of the lawn (:func:`ceilings`), a sweep records the first-reaching times of the
levels ``level × ceiling`` of the whole lawn (:func:`sweep_levels`), and :func:`cuttable_runs` turns
its tables into one row per run with ``time_to_90_cuttable_s``, ``time_to_99_cuttable_s`` and the
coverage at each checkpoint. The summaries (:func:`effect_summary`, :func:`hours_a_day`,
:func:`coverage_against`, :func:`strategy_summary`) give every mean with its 95 % interval
(:func:`lawnsim.analysis.mean_ci`, :func:`lawnsim.analysis.difference_ci`).

Units: times in s in the run tables and h in the summaries, areas in m², coverage as a fraction in
the run tables and in % in the summaries.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np
import pandas as pd

from .analysis import difference_ci, level_column, mean_ci, timer_table
from .body import cuttable_lawn
from .coverage import lawn_pixels
from .maps import GroundMap

__all__ = [
    "EFFECT_METRICS", "LEVELS", "ceilings", "coverage_against", "coverage_column", "cuttable_column", "cuttable_runs",
    "edge_band", "effect_summary", "hours_a_day", "strategy_summary", "sweep_levels", "uncut_parts",
]

LEVELS = (0.9, 0.99)
"""Shares of the cuttable lawn whose first-reaching times notebook 08 reports."""


def cuttable_column(level: float) -> str:
    """Column of the time to a share of the cuttable lawn: ``0.9 -> "time_to_90_cuttable_s"``."""
    return f"time_to_{100 * level:g}_cuttable_s"


def coverage_column(time_s: float) -> str:
    """Column of the coverage at a checkpoint: ``7200 -> "coverage_2h"``."""
    return f"coverage_{time_s / 3600:g}h"


def ceilings(grounds: Mapping[str, GroundMap], body_radii, *, n: int, cutting_width: float | None) -> dict:
    """The share of each map's lawn a mower can ever cut, for each body radius.

    Parameters
    ----------
    grounds : mapping of str to GroundMap
        Map name -> map (the names of a sweep's ``map`` column).
    body_radii : iterable of float
        Body radii [m] (0: a point mower).
    n : int
        Pixels per metre of the coverage map.
    cutting_width : float or None
        Width [m] of the disc cutter; ``None`` for the point cutter.

    Returns
    -------
    dict
        ``(name, body_radius) -> ceiling``: cuttable lawn pixels / lawn pixels, in [0, 1].
    """
    return {(name, float(r)): float(cuttable_lawn(g, n, float(r), cutting_width).sum() / lawn_pixels(g, n).sum())
            for name, g in grounds.items() for r in body_radii}


def sweep_levels(ceiling: Mapping, levels=LEVELS) -> list[float]:
    """The levels of the whole lawn a sweep must record: every ``level × ceiling``, sorted, once each."""
    return sorted({level * c for c in ceiling.values() for level in levels})


def cuttable_runs(result, ceiling: Mapping, levels=LEVELS, curves: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per run of a sweep, with the times to shares of the lawn the mower can cut.

    Parameters
    ----------
    result : lawnsim.sweep.SweepResult or pandas.DataFrame
        A finished sweep (its ``.runs`` and ``.curves``), or its run table (then ``curves`` may
        be given). It must have recorded the levels :func:`sweep_levels` gives for ``ceiling``.
    ceiling : mapping
        ``(map, body_radius) -> ceiling`` (:func:`ceilings`) for every map and body of the runs;
        a run table without a ``body_radius`` column is of point mowers (radius 0).
    levels : sequence of float
        Shares of the cuttable lawn.
    curves : pandas.DataFrame, optional
        The curve table, with a run table.

    Returns
    -------
    pandas.DataFrame
        The run table without its ``time_to_<level>_s`` columns, with ``ceiling`` [fraction], one
        :func:`cuttable_column` [s] per level (``inf`` where a run did not get there) and, with a
        curve table, one :func:`coverage_column` [fraction of the whole lawn] per checkpoint
        before the end of the run (the end's is the run table's ``coverage``).

    Raises
    ------
    ValueError
        If a run's (map, body radius) has no ceiling, or the sweep did not record a level needed.
    """
    if isinstance(result, pd.DataFrame):
        runs = result
    else:
        runs, curves = result.runs, result.curves
    radius = runs["body_radius"] if "body_radius" in runs else pd.Series(0.0, index=runs.index)
    keys = list(zip(runs["map"], radius.astype(float)))
    missing = [key for key in dict.fromkeys(keys) if key not in ceiling]
    if missing:
        raise ValueError(f"cuttable_runs: no ceiling for map {missing[0][0]!r} with a body of {missing[0][1]:g} m")
    top = np.array([ceiling[key] for key in keys], dtype=float)
    table = runs.drop(columns=[c for c in runs.columns if c.startswith("time_to_")]).assign(ceiling=top)
    for level in levels:
        times = np.empty(len(runs))
        for c in np.unique(top):
            column = level_column(level * c)
            if column not in runs:
                raise ValueError(f"cuttable_runs: the sweep has no column {column!r} (levels: use sweep_levels)")
            at = top == c
            times[at] = runs[column].to_numpy(dtype=float)[at]
        table[cuttable_column(level)] = times
    if curves is not None:
        before_end = curves["time_s"] < curves.groupby("point")["time_s"].transform("max")
        wide = curves[before_end].pivot(index=["point", "run"], columns="time_s", values="coverage")
        wide.columns = [coverage_column(t) for t in wide.columns]
        table = table.merge(wide.reset_index(), on=["point", "run"], how="left")
    return table


def edge_band(region: np.ndarray, width_pixels: int) -> np.ndarray:
    """The pixels of ``region`` within ``width_pixels`` steps of a pixel outside it.

    A step goes to a side neighbour (4-connectivity); beyond the array counts as outside. With
    ``region`` = the cuttable lawn and ``width_pixels`` = the cutting width in pixels it is the
    band the edge pass drives along.

    Parameters
    ----------
    region : ndarray(bool, shape=(rows, cols))
    width_pixels : int, >= 0

    Returns
    -------
    ndarray(bool, shape=(rows, cols))
        A subset of ``region``; empty for ``width_pixels = 0``.
    """
    region = np.asarray(region, dtype=bool)
    if int(width_pixels) != width_pixels or width_pixels < 0:
        raise ValueError(f"edge_band: width_pixels must be a whole number >= 0, not {width_pixels!r}")
    inner = region.copy()
    for _ in range(int(width_pixels)):
        padded = np.pad(inner, 1, constant_values=False)
        inner &= padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2] & padded[1:-1, 2:]
    return region & ~inner


def uncut_parts(uncut: np.ndarray, cuttable: np.ndarray, band: np.ndarray, pixel_m2: float) -> dict:
    """Where the uncut lawn of one run lies [m²]: all of it, the strip the body keeps the cutter from
    (outside ``cuttable``), the edge band (:func:`edge_band`) and the rest of the cuttable lawn.

    Parameters
    ----------
    uncut, cuttable, band : ndarray(bool, shape=(rows, cols))
        The run's uncut lawn pixels, the cuttable lawn, the edge band (within ``cuttable``).
    pixel_m2 : float
        Area of one pixel [m²].

    Returns
    -------
    dict
        ``uncut_m2``, ``uncut_strip_m2``, ``uncut_edge_band_m2``, ``uncut_inside_m2``; the last three add up
        to the first when ``band`` lies within ``cuttable``.
    """
    uncut = np.asarray(uncut, dtype=bool)
    return {"uncut_m2": uncut.sum() * pixel_m2, "uncut_strip_m2": (uncut & ~cuttable).sum() * pixel_m2,
            "uncut_edge_band_m2": (uncut & band).sum() * pixel_m2,
            "uncut_inside_m2": (uncut & cuttable & ~band).sum() * pixel_m2}


EFFECT_METRICS = {
    "coverage_2h": ("coverage after 2 h", "%"),
    "t90_h": ("time to 90 % of the cuttable lawn", "h"),
    "t99_h": ("time to 99 % of the cuttable lawn", "h"),
    "uncut_24h_m2": ("lawn uncut after 24 h", "m²"),
}
"""The metrics of :func:`effect_summary`: column -> (what it is, unit)."""


def _effect_values(group: pd.DataFrame, lawn_m2: float) -> dict:
    return {"coverage_2h": 100 * group[coverage_column(7200)].to_numpy(dtype=float),
            "t90_h": group[cuttable_column(0.9)].to_numpy(dtype=float) / 3600,
            "t99_h": group[cuttable_column(0.99)].to_numpy(dtype=float) / 3600,
            "uncut_24h_m2": (1 - group[coverage_column(86400)].to_numpy(dtype=float)) * lawn_m2}


def effect_summary(runs: pd.DataFrame, lawn_m2: Mapping[str, float], *, by: str = "variant",
                   baseline: str = "idealised") -> pd.DataFrame:
    """Each variant's metrics on each map, and its effect against the baseline variant, with 95 % intervals.

    Parameters
    ----------
    runs : pandas.DataFrame
        One row per run (:func:`cuttable_runs` of a sweep with levels 0.9 and 0.99 and checkpoints at
        2 h and 24 h): ``map``, ``by``, ``ceiling``, ``coverage_2h``, ``coverage_24h``,
        ``time_to_90_cuttable_s``, ``time_to_99_cuttable_s``.
    lawn_m2 : mapping of str to float
        Map name -> its lawn area [m²].
    by : str
        The column of the variants.
    baseline : str
        The variant every effect is measured against, on the same map.

    Returns
    -------
    pandas.DataFrame
        One row per (map, variant), in the order they first appear: ``map``, ``variant``, ``runs``,
        ``ceiling``, ``reached_99`` (runs that reached 99 % of the cuttable lawn) and for each of
        :data:`EFFECT_METRICS` the mean, ``<metric>_ci95`` (half-width), ``<metric>_effect`` (variant
        mean minus baseline mean, independent runs) and ``<metric>_effect_ci95``; then
        ``t99_median_h``.

    Raises
    ------
    ValueError
        If a map has no run of the baseline variant.
    """
    rows = []
    for (name, variant), group in runs.groupby(["map", by], sort=False):
        base = runs[(runs["map"] == name) & (runs[by] == baseline)]
        if base.empty:
            raise ValueError(f"effect_summary: map {name!r} has no run of the baseline {baseline!r}")
        values, base_values = _effect_values(group, lawn_m2[name]), _effect_values(base, lawn_m2[name])
        row = {"map": name, "variant": variant, "runs": len(group), "ceiling": group["ceiling"].iloc[0],
               "reached_99": int(np.isfinite(group[cuttable_column(0.99)]).sum())}
        for metric in EFFECT_METRICS:
            row[metric], row[f"{metric}_ci95"] = mean_ci(values[metric])
            row[f"{metric}_effect"], row[f"{metric}_effect_ci95"] = difference_ci(values[metric], base_values[metric])
        row["t99_median_h"] = float(np.median(values["t99_h"]))
        rows.append(row)
    return pd.DataFrame(rows)


def hours_a_day(runs: pd.DataFrame, *, models: Mapping[str, str], nominal_m2: Mapping[str, float],
                lawn_m2: Mapping[str, float], revisit_days: int = 2, days_per_week: int = 7) -> pd.DataFrame:
    """The hours a day a mower needs for 99 % of the cuttable lawn every ``revisit_days`` days, beside the
    manufacturer's timer table (:data:`lawnsim.analysis.TIMER_TABLES`).

    ``revisit_days`` days of ``h`` hours make one run of ``revisit_days × h`` hours, so the hours a day
    are the mean time to 99 % of the cuttable lawn / ``revisit_days`` (the report's criterion with
    ``revisit_days = 2``); the runs' clock (with a battery: mowing, driving home and charging) is the
    operating time the timer table counts.

    Parameters
    ----------
    runs : pandas.DataFrame
        One row per run (:func:`cuttable_runs`): ``map``, ``mower``, ``v``, ``ceiling``,
        ``time_to_99_cuttable_s``.
    models : mapping of str to str
        Label of the ``mower`` column -> the timer table's model (e.g. ``"Automower 310"``).
    nominal_m2 : mapping of str to float
        Map name -> the area [m²] of the timer table's row it is compared with.
    lawn_m2 : mapping of str to float
        Map name -> its lawn area [m²] (shown).
    revisit_days, days_per_week : int

    Returns
    -------
    pandas.DataFrame
        One row per (map, mower): ``map``, ``area_m2``, ``lawn_m2``, ``mower``, ``v``, ``runs``,
        ``ceiling``, ``t99_h``, ``t99_ci95_h``, ``hours_per_day``, ``hours_per_day_ci95``,
        ``husqvarna_hours_per_day`` and ``ratio`` (simulated / timer table).

    Raises
    ------
    ValueError
        If the timer table has no row for a model and area.
    """
    rows = []
    for (name, mower), group in runs.groupby(["map", "mower"], sort=False):
        area = nominal_m2[name]
        table = timer_table(models[mower], days_per_week)
        if area not in table.hours:
            raise ValueError(f"hours_a_day: the {table.mower} timer table has no row for {area:g} m²")
        t99, ci = mean_ci(group[cuttable_column(0.99)] / 3600)
        published = table.hours[area]
        rows.append({"map": name, "area_m2": area, "lawn_m2": lawn_m2[name], "mower": mower,
                     "v": group["v"].iloc[0], "runs": len(group), "ceiling": group["ceiling"].iloc[0],
                     "t99_h": t99, "t99_ci95_h": ci, "hours_per_day": t99 / revisit_days,
                     "hours_per_day_ci95": ci / revisit_days, "husqvarna_hours_per_day": published,
                     "ratio": t99 / revisit_days / published})
    return pd.DataFrame(rows)


def coverage_against(runs: pd.DataFrame, published: Mapping[float, float], *, by, lawn_m2: Mapping[str, float]
                     ) -> pd.DataFrame:
    """The mean coverage of the whole lawn at given times, beside published values.

    Parameters
    ----------
    runs : pandas.DataFrame
        One row per run (:func:`cuttable_runs` with a curve table): the ``by`` columns (``map``
        among them), ``duration_s``, ``coverage`` (at the end) and a :func:`coverage_column` for
        every other time.
    published : mapping of float to float
        Time [s] -> published coverage [fraction] (e.g. Sportelli et al. 2022).
    by : sequence of str
        The columns of a group.
    lawn_m2 : mapping of str to float
        Map name -> lawn area [m²] (shown).

    Returns
    -------
    pandas.DataFrame
        One row per (group, time): the ``by`` columns, ``lawn_m2``, ``time_h``, ``coverage`` and
        ``coverage_ci95`` [%], ``published`` [%] and ``ratio`` (simulated / published).
    """
    by = list(by)
    rows = []
    for key, group in runs.groupby(by, sort=False):
        labels = dict(zip(by, key if isinstance(key, tuple) else (key,)))
        for t, value in published.items():
            at_end = (group["duration_s"] == t).all()
            values = group["coverage"] if at_end else group[coverage_column(t)]
            mean, ci = mean_ci(100 * values.to_numpy(dtype=float))
            rows.append({**labels, "lawn_m2": lawn_m2[labels["map"]], "time_h": t / 3600, "coverage": mean,
                         "coverage_ci95": ci, "published": 100 * value, "ratio": mean / (100 * value)})
    return pd.DataFrame(rows)


def strategy_summary(runs: pd.DataFrame, lawn_m2: Mapping[str, float], *, by=("map", "strategy", "edge"),
                     levels=LEVELS, at_s: float = 86400) -> pd.DataFrame:
    """Per strategy (and edge pass): the times to shares of the cuttable lawn and the cuttable lawn left
    uncut after ``at_s``, with 95 % intervals (half-width 0 for a single run: a planned route is
    deterministic).

    Parameters
    ----------
    runs : pandas.DataFrame
        One row per run (:func:`cuttable_runs` with a checkpoint at ``at_s`` before the end): the ``by``
        columns (``map`` among them), ``ceiling``, the :func:`cuttable_column` of each level and the
        :func:`coverage_column` of ``at_s``.
    lawn_m2 : mapping of str to float
        Map name -> lawn area [m²].
    by : sequence of str
    levels : sequence of float
    at_s : float
        [s].

    Returns
    -------
    pandas.DataFrame
        One row per group: the ``by`` columns, ``runs``, ``t<level>_h`` and ``t<level>_ci95_h`` per level,
        ``uncut_cuttable_<at>h_m2`` and ``uncut_cuttable_<at>h_ci95_m2`` ((ceiling − coverage) × lawn area).
    """
    by = list(by)
    hours = f"{at_s / 3600:g}h"
    rows = []
    for key, group in runs.groupby(by, sort=False):
        row = {**dict(zip(by, key if isinstance(key, tuple) else (key,))), "runs": len(group)}
        for level in levels:
            row[f"t{100 * level:g}_h"], row[f"t{100 * level:g}_ci95_h"] = mean_ci(group[cuttable_column(level)] / 3600)
        uncut = (group["ceiling"] - group[coverage_column(at_s)]) * lawn_m2[row["map"]]
        row[f"uncut_cuttable_{hours}_m2"], row[f"uncut_cuttable_{hours}_ci95_m2"] = mean_ci(uncut)
        rows.append(row)
    return pd.DataFrame(rows)
