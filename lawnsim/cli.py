"""The ``lawnsim`` command.

``lawnsim simulate MAP [--hours H | --minutes M | --seconds S] [--dt 0.1 | --exact] [--n 5]
[--strategy NAME] [--cutting-model point|disc] [--battery RUN,CHARGE] [--seed S] [--runs R]
[--checkpoints 30m,1h] [--plot DIR] [--json]``

``lawnsim compare MAP [MAP ...] [--strategies a,b] [--runs 100] [--hours 48] ...``: time to
90 % and 99 % coverage, efficiency against the physical bound and overlap of each strategy.

``lawnsim strategies``: one line per strategy, its name first.

``lawnsim report [--data data] [--maps maps] [--out report]``: the written report from the tables.

``lawnsim grow MAP [--weeks 4] [--hours-per-day 10] [--start 09:00] [--days mon-sun] [--growth 5.3]
[--cutting-height 30] [--runs R] [--find-hours SHARE] [--table FILE.csv] ...``: grass growth under a
mowing schedule, the share of the lawn within the one-third rule in steady state, or the least
hours a day that keep a share of it there.

Bad input (a missing or malformed map, parameters out of range, an unknown
option, a trapped robot) prints one line ``lawnsim: error: ...`` on stderr and
exits with status 2; nothing already written is left half-written.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from . import __version__
from .analysis import sample_sd
from .experiments import compare_strategies, run_many
from .files import atomic_write, write_table
from .maps import MapError, read_map
from .battery import Battery
from .strategies import STRATEGIES
from .defaults import CUTTING_MODELS, DEFAULT_CUTTING_WIDTH, DEFAULT_DT, DEFAULT_N, MOWER_SPEED
from .inputs import TrappedError
from .simulation import simulate

EXIT_USAGE = 2


class UsageError(Exception):
    """Bad input from the user: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, no usage dump
        raise UsageError(message)


def _non_negative(text: str) -> float:
    value = _number(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text}")
    return value


def _positive(text: str) -> float:
    value = _number(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text}")
    return value


def _battery(text: str) -> Battery:
    try:
        return Battery.parse(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


_UNITS = {"s": 1.0, "m": 60.0, "min": 60.0, "h": 3600.0}


def _times(text: str) -> list[float]:
    """Parse ``"30m,1h,5400"`` into seconds."""
    times = []
    for item in text.split(","):
        item = item.strip().lower()
        unit = next((u for u in ("min", "s", "m", "h") if item.endswith(u)), "")
        value = _non_negative(item[: len(item) - len(unit)] if unit else item)
        times.append(value * _UNITS.get(unit, 1.0))
    return times


def _whole(minimum: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {text}")
        return value

    parse.__name__ = "whole number"
    return parse


def _add_run_options(cmd, *, default_hours: float, default_runs: int, default_model: str) -> None:
    """Options shared by ``simulate`` and ``compare``: duration, motion, mower, seeds."""
    duration = cmd.add_mutually_exclusive_group()
    duration.add_argument("--hours", type=_non_negative, help=f"simulated time [h] (default {default_hours:g} h)")
    duration.add_argument("--minutes", type=_non_negative, help="simulated time [min]")
    duration.add_argument("--seconds", type=_non_negative, help="simulated time [s]")
    cmd.set_defaults(default_hours=default_hours)
    motion = cmd.add_mutually_exclusive_group()
    motion.add_argument("--dt", type=_positive, default=DEFAULT_DT, help="time step [s] (default %(default)s)")
    motion.add_argument("--exact", action="store_true", help="exact motion: straight to the wall, no time step")
    cmd.add_argument("--n", type=_whole(1), default=DEFAULT_N, help="pixels per metre (default %(default)s)")
    cmd.add_argument("--v", type=_positive, default=MOWER_SPEED, help="speed [m/s] (default %(default)s)")
    cmd.add_argument("--seed", type=_whole(0), default=None, help="master seed (default: fresh, printed)")
    cmd.add_argument("--runs", type=_whole(1), default=default_runs, help="independent runs (default %(default)s)")
    cmd.add_argument(
        "--cutting-model", choices=CUTTING_MODELS, default=default_model,
        help="point: the pixel of each trace point (the seed model); disc: a cutter --cutting-width wide "
        "(default %(default)s)",
    )
    cmd.add_argument(
        "--cutting-width", type=_positive, metavar="W",
        help=f"cutting width [m] of the disc model (default {DEFAULT_CUTTING_WIDTH})",
    )
    cmd.add_argument(
        "--battery", type=_battery, metavar="RUN_MIN,CHARGE_MIN",
        help="battery and charging station at the start, e.g. 70,60 (minutes of cutting, of charging)",
    )
    cmd.add_argument("--json", action="store_true", help="print one JSON object instead of text")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="lawnsim", description="Simulate a robotic lawnmower on a ground map.")
    parser.add_argument("--version", action="version", version=f"lawnsim {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)

    sim = commands.add_parser("simulate", help="simulate runs on a map and report the coverage")
    sim.add_argument("map", metavar="MAP", help="ground map CSV file (L lawn, O obstacle, S start)")
    _add_run_options(sim, default_hours=2.0, default_runs=1, default_model="point")
    sim.add_argument(
        "--strategy", choices=list(STRATEGIES), default="random", help="movement strategy (default %(default)s)",
    )
    sim.add_argument(
        "--checkpoints", type=_times, metavar="T,T,...",
        help="also report coverage at these times, e.g. 30m,1h,90m (units s, m, h; default s)",
    )
    sim.add_argument("--plot", metavar="DIR", type=Path, help="write map.png, trace.png, coverage.png of the last run")
    sim.set_defaults(handler=_simulate)

    comp = commands.add_parser(
        "compare", help="time to 90 %% and 99 %% coverage, efficiency and overlap of every strategy",
    )
    comp.add_argument("maps", metavar="MAP", nargs="+", help="ground map CSV files")
    _add_run_options(comp, default_hours=48.0, default_runs=100, default_model="disc")
    comp.add_argument(
        "--strategies", type=_strategy_list, default=list(STRATEGIES), metavar="NAME,NAME,...",
        help="strategies to compare (default: all)",
    )
    comp.set_defaults(handler=_compare)

    strategies = commands.add_parser("strategies", help="list the movement strategies")
    strategies.set_defaults(handler=_strategies)

    report = commands.add_parser("report", help="build report/report.md and its figures from the tables in data/")
    report.add_argument("--data", type=Path, default=Path("data"), help="folder of the result tables (default data)")
    report.add_argument("--maps", type=Path, default=Path("maps"), help="folder of the ground maps (default maps)")
    report.add_argument("--out", type=Path, default=Path("report"), help="output folder (default report)")
    report.set_defaults(handler=_report)
    _add_grow(commands)
    return parser


_SPANS = {"s": 1.0, "m": 60.0, "min": 60.0, "h": 3600.0, "d": 86400.0, "w": 604800.0}


def _span(text: str) -> float:
    """``"90m"``, ``"1h"``, ``"7d"``, ``"2w"`` or seconds -> seconds (>= 0)."""
    item = text.strip().lower()
    unit = next((u for u in ("min", "s", "m", "h", "d", "w") if item.endswith(u)), "")
    value = _non_negative(item[: len(item) - len(unit)] if unit else item)
    return value * _SPANS.get(unit, 1.0)


def _clock_time(text: str) -> float:
    """``"09:30"`` or ``"9.5"`` -> hours after midnight, in [0, 24)."""
    item = text.strip()
    if ":" in item:
        hours, _, minutes = item.partition(":")
        try:
            value = int(hours) + int(minutes) / 60
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a time of day: {text!r} (use e.g. 09:30)") from None
        if not 0 <= int(minutes) < 60:
            raise argparse.ArgumentTypeError(f"not a time of day: {text!r} (use e.g. 09:30)")
    else:
        value = _non_negative(item)
    if not 0 <= value < 24:
        raise argparse.ArgumentTypeError(f"must lie in [0, 24), got {text}")
    return value


def _share(text: str) -> float:
    value = _number(text)
    if not 0 < value <= 1:
        raise argparse.ArgumentTypeError(f"must lie in (0, 1], got {text}")
    return value


def _add_grow(commands) -> None:
    grow = commands.add_parser(
        "grow", help="grass growth under a mowing schedule: the lawn's height over weeks, the hours that keep it short",
    )
    grow.add_argument("map", metavar="MAP", help="ground map file")
    duration = grow.add_mutually_exclusive_group()
    duration.add_argument("--weeks", type=_positive, default=4.0, help="simulated weeks (default %(default)g)")
    duration.add_argument("--days", type=_positive, dest="run_days", metavar="DAYS", help="simulated days")
    grow.add_argument("--hours-per-day", type=_positive, default=10.0, metavar="H",
                      help="length of the daily mowing window [h], at most 24 (default %(default)g)")
    grow.add_argument("--start", type=_clock_time, default=9.0, metavar="HH:MM",
                      help="when the window opens (default 09:00)")
    grow.add_argument("--weekdays", default="all", metavar="DAYS",
                      help="days with a window, e.g. mon-fri or mon,wed,fri (default all)")
    grow.add_argument("--growth", type=_non_negative, default=5.3, metavar="MM_PER_DAY",
                      help="growth rate [mm/day]; with --temperatures the rate at 20 °C (default %(default)g)")
    grow.add_argument("--temperatures", type=Path, metavar="FILE",
                      help="daily mean temperatures [°C], one a line from day 0 (PACE Turf's growth potential)")
    grow.add_argument("--cutting-height", type=_positive, default=30.0, metavar="MM", help="(default %(default)g mm)")
    grow.add_argument("--max-height", type=_positive, default=150.0, metavar="MM",
                      help="cap on the height, an assumption (default %(default)g mm)")
    grow.add_argument("--start-height", type=_positive, metavar="MM", help="the lawn's height at the start "
                      "(default: the cutting height)")
    grow.add_argument("--burn-in", type=_span, default=7 * 86400.0, metavar="SPAN",
                      help="left out of the steady state, e.g. 7d (default 7d)")
    grow.add_argument("--sample-every", type=_span, default=3600.0, metavar="SPAN",
                      help="interval of the height samples, e.g. 1h or 15m (default 1h)")
    grow.add_argument("--runs", type=_whole(1), default=1, help="independent runs (default %(default)s)")
    grow.add_argument("--seed", type=_whole(0), default=None, help="master seed (default: fresh, printed)")
    grow.add_argument("--n", type=_whole(1), default=DEFAULT_N, help="pixels per metre (default %(default)s)")
    grow.add_argument("--v", type=_positive, default=MOWER_SPEED, help="speed [m/s] (default %(default)s)")
    grow.add_argument("--cutting-width", type=_positive, default=DEFAULT_CUTTING_WIDTH, metavar="W",
                      help="width of the cutting disc [m] (default %(default)s)")
    battery = grow.add_mutually_exclusive_group()
    battery.add_argument("--battery", type=_battery, default=Battery(), metavar="RUN_MIN,CHARGE_MIN",
                         help="battery (default 70,60)")
    battery.add_argument("--no-battery", action="store_true", help="a mower that never charges")
    grow.add_argument("--strategy", choices=[name for name, s in STRATEGIES.items() if s.exact], default="random",
                      help="movement strategy (default %(default)s)")
    grow.add_argument("--find-hours", type=_share, metavar="SHARE",
                      help="instead: the least hours a day that keep SHARE of the lawn within the one-third rule "
                      "at each day's worst moment (bisection over 0-24 h, per run)")
    grow.add_argument("--steps", type=_whole(1), default=9, help="halvings of the bisection (default %(default)s: "
                      "24/2^9 = 0.047 h)")
    grow.add_argument("--table", type=Path, metavar="FILE.csv", help="write the samples (or the search) as CSV")
    grow.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    grow.set_defaults(handler=_grow)


def _temperatures(path: Path) -> list[float]:
    """Daily mean temperatures from a file: one number a line (a first line that is not a number is a header)."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise UsageError(f"--temperatures {path}: {err.strerror}") from None
    except UnicodeDecodeError:
        raise UsageError(f"--temperatures {path}: not a text file") from None
    values = []
    for number, line in enumerate(text.splitlines(), start=1):
        item = line.split(",")[0].strip()
        if not item or item.startswith("#"):
            continue
        try:
            value = float(item)
        except ValueError:
            if not values and number == 1:
                continue  # a header
            raise UsageError(f"{path}, line {number}: not a temperature: {item!r}") from None
        if not math.isfinite(value):
            raise UsageError(f"{path}, line {number}: not a finite temperature: {item!r}")
        values.append(value)
    if not values:
        raise UsageError(f"--temperatures {path}: no temperatures in the file")
    return values


def _grow(args) -> int:
    from .growth import Grass, Schedule, grow, hours_for_share, hours_summary, steady_state

    ground = read_map(args.map)
    if args.table is not None and args.table.parent and not args.table.parent.is_dir():
        raise UsageError(f"--table {args.table}: the folder {args.table.parent} does not exist")
    duration_s = args.run_days * 86400.0 if args.run_days is not None else args.weeks * 604800.0
    if args.hours_per_day > 24:
        raise UsageError(f"--hours-per-day must be at most 24, got {args.hours_per_day:g}")
    if args.burn_in >= duration_s:
        raise UsageError(f"--burn-in {args.burn_in / 86400:g} d leaves nothing of a {duration_s / 86400:g}-day run")
    temps = _temperatures(args.temperatures) if args.temperatures is not None else None
    try:
        grass = Grass(args.growth, args.cutting_height, args.max_height, args.start_height, temps)
        schedule = Schedule(args.hours_per_day, args.start, args.weekdays)
    except ValueError as err:
        raise UsageError(_option_names(str(err))) from None
    mower = dict(n=args.n, v=args.v, strategy=args.strategy, cutting_width=args.cutting_width,
                 battery=None if args.no_battery else args.battery)
    progress = not args.json and sys.stderr.isatty()
    if args.find_hours is not None:
        table = hours_for_share(ground, args.find_hours, weeks=duration_s / 604800.0,
                                burn_in_days=args.burn_in / 86400.0, runs=args.runs, seed=args.seed, grass=grass,
                                start_hour=args.start, days=args.weekdays, steps=args.steps,
                                sample_every_s=args.sample_every, progress=progress, **mower)
        summary = hours_summary(table).iloc[0]
        if args.table is not None:
            write_table(table, args.table, sort_by=["run"])
        if args.json:
            columns = ["run", "seed", "hours_per_day", "hours_low", "achieved"]
            runs = [{k: _plain(v) for k, v in row.items()} for row in table[columns].to_dict(orient="records")]
            print(json.dumps({"map": str(args.map), "share": args.find_hours, "master_seed": table.attrs["master_seed"],
                              "runs": runs, "summary": {k: _plain(v) for k, v in summary.items()}}))
            return 0
        print(f"{ground.name}: {ground.lawn_area:g} m² of lawn; {100 * args.find_hours:g} % of it at most "
              f"{1.5 * args.cutting_height:g} mm tall (1.5 x {args.cutting_height:g} mm) at each day's worst moment, "
              f"growth {args.growth:g} mm/day; {args.runs} run(s), master seed {table.attrs['master_seed']}")
        for row in table.itertuples():
            print(f"run {row.run:3d}  seed {row.seed:10d}  {row.hours_per_day:6.3f} h/day  (share {row.achieved:.4f})")
        print(f"hours a day: mean {summary['hours_mean']:.3f}, 95 % CI {summary['ci95_low']:.3f} - "
              f"{summary['ci95_high']:.3f}, runs {summary['hours_q05']:.3f} - {summary['hours_q95']:.3f} "
              f"(5-95 %), resolution {summary['resolution_h']:.3f} h")
        if args.table is not None:
            print(f"wrote     {args.table}")
        return 0
    result = grow(ground, duration_s, schedule=schedule, grass=grass, runs=args.runs, seed=args.seed,
                  sample_every_s=args.sample_every, window_start_s=args.burn_in, progress=progress, **mower)
    steady = steady_state(result.samples, args.burn_in)
    if args.table is not None:
        write_table(result.samples, args.table, sort_by=["run", "time_s"])
    if args.json:
        print(json.dumps({"map": str(args.map), "master_seed": result.samples.attrs["master_seed"],
                          "steady_state": [{k: _plain(v) for k, v in row.items()}
                                           for row in steady.to_dict(orient="records")]}))
        return 0
    print(f"{ground.name}: {ground.lawn_area:g} m² of lawn, {duration_s / 86400:g} days, {schedule.hours_per_day:g} h "
          f"a day from {_hhmm(schedule.start_hour)} ({schedule.days_label}), growth {args.growth:g} mm/day, "
          f"cut to {args.cutting_height:g} mm; {args.runs} run(s), master seed {result.samples.attrs['master_seed']}")
    print(f"steady state after {args.burn_in / 86400:g} days, share of the lawn <= {1.5 * args.cutting_height:g} mm:")
    for row in steady.itertuples():
        print(f"run {row.run:3d}  seed {row.seed:10d}  mean {100 * row.within_mean:6.2f} %  daily low "
              f"{100 * row.within_daily_low:6.2f} %  worst {100 * row.within_worst:6.2f} %  mean height "
              f"{row.mean_mm:5.1f} mm  tallest {row.max_mm:5.1f} mm")
    if args.table is not None:
        print(f"wrote     {args.table}")
    return 0


def _plain(value):
    """A table value as JSON has it: NumPy scalars as Python ones, inf and NaN as null."""
    if hasattr(value, "item"):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _hhmm(hours: float) -> str:
    return f"{int(hours):02d}:{round(60 * (hours % 1)):02d}"


def _option_names(message: str) -> str:
    """A library message in the CLI's words: ``cutting_height_mm`` -> ``--cutting-height``."""
    for name, option in (("growth_mm_per_day", "--growth"), ("cutting_height_mm", "--cutting-height"),
                         ("max_height_mm", "--max-height"), ("start_height_mm", "--start-height"),
                         ("hours_per_day", "--hours-per-day"), ("start_hour", "--start"), ("days:", "--weekdays:")):
        message = message.replace(name, option)
    return message


def _report(args) -> int:
    from .report import build_report

    path = build_report(args.data, args.maps, args.out)
    print(f"wrote {path} and {path.parent / 'figures'}/")
    return 0


def _strategy_list(text: str) -> list[str]:
    names = [name.strip() for name in text.split(",") if name.strip()]
    unknown = [name for name in names if name not in STRATEGIES]
    if unknown or not names:
        raise argparse.ArgumentTypeError(
            f"unknown strategy {unknown[0] if unknown else text!r}; choose from {', '.join(STRATEGIES)}"
        )
    return names


def _strategies(args) -> int:
    for strategy in STRATEGIES.values():
        print(f"{strategy.name}  {strategy.description}")
    return 0


def _mower_options(args) -> dict:
    if args.cutting_width is not None and args.cutting_model != "disc":
        raise UsageError("--cutting-width goes with --cutting-model disc")
    return dict(
        dt=None if args.exact else args.dt, n=args.n, v=args.v, cutting_model=args.cutting_model,
        cutting_width=args.cutting_width, battery=args.battery,
    )


def _compare(args) -> int:
    grounds = [read_map(path) for path in args.maps]
    duration_s = _duration_s(args)
    options = _mower_options(args)
    tables = [
        compare_strategies(ground, duration_s, strategies=args.strategies, runs=args.runs, seed=args.seed,
                           progress=not args.json and sys.stderr.isatty(), **options)
        for ground in grounds
    ]
    table = pd.concat(tables, ignore_index=True)
    if args.json:
        print(table.replace({np.inf: None}).to_json(orient="records"))
        return 0
    width = table["swath_m"].iloc[0]
    motion = "exact motion" if args.exact else f"dt {args.dt:g} s"
    print(f"{args.cutting_model} cutter {width:g} m wide, v {args.v:g} m/s, {motion}, n {args.n}, "
          f"{duration_s / 3600:g} h runs, master seed {table['master_seed'].iloc[0]}"
          + ("" if args.battery is None else f", battery {args.battery.label()}"))
    shown = table.assign(
        t90_h=table["time_to_90_mean_s"] / 3600,
        t99_h=table["time_to_99_mean_s"] / 3600,
        bound_h=table["bound_s"] / 3600,
        reached=table["reached_99"].astype(str) + "/" + table["runs"].astype(str),
    )[["map", "strategy", "runs", "t90_h", "t99_h", "reached", "bound_h", "efficiency", "overlap"]]
    print(shown.to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``lawnsim`` console script; returns the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        return args.handler(args)
    except (UsageError, MapError, TrappedError, ValueError, OSError) as err:
        print(f"lawnsim: error: {_one_line(err)}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("lawnsim: interrupted", file=sys.stderr)
        return 130


def _one_line(err: BaseException) -> str:
    text = str(err) or type(err).__name__
    return " ".join(text.split())


def _duration_s(args) -> float:
    if args.seconds is not None:
        return args.seconds
    if args.minutes is not None:
        return args.minutes * 60.0
    return (args.default_hours if args.hours is None else args.hours) * 3600.0


def _simulate(args) -> int:
    ground = read_map(args.map)
    duration_s = _duration_s(args)
    if args.plot is not None:
        _check_writable_dir(args.plot)
    checkpoints = sorted(set(args.checkpoints or []) | {duration_s})
    model = dict(_mower_options(args), strategy=args.strategy)
    table = run_many(
        ground, duration_s, runs=args.runs, seed=args.seed, checkpoints_s=checkpoints,
        progress=not args.json and sys.stderr.isatty(), **model,
    )
    by_time = table.groupby("time_s")["coverage"]
    final = table[table["time_s"] == duration_s]
    coverages = final["coverage"].to_numpy()
    summary = {
        "map": str(args.map),
        "name": ground.name,
        "width_m": ground.width,
        "height_m": ground.height,
        "lawn_area_m2": ground.lawn_area,
        "strategy": args.strategy,
        "cutting_model": args.cutting_model,
        "cutting_width": None if args.cutting_model == "point" else float(final["cutting_width"].iloc[0]),
        "battery": None if args.battery is None else [args.battery.run_min, args.battery.charge_min],
        "motion": "exact" if args.exact else "stepped",
        "duration_s": duration_s,
        "dt": None if args.exact else args.dt,
        "n": args.n,
        "v": args.v,
        "runs": args.runs,
        "seed": table.attrs["master_seed"],
        "seeds": final["seed"].tolist(),
        "mean_coverage": float(coverages.mean()),
        "std_coverage": sample_sd(coverages),
        "min_coverage": float(coverages.min()),
        "max_coverage": float(coverages.max()),
        "coverages": coverages.tolist(),
        "checkpoints": [
            {"time_s": float(t), "mean_coverage": float(c.mean()), "std_coverage": sample_sd(c.to_numpy())}
            for t, c in by_time
        ],
    }
    if args.plot is not None:
        last = simulate(ground, duration_s, seed=summary["seeds"][-1], **model)
        summary["plots"] = [str(p) for p in _write_plots(last, args.plot)]
    if args.json:
        print(json.dumps(summary))
    else:
        print(_text_report(summary))
    return 0


def _clock(seconds: float) -> str:
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{int(hours)}:{int(minutes):02d}:{secs:04.1f}" if secs % 1 else f"{int(hours)}:{int(minutes):02d}:{int(secs):02d}"


def _text_report(s: dict) -> str:
    lines = [
        f"map       {s['map']}: {s['width_m']} x {s['height_m']} m, {s['lawn_area_m2']} m² of lawn",
        f"model     {s['strategy']}, v {s['v']:g} m/s, "
        + ("exact motion" if s["dt"] is None else f"dt {s['dt']:g} s")
        + f", n {s['n']} pixels/m, "
        + ("point cutter" if s["cutting_model"] == "point" else f"disc cutter {s['cutting_width']:g} m")
        + ("" if s["battery"] is None else ", battery {:g} min / charge {:g} min".format(*s["battery"])),
        f"time      {s['duration_s']:g} s ({s['duration_s'] / 3600:.3g} h), {s['runs']} run(s), seed {s['seed']}",
    ]
    if len(s["checkpoints"]) > 1:
        for c in s["checkpoints"]:
            spread = f" ± {100 * c['std_coverage']:.2f}" if s["runs"] > 1 else ""
            lines.append(f"at {_clock(c['time_s']):>9} {100 * c['mean_coverage']:6.2f}{spread} %")
    if s["runs"] == 1:
        lines.append(f"coverage  {100 * s['mean_coverage']:.2f} %")
    else:
        lines.append(
            f"coverage  mean {100 * s['mean_coverage']:.2f} %, sd {100 * s['std_coverage']:.2f} %, "
            f"min {100 * s['min_coverage']:.2f} %, max {100 * s['max_coverage']:.2f} %"
        )
    for path in s.get("plots", []):
        lines.append(f"wrote     {path}")
    return "\n".join(lines)


def _check_writable_dir(directory: Path) -> None:
    if directory.exists() and not directory.is_dir():
        raise UsageError(f"--plot {directory}: not a directory")
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise UsageError(f"--plot {directory}: cannot create the directory: {err.strerror}") from None
    if not os.access(directory, os.W_OK):
        raise UsageError(f"--plot {directory}: the directory is not writable")


def _write_plots(result, directory: Path) -> list[Path]:
    """Write map.png, trace.png and coverage.png, each atomically (temp file, then rename)."""
    from matplotlib.figure import Figure

    from .plotting import plot_coverage, plot_map, plot_trace

    written = []
    for name, plot, arg in (
        ("map.png", plot_map, result.ground),
        ("trace.png", plot_trace, result),
        ("coverage.png", plot_coverage, result),
    ):
        fig = Figure(figsize=(7, 7), layout="constrained")
        plot(arg, ax=fig.add_subplot())
        path = directory / name
        with atomic_write(path, "wb") as handle:
            fig.savefig(handle, format="png", dpi=120, metadata={"Software": None})
        written.append(path)
    return written


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
