"""The written report, generated from the result tables in ``data/``.

:func:`build_report` fills the prose template ``report_template.md`` (package data)
with numbers and tables computed from the tables in ``data/`` (the sweeps' per-run
and curve tables in Parquet, the small summaries in CSV; all read with
:func:`lawnsim.files.read_table`) and draws every figure from the same tables (and
the maps in ``maps/``). The output is ``report.md`` plus
``figures/*.png``; the same tables give the same ``report.md`` byte for byte.
Run it as ``lawnsim report`` or ``make report``.

Every table is checked against :data:`SCHEMAS` before anything is drawn (each
column the report uses: present, a number where it needs one, a value where
it cannot do without; a bad cell is named by its line in a CSV file, by its row
in a Parquet file), and the report is written all together or not at all:
into a temporary folder beside it, then moved into place
(:func:`lawnsim.files.staged_files`), so that an error or Ctrl-C leaves the
previous report as it was.
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path
from string import Template

import numpy as np
import pandas as pd

from .analysis import curve_rows, timer_hours, timer_table
from .defaults import MOWER_SPEED
from .files import read_table, staged_files
from .maps import read_map
from .strategies import STRATEGIES

__all__ = ["ReportError", "build_report", "REQUIRED_TABLES", "SCHEMAS"]

REQUIRED_TABLES = (
    "dt_n_sweep.parquet",
    "cutting_width.csv",
    "workload_runs.parquet",
    "workload_curves.parquet",
    "workload_summary.csv",
    "strategies_runs.parquet",
    "strategies_curves.parquet",
    "strategy_summary.csv",
    "my_map_summary.csv",
    "disc_convergence.parquet",
    "exact_vs_stepped.parquet",
    "realism_effects.csv",
    "realism_uncut.csv",
    "realism_calibration.csv",
    "realism_strategies.csv",
    "growth_workload.csv",
    "growth_variants.csv",
    "growth_pixels.parquet",
    "growth_preset.csv",
    "real_garden_summary.csv",
    "real_garden_runs.parquet",
)
MAP_NAMES = ("simple", "small_house", "my_map", "comb_garden")
REFERENCE = (0.1, 5)  # the assignment's (dt [s], N)
REVISIT_DAYS = 2  # the workload criterion's revisit interval (see notebooks/04-workload.ipynb)
LEVEL = 0.99  # "every spot": the coverage level of the workload criterion
ASSUMED_GROWTH_MM_PER_DAY = 5.0  # [mm/day] an assumption, in the busiest weeks (see the workload section)
HUSQVARNA = ("Automower 310", "Automower 315")  # the timer tables compared with (lawnsim.analysis.TIMER_TABLES)
HUSQVARNA_BRACKET = (500, 750)  # [m²] the table's areas around small_house's
TUNED_ON_M2 = 500  # [m²] the calibration lawn notebook 08 tunes the 310's speed on
REAL_GARDEN = "real_garden.toml"  # the garden drawn as outlines (notebook 10), in maps/


# What each column the report reads must hold:
TEXT = "text"  # a value (any text)
LABEL = "label"  # a text, or empty where it does not apply
NUMBER = "number"  # a finite number
TIME = "time"  # a number, inf allowed ("not reached")
WHOLE = "whole"  # a whole number
OPTIONAL = "optional"  # a number, or empty (NaN) where the option does not apply

CURVE = {"point": WHOLE, "run": WHOLE, "time_s": NUMBER, "coverage": NUMBER, "cut_pixels": WHOLE}  # a sweep's curves

SCHEMAS = {
    "dt_n_sweep.parquet": {"dt": NUMBER, "n": WHOLE, "run": WHOLE, "coverage": NUMBER, "v": NUMBER,
                           "duration_s": NUMBER},
    "cutting_width.csv": {"n": WHOLE, "v": NUMBER, "dt": NUMBER, "runs": WHOLE, "length_m": NUMBER,
                          "width_mean_m": NUMBER, "width_sd_m": NUMBER, "width_formula_m": NUMBER},
    "workload_runs.parquet": {"point": WHOLE, "model": TEXT, "run": WHOLE, "duration_s": NUMBER, "dt": OPTIONAL,
                              "n": WHOLE, "cutting_width": OPTIONAL, "battery_run_min": OPTIONAL,
                              "battery_charge_min": OPTIONAL},
    "workload_curves.parquet": CURVE,
    "workload_summary.csv": {"model": TEXT, "level": NUMBER, "runs": WHOLE, "reached": WHOLE, "time_mean_s": TIME,
                             "time_median_s": TIME},
    "strategies_runs.parquet": {"point": WHOLE, "map": TEXT, "strategy": TEXT, "run": WHOLE},
    "strategies_curves.parquet": CURVE,
    "strategy_summary.csv": {"map": TEXT, "strategy": TEXT, "runs": WHOLE, "time_to_90_mean_s": TIME,
                             "time_to_99_mean_s": TIME, "bound_s": NUMBER, "efficiency": OPTIONAL,
                             "overlap": OPTIONAL, "swath_m": NUMBER, "v": NUMBER},
    "my_map_summary.csv": {"map": TEXT, "model": TEXT, "level": NUMBER, "time_mean_s": TIME, "time_sd_s": OPTIONAL,
                           "time_median_s": TIME, "coverage_2h_runs": OPTIONAL, "coverage_2h_mean": OPTIONAL,
                           "coverage_2h_sd": OPTIONAL, "coverage_2h_ci95": OPTIONAL},
    "disc_convergence.parquet": {"motion": TEXT, "dt": OPTIONAL, "n": WHOLE, "run": WHOLE, "coverage": NUMBER,
                                 "duration_s": NUMBER},
    "exact_vs_stepped.parquet": {"motion": TEXT, "dt": OPTIONAL, "n": WHOLE, "run": WHOLE, "coverage": NUMBER,
                                 "duration_s": NUMBER},
    "realism_effects.csv": {"map": TEXT, "variant": TEXT, "runs": WHOLE, "ceiling": NUMBER, "reached_99": WHOLE,
                            **{f"{m}{s}": OPTIONAL for m in ("coverage_2h", "t99_h", "uncut_24h_m2")
                               for s in ("_ci95", "_effect", "_effect_ci95")},
                            "coverage_2h": NUMBER, "t99_h": TIME, "uncut_24h_m2": NUMBER},
    "realism_uncut.csv": {"map": TEXT, "variant": TEXT, "seed": WHOLE, "uncut_m2": NUMBER, "uncut_strip_m2": NUMBER,
                          "uncut_edge_band_m2": NUMBER, "uncut_inside_m2": NUMBER},
    "realism_calibration.csv": {"comparison": TEXT, "map": TEXT, "mower": TEXT, "lawn_m2": NUMBER, "area_m2": OPTIONAL,
                                "v": OPTIONAL, "runs": OPTIONAL, "hours_per_day": OPTIONAL,
                                "hours_per_day_ci95": OPTIONAL, "husqvarna_hours_per_day": OPTIONAL, "ratio": OPTIONAL,
                                "clock": LABEL, "time_h": OPTIONAL, "coverage": OPTIONAL, "coverage_ci95": OPTIONAL,
                                "sportelli": OPTIONAL},
    "realism_strategies.csv": {"map": TEXT, "strategy": TEXT, "edge": TEXT, "runs": WHOLE, "t99_h": TIME,
                               "t99_ci95_h": OPTIONAL, "uncut_cuttable_24h_m2": NUMBER,
                               "uncut_cuttable_24h_ci95_m2": OPTIONAL, "t99_idealised_no_battery_h": TIME},
    "growth_workload.csv": {"map": TEXT, "lawn_area_m2": NUMBER, "share": NUMBER, "cutting_height_mm": NUMBER,
                            "growth_mm_per_day": NUMBER, "runs": WHOLE, "hours_mean": TIME, "ci95_low": TIME,
                            "ci95_high": TIME, "hours_q05": TIME, "hours_q95": TIME, "resolution_h": NUMBER,
                            "rule_99pc_2days_h": TIME, "husqvarna_310_h": NUMBER, "husqvarna_315_h": NUMBER,
                            "gardena_city_500_max_h": NUMBER, "mcculloch_500_max_h": NUMBER},
    "growth_preset.csv": {"map": TEXT, "mower": TEXT, "run": WHOLE, "share": NUMBER, "share_of_cuttable": NUMBER,
                          "cuttable_share": NUMBER, "hours_per_day": TIME, "resolution_h": NUMBER},
    "growth_variants.csv": {"map": TEXT, "run": WHOLE, "share": NUMBER, "cutting_height_mm": NUMBER,
                            "growth_mm_per_day": NUMBER, "hours_per_day": TIME, "resolution_h": NUMBER},
    "growth_pixels.parquet": {"map": TEXT, "hours_per_day": NUMBER, "run": WHOLE, "x_m": NUMBER, "y_m": NUMBER,
                          "mean_height_mm": NUMBER, "max_height_mm": NUMBER},
    "real_garden_summary.csv": {"cells": TEXT, "cell_size_m": NUMBER, "lawn_m2": NUMBER, "coverage_2h_mean": NUMBER,
                                "coverage_2h_ci95": NUMBER, "time_to_99_mean_h": TIME, "time_to_99_ci95_h": OPTIONAL,
                                "hours_per_day": TIME, "boustrophedon_efficiency": OPTIONAL},
    "real_garden_runs.parquet": {"experiment": TEXT, "map": TEXT, "run": WHOLE},
}
OPTIONAL_COLUMNS = {"cutting_width.csv": {"a": OPTIONAL}}  # used when present
# The order the report reads the rows of the per-run tables in, whatever order their files hold them in:
# groups (models, strategies, time steps) appear in its tables, sentences and figures in this order.
ORDER = {
    "dt_n_sweep.parquet": ["dt", "n", "run"],
    "disc_convergence.parquet": ["motion", "dt", "n", "run"],
    "exact_vs_stepped.parquet": ["motion", "dt", "run"],
    "workload": ["model", "run", "time_s"],
    "strategies": ["map", "strategy", "run", "time_s"],
}


class ReportError(ValueError):
    """A table the report needs is missing or malformed."""


def build_report(data_dir="data", maps_dir="maps", out_dir="report") -> Path:
    """Write ``out_dir/report.md`` and ``out_dir/figures/*.png`` from the tables in ``data_dir``.

    Parameters
    ----------
    data_dir, maps_dir, out_dir : path-like
        Folders of the result tables, of the ground maps, and of the report.

    Returns
    -------
    Path
        The report's path.

    Raises
    ------
    ReportError
        If a table is missing, lacks a column the report needs, holds a value
        of the wrong kind there (the message names the file, the line of a CSV
        or the row of a Parquet table, and the column), or
        lacks the rows the report quotes. Nothing is written then.
    MapError
        If a map is missing or malformed.
    OSError
        If ``out_dir`` cannot be written; nothing is written then either.
    """
    data_dir, maps_dir, out_dir = Path(data_dir), Path(maps_dir), Path(out_dir)
    tables = {name: _read(data_dir / name) for name in REQUIRED_TABLES}
    grounds = {name: read_map(maps_dir / f"{name}.csv") for name in MAP_NAMES}
    template = Template(resources.files("lawnsim").joinpath("report_template.md").read_text(encoding="utf-8"))

    with staged_files(out_dir) as tmp:  # all files together, or none
        figures = tmp / "figures"
        figures.mkdir()
        values = {}
        for section, names, args in (
            (_model_section, (), (grounds, figures)),
            (_two_hours_section, ("dt_n_sweep.parquet",), (grounds["small_house"], figures)),
            (_width_section, ("cutting_width.csv",), (figures,)),
            (_workload_section, ("workload_runs.parquet", "workload_curves.parquet", "workload_summary.csv"),
             (figures, grounds["small_house"].lawn_area)),
            (_realistic_section, ("disc_convergence.parquet", "exact_vs_stepped.parquet"), ()),
            (_strategy_section, ("strategies_runs.parquet", "strategies_curves.parquet", "strategy_summary.csv"),
             (figures,)),
            (_my_map_section, ("my_map_summary.csv",), ()),
            (_realism_section, ("realism_effects.csv", "realism_uncut.csv", "realism_calibration.csv",
                                "realism_strategies.csv"), (grounds, figures)),
            (_growth_section, ("growth_workload.csv", "growth_variants.csv", "growth_pixels.parquet",
                               "workload_summary.csv", "my_map_summary.csv", "growth_preset.csv"), (figures,)),
            (_real_garden_section, ("real_garden_summary.csv", "real_garden_runs.parquet"), (maps_dir,)),
        ):
            try:
                values.update(section(*(tables[name] for name in names), *args))
            except ReportError as err:  # "table.csv: no row for ..." -> "data/table.csv: no row for ..."
                if str(err).startswith(REQUIRED_TABLES):
                    raise ReportError(f"{data_dir / str(err)}") from None
                raise
            except (KeyError, IndexError, TypeError, ValueError, ZeroDivisionError, AttributeError) as err:
                # a check above missed something: still one clear line naming the tables
                where = ", ".join(str(data_dir / name) for name in names) or str(maps_dir)
                raise ReportError(f"{where}: the report cannot be built from these tables "
                                  f"({type(err).__name__}: {err})") from err
        values["sh_area"] = f"{grounds['small_house'].lawn_area:g}"
        text = template.substitute(values)
        with open(tmp / "report.md", "w", encoding="utf-8", newline="\n") as handle:
            handle.write(text)
    return out_dir / "report.md"


# -- helpers -------------------------------------------------------------------


def _read(path: Path) -> pd.DataFrame:
    """Read one table (CSV or Parquet) and check it against its schema (:data:`SCHEMAS`)."""
    if not path.is_file():
        raise ReportError(f"{path}: missing (run `make notebooks` to write the tables)")
    if path.suffix == ".parquet":
        try:
            frame = read_table(path)
        except (OSError, ValueError) as err:  # not Parquet, or cut short (pyarrow: ArrowInvalid, a ValueError)
            raise ReportError(f"{path}: not a readable Parquet table ({' '.join(str(err).split())})") from None
    else:
        try:
            frame = pd.read_csv(path, skip_blank_lines=False)  # so that row i is line i + 2 of the file
        except (pd.errors.ParserError, UnicodeDecodeError, pd.errors.EmptyDataError) as err:
            raise ReportError(f"{path}: not a readable CSV table ({' '.join(str(err).split())})") from None
        filled = np.flatnonzero(frame.notna().any(axis=1).to_numpy())
        frame = frame.iloc[: filled[-1] + 1 if filled.size else 0]  # blank lines at the end are no rows
    return _checked(frame, path, {**SCHEMAS[path.name], **{
        column: kind for column, kind in OPTIONAL_COLUMNS.get(path.name, {}).items() if column in frame.columns}})


def _checked(frame: pd.DataFrame, path: Path, schema: dict) -> pd.DataFrame:
    """``frame`` with its numeric columns as numbers, or a ReportError naming the first bad cell."""
    missing = [column for column in schema if column not in frame.columns]
    if missing:
        raise ReportError(f"{path}: missing column(s) {', '.join(missing)}")
    if frame.empty:
        raise ReportError(f"{path}: no rows")
    frame = frame.copy()
    for column, kind in schema.items():
        raw = frame[column]
        empty = raw.isna().to_numpy()
        if kind in (TEXT, LABEL):
            if kind == TEXT:
                _first_bad(path, column, raw, empty, "empty (a value is needed)")
            continue
        values = pd.to_numeric(raw, errors="coerce").astype(float)
        _first_bad(path, column, raw, values.isna().to_numpy() & ~empty, "is not a number")
        if kind != OPTIONAL:
            _first_bad(path, column, raw, empty, "empty (a number is needed)")
        if kind in (NUMBER, WHOLE):
            _first_bad(path, column, raw, np.isinf(values.to_numpy()), "is not a finite number")
        if kind == TIME:
            _first_bad(path, column, raw, (values == -np.inf).to_numpy(), "is not a time (a number, or inf)")
        if kind == WHOLE:
            _first_bad(path, column, raw, (values != np.round(values)).to_numpy(), "is not a whole number")
            frame[column] = values.astype(np.int64)
        elif not pd.api.types.is_numeric_dtype(raw):
            frame[column] = values
    return frame


def _first_bad(path: Path, column: str, raw: pd.Series, bad: np.ndarray, problem: str) -> None:
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        value = "" if pd.isna(raw.iloc[row]) else f"{str(raw.iloc[row])[:40]!r} "
        raise ReportError(f"{_cell(path, row)}: column {column}: {value}{problem}")


def _cell(table, row: int) -> str:
    """Where row ``row`` (from 0) of a table is: ``table.csv:LINE`` (the header is line 1), or
    ``table.parquet: row N`` (the first row is 1)."""
    if str(table).endswith(".parquet"):
        return f"{table}: row {row + 1}"
    return f"{table}:{row + 2}"


def _ordered(frame: pd.DataFrame, order: list) -> pd.DataFrame:
    """The rows of ``frame`` sorted by ``order`` (stable; an empty dt, exact motion, last)."""
    return frame.sort_values(order, kind="stable").reset_index(drop=True)


def _curves(runs: pd.DataFrame, curves: pd.DataFrame, name: str) -> pd.DataFrame:
    """The long table (one row per run and checkpoint) of a sweep's ``<name>_runs`` and ``<name>_curves``."""
    try:
        rows = curve_rows(runs, curves)
    except ValueError as err:  # a curve without its run, a run twice
        raise ReportError(f"{name}_curves.parquet: {str(err).removeprefix('curve_rows: ')} "
                          f"({name}_runs.parquet)") from None
    return _ordered(rows, ORDER[name])


def _one(frame: pd.DataFrame, table: str, what: str) -> pd.Series:
    """The first row of ``frame``, or a ReportError saying which row ``table`` lacks."""
    if frame.empty:
        raise ReportError(f"{table}: no row for {what}")
    return frame.iloc[0]


def _pct(x: float, digits: int = 1) -> str:
    return f"{100 * x:.{digits}f}"


def _hours(seconds: float, digits: int = 1) -> str:
    return "not reached" if not math.isfinite(seconds) else f"{seconds / 3600:.{digits}f}"


def _markdown_table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def _figure(width: float, height: float, ncols: int = 1):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    axes = fig.subplots(1, ncols)
    return fig, axes


def _save(fig, path: Path) -> None:
    with open(path, "wb") as handle:  # into the staging folder: build_report moves it into place
        fig.savefig(handle, format="png", dpi=110, metadata={"Software": None})


# -- sections ------------------------------------------------------------------


def _model_section(grounds: dict, figures: Path) -> dict:
    from .plotting import plot_map

    rows = []
    for ground in grounds.values():
        rows.append([f"`{ground.name}`", f"{ground.width} × {ground.height} m", f"{ground.lawn_area} m²",
                     f"{ground.obstacle_area} m²", f"({ground.start[0]:g}, {ground.start[1]:g})"])
    fig, axes = _figure(16, 4.8, ncols=len(grounds))
    for ax, ground in zip(axes, grounds.values()):
        plot_map(ground, ax=ax, legend=ground.name == "simple")
    _save(fig, figures / "maps.png")
    return {"maps_table": _markdown_table(["map", "size", "lawn", "obstacles", "start (x, y) [m]"], rows)}


def _two_hours_section(sweep: pd.DataFrame, ground, figures: Path) -> dict:
    from .theory import effective_width_point

    sweep = _ordered(sweep, ORDER["dt_n_sweep.parquet"])
    dt_ref, n_ref = REFERENCE
    ref = sweep[(sweep["dt"] == dt_ref) & (sweep["n"] == n_ref)]["coverage"]
    if ref.empty:
        raise ReportError(f"dt_n_sweep.parquet: no runs at dt {dt_ref}, n {n_ref}")
    summary = sweep.groupby(["dt", "n"])["coverage"].agg(["mean", "std", "size"]).reset_index()
    v = float(sweep["v"].iloc[0])
    duration = float(sweep["duration_s"].iloc[0])
    summary["sweeps"] = effective_width_point(summary["n"], v, summary["dt"]) * v * duration / ground.lawn_area
    by_n = summary[summary["dt"] == dt_ref].set_index("n")["mean"]
    by_dt = summary[summary["n"] == n_ref].set_index("dt")["mean"]
    rank = summary["mean"].rank().corr(summary["sweeps"].rank())
    ref_sweeps = summary[(summary["dt"] == dt_ref) & (summary["n"] == n_ref)]["sweeps"].iloc[0]

    heat = summary.pivot(index="dt", columns="n", values="mean")
    fig, ax = _figure(8, 5.5)
    image = ax.imshow(100 * heat.to_numpy(), cmap="viridis", vmin=0, vmax=100, aspect="auto", origin="upper")
    for i in range(heat.shape[0]):
        for j in range(heat.shape[1]):
            value = 100 * heat.iloc[i, j]
            ax.text(j, i, f"{value:.0f}", ha="center", va="center", color="white" if value < 60 else "black",
                    fontsize=9)
    ax.set_xticks(range(heat.shape[1]), [str(n) for n in heat.columns])
    ax.set_yticks(range(heat.shape[0]), [f"{dt:g}" for dt in heat.index])
    ax.set_xlabel("N [pixels per metre]")
    ax.set_ylabel("time step Δt [s]")
    ax.set_title(f"small_house: mean coverage after {duration / 3600:g} h [%], {int(summary['size'].iloc[0])} runs each")
    fig.colorbar(image, ax=ax, label="mean coverage [%]")
    _save(fig, figures / "dt_n_heatmap.png")

    fig, ax = _figure(8.5, 5)
    for n, rows in summary.groupby("n"):
        half = 1.96 * rows["std"] / np.sqrt(rows["size"])
        ax.plot(rows["dt"], 100 * rows["mean"], marker="o", label=f"N = {n}")
        ax.fill_between(rows["dt"], 100 * (rows["mean"] - half), 100 * (rows["mean"] + half), alpha=0.25)
    ax.set_xscale("log")
    ax.set_xlabel("time step Δt [s]")
    ax.set_ylabel("mean coverage after 2 h [%]")
    ax.set_title("small_house, seed model (95 % confidence bands)")
    ax.legend(ncols=2)
    _save(fig, figures / "dt_curves.png")

    n_low, n_high = int(by_n.index.min()), int(by_n.index.max())
    dt_low, dt_high = float(by_dt.index.min()), float(by_dt.index.max())
    return {
        "speed": f"{v:g}",
        "ref_hours": f"{duration / 3600:g}",
        "ref_dt": f"{dt_ref:g}",
        "ref_n": str(n_ref),
        "ref_runs": str(ref.size),
        "ref_mean": _pct(ref.mean()),
        "ref_sd": _pct(ref.std()),
        "ref_ci": _pct(1.96 * ref.std() / math.sqrt(ref.size), 2),
        "ref_lo": _pct(ref.quantile(0.025)),
        "ref_hi": _pct(ref.quantile(0.975)),
        "distance_m": f"{v * duration:.0f}",
        "ref_sweeps": f"{ref_sweeps:.2f}",
        "sweep_runs": str(int(summary["size"].min())),
        "sweep_points": str(len(summary)),
        "n_low": str(n_low),
        "n_high": str(n_high),
        "n_low_cov": _pct(by_n[n_low]),
        "n_high_cov": _pct(by_n[n_high]),
        "dt_low": f"{dt_low:g}",
        "dt_high": f"{dt_high:g}",
        "dt_low_cov": _pct(by_dt[dt_low]),
        "dt_high_cov": _pct(by_dt[dt_high]),
        "rank_corr": f"{rank:.3f}",
    }


def _width_section(widths: pd.DataFrame, figures: Path) -> dict:
    widths = widths.copy()
    se = widths["width_sd_m"] / np.sqrt(widths["runs"])
    deviation = widths["width_mean_m"] / widths["width_formula_m"] - 1
    within = int((np.abs(widths["width_mean_m"] - widths["width_formula_m"]) <= 2 * se + 1e-15).sum())
    dt_ref, n_ref = REFERENCE
    ref = widths[(widths["n"] == n_ref) & np.isclose(widths["v"], MOWER_SPEED) & np.isclose(widths["dt"], dt_ref)]
    if ref.empty:
        raise ReportError(f"cutting_width.csv: no point at n {n_ref}, v {MOWER_SPEED:g}, dt {dt_ref:g}")
    table_rows = []
    subset = widths[np.isclose(widths["v"], 0.3) & widths["n"].isin([1, 5, 20])]
    for row in subset.itertuples():
        table_rows.append([str(row.n), f"{row.dt:g}", f"{row.a:.3g}" if hasattr(row, "a") else "",
                           f"{100 * row.width_mean_m:.2f}", f"{100 * row.width_formula_m:.2f}"])

    fig, axes = _figure(13, 5, ncols=2)
    ax, ax_n = axes
    ax.loglog(100 * widths["width_formula_m"], 100 * widths["width_mean_m"], "o", markersize=3, alpha=0.6)
    lims = [100 * widths["width_formula_m"].min() * 0.8, 100 * widths["width_formula_m"].max() * 1.2]
    ax.plot(lims, lims, color="black", linewidth=0.8, label="measured = formula")
    ax.set_xlabel("formula width [cm]")
    ax.set_ylabel("measured width [cm]")
    ax.set_title(f"all {len(widths)} (N, v, Δt) points, {int(widths['runs'].iloc[0])} runs each")
    ax.legend()
    for dt, rows in widths[np.isclose(widths["v"], 0.3)].groupby("dt"):
        if dt in (0.01, 0.1, 1.0, 2.0):
            ax_n.plot(rows["n"], 100 * rows["width_formula_m"], label=f"formula, Δt {dt:g} s")
            ax_n.plot(rows["n"], 100 * rows["width_mean_m"], "o", color=ax_n.lines[-1].get_color())
    ax_n.set_xscale("log")
    ax_n.set_yscale("log")
    ax_n.set_xlabel("N [pixels per metre]")
    ax_n.set_ylabel("effective width [cm]")
    ax_n.set_title("v = 0.3 m/s: lines the formula, dots measured")
    ax_n.legend()
    _save(fig, figures / "cutting_width.png")
    return {
        "cw_length": f"{widths['length_m'].max():.0f}",
        "cw_ref_n": str(n_ref),
        "cw_ref_v": f"{MOWER_SPEED:g}",
        "cw_ref_dt": f"{dt_ref:g}",
        "cw_runs": str(int(widths["runs"].min())),
        "cw_points": str(len(widths)),
        "cw_ref_measured": f"{100 * ref['width_mean_m'].iloc[0]:.2f}",
        "cw_ref_formula": f"{100 * ref['width_formula_m'].iloc[0]:.2f}",
        "cw_max_dev": f"{100 * deviation.abs().max():.2f}",
        "cw_within": str(within),
        "cw_table": _markdown_table(["N", "Δt [s]", "a = vΔtN", "measured [cm]", "formula [cm]"], table_rows),
    }


def _workload_section(run_table: pd.DataFrame, curves: pd.DataFrame, summary: pd.DataFrame, figures: Path,
                      area: float) -> dict:
    per_run = _ordered(run_table, ["model", "run"])
    curves = _curves(per_run, curves, "workload")
    fig, ax = _figure(9, 5)
    day = curves[curves["time_s"] <= 24 * 3600]
    for model, rows in day.groupby("model", sort=False):
        stats = rows.groupby("time_s")["coverage"].agg(["mean", "std", "size"])
        half = 1.96 * stats["std"] / np.sqrt(stats["size"])
        hours = stats.index / 3600
        ax.plot(hours, 100 * stats["mean"], label=model)
        ax.fill_between(hours, 100 * (stats["mean"] - half), 100 * (stats["mean"] + half), alpha=0.25)
        low = rows.groupby("time_s")["coverage"].quantile(0.05)
        high = rows.groupby("time_s")["coverage"].quantile(0.95)
        ax.fill_between(hours, 100 * low, 100 * high, alpha=0.08, color=ax.lines[-1].get_color())
    ax.set_xlabel("time [h]")
    ax.set_ylabel("coverage [%]")
    ax.set_xlim(0, 24)
    ax.set_title("small_house: mean coverage (95 % CI dark, 5–95 % of runs light)")
    ax.legend()
    _save(fig, figures / "workload.png")

    rows = []
    for r in summary.itertuples():
        rows.append([f"`{r.model}`", f"{100 * r.level:g} %", f"{r.reached}/{r.runs}", _hours(r.time_mean_s, 2),
                     _hours(r.time_median_s, 2), _hours(r.time_mean_s / REVISIT_DAYS)])
    table = _markdown_table(
        ["model", "level", "runs reaching it", "mean time [h]", "median [h]",
         f"h/day for every {REVISIT_DAYS} days"],
        rows,
    )

    def level_time(model: str, level: float) -> float:
        row = summary[(summary["model"] == model) & np.isclose(summary["level"], level)]
        if row.empty:
            raise ReportError(f"workload_summary.csv: no row for model {model!r} at level {level:g}")
        return float(row["time_mean_s"].iloc[0])

    answer_h = level_time("disc+battery", LEVEL) / 3600 / REVISIT_DAYS
    seed_h = level_time("seed", LEVEL) / 3600 / REVISIT_DAYS
    disc_h = level_time("disc", LEVEL) / 3600 / REVISIT_DAYS
    three_days_h = level_time("disc+battery", LEVEL) / 3600 / 3
    one_day_h = level_time("disc+battery", LEVEL) / 3600
    ratios = [level_time(m, LEVEL) / level_time(m, 0.9) for m in ("seed", "disc", "disc+battery")]
    _one(per_run[per_run["model"] == "disc+battery"][["battery_run_min", "battery_charge_min"]].dropna(),
         "workload_runs.parquet", "model 'disc+battery' with its battery_run_min and battery_charge_min")
    husqvarna = {model[-3:]: timer_hours(model, area, between=HUSQVARNA_BRACKET) for model in HUSQVARNA}
    tables = {model[-3:]: timer_table(model).hours for model in HUSQVARNA}
    low, high = HUSQVARNA_BRACKET
    points = (f"{tables['310'][low]:g} h a day for {low} m² and {tables['310'][high]:g} h for {high} m² "
              f"(Automower 310), and {tables['315'][low]:g} h and {tables['315'][high]:g} h (Automower 315)")
    disc = _one(per_run[per_run["model"] == "disc+battery"], "workload_runs.parquet", "model 'disc+battery'")
    seed = _one(per_run[per_run["model"] == "seed"], "workload_runs.parquet", "model 'seed'")
    disc_width = float(disc["cutting_width"])
    runs = int(summary["runs"].iloc[0])
    t99 = level_time("disc+battery", LEVEL) / 3600
    return {
        "husqvarna_points": points,
        "disc_width_cm": f"{100 * disc_width:g}",
        "battery_run": f"{disc['battery_run_min']:g}",
        "battery_charge": f"{disc['battery_charge_min']:g}",
        "revisit_days": str(REVISIT_DAYS),
        "growth_mm_day": f"{ASSUMED_GROWTH_MM_PER_DAY:g}",
        "growth_cm_period": f"{ASSUMED_GROWTH_MM_PER_DAY * REVISIT_DAYS / 10:g}",
        "level_pct": f"{100 * LEVEL:g}",
        "wl_runs": str(runs),
        "wl_hours": f"{float(per_run['duration_s'].iloc[0]) / 3600:g}",
        "wl_seed_dt": f"{seed['dt']:g}",
        "wl_seed_n": str(int(seed["n"])),
        "workload_table": table,
        "wl_answer_h": f"{answer_h:.1f}",
        "wl_seed_h": f"{seed_h:.1f}",
        "wl_disc_h": f"{disc_h:.1f}",
        "wl_three_days_h": f"{three_days_h:.1f}",
        "wl_one_day_h": f"{one_day_h:.1f}",
        "wl_ratio_lo": f"{min(ratios):.1f}",
        "wl_ratio_hi": f"{max(ratios):.1f}",
        "husqvarna_310": f"{husqvarna['310']:.1f}",
        "husqvarna_315": f"{husqvarna['315']:.1f}",
        "ratio_310": f"{answer_h / husqvarna['310']:.2f}",
        "ratio_315": f"{answer_h / husqvarna['315']:.2f}",
        "days_310": f"{t99 / husqvarna['310']:.1f}",
        "days_315": f"{t99 / husqvarna['315']:.1f}",
    }


def _realistic_section(disc: pd.DataFrame, exact: pd.DataFrame) -> dict:
    for table, name in ((disc, "disc_convergence.parquet"), (exact, "exact_vs_stepped.parquet")):
        stepped_without_dt = (table["motion"] != "exact") & table["dt"].isna()
        if stepped_without_dt.any():
            row = int(np.flatnonzero(stepped_without_dt)[0])
            raise ReportError(f"{_cell(name, row)}: column dt: empty, but motion is not 'exact'")
    disc = _ordered(disc, ORDER["disc_convergence.parquet"])
    exact = _ordered(exact, ORDER["exact_vs_stepped.parquet"])
    disc = disc.assign(label=np.where(disc["motion"] == "exact", "exact", disc["dt"].map(lambda d: f"{d:g} s")))
    stats = disc.groupby(["label", "n"], sort=False)["coverage"].agg(["mean", "std", "size"]).reset_index()
    spans = stats.groupby("label")["mean"].agg(lambda m: m.max() - m.min())
    rows = [[r.label, str(r.n), f"{100 * r.mean:.2f}", f"{100 * r.std / math.sqrt(r.size):.2f}", str(r.size)]
            for r in stats.itertuples()]
    ref = stats[(stats["label"] == "0.1 s") & (stats["n"] == 5)]
    exact_runs = exact[exact["motion"] == "exact"]["coverage"]
    if exact_runs.size < 2:
        raise ReportError("exact_vs_stepped.parquet: fewer than 2 runs with motion 'exact'")
    lines = []
    off = {}  # dt -> standard errors from exact motion
    for (motion, dt), rows_ in exact.groupby(["motion", "dt"], dropna=False, sort=False):
        c = rows_["coverage"]
        label = "exact motion" if motion == "exact" else f"Δt {dt:g} s"
        se = math.sqrt(c.var() / c.size + exact_runs.var() / exact_runs.size)
        diff = (c.mean() - exact_runs.mean()) / se if motion != "exact" else 0.0
        suffix = "" if motion == "exact" else f" ({diff:+.1f} standard errors from exact)"
        lines.append(f"{label} {100 * c.mean():.2f} %{suffix}")
        if motion != "exact":
            off[dt] = diff
    # the largest time step from which on every smaller one is within 2 standard errors of exact motion
    within = [dt for dt in sorted(off) if all(abs(off[d]) < 2 for d in off if d <= dt)]
    from .theory import effective_width_point

    dt_ref, n_ref = REFERENCE
    v = MOWER_SPEED
    narrower = 100 * (1 - effective_width_point(n_ref, v, dt_ref) / effective_width_point(n_ref, v, 1e-12))
    return {
        "disc_hours": f"{disc['duration_s'].iloc[0] / 3600:g}",
        "disc_n_lo": str(int(disc["n"].min())),
        "disc_n_hi": str(int(disc["n"].max())),
        "exact_n": str(int(exact["n"].iloc[0])),
        "exact_hours": f"{exact['duration_s'].iloc[0] / 3600:g}",
        "disc_ref": f"{100 * _one(ref, 'disc_convergence.parquet', 'dt 0.1, n 5')['mean']:.1f}",
        "disc_span": f"{100 * spans.max():.2f}",
        "disc_sd": f"{100 * stats['std'].mean():.1f}",
        "disc_table": _markdown_table(["Δt", "N", "mean coverage after 2 h [%]", "standard error", "runs"], rows),
        "exact_lines": "; ".join(lines),
        "exact_narrower": f"{narrower:.2f}",
        "exact_within_dt": f"{max(within):g}" if within else "no time step",
    }


def _strategy_section(runs: pd.DataFrame, curves: pd.DataFrame, summary: pd.DataFrame, figures: Path) -> dict:
    curves = _curves(runs, curves, "strategies")
    for name in dict.fromkeys(summary["map"]):
        have = set(summary[summary["map"] == name]["strategy"])
        lacking = [strategy for strategy in ("random", "spiral", "boustrophedon", "greedy") if strategy not in have]
        if lacking:
            raise ReportError(f"strategy_summary.csv: no row for map {name!r}, strategy {lacking[0]!r}")
    rows = []
    for r in summary.itertuples():
        rows.append([f"`{r.map}`", f"`{r.strategy}`", str(r.runs), _hours(r.time_to_90_mean_s, 2),
                     _hours(r.time_to_99_mean_s, 2), _hours(r.bound_s, 2),
                     f"{r.efficiency:.2f}" if math.isfinite(r.efficiency) else "–",
                     "–" if not math.isfinite(r.overlap) else f"{r.overlap:.2f}"])
    table = _markdown_table(
        ["map", "strategy", "runs", "time to 90 % [h]", "time to 99 % [h]", "bound [h]", "efficiency", "overlap"],
        rows,
    )
    maps = []
    for name in dict.fromkeys(curves["map"]):  # maps whose curve the checkpoints resolve (>= 8 before the slowest 99 %)
        slowest = summary[summary["map"] == name]["time_to_99_mean_s"].max()
        if curves[(curves["map"] == name) & (curves["time_s"] <= slowest)]["time_s"].nunique() >= 8:
            maps.append(name)
    if not maps:
        raise ReportError("strategies_curves.parquet: no map has 8 checkpoints before its slowest mean time to 99 %")
    fig, axes = _figure(6 * len(maps), 4.5, ncols=len(maps))
    axes = np.atleast_1d(axes)
    for ax, name in zip(axes, maps):
        slowest = summary[summary["map"] == name]["time_to_99_mean_s"].max()
        for strategy, rows_ in curves[curves["map"] == name].groupby("strategy", sort=False):
            stats = rows_.groupby("time_s")["coverage"].mean()
            ax.plot(stats.index / 3600, 100 * stats, marker=".", markersize=3, label=strategy)
        ax.set_xlabel("time [h]")
        ax.set_ylabel("mean coverage [%]")
        ax.set_title(f"{name}: mean of the runs")
        ax.set_xlim(0, 1.2 * slowest / 3600)
    axes[0].legend()
    _save(fig, figures / "strategies.png")

    best = summary.loc[summary.groupby("map")["time_to_99_mean_s"].idxmin()]
    lines = []
    for r in best.itertuples():
        random = summary[(summary["map"] == r.map) & (summary["strategy"] == "random")].iloc[0]
        lines.append(
            f"on `{r.map}`, `{r.strategy}` reaches 99 % in {_hours(r.time_to_99_mean_s, 2)} h, "
            f"{random.time_to_99_mean_s / r.time_to_99_mean_s:.1f} times faster than `random` "
            f"({_hours(random.time_to_99_mean_s, 2)} h), at {100 * r.efficiency:.0f} % of the physical bound"
        )
    def t99(name: str, strategy: str) -> float:
        return float(summary[(summary["map"] == name) & (summary["strategy"] == strategy)]["time_to_99_mean_s"].iloc[0])

    names = list(dict.fromkeys(summary["map"]))
    greedy_gain = [t99(m, "random") / t99(m, "greedy") for m in names]
    spiral_loss = [t99(m, "spiral") / t99(m, "random") for m in names]
    lost = 1 - summary[summary["strategy"] == "boustrophedon"]["efficiency"]
    width, v = float(summary["swath_m"].iloc[0]), float(summary["v"].iloc[0])
    lanes = math.ceil(1.0 / width - 1e-9)  # lanes per metre row (lawnsim.planning.boustrophedon_route)
    return {
        "strategy_table": table,
        "strategy_winners": "; ".join(lines),
        "bous_lost_lo": f"{100 * lost.min():.0f}",
        "bous_lost_hi": f"{100 * lost.max():.0f}",
        "bous_lanes": str(lanes),
        "bous_spacing": f"{1 / lanes:g}",
        "greedy_gain_lo": f"{min(greedy_gain):.1f}",
        "greedy_gain_hi": f"{max(greedy_gain):.1f}",
        "spiral_loss_lo": f"{min(spiral_loss):.2f}",
        "spiral_loss_hi": f"{max(spiral_loss):.2f}",
        "strat_width_cm": f"{100 * width:g}",
        "strat_width_m": f"{width:g}",
        "strat_v": f"{v:g}",
        "strat_rate": f"{width * v:.3g}",
        "greedy_candidates": f"{STRATEGIES['greedy'].parameter('candidates'):g}",
    }


def _my_map_section(summary: pd.DataFrame) -> dict:
    two_hours = summary.dropna(subset=["coverage_2h_mean"]).drop_duplicates("map")
    for r in two_hours.itertuples():
        for column in ("coverage_2h_runs", "coverage_2h_sd", "coverage_2h_ci95"):
            if not math.isfinite(getattr(r, column)):
                raise ReportError(f"{_cell('my_map_summary.csv', r.Index)}: column {column}: empty, "
                                  "but coverage_2h_mean is given")
    sentences = [
        f"`{r.map}` {100 * r.coverage_2h_mean:.1f} % ± {100 * r.coverage_2h_sd:.1f} % "
        f"(mean ± sd of {int(r.coverage_2h_runs)} runs; the mean ± {100 * r.coverage_2h_ci95:.2f} %, 95 % CI)"
        for r in two_hours.itertuples()
    ]
    rows = [[f"`{r.map}`", f"`{r.model}`", f"{100 * r.level:g} %", _hours(r.time_mean_s, 2), _hours(r.time_median_s, 2),
             _hours(r.time_mean_s / REVISIT_DAYS)] for r in summary.itertuples()]
    realistic = summary[(summary["model"] == "disc+battery") & np.isclose(summary["level"], LEVEL)]
    answers = " and ".join(f"**{r.time_mean_s / 3600 / REVISIT_DAYS:.1f} h a day** on `{r.map}`"
                           for r in realistic.itertuples())
    for name in ("my_map", "comb_garden"):
        if not (realistic["map"] == name).any():
            raise ReportError(f"my_map_summary.csv: no row for map {name!r}, model 'disc+battery', level {LEVEL:g}")
    comb = realistic[realistic["map"] == "comb_garden"]
    spread = summary[np.isclose(summary["level"], LEVEL)].assign(cv=lambda f: f["time_sd_s"] / f["time_mean_s"])
    cv = spread.groupby("map")["cv"].max()
    return {
        "mm_two_hours": "; ".join(sentences),
        "mm_table": _markdown_table(["map", "model", "level", "mean time [h]", "median [h]",
                                     f"h/day for every {REVISIT_DAYS} days"], rows),
        "mm_answers": answers,
        "mm_cv_comb": f"{100 * cv.get('comb_garden', float('nan')):.0f}",
        "mm_cv_my": f"{100 * cv.get('my_map', float('nan')):.0f}",
        "mm_comb_mean": _hours(comb["time_mean_s"].iloc[0]),
        "mm_comb_median": _hours(comb["time_median_s"].iloc[0]),
    }



# -- the real mower, grass growth, the real garden ----------------------------------


def _needed(frame: pd.DataFrame, table: str, columns, why: str) -> None:
    """A ReportError naming the first row of ``frame`` (its index: the row of ``table``) that has an empty cell
    in one of ``columns``, which ``why`` needs."""
    for column in columns:
        empty = frame[column].isna()
        if empty.any():
            raise ReportError(f"{_cell(table, int(frame.index[np.flatnonzero(empty.to_numpy())[0]]))}: "
                              f"column {column}: empty, but {why}")


def _pm(value: float, half: float, digits: int = 2, sign: bool = False) -> str:
    """``value ± half`` (``half`` NaN: the value alone); "not reached" for an infinite value."""
    if not math.isfinite(value):
        return "not reached"
    text = f"{value:+.{digits}f}" if sign else f"{value:.{digits}f}"
    return text if not math.isfinite(half) else f"{text} ± {half:.{digits}f}"


def _rows_for(frame: pd.DataFrame, table: str, **where) -> pd.DataFrame:
    """The rows of ``frame`` with ``column == value`` for every ``where`` item, or a ReportError naming them."""
    mask = np.ones(len(frame), dtype=bool)
    for column, value in where.items():
        mask &= (frame[column] == value).to_numpy()
    if not mask.any():
        raise ReportError(f"{table}: no row for " + ", ".join(f"{c} {v!r}" for c, v in where.items()))
    return frame[mask]


def _variant_order(variants) -> list:
    """``idealised`` first, the preset last, the single factors between them in the table's order."""
    names = list(dict.fromkeys(variants))
    return [v for v in ("idealised",) if v in names] + [v for v in names if v not in ("idealised", "preset")] + \
        [v for v in ("preset",) if v in names]


def _realism_section(effects: pd.DataFrame, uncut: pd.DataFrame, calibration: pd.DataFrame,
                     strategies: pd.DataFrame, grounds: dict, figures: Path) -> dict:
    from .mowers import AUTOMOWER_310, AUTOMOWER_315, FIGURES

    # the presets' figures and their basis (lawnsim.mowers: source, derived, assumption, numerical)
    preset_rows = [[f"`{name}`", AUTOMOWER_310.figure_text(name), AUTOMOWER_315.figure_text(name),
                    AUTOMOWER_310.sources[name].split(":")[0]] for name in FIGURES]
    assumed = [name for name in FIGURES if AUTOMOWER_310.sources[name].startswith("assumption")]

    # 1. the effects of each factor
    names = list(dict.fromkeys(effects["map"]))
    table_rows, factor_lines, strip_lines, sums = [], [], [], {}
    for name in names:
        rows = effects[effects["map"] == name]
        for variant in ("idealised", "+ body", "preset"):
            _rows_for(rows, "realism_effects.csv", map=name, variant=variant)
        if name not in grounds:
            raise ReportError(f"realism_effects.csv: map {name!r} is not one of the report's maps")
        _needed(rows[rows["variant"] != "idealised"], "realism_effects.csv",
                ["t99_h_effect", "t99_h_effect_ci95", "uncut_24h_m2_effect", "uncut_24h_m2_effect_ci95"],
                "the variant is not the idealised mower")
        by = rows.set_index("variant")
        for variant in _variant_order(rows["variant"]):
            r = by.loc[variant]
            effect = variant != "idealised"
            table_rows.append([f"`{name}`", variant, _pct(r["ceiling"], 2), _pm(r["coverage_2h"], r["coverage_2h_ci95"]),
                               _pm(r["t99_h"], r["t99_h_ci95"]),
                               _pm(r["t99_h_effect"], r["t99_h_effect_ci95"], sign=True) if effect else "–",
                               _pm(r["uncut_24h_m2"], r["uncut_24h_m2_ci95"]),
                               _pm(r["uncut_24h_m2_effect"], r["uncut_24h_m2_effect_ci95"], sign=True)
                               if effect else "–"])
        factors = [v for v in _variant_order(rows["variant"]) if v.startswith("+ ") and v != "+ body"]
        parts = []
        for variant in factors:
            r = by.loc[variant]
            resolved = abs(r["t99_h_effect"]) > r["t99_h_effect_ci95"]
            parts.append(f"{variant[2:]} {_pm(r['t99_h_effect'], r['t99_h_effect_ci95'], sign=True)} h"
                         + ("" if resolved else " (not resolved)"))
        alone = sum(by.loc[v, "t99_h_effect"] for v in _variant_order(rows["variant"]) if v.startswith("+ "))
        preset = by.loc["preset"]
        interact = abs(preset["t99_h_effect"] - alone) > preset["t99_h_effect_ci95"]
        factor_lines.append(f"on `{name}` {', '.join(parts)}; all five together (the preset) "
                            f"{_pm(preset['t99_h_effect'], preset['t99_h_effect_ci95'], sign=True)} h against "
                            f"{alone:+.2f} h for the sum of the five alone ("
                            + ("outside the preset's interval: the factors interact" if interact else
                               "within the preset's interval") + ")")
        body = by.loc["+ body"]
        strip_lines.append(f"{(1 - body['ceiling']) * grounds[name].lawn_area:.1f} m² of `{name}` (a ceiling of "
                           f"{_pct(body['ceiling'], 2)} % of its {grounds[name].lawn_area:g} m²), and it adds "
                           f"{_pm(body['uncut_24h_m2_effect'], body['uncut_24h_m2_effect_ci95'], sign=True)} m² "
                           "to the lawn uncut after 24 h")

    # where the grass stays uncut after 24 h: the mean over the runs of each (map, variant)
    means = uncut.groupby(["map", "variant"], sort=False)[["uncut_m2", "uncut_strip_m2", "uncut_edge_band_m2",
                                                           "uncut_inside_m2"]].mean()
    uncut_lines = []
    for name in dict.fromkeys(uncut["map"]):
        for variant in ("preset", "preset, no edge pass"):
            _rows_for(uncut, "realism_uncut.csv", map=name, variant=variant)
        p, q = means.loc[(name, "preset")], means.loc[(name, "preset, no edge pass")]
        uncut_lines.append(f"on `{name}` the preset leaves {p['uncut_m2']:.2f} m² uncut, {p['uncut_strip_m2']:.2f} m² "
                           f"of it in the strip; in the edge band {p['uncut_edge_band_m2']:.2f} m² "
                           f"({q['uncut_edge_band_m2']:.2f} m² without the edge pass), inside "
                           f"{p['uncut_inside_m2']:.2f} m² ({q['uncut_inside_m2']:.2f} m²)")
    uncut_runs = int(uncut.groupby(["map", "variant"]).size().min())

    # 2. calibration: Husqvarna's timer table
    timer = calibration[calibration["comparison"].str.startswith("hours a day")]
    if timer.empty:
        raise ReportError("realism_calibration.csv: no row for comparison 'hours a day, Husqvarna timer table'")
    _needed(timer, "realism_calibration.csv", ["area_m2", "v", "runs", "hours_per_day", "hours_per_day_ci95",
                                               "husqvarna_hours_per_day", "ratio"], "comparison is the timer table")
    timer = timer.sort_values(["mower", "area_m2"], kind="stable")
    cal_rows = [[f"{r.area_m2:g} m² (`{r.map}`)", f"`{r.mower}`", f"{r.v:g}", _pm(r.hours_per_day, r.hours_per_day_ci95),
                 f"{r.husqvarna_hours_per_day:g}", f"{r.ratio:.3f}"] for r in timer.itertuples()]
    untuned = {p.name: _rows_for(timer, "realism_calibration.csv", mower=p.name) for p in (AUTOMOWER_310, AUTOMOWER_315)}
    tuned_name = f"{AUTOMOWER_310.name} (tuned v)"
    tuned = _rows_for(timer, "realism_calibration.csv", mower=tuned_name)
    at_tuning = _rows_for(untuned[AUTOMOWER_310.name], "realism_calibration.csv", area_m2=TUNED_ON_M2).iloc[0]
    tuned_v = float(tuned["v"].iloc[0])
    if not math.isclose(round(at_tuning["v"] * at_tuning["ratio"], 2), tuned_v):
        raise ReportError(f"realism_calibration.csv: the tuned speed {tuned_v:g} m/s is not the 310's "
                          f"{at_tuning['v']:g} m/s x its ratio {at_tuning['ratio']:.3f} at {TUNED_ON_M2} m²")
    predicted = tuned[tuned["area_m2"] != TUNED_ON_M2]

    def ratios(rows):
        return ", ".join(f"{r.ratio:.3f}" for r in rows.itertuples())

    # Sportelli et al. 2022: coverage after 1 h and 2 h
    field = calibration[calibration["comparison"].str.startswith("coverage, Sportelli")]
    if field.empty:
        raise ReportError("realism_calibration.csv: no row for comparison 'coverage, Sportelli et al. 2022'")
    _needed(field, "realism_calibration.csv", ["clock", "time_h", "coverage", "coverage_ci95", "sportelli", "ratio"],
            "comparison is Sportelli et al. 2022")
    published = field.groupby("time_h")["sportelli"].first()
    if set(published.index) != {1.0, 2.0}:
        raise ReportError("realism_calibration.csv: the Sportelli rows need time_h 1 and 2")
    field_rows = []
    cells = field.set_index(["map", "mower", "clock", "time_h"])
    order = field.drop_duplicates(["map", "mower"]).sort_values(["lawn_m2", "mower"], kind="stable")
    for r in order.itertuples():
        row = [f"`{r.map}`", f"{r.lawn_m2:g}", f"`{r.mower}`"]
        for clock, time_h in (("mowing only", 1.0), ("mowing only", 2.0), ("operating time", 2.0)):
            try:
                c = cells.loc[(r.map, r.mower, clock, time_h)]
            except KeyError:
                raise ReportError(f"realism_calibration.csv: no Sportelli row for map {r.map!r}, mower {r.mower!r}, "
                                  f"clock {clock!r}, time_h {time_h:g}") from None
            row.append(f"{_pm(c['coverage'], c['coverage_ci95'], 1)} ({c['ratio']:.2f})")
        field_rows.append(row)
    p310 = field[(field["mower"] == AUTOMOWER_310.name) & (field["clock"] == "mowing only")]
    smallest = p310[p310["lawn_m2"] == p310["lawn_m2"].min()].set_index("time_h")
    largest = p310[p310["lawn_m2"] == p310["lawn_m2"].max()].set_index("time_h")
    rate = -math.log(1 - published[1.0] / 100)  # [1/h] the exponential law through the 1 h figure
    swept = AUTOMOWER_310.cutting_width * AUTOMOWER_310.v * 3600  # [m²/h]

    # the calibration figure: hours a day against the lawn's area
    fig, ax = _figure(7, 4.5)
    for mower, rows_ in timer.groupby("mower", sort=False):
        ax.errorbar(rows_["area_m2"], rows_["hours_per_day"], yerr=rows_["hours_per_day_ci95"], marker="o", capsize=3,
                    label=f"lawnsim, {mower} ({rows_['v'].iloc[0]:g} m/s)")
    for mower in (AUTOMOWER_310.name, AUTOMOWER_315.name):
        rows_ = untuned[mower]
        ax.plot(rows_["area_m2"], rows_["husqvarna_hours_per_day"], "k--" if "310" in mower else "k:", linewidth=1,
                label=f"Husqvarna's timer table, {mower[-3:]}")
    ax.set_xlabel("lawn area [m²]")
    ax.set_ylabel("hours a day (99 % of the cuttable lawn every 2 days) [h]")
    ax.set_title("The presets against Husqvarna's timer table (95 % CI)")
    ax.legend(fontsize=8)
    _save(fig, figures / "calibration.png")

    # 3. the strategies with the preset
    strat_rows, ranking = [], []
    for name in dict.fromkeys(strategies["map"]):
        rows = strategies[strategies["map"] == name]
        with_edge = _rows_for(rows, "realism_strategies.csv", map=name, edge="edge pass")
        ranked = with_edge.sort_values("t99_h", kind="stable")
        text = []
        for k, r in enumerate(ranked.itertuples()):
            text.append(f"`{r.strategy}` {_pm(r.t99_h, r.t99_ci95_h)} h")
            if k + 1 < len(ranked):
                nxt = ranked.iloc[k + 1]
                half = math.hypot(np.nan_to_num(r.t99_ci95_h), np.nan_to_num(nxt["t99_ci95_h"]))
                text.append("<" if nxt["t99_h"] - r.t99_h > half else "≈")
        ranking.append(f"on `{name}` " + " ".join(text))
        for strategy in dict.fromkeys(ranked["strategy"]):
            one = rows[rows["strategy"] == strategy].set_index("edge")
            if "no edge pass" not in one.index:
                raise ReportError(f"realism_strategies.csv: no row for map {name!r}, strategy {strategy!r}, "
                                  "edge 'no edge pass'")
            e, o = one.loc["edge pass"], one.loc["no edge pass"]
            strat_rows.append([f"`{name}`", f"`{strategy}`", str(int(e["runs"])), _pm(e["t99_h"], e["t99_ci95_h"]),
                               _pm(o["t99_h"], o["t99_ci95_h"]),
                               _pm(e["uncut_cuttable_24h_m2"], e["uncut_cuttable_24h_ci95_m2"]),
                               _pm(o["uncut_cuttable_24h_m2"], o["uncut_cuttable_24h_ci95_m2"]),
                               _hours(3600 * e["t99_idealised_no_battery_h"], 2)])
    return {
        "rm_preset_table": _markdown_table(["figure", f"`{AUTOMOWER_310.name}`", f"`{AUTOMOWER_315.name}`", "basis"],
                                           preset_rows),
        "rm_assumed": ", ".join(f"`{name}`" for name in assumed),
        "rm_sourced": " and ".join(f"`{name}`" for name in FIGURES if AUTOMOWER_310.sources[name].startswith("source")),
        "rm_body_radius": f"{AUTOMOWER_310.body_radius:g}",
        "rm_edge_every": f"{AUTOMOWER_310.edge_every:g}",
        "rm_runs": str(int(effects["runs"].min())),
        "rm_effects_table": _markdown_table(
            ["map", "variant", "ceiling [%]", "coverage after 2 h [%]", "time to 99 % of the cuttable lawn [h]",
             "effect [h]", "uncut after 24 h [m²]", "effect [m²]"], table_rows),
        "rm_strip": "; ".join(strip_lines),
        "rm_factors": "; ".join(factor_lines),
        "rm_uncut_runs": str(uncut_runs),
        "rm_uncut": "; ".join(uncut_lines),
        "rm_cal_runs": str(int(timer["runs"].min())),
        "rm_cal_table": _markdown_table(["lawn", "mower", "v [m/s]", "hours a day [h] (95 % CI)",
                                         "Husqvarna [h]", "ratio"], cal_rows),
        "rm_ratios_310": ratios(untuned[AUTOMOWER_310.name]),
        "rm_ratios_315": ratios(untuned[AUTOMOWER_315.name]),
        "rm_areas": ", ".join(f"{a:g}" for a in untuned[AUTOMOWER_310.name]["area_m2"]),
        "rm_v_310": f"{at_tuning['v']:g}",
        "rm_tuned_on": str(TUNED_ON_M2),
        "rm_tuned_v": f"{tuned_v:g}",
        "rm_tuned_predicted": " and ".join(f"{r.ratio:.3f} at {r.area_m2:g} m² ({r.hours_per_day:.2f} h against "
                                           f"{r.husqvarna_hours_per_day:g} h)" for r in predicted.itertuples()),
        "rm_sportelli_1h": f"{published[1.0]:.2f}",
        "rm_sportelli_2h": f"{published[2.0]:.2f}",
        "rm_field_table": _markdown_table(["map", "lawn [m²]", "mower", "mowing only, 1 h [%] (ratio)",
                                           "mowing only, 2 h [%] (ratio)", "operating time, 2 h [%] (ratio)"],
                                          field_rows),
        "rm_small_lawn": f"`{smallest['map'].iloc[0]}`",
        "rm_small_1h": f"{smallest.loc[1.0, 'coverage']:.1f}",
        "rm_small_2h": f"{smallest.loc[2.0, 'coverage']:.1f}",
        "rm_small_ratios": f"{smallest.loc[1.0, 'ratio']:.2f} and {smallest.loc[2.0, 'ratio']:.2f}",
        "rm_large_lawn": f"`{largest['map'].iloc[0]}`",
        "rm_large_ratios": f"{largest.loc[1.0, 'ratio']:.2f} and {largest.loc[2.0, 'ratio']:.2f}",
        "rm_equivalent_m2": f"{swept / rate:.0f}",
        "rm_strategy_table": _markdown_table(
            ["map", "strategy", "runs", "to 99 % [h], edge pass", "no edge pass", "uncut after 24 h [m²], edge pass",
             "no edge pass", "idealised, no battery [h]"], strat_rows),
        "rm_ranking": "; ".join(ranking),
    }


def _growth_section(workload: pd.DataFrame, variants: pd.DataFrame, pixels: pd.DataFrame, rule_small: pd.DataFrame,
                    rule_mine: pd.DataFrame, preset: pd.DataFrame, figures: Path) -> dict:
    from .growth import ONE_THIRD, hours_summary

    # the section-4 rule, as the report computes it, must be the rule the growth table compares with
    rules = {"small_house": ("workload_summary.csv", rule_small),
             "my_map": ("my_map_summary.csv", rule_mine[rule_mine["map"] == "my_map"])}
    for name, (table, summary) in rules.items():
        row = _rows_for(workload, "growth_workload.csv", map=name)
        ours = summary[(summary["model"] == "disc+battery") & np.isclose(summary["level"], LEVEL)]
        ours = _one(ours, table, f"model 'disc+battery' at level {LEVEL:g}")["time_mean_s"] / 3600 / REVISIT_DAYS
        theirs = float(row["rule_99pc_2days_h"].iloc[0])
        if not math.isclose(ours, theirs, rel_tol=1e-9):
            raise ReportError(f"{_cell('growth_workload.csv', int(row.index[0]))}: column rule_99pc_2days_h: "
                              f"{theirs:g} h, but {table} gives {ours:g} h")
    rows, lines = [], []
    for r in workload.itertuples():
        rows.append([f"`{r.map}`", f"{r.lawn_area_m2:g}", f"**{r.hours_mean:.2f}** ({r.ci95_low:.2f}–{r.ci95_high:.2f}; "
                     f"runs {r.hours_q05:.2f}–{r.hours_q95:.2f})", f"{r.rule_99pc_2days_h:.2f}",
                     f"{r.husqvarna_310_h:.2f} / {r.husqvarna_315_h:.2f}",
                     f"{r.gardena_city_500_max_h:g} / {r.mcculloch_500_max_h:g}"])
        lines.append(f"{r.hours_mean / r.rule_99pc_2days_h:.2f} times the rule's hours and "
                     f"{r.hours_mean / r.husqvarna_310_h:.2f} times the Automower 310's on `{r.map}`")
    first = workload.iloc[0]
    for column in ("share", "cutting_height_mm", "growth_mm_per_day", "resolution_h", "runs"):
        if not (workload[column] == first[column]).all():
            raise ReportError(f"growth_workload.csv: column {column}: the maps differ; the report quotes one value")
    cut, rate, share = float(first["cutting_height_mm"]), float(first["growth_mm_per_day"]), float(first["share"])
    limit_mm = ONE_THIRD * cut

    def gap_days(cut_mm: float) -> float:  # [days] the longest a pixel may go uncut within the one-third rule
        return (ONE_THIRD - 1) * cut_mm / rate

    summary = hours_summary(variants, by=("cutting_height_mm", "share"))
    summary = summary.sort_values(["share", "cutting_height_mm"], kind="stable")
    var_rows = [[f"{r.cutting_height_mm:g}", f"{100 * r.share:g} %", f"{gap_days(r.cutting_height_mm):.2f}",
                 str(r.runs), f"{r.hours_mean:.2f} ({r.ci95_low:.2f}–{r.ci95_high:.2f})", f"{r.resolution_h:g}"]
                for r in summary.itertuples()]
    # the rule's own terms: a gap of REVISIT_DAYS days (the cutting height that allows it) and LEVEL of the lawn
    own = summary[np.isclose(summary["share"], LEVEL)]
    own = own.iloc[(own["cutting_height_mm"].map(gap_days) - REVISIT_DAYS).abs().argsort()[:1]]
    own = _one(own, "growth_variants.csv", f"share {LEVEL:g}").copy()
    rule_small_h = float(_rows_for(workload, "growth_workload.csv", map="small_house")["rule_99pc_2days_h"].iloc[0])

    # where the grass grows long: the time-averaged height of every pixel, and the share ever above the rule
    heights, long_lines = {}, []
    for name, part in pixels.groupby("map", sort=False):
        xs, ys = np.unique(part["x_m"]), np.unique(part["y_m"])
        step = float(np.min(np.diff(xs))) if xs.size > 1 else 1.0  # [m] the pixel side
        col = np.rint((part["x_m"].to_numpy() - xs[0]) / step).astype(np.int64)  # a column without lawn stays empty
        row = np.rint((part["y_m"].to_numpy() - ys[0]) / step).astype(np.int64)
        if col.max() > 10_000 or row.max() > 10_000:
            raise ReportError(f"growth_pixels.parquet: the pixels of map {name!r} do not lie on a grid")
        grid = np.full((row.max() + 1, col.max() + 1), np.nan)
        grid[row, col] = part["mean_height_mm"].to_numpy()
        heights[name] = (grid, (xs[0] - step / 2, xs[0] + (col.max() + 0.5) * step,
                                ys[0] - step / 2, ys[0] + (row.max() + 0.5) * step))
        long_lines.append(f"on `{name}` ({part['hours_per_day'].iloc[0]:g} h a day) the mean height is "
                          f"{part['mean_height_mm'].mean():.1f} mm, the tallest pixel {part['max_height_mm'].max():.0f} mm, "
                          f"and {_pct((part['max_height_mm'] > limit_mm).mean(), 0)} % of the lawn is taller than "
                          f"{limit_mm:g} mm at some moment")
    fig, axes = _figure(5.2 * len(heights), 4.6, ncols=len(heights))
    axes = np.atleast_1d(axes)
    top = max(np.nanmax(grid) for grid, _ in heights.values())
    for ax, (name, (grid, extent)) in zip(axes, heights.items()):
        image = ax.imshow(grid, origin="lower", extent=extent, cmap="YlGn", vmin=cut, vmax=top, interpolation="nearest")
        ax.set_title(f"{name}: time-averaged height [mm]")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
    fig.colorbar(image, ax=list(axes), shrink=0.8, label="mm")
    _save(fig, figures / "growth_heights.png")
    return {
        "gr_rate": f"{rate:g}",
        "gr_cut": f"{cut:g}",
        "gr_limit": f"{limit_mm:g}",
        "gr_share": f"{100 * share:g}",
        "gr_gap": f"{gap_days(cut):.2f}",
        "gr_runs": str(int(first["runs"])),
        "gr_resolution": f"{first['resolution_h']:g}",
        "gr_table": _markdown_table(["map", "lawn [m²]", f"growth model: {100 * share:g} % within the rule [h/day] "
                                     "(95 % CI; 5–95 % of runs)", f"rule: {100 * LEVEL:g} % every {REVISIT_DAYS} days "
                                     "[h/day]", "Husqvarna 310 / 315 [h/day]",
                                     "Gardena SILENO city / McCulloch ROB S, 500 m² models: at most [h/day]"], rows),
        "gr_ratios": "; ".join(lines),
        "gr_variants_table": _markdown_table(["cutting height [mm]", "share", "allowed gap [days]", "runs",
                                              "hours a day (95 % CI)", "resolution [h]"], var_rows),
        "gr_own_cut": f"{own['cutting_height_mm']:g}",
        "gr_own_gap": f"{gap_days(own['cutting_height_mm']):.2f}",
        "gr_own_share": f"{100 * own['share']:g}",
        "gr_own_hours": f"{own['hours_mean']:.1f}",
        "gr_rule_small": f"{rule_small_h:.1f}",
        "gr_long": "; ".join(long_lines),
        **_growth_preset(preset, workload),
    }


def _growth_preset(preset: pd.DataFrame, workload: pd.DataFrame) -> dict:
    """The workload of notebook 09's preset run (``growth_preset.csv``) beside the idealised mower's."""
    from .growth import hours_summary
    from .mowers import get_preset

    if preset["map"].nunique() != 1 or preset["mower"].nunique() != 1:
        raise ReportError("growth_preset.csv: the report quotes one map and one mower; the table has more")
    name, mower = str(preset["map"].iloc[0]), get_preset(str(preset["mower"].iloc[0]))
    ours = hours_summary(preset).iloc[0]
    ideal = _rows_for(workload, "growth_workload.csv", map=name).iloc[0]
    husqvarna = float(ideal["husqvarna_310_h"])
    return {
        "gp_map": name,
        "gp_mower": mower.title,
        "gp_runs": str(int(ours["runs"])),
        "gp_share": f"{100 * float(preset['share_of_cuttable'].iloc[0]):g}",
        "gp_cuttable": _pct(float(preset["cuttable_share"].iloc[0]), 1),
        "gp_strip": _pct(1 - float(preset["cuttable_share"].iloc[0]), 1),
        "gp_hours": f"{ours['hours_mean']:.2f}",
        "gp_ci": f"{ours['ci95_low']:.2f}–{ours['ci95_high']:.2f}",
        "gp_resolution": f"{ours['resolution_h']:g}",
        "gp_ideal": f"{ideal['hours_mean']:.2f}",
        "gp_ratio_ideal": f"{ours['hours_mean'] / ideal['hours_mean']:.2f}",
        "gp_husqvarna": f"{husqvarna:.2f}",
        "gp_ratio_husqvarna": f"{ours['hours_mean'] / husqvarna:.2f}",
    }


def _real_garden_section(summary: pd.DataFrame, runs: pd.DataFrame, maps_dir: Path) -> dict:
    import tomllib

    path = maps_dir / REAL_GARDEN
    try:
        own_cell = float(tomllib.loads(path.read_text(encoding="utf-8"))["cell_size"])
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError, KeyError, TypeError, ValueError) as err:
        raise ReportError(f"{path}: no readable cell_size ({type(err).__name__}: {err})") from None
    summary = summary.sort_values("cell_size_m", ascending=False, kind="stable")
    counts = runs.groupby(["experiment", "map"]).size()
    for experiment in ("2 h", "workload"):
        if experiment not in counts.index.get_level_values(0):
            raise ReportError(f"real_garden_runs.parquet: no runs of experiment {experiment!r}")
    rows = []
    for r in summary.itertuples():
        eff = r.boustrophedon_efficiency
        rows.append([f"{r.cell_size_m:g} m", f"{r.lawn_m2:g}", _pm(100 * r.coverage_2h_mean, 100 * r.coverage_2h_ci95, 1),
                     _pm(r.time_to_99_mean_h, r.time_to_99_ci95_h), _pm(r.hours_per_day, r.time_to_99_ci95_h / REVISIT_DAYS),
                     f"{eff:.2f}" if math.isfinite(eff) else "–"])
    own = summary[np.isclose(summary["cell_size_m"], own_cell)]
    own = _one(own, "real_garden_summary.csv", f"the garden's own cell size, {own_cell:g} m")
    if not math.isfinite(own["hours_per_day"]) or not math.isfinite(own["boustrophedon_efficiency"]):
        raise ReportError(f"real_garden_summary.csv: the row at {own_cell:g} m needs hours_per_day and "
                          "boustrophedon_efficiency")
    husqvarna = {model[-3:]: timer_hours(model, float(own["lawn_m2"])) for model in HUSQVARNA}
    coarse = summary.iloc[0]
    finest = summary.iloc[-1]
    coarse_map = read_map(path, cell_size=float(coarse["cell_size_m"]))
    regions = coarse_map.lawn_regions()
    reached = summary[np.isfinite(summary["hours_per_day"])]
    if reached.empty:
        raise ReportError("real_garden_summary.csv: no cell size reaches 99 %")
    return {
        "rg_runs_2h": str(int(counts.loc["2 h"].min())),
        "rg_runs_work": str(int(counts.loc["workload"].min())),
        "rg_sizes": ", ".join(f"{c:g}" for c in summary["cell_size_m"]),
        "rg_table": _markdown_table(["cell size", "lawn [m²]", "coverage after 2 h [%] (95 % CI)",
                                     "time to 99 % [h]", f"hours a day, {100 * LEVEL:g} % every {REVISIT_DAYS} days",
                                     "boustrophedon efficiency"], rows),
        "rg_own_cell": f"{own_cell:g}",
        "rg_own_lawn": f"{own['lawn_m2']:g}",
        "rg_own_cov": _pm(100 * own["coverage_2h_mean"], 100 * own["coverage_2h_ci95"], 1),
        "rg_own_hours": _pm(own["hours_per_day"], own["time_to_99_ci95_h"] / REVISIT_DAYS, 1),
        "rg_husqvarna_310": f"{husqvarna['310']:.1f}",
        "rg_husqvarna_315": f"{husqvarna['315']:.1f}",
        "rg_ratio_310": f"{own['hours_per_day'] / husqvarna['310']:.2f}",
        "rg_efficiency": f"{own['boustrophedon_efficiency']:.2f}",
        "rg_coarse": f"{coarse['cell_size_m']:g}",
        "rg_coarse_lawn": f"{coarse['lawn_m2']:g}",
        "rg_finest": f"{finest['cell_size_m']:g}",
        "rg_finest_lawn": f"{finest['lawn_m2']:g}",
        "rg_coarse_regions": str(regions.count),
        "rg_coarse_unreachable": f"{regions.unreachable_area:g}",
        "rg_cov_lo": f"{100 * summary['coverage_2h_mean'].min():.1f}",
        "rg_cov_hi": f"{100 * summary['coverage_2h_mean'].max():.1f}",
        "rg_coarse_reach": ("so 99 % is never reached there" if not math.isfinite(coarse["hours_per_day"])
                            else "yet 99 % is reached there"),
        "rg_hours_spread": f"{reached['hours_per_day'].max() - reached['hours_per_day'].min():.2f}",
        "rg_half_lo": f"{(reached['time_to_99_ci95_h'] / REVISIT_DAYS).min():.2f}",
        "rg_half_hi": f"{(reached['time_to_99_ci95_h'] / REVISIT_DAYS).max():.2f}",
        "rg_hours_lo": f"{reached['hours_per_day'].min():.1f}",
        "rg_hours_hi": f"{reached['hours_per_day'].max():.1f}",
        "rg_reached_from": f"{reached['cell_size_m'].max():g}",
        "rg_eff_lo": f"{summary['boustrophedon_efficiency'].min():.2f}",
        "rg_eff_hi": f"{summary['boustrophedon_efficiency'].max():.2f}",
    }
