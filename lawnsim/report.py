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
)
MAP_NAMES = ("simple", "small_house", "my_map", "comb_garden")
REFERENCE = (0.1, 5)  # the assignment's (dt [s], N)
REVISIT_DAYS = 2  # the workload criterion's revisit interval (see notebooks/04-workload.ipynb)
LEVEL = 0.99  # "every spot": the coverage level of the workload criterion
ASSUMED_GROWTH_MM_PER_DAY = 5.0  # [mm/day] an assumption, in the busiest weeks (see the workload section)
HUSQVARNA = ("Automower 310", "Automower 315")  # the timer tables compared with (lawnsim.analysis.TIMER_TABLES)
HUSQVARNA_BRACKET = (500, 750)  # [m²] the table's areas around small_house's


# What each column the report reads must hold:
TEXT = "text"  # a value (any text)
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

