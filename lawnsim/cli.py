"""The ``lawnsim`` command.

``lawnsim simulate MAP [--hours H | --minutes M | --seconds S] [--dt 0.1 | --exact] [--n 5]
[--strategy NAME] [--cutting-model point|disc] [--battery RUN,CHARGE] [--seed S] [--runs R]
[--checkpoints 30m,1h] [--plot DIR] [--json]`` and the driving options ``[--bounce
uniform|reflect|turn] [--bounce-jitter DEG] [--turn-range LO,HI] [--turn-rate PER_M]
[--curvature PER_M] [--heading-noise RAD_PER_SQRT_M] [--slip RATE,LENGTH,FACTOR]
[--turn-speed DEG_PER_S]`` (``docs/model.md``, "Driving").

``lawnsim compare MAP [MAP ...] [--strategies a,b] [--runs 100] [--hours 48] ...``: time to
90 % and 99 % coverage, efficiency against the physical bound and overlap of each strategy.
With ``--exact`` and no ``--strategies``, the strategies that need a time step are left out
(one line on stderr says which).

``lawnsim strategies``: one line per strategy, its name first.

``lawnsim report [--data data] [--maps maps] [--out report]``: the written report from the tables.

``lawnsim grow MAP [--weeks 4] [--hours-per-day 10] [--start 09:00] [--days mon-sun] [--growth 5.3]
[--cutting-height 30] [--runs R] [--find-hours SHARE] [--table FILE.csv] ...``: grass growth under a
mowing schedule, the share of the lawn within the one-third rule in steady state, or the least
hours a day that keep a share of it there. It takes the mower options of ``simulate``:
``[--mower NAME] [--body-radius R] [--edge-every K]`` and the driving options, parsed as
``simulate`` parses them (an option given on the command line overrides the preset's); the
motion is always exact and the cutter the disc.

Bad input (a missing or malformed map, parameters out of range, an unknown
option, a trapped robot, a job too large for the memory) prints one line
``lawnsim: error: ...`` on stderr, naming the option as it was typed, and exits
with status 2; nothing already written is left half-written. Ctrl-C prints
``lawnsim: interrupted`` and exits with status 130, wherever it comes: in a run,
while plots or the report are written (nothing half-written), while the
arguments are parsed or NumPy and numba are imported (this module imports only
the standard library at the top, and sets ``sys.excepthook`` first thing for the
command) -- all but the first few tens of milliseconds, while Python itself
starts and finds the package.

Durations and sizes are checked here, in the user's terms, before the library is
called; the library checks them again in its own terms.
"""

from __future__ import annotations

import os
import sys

EXIT_USAGE = 2
EXIT_INTERNAL = 1  # a bug in lawnsim (still one line; LAWNSIM_TRACEBACK=1 shows the traceback)
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as a shell reports a process stopped by Ctrl-C
EXIT_BROKEN_PIPE = 1  # stdout closed early (``lawnsim strategies | head -1``): no message


def _interrupted_before_main(kind, value, traceback, _previous=sys.excepthook):
    """Ctrl-C before :func:`main` could catch it (while this module's imports run): one line, 130."""
    if not issubclass(kind, KeyboardInterrupt):
        return _previous(kind, value, traceback)
    try:
        sys.stdout.flush()
        print("lawnsim: interrupted", file=sys.stderr, flush=True)
    finally:
        os._exit(EXIT_INTERRUPTED)


def _run_as_command() -> bool:
    """Whether this process is the ``lawnsim`` command (console script or ``python -m lawnsim``)."""
    path = (getattr(sys, "argv", None) or [""])[0]
    name = os.path.basename(path)
    return name in ("lawnsim", "lawnsim.exe") or (name == "__main__.py" and os.path.basename(os.path.dirname(path)) == "lawnsim")


if _run_as_command():  # first thing: the imports below take tens of milliseconds
    sys.excepthook = _interrupted_before_main

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import re  # noqa: E402
import warnings  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import NamedTuple  # noqa: E402

from .options import MOWER_OPTIONS  # noqa: E402  (the standard library's only, as units)
from .units import WITH_UNIT, DurationError, parse_duration  # noqa: E402
from .units import shown as _shown  # noqa: E402


class UsageError(Exception):
    """Bad input from the user: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, no usage dump
        if message.endswith("expected one argument"):
            message += " (write a value that starts with '-' as --option=VALUE)"
        raise UsageError(message)


# -- numbers, durations, paths -------------------------------------------------------------

_UNIT_NAMES = {"s": "seconds", "min": "minutes", "h": "hours", "m": "metres", "m/s": "metres a second"}


def _number(text: str, unit: str = "") -> float:
    """A finite number; the message says what is wrong, in the option's unit."""
    try:
        value = float(text)
    except ValueError:
        hint = ""
        if unit and WITH_UNIT.match(text):
            hint = f" (give the number alone: the unit is {_UNIT_NAMES.get(unit, unit)})"
        raise argparse.ArgumentTypeError(f"not a number: {_shown(text)}{hint}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text.strip()[:40]}")
    return value


def _positive(unit: str):
    def parse(text: str) -> float:
        value = _number(text, unit)
        if value <= 0:
            raise argparse.ArgumentTypeError(f"must be > 0 {unit}, got {text.strip()}".replace("  ", " "))
        return value

    parse.__name__ = "number"
    return parse


class Time(NamedTuple):
    """A time as the user typed it, and in seconds (converted exactly: ``1.1h`` is 3960 s)."""

    text: str
    seconds: float


def _positive_or_zero(unit: str):
    """A finite number >= 0 in ``unit`` (a body radius of 0 is a point)."""
    def parse(text: str) -> float:
        value = _number(text, unit)
        if value < 0:
            raise argparse.ArgumentTypeError(f"must be >= 0, got {text.strip()[:40]}")
        return value

    parse.__name__ = f"number of {_UNIT_NAMES.get(unit, unit)}"
    return parse


def _duration_in(unit: str | None = None):
    """The type of a duration option: :func:`lawnsim.units.parse_duration` (``unit``: a bare number of it)."""
    def parse(text: str) -> float:
        try:
            return parse_duration(text, unit)
        except DurationError as err:
            raise argparse.ArgumentTypeError(str(err)) from None

    parse.__name__ = "time"
    return parse


def _time_in(unit: str):
    """The type of ``--hours``, ``--minutes``, ``--seconds``: a number >= 0 of ``unit``, and the text typed."""
    seconds = _duration_in(unit)

    def parse(text: str) -> Time:
        return Time(text.strip(), seconds(text))

    parse.__name__ = "time"
    return parse


def _times(text: str) -> list[Time]:
    """Parse ``"30m,1h,5400"`` (:func:`lawnsim.units.parse_duration` for each; seconds by default)."""
    seconds = _duration_in()
    times = []
    for item in text.split(","):
        item = item.strip()
        if not item:
            raise argparse.ArgumentTypeError(f"an empty time in {_shown(text)}")
        times.append(Time(item, seconds(item)))
    return times


def _whole(minimum: int, maximum: int | None = None, what: str = ""):
    def parse(text: str) -> int:
        digits = text.strip()
        if len(digits) > 100:
            raise argparse.ArgumentTypeError(f"far too large: {_shown(text)}")
        try:
            value = int(digits)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a whole number: {_shown(text)}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {digits}")
        if maximum is not None and value > maximum:
            raise argparse.ArgumentTypeError(f"must be at most {maximum:,}{what}, got {digits}")
        return value

    parse.__name__ = "whole number"
    return parse


def _battery(text: str):
    """``RUN_MIN,CHARGE_MIN`` in minutes -> :class:`lawnsim.Battery`."""
    from .battery import Battery

    parts = text.split(",")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"expected RUN_MIN,CHARGE_MIN in minutes, e.g. 70,60; got {_shown(text)}")
    values = []
    for name, part in zip(("RUN_MIN", "CHARGE_MIN"), parts):
        try:
            values.append(_number(part, "min"))
        except argparse.ArgumentTypeError as err:
            raise argparse.ArgumentTypeError(f"{name}: {err}") from None
    try:
        return Battery(*values)
    except ValueError as err:
        message = str(err).replace("battery run_min", "RUN_MIN").replace("battery charge_min", "CHARGE_MIN")
        raise argparse.ArgumentTypeError(message) from None


def _path(text: str) -> Path:
    if not text.strip():
        raise argparse.ArgumentTypeError("an empty path")
    return Path(text)


def _strategy_list(text: str) -> list[str]:
    from .strategies import STRATEGIES

    names = [name.strip() for name in text.split(",")]
    if "" in names:
        raise argparse.ArgumentTypeError(f"an empty strategy name in {_shown(text)}")
    unknown = [name for name in names if name not in STRATEGIES]
    if unknown:
        raise argparse.ArgumentTypeError(
            f"unknown strategy {_shown(unknown[0])}; choose from {', '.join(STRATEGIES)}"
        )
    return list(dict.fromkeys(names))


# -- the parser --------------------------------------------------------------------------


def _add_run_options(cmd, *, default_hours: float, default_runs: int, default_model: str) -> None:
    """Options shared by ``simulate`` and ``compare``: duration, motion, mower, seeds."""
    from .defaults import DEFAULT_DT, DEFAULT_N, MOWER_SPEED
    from .options import add_cli_options
    from .seeds import MAX_RUNS, SEED_LIMIT

    duration = cmd.add_mutually_exclusive_group()
    duration.add_argument("--hours", type=_time_in("h"), help=f"simulated time [h] (default {default_hours:g} h)")
    duration.add_argument("--minutes", type=_time_in("min"), help="simulated time [min]")
    duration.add_argument("--seconds", type=_time_in("s"), help="simulated time [s]")
    cmd.set_defaults(default_hours=default_hours)
    motion = cmd.add_mutually_exclusive_group()
    motion.add_argument("--dt", type=_positive("s"), default=DEFAULT_DT, help="time step [s] (default %(default)s)")
    motion.add_argument("--exact", action="store_true", help="exact motion: straight to the wall, no time step")
    cmd.add_argument("--n", type=_whole(1), default=None,
                     help=f"pixels per metre (default {DEFAULT_N}, or the fewest above it that put a whole number "
                          "in a cell of the map)")
    cmd.add_argument("--v", type=_positive("m/s"), default=MOWER_SPEED, help="speed [m/s] (default %(default)s)")
    cmd.add_argument("--seed", type=_whole(0, SEED_LIMIT - 1, " (seeds are 32-bit)"), default=None,
                     help="master seed of the runs, as lawnsim.run_many's seed (default: fresh, printed); each run "
                     "has its own seed, derived from it, which the output names for lawnsim.simulate(..., seed=)")
    cmd.add_argument("--runs", type=_whole(1, MAX_RUNS, " runs per call"), default=default_runs,
                     help=f"independent runs, at most {MAX_RUNS:,} (default %(default)s)")
    add_cli_options(cmd, ("cutting_model", "cutting_width", "body_radius", "edge_every"),
                    defaults={"cutting_model": default_model})
    cmd.add_argument(
        "--battery", type=_battery, metavar="RUN_MIN,CHARGE_MIN",
        help="battery and charging station at the start, e.g. 70,60 (minutes of cutting, of charging)",
    )
    _add_driving_options(cmd)
    _add_mower_option(cmd)
    cmd.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    _add_quiet_option(cmd)


def _add_quiet_option(cmd) -> None:
    cmd.add_argument("--quiet", action="store_true",
                     help="no progress (by default: a bar on a terminal, else a line on stderr every 10 s, for jobs "
                     "longer than a few seconds)")


def _add_driving_options(cmd) -> None:
    """The driving options (lawnsim.driving; docs/model.md, "Driving"), each off by default."""
    from .options import DRIVING_OPTIONS, add_cli_options

    group = cmd.add_argument_group("driving (docs/model.md, \"Driving\"; every option off by default)")
    add_cli_options(group, DRIVING_OPTIONS)


def _add_mower_option(cmd) -> None:
    from .mowers import PRESETS

    cmd.add_argument(
        "--mower", choices=list(PRESETS), metavar="NAME",
        help=f"a real mower's options, each with its source (lawnsim.mowers; {', '.join(PRESETS)}): cutter, body, "
        "speed, battery, bounce, turning speed, motion noise, edge pass, exact motion and --n 10; an option given "
        "on the command line overrides the preset's",
    )


# the CLI's options a preset sets (their dests are the library's names; --dt/--exact give dt)
_PRESET_DESTS = ("n", "v", "cutting_model", "cutting_width", "battery", *MOWER_OPTIONS)


def _apply_mower(parser, argv: list[str], args) -> None:
    """Fill in the options of ``--mower NAME`` that the command line does not give itself.

    An option typed on the command line (in any spelling argparse accepts) overrides the
    preset's; the preset's options that go only with one so overridden are dropped with it
    (:func:`lawnsim.mowers.merge_options`), and ``simulate --strategy boustrophedon`` (a planned
    route) takes none of the preset's driving options."""
    from .mowers import get_preset

    preset = get_preset(args.mower)
    sub = next(action.choices[args.command] for action in parser._actions
               if isinstance(action, argparse._SubParsersAction))
    given = _given_dests(sub, argv[argv.index(args.command) + 1:])
    overrides = {name: getattr(args, name) for name in _PRESET_DESTS if name in given}
    if "dt" in given or "exact" in given:
        overrides["dt"] = None if args.exact else args.dt
    merged = preset.options(strategy=getattr(args, "strategy", None), **overrides)
    for name in _PRESET_DESTS:
        setattr(args, name, merged.get(name, sub.get_default(name)))
    args.exact = merged["dt"] is None
    if not args.exact:
        args.dt = merged["dt"]
    args.mower_preset = preset


def _given_dests(sub, argv: list[str]) -> set[str]:
    """The dests of the options on ``argv``: ``sub`` parses it again with every default suppressed."""
    saved = [(action, action.default) for action in sub._actions]
    saved_defaults = dict(sub._defaults)
    try:
        for action, _ in saved:
            action.default = argparse.SUPPRESS
        sub._defaults.clear()
        return set(vars(sub.parse_args(argv)))
    finally:
        for action, default in saved:
            action.default = default
        sub._defaults.update(saved_defaults)


def _driving_options(args) -> dict:
    """The driving options of the command line, as keyword arguments of simulate/run_many.

    Checked once a command: each flag's value by argparse (through :data:`lawnsim.options.OPTIONS`),
    the rules that join two of them here, in the flags' names."""
    if not hasattr(args, "checked_driving"):
        from .driving import driving_settings
        from .options import DRIVING_OPTIONS

        if args.bounce_jitter is not None and args.bounce != "reflect":
            raise UsageError("--bounce-jitter goes with --bounce reflect")
        if args.turn_range is not None and args.bounce != "turn":
            raise UsageError("--turn-range goes with --bounce turn")
        options = {name: getattr(args, name) for name in DRIVING_OPTIONS}
        args.checked_driving = options, driving_settings(**options)
    return dict(args.checked_driving[0])


def _driving_settings(args):
    """The checked :class:`lawnsim.driving.Driving` of the command line."""
    _driving_options(args)
    return args.checked_driving[1]


_MAP_HELP = ("ground map file: .csv squares (L lawn, O obstacle, S start), .toml garden outlines or .png picture "
             "(maps/README.md)")
_COMPARE_COLUMNS = """columns: runs (runs of the strategy: a planned route, boustrophedon, draws no random number, so one
run is its exact answer), t90_h and t99_h (mean hours to 90 % and 99 % of the lawn cut), reached (runs
that reached 99 % within the run's length, of runs), bound_h (the physical bound: lawn area / (cutting
width x v), in hours, the least time cutting the lawn once can take), efficiency (bound_h / t99_h, 1 at
best), overlap (distance driven by 99 % x cutting width / lawn area: how many times the lawn was
driven over; without a battery 1 / efficiency)."""


def _add_cell_option(cmd) -> None:
    cmd.add_argument(
        "--cell", type=_positive("m"), metavar="M",
        help="cell size [m]: CSV squares' side (default 1), TOML rasterisation (default the file's or 0.1), "
        "PNG resampling (default one pixel)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The ``lawnsim`` argument parser (it imports the strategy registry, hence NumPy and numba)."""
    from .strategies import STRATEGIES

    parser = _Parser(prog="lawnsim", description="Simulate a robotic lawnmower on a ground map.")
    parser.add_argument("--version", action="version", version=f"lawnsim {_version()}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)

    sim = commands.add_parser("simulate", help="simulate runs on a map and report the coverage")
    sim.add_argument("map", metavar="MAP", type=_path, help=_MAP_HELP)
    _add_cell_option(sim)
    _add_run_options(sim, default_hours=2.0, default_runs=1, default_model="point")
    sim.add_argument(
        "--strategy", choices=list(STRATEGIES), default="random", help="movement strategy (default %(default)s)",
    )
    sim.add_argument(
        "--checkpoints", type=_times, metavar="T,T,...",
        help="also report coverage at these times, e.g. 30m,1h,90m (units s, m or min, h, d, w; default s)",
    )
    sim.add_argument("--plot", metavar="DIR", type=_path,
                     help="write map.png, trace.png, coverage.png of the last run")
    sim.set_defaults(handler=_simulate)

    comp = commands.add_parser(
        "compare", help="time to 90 %% and 99 %% coverage, efficiency and overlap of every strategy",
        description="Time to 90 % and 99 % coverage, efficiency against the physical bound and overlap of each "
        "movement strategy on each map.", epilog=_COMPARE_COLUMNS,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    comp.add_argument("maps", metavar="MAP", nargs="+", type=_path, help=_MAP_HELP.replace("file:", "files:"))
    _add_cell_option(comp)
    _add_run_options(comp, default_hours=48.0, default_runs=100, default_model="disc")
    comp.add_argument(
        "--strategies", type=_strategy_list, default=None, metavar="NAME,NAME,...",
        help="strategies to compare (default: all; with --exact, all that run without a time step)",
    )
    comp.set_defaults(handler=_compare)

    warm = commands.add_parser(
        "warmup", help="compile every kernel the commands use, once (numba caches them; later runs start at once)",
        description="Compile, once, every kernel the lawnsim commands can reach, one line per feature with the "
        "CPU seconds it took; numba keeps them in its cache, so later commands start at once.")
    warm.set_defaults(handler=_warmup)
    strategies = commands.add_parser(
        "strategies", help="list the movement strategies",
        description="List the movement strategies (lawnsim.strategies), one a line: its name, then what it does "
        "and whether it runs with exact motion; docs/strategies.md says how to add one.")
    strategies.set_defaults(handler=_strategies)

    report = commands.add_parser(
        "report", help="build report/report.md and its figures from the tables in data/",
        description="Build the written report (report/report.md and report/figures/) from the result tables that "
        "the notebooks write in data/, and the maps; nothing in it is written by hand. A missing or malformed "
        "table is one line naming the file, line and column; nothing is written then.")
    report.add_argument("--data", type=_path, default=Path("data"), help="folder of the result tables (default data)")
    report.add_argument("--maps", type=_path, default=Path("maps"), help="folder of the ground maps (default maps)")
    report.add_argument("--out", type=_path, default=Path("report"), help="output folder (default report)")
    report.set_defaults(handler=_report)

    show = commands.add_parser(
        "map", help="read a map (.csv, .toml or .png), print its lawn area, start and regions, draw it",
    )
    show.add_argument("file", metavar="FILE", help=_MAP_HELP)
    _add_cell_option(show)
    show.add_argument("--scale", type=_positive("m"), metavar="M", help="PNG only: metres per pixel")
    show.add_argument(
        "--legend", type=_legend, metavar="CLASS=#RRGGBB,...",
        help="PNG only: colours of lawn, obstacle and start pixels, e.g. lawn=#22b14c,obstacle=#808080+#ffffff",
    )
    show.add_argument("--plot", metavar="DIR", type=Path, help="write DIR/map.png")
    show.set_defaults(handler=_map)
    _add_sweep_command(commands)
    _add_grow_command(commands)
    return parser


# -- grow ----------------------------------------------------------------------------------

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
        value = _positive_or_zero("h")(item)
    if not 0 <= value < 24:
        raise argparse.ArgumentTypeError(f"must lie in [0, 24), got {text}")
    return value


def _share(text: str) -> float:
    value = _number(text)
    if not 0 < value <= 1:
        raise argparse.ArgumentTypeError(f"must lie in (0, 1], got {text}")
    return value


def _add_grow_command(commands) -> None:
    from .defaults import DEFAULT_CUTTING_WIDTH, DEFAULT_N, MOWER_SPEED
    from .options import add_cli_options
    from .strategies import STRATEGIES

    grow = commands.add_parser(
        "grow", help="grass growth under a mowing schedule: the lawn's height over weeks, the hours that keep it short",
    )
    grow.add_argument("map", metavar="MAP", type=_path, help=_MAP_HELP)
    _add_cell_option(grow)
    duration = grow.add_mutually_exclusive_group()
    duration.add_argument("--weeks", type=_positive("weeks"), default=4.0, help="simulated weeks (default %(default)g)")
    duration.add_argument("--days", type=_positive("days"), dest="run_days", metavar="DAYS", help="simulated days")
    grow.add_argument("--hours-per-day", type=_positive("h"), default=10.0, metavar="H",
                      help="length of the daily mowing window [h], at most 24 (default %(default)g)")
    grow.add_argument("--start", type=_clock_time, default=9.0, metavar="HH:MM",
                      help="when the window opens (default 09:00)")
    grow.add_argument("--weekdays", default="all", metavar="DAYS",
                      help="days with a window, e.g. mon-fri or mon,wed,fri (default all)")
    grow.add_argument("--growth", type=_positive_or_zero("mm/day"), default=5.3, metavar="MM_PER_DAY",
                      help="growth rate [mm/day]; with --temperatures the rate at 20 °C (default %(default)g)")
    grow.add_argument("--temperatures", type=Path, metavar="FILE",
                      help="daily mean temperatures [°C], one a line from day 0 (PACE Turf's growth potential)")
    grow.add_argument("--cutting-height", type=_positive("mm"), default=30.0, metavar="MM",
                      help="the mower's cutting height [mm]: it cuts the grass to it, and the one-third rule keeps "
                      "the lawn under 1.5 times it (default %(default)g mm)")
    grow.add_argument("--max-height", type=_positive("mm"), default=150.0, metavar="MM",
                      help="cap on the height, an assumption (default %(default)g mm)")
    grow.add_argument("--start-height", type=_positive("mm"), metavar="MM", help="the lawn's height at the start "
                      "(default: the cutting height)")
    grow.add_argument("--burn-in", type=_duration_in(), default=7 * 86400.0, metavar="SPAN",
                      help="left out of the steady state, e.g. 7d (default 7d)")
    grow.add_argument("--sample-every", type=_duration_in(), default=3600.0, metavar="SPAN",
                      help="interval of the height samples, e.g. 1h or 15m (default 1h)")
    grow.add_argument("--runs", type=_whole(1), default=1, help="independent runs (default %(default)s)")
    grow.add_argument("--seed", type=_whole(0), default=None, help="master seed (default: fresh, printed)")
    grow.add_argument("--n", type=_whole(1), default=None, help=f"pixels per metre (default {DEFAULT_N}, or the "
                      "fewest above it that put a whole number in a cell of the map, as simulate's)")
    grow.add_argument("--v", type=_positive("m/s"), default=MOWER_SPEED, help="speed [m/s] (default %(default)s)")
    add_cli_options(grow, ("cutting_width",), defaults={"cutting_width": DEFAULT_CUTTING_WIDTH})  # the disc's
    battery = grow.add_mutually_exclusive_group()
    battery.add_argument("--battery", type=_battery, default="70,60", metavar="RUN_MIN,CHARGE_MIN",
                         help="battery (default 70,60)")
    battery.add_argument("--no-battery", action="store_true", help="a mower that never charges")
    grow.add_argument("--strategy", choices=[name for name, s in STRATEGIES.items() if s.exact], default="random",
                      help="movement strategy (default %(default)s)")
    add_cli_options(grow, ("body_radius", "edge_every"))
    _add_driving_options(grow)
    _add_mower_option(grow)
    grow.add_argument("--find-hours", type=_share, metavar="SHARE",
                      help="instead: the least hours a day that keep SHARE of the lawn within the one-third rule "
                      "at each day's worst moment (bisection over 0-24 h, per run)")
    grow.add_argument("--steps", type=_whole(1), default=9, help="halvings of the bisection (default %(default)s: "
                      "24/2^9 = 0.047 h)")
    grow.add_argument("--table", type=Path, metavar="FILE.csv", help="write the samples (or the search) as CSV")
    grow.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    _add_quiet_option(grow)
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


def _grow(args) -> str:
    from .files import write_table
    from .growth import Grass, Schedule, grow, hours_for_share, hours_summary, steady_state
    from .options import OPTIONS

    [(_, ground)] = _read_maps([args.map], args.cell)
    args.n = OPTIONS["n"].value_for(args.n, ground)  # the map's default n, as simulate's (it is printed)
    lines = []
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
                 battery=None if args.no_battery else args.battery, body_radius=args.body_radius,
                 edge_every=args.edge_every, **_driving_options(args))
    progress = not args.quiet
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
            return json.dumps({"map": str(args.map), "share": args.find_hours, "master_seed": table.attrs["master_seed"],
                               "runs": runs, "summary": {k: _plain(v) for k, v in summary.items()}})
        lines.extend(_grow_mower_lines(args))
        lines.append(f"{ground.name}: {ground.lawn_area:g} m² of lawn; {100 * args.find_hours:g} % of it at most "
                     f"{1.5 * args.cutting_height:g} mm tall (1.5 x {args.cutting_height:g} mm) at each day's worst moment, "
                     f"growth {args.growth:g} mm/day; {args.runs} run(s), master seed {table.attrs['master_seed']}")
        for row in table.itertuples():
            lines.append(f"run {row.run:3d}  seed {row.seed:10d}  {row.hours_per_day:6.3f} h/day  "
                         f"(share {row.achieved:.4f})")
        lines.append(f"hours a day: mean {summary['hours_mean']:.3f}, 95 % CI {summary['ci95_low']:.3f} - "
                     f"{summary['ci95_high']:.3f}, runs {summary['hours_q05']:.3f} - {summary['hours_q95']:.3f} "
                     f"(5-95 %), resolution {summary['resolution_h']:.3f} h")
        if args.table is not None:
            lines.append(f"wrote     {args.table}")
        return "\n".join(lines)
    result = grow(ground, duration_s, schedule=schedule, grass=grass, runs=args.runs, seed=args.seed,
                  sample_every_s=args.sample_every, window_start_s=args.burn_in, progress=progress, **mower)
    steady = steady_state(result.samples, args.burn_in)
    if args.table is not None:
        write_table(result.samples, args.table, sort_by=["run", "time_s"])
    if args.json:
        return json.dumps({"map": str(args.map), "master_seed": result.samples.attrs["master_seed"],
                           "steady_state": [{k: _plain(v) for k, v in row.items()}
                                            for row in steady.to_dict(orient="records")]})
    lines.extend(_grow_mower_lines(args))
    lines.append(f"{ground.name}: {ground.lawn_area:g} m² of lawn, {duration_s / 86400:g} days, "
                 f"{schedule.hours_per_day:g} h a day from {_hhmm(schedule.start_hour)} ({schedule.days_label}), "
                 f"growth {args.growth:g} mm/day, cut to {args.cutting_height:g} mm; {args.runs} run(s), "
                 f"master seed {result.samples.attrs['master_seed']}")
    lines.append(f"steady state after {args.burn_in / 86400:g} days, share of the lawn <= "
                 f"{1.5 * args.cutting_height:g} mm:")
    for row in steady.itertuples():
        lines.append(f"run {row.run:3d}  seed {row.seed:10d}  mean {100 * row.within_mean:6.2f} %  daily low "
                     f"{100 * row.within_daily_low:6.2f} %  worst {100 * row.within_worst:6.2f} %  mean height "
                     f"{row.mean_mm:5.1f} mm  tallest {row.max_mm:5.1f} mm")
    if args.table is not None:
        lines.append(f"wrote     {args.table}")
    return "\n".join(lines)


def _grow_mower_lines(args) -> list[str]:
    """``lawnsim grow``'s line on the mower (the preset, the body, the edge pass, the driving), when it is
    not today's default mower (whose output stays as it was: no line)."""
    driving = _driving_settings(args).label()
    if args.mower is None and args.body_radius == 0 and args.edge_every == 0 and not driving:
        return []
    parts = [args.mower_preset.title + f" (--mower {args.mower})"] if args.mower is not None else []
    battery = "no battery" if args.no_battery else f"battery {args.battery.label()}"
    parts.append(f"disc {args.cutting_width:g} m, {args.v:g} m/s, {battery}, n = {args.n}, {args.strategy}")
    if args.body_radius > 0:
        parts.append(f"body r = {args.body_radius:g} m")
    if args.edge_every > 0:
        parts.append(f"edge pass every {args.edge_every} sessions")
    if driving:
        parts.append(driving)
    return ["mower: " + "; ".join(parts)]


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


def _version() -> str:
    from . import __version__

    return __version__


_NEGATIVE = re.compile(r"^-(\d|\.\d|inf|nan)", re.IGNORECASE)


def _join_negative_values(parser: argparse.ArgumentParser, argv: list[str]) -> list[str]:
    """``--battery -1,5`` -> ``--battery=-1,5``: argparse takes ``-1,5`` (or ``-1e3``, ``-inf``)
    for an option and says "expected one argument"; joined, the option's own check answers."""
    takes_value, flags = set(), set()
    for sub in [parser, *_subparsers(parser)]:
        for action in sub._actions:
            (flags if action.nargs == 0 else takes_value).update(s for s in action.option_strings if s.startswith("--"))

    def wants_value(token: str) -> bool:
        if token in flags:
            return False
        return token in takes_value or (
            any(o.startswith(token) for o in takes_value) and not any(o.startswith(token) for o in flags)
        )

    joined, i = [], 0
    while i < len(argv):
        token = argv[i]
        if token == "--":
            joined += argv[i:]
            break
        if (token.startswith("--") and "=" not in token and i + 1 < len(argv) and _NEGATIVE.match(argv[i + 1])
                and wants_value(token)):
            joined.append(f"{token}={argv[i + 1]}")
            i += 2
        else:
            joined.append(token)
            i += 1
    return joined


def _subparsers(parser: argparse.ArgumentParser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            yield from action.choices.values()


# -- checks in the user's terms ---------------------------------------------------------


def _duration(args) -> tuple[str, Time]:
    """The option that set the duration, as typed (``"--minutes 66"``, ``"the default --hours 2"``),
    and the time."""
    for option in ("hours", "minutes", "seconds"):
        given = getattr(args, option)
        if given is not None:
            return f"--{option} {given.text}", given
    return f"the default --hours {args.default_hours:g}", Time(f"{args.default_hours:g}", args.default_hours * 3600.0)


def _fmt_s(seconds: float) -> str:
    """Seconds with as many digits as it takes to tell two times apart."""
    text = f"{seconds:g}"
    return text if float(text) == seconds else repr(seconds)


def _check_run(args, grounds) -> float:
    """Check duration, steps, pixels and the mower options against each other; return the duration [s]."""
    from .coverage import pixels_per_cell
    from .defaults import MAX_PIXELS, MAX_STEPS

    where, duration = _duration(args)
    seconds = duration.seconds
    if not args.exact:
        steps = seconds / args.dt
        if not math.isfinite(steps) or round(steps) > MAX_STEPS:
            count = f"{steps:.4g} steps" if math.isfinite(steps) else "more steps than a float can count"
            raise UsageError(
                f"{where} at --dt {args.dt:g} s is {count}; the limit is {MAX_STEPS:,} steps a run "
                "(use a larger --dt, a shorter time, or --exact)"
            )
        if not 0 < args.v * args.dt < math.inf:
            small = args.v * args.dt == 0
            raise UsageError(f"--v {args.v:g} with --dt {args.dt:g}: the step v·dt "
                             f"{'underflows to 0 m' if small else 'is not finite'} "
                             f"(use a {'larger' if small else 'smaller'} --v or --dt)")
    for path, ground in grounds:
        if args.n is None:
            continue  # the map's default n: the library checks it, naming n
        try:
            per_cell = pixels_per_cell(ground, args.n)
        except ValueError as err:
            raise UsageError(f"--n {args.n}: {err}") from None
        pixels = ground.free.size * per_cell * per_cell
        if pixels > MAX_PIXELS:
            largest = math.isqrt(MAX_PIXELS // ground.free.size)
            shown = f"{pixels:,}" if pixels < 10**15 else f"about 1e{round((pixels.bit_length() - 1) * math.log10(2))}"
            raise UsageError(
                f"--n {args.n} gives a coverage map of {shown} pixels for {path} ({ground.width} x "
                f"{ground.height} m); the limit is {MAX_PIXELS:,} (use --n {largest} or less)"
            )
    if args.cutting_width is not None and args.cutting_model != "disc":
        raise UsageError("--cutting-width goes with --cutting-model disc")
    return seconds


def _mower_options(args) -> dict:
    return dict(
        dt=None if args.exact else args.dt, n=args.n, v=args.v, cutting_model=args.cutting_model,
        cutting_width=args.cutting_width, battery=args.battery, body_radius=args.body_radius,
        edge_every=args.edge_every, **_driving_options(args),
    )


def _check_plot_dir(directory: Path) -> None:
    """Fail early, before a long run, if the plots could not be written into ``directory``."""
    if directory.exists():
        if not directory.is_dir():
            raise UsageError(f"--plot {directory}: not a directory")
        if not os.access(directory, os.W_OK | os.X_OK):
            raise UsageError(f"--plot {directory}: the directory is not writable")
        return
    parent = directory.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise UsageError(f"--plot {directory}: cannot create the directory: {parent} is not a directory")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UsageError(f"--plot {directory}: cannot create the directory in {parent}: not writable")


def _check_out_dir(option: str, directory: Path) -> None:
    if directory.exists() and not directory.is_dir():
        raise UsageError(f"{option} {directory}: not a directory")


def _read_maps(paths, cell=None) -> list:
    """The maps of ``paths``, each at the cell size ``cell`` [m] (``--cell``; ``None``: the file's own)."""
    from .maps import read_map

    return [(path, read_map(path, cell_size=cell)) for path in paths]


# -- the commands --------------------------------------------------------------------------


def _simulate(args) -> str:
    from .strategies import STRATEGIES

    [(_, ground)] = _read_maps([args.map], args.cell)
    duration_s = _check_run(args, [(args.map, ground)])
    if args.exact and not STRATEGIES[args.strategy].exact:
        raise UsageError(f"--strategy {args.strategy} needs a time step: use --dt, not --exact")
    where, _ = _duration(args)
    for time in args.checkpoints or []:
        if time.seconds > duration_s:
            raise UsageError(f"--checkpoints {time.text} ({_fmt_s(time.seconds)} s) is after the end of the run "
                             f"({_fmt_s(duration_s)} s: {where})")
    if args.plot is not None:
        _check_plot_dir(args.plot)

    from .experiments import run_many

    checkpoints = sorted({t.seconds for t in args.checkpoints or []} | {duration_s})
    model = dict(_mower_options(args), strategy=args.strategy)
    table = run_many(
        ground, duration_s, runs=args.runs, seed=args.seed, checkpoints_s=checkpoints,
        progress=not args.quiet, **model,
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
        "mower": args.mower,
        "strategy": args.strategy,
        "cutting_model": args.cutting_model,
        "cutting_width": None if args.cutting_model == "point" else float(final["cutting_width"].iloc[0]),
        "battery": None if args.battery is None else [args.battery.run_min, args.battery.charge_min],
        "body_radius": args.body_radius,
        "edge_every": args.edge_every,
        "driving": _driving_settings(args).columns(),
        "motion": "exact" if args.exact else "stepped",
        "duration_s": duration_s,
        "dt": None if args.exact else args.dt,
        "n": int(final["n"].iloc[0]),
        "v": args.v,
        "runs": args.runs,
        "seed": table.attrs["master_seed"],
        "seeds": final["seed"].tolist(),
        "mean_coverage": float(coverages.mean()),
        "std_coverage": _sd(coverages),
        "min_coverage": float(coverages.min()),
        "max_coverage": float(coverages.max()),
        "coverages": coverages.tolist(),
        "checkpoints": [
            {"time_s": float(t), "mean_coverage": float(c.mean()), "std_coverage": _sd(c.to_numpy())}
            for t, c in by_time
        ],
    }
    if args.plot is not None:
        from .simulation import simulate

        last = simulate(ground, duration_s, seed=summary["seeds"][-1], **model)
        summary["plots"] = [str(p) for p in _write_plots(last, args.plot)]
    title = args.mower_preset.title if args.mower is not None else None
    return json.dumps(summary) if args.json else _text_report(
        {**summary, "driving_label": _driving_settings(args).label(), "mower_title": title})


def _compare(args) -> str:
    from .experiments import compare_strategies
    from .strategies import STRATEGIES

    grounds = _read_maps(args.maps, args.cell)
    duration_s = _check_run(args, grounds)
    strategies = args.strategies
    if args.exact:
        stepped = [name for name in (strategies or STRATEGIES) if not STRATEGIES[name].exact]
        if strategies is not None and stepped:
            raise UsageError(f"--strategies {stepped[0]}: the {stepped[0]} strategy needs a time step: "
                             "use --dt, not --exact")
        if stepped:  # the default list: leave them out, and say so
            exact = f"--mower {args.mower} (exact motion)" if args.mower is not None else "--exact"
            print(f"lawnsim: note: {exact} leaves out {', '.join(stepped)} (needs a time step, --dt)",
                  file=sys.stderr)
    options = _mower_options(args)
    if strategies is None and args.mower is not None and not _driving_settings(args).is_default:
        routes = [name for name, s in STRATEGIES.items() if s.plan is not None]
        print(f"lawnsim: note: --mower {args.mower} drives with its bounce rule and motion noise, which leaves out "
              f"{', '.join(routes)} (a planned route takes no driving options; give --strategies to choose)",
              file=sys.stderr)
    tables = [
        compare_strategies(ground, duration_s, strategies=strategies, runs=args.runs, seed=args.seed,
                           progress=not args.quiet, **options)
        for _, ground in grounds
    ]
    import numpy as np
    import pandas as pd

    table = pd.concat(tables, ignore_index=True)
    if args.mower is not None:
        table = args.mower_preset.tag(table)
    if args.json:
        return table.replace({np.inf: None}).to_json(orient="records")
    width = table["swath_m"].iloc[0]
    motion = "exact motion" if args.exact else f"dt {args.dt:g} s"
    driving = _driving_settings(args).label()
    header = ((f"{args.mower_preset.title} (--mower {args.mower}): " if args.mower is not None else "")
              + f"{args.cutting_model} cutter {width:g} m wide, v {args.v:g} m/s, {motion}, n {table['n'].iloc[0]}, "
              f"{duration_s / 3600:g} h runs, master seed {table['master_seed'].iloc[0]}"
              + ("" if args.battery is None else f", battery {args.battery.label()}")
              + (f", body radius {args.body_radius:g} m" if args.body_radius else "")
              + (f", edge pass every {args.edge_every} session(s)" if args.edge_every else "")
              + ("" if not driving else f", {driving}"))
    shown = table.assign(
        t90_h=table["time_to_90_mean_s"] / 3600,
        t99_h=table["time_to_99_mean_s"] / 3600,
        bound_h=table["bound_s"] / 3600,
        reached=table["reached_99"].astype(str) + "/" + table["runs"].astype(str),
    )[["map", "strategy", "runs", "t90_h", "t99_h", "reached", "bound_h", "efficiency", "overlap"]]
    return header + "\n" + shown.to_string(index=False, float_format=lambda x: f"{x:.3f}")


def _warmup(args) -> str:
    from .warmup import warmup

    seconds = warmup(sys.stderr)
    return f"compiled or loaded every kernel in {seconds:.1f} s of CPU; later commands start at once"


def _strategies(args) -> str:
    from .strategies import STRATEGIES

    return "\n".join(f"{strategy.name}  {strategy.description}" for strategy in STRATEGIES.values())


def _report(args) -> str:
    from .report import ReportError, build_report

    _check_out_dir("--out", args.out)
    try:
        path = build_report(args.data, args.maps, args.out)
    except ReportError as err:  # it names the table's file, line and column: as it is
        raise UsageError(str(err)) from None
    except OSError as err:
        if err.filename is None or not _within(Path(err.filename), args.out):
            raise
        raise UsageError(f"--out {args.out}: cannot write the report: {err.strerror}") from None
    return f"wrote {path} and {path.parent / 'figures'}/"


def _within(path: Path, directory: Path) -> bool:
    try:
        path.resolve().relative_to(directory.resolve())
    except ValueError:
        return False
    return True


# -- map and sweep ----------------------------------------------------------------------


def _legend(text: str) -> dict:
    """Parse ``"lawn=#22b14c,obstacle=#808080+#ffffff"`` into a legend dict."""
    legend = {}
    for item in text.split(","):
        key, sep, colours = item.partition("=")
        if not sep or not colours.strip():
            raise argparse.ArgumentTypeError(f"expected CLASS=#RRGGBB[+#RRGGBB...], got {item.strip()!r}")
        legend[key.strip()] = [c.strip() for c in colours.split("+")]
    return legend


def _map(args) -> str:
    from .maps import read_map

    image_options = {"scale": args.scale, "legend": args.legend}
    ground = read_map(args.file, cell_size=args.cell, **{k: v for k, v in image_options.items() if v is not None})
    if args.plot is not None:
        _check_plot_dir(args.plot)
    regions = ground.lawn_regions()
    rows, cols = ground.shape
    x, y = ground.start
    sx, sy = ground.start_square
    lines = [
        f"map       {args.file} ({ground.name})",
        f"size      {_metres(ground.width)} x {_metres(ground.height)} m, "
        f"{cols} x {rows} cells of {ground.cell_size:g} m",
        f"lawn      {_metres(ground.lawn_area)} m² ({ground.lawn_cells} cells)",
        f"start     ({x:g}, {y:g}) m, in cell ({sx}, {sy})",
    ]
    if regions.count == 1:
        lines.append("regions   1 connected lawn region (4-connected): the start reaches all the lawn")
    else:
        lines.append(
            f"regions   {regions.count} connected lawn regions (4-connected); the start's has "
            f"{_metres(float(regions.areas[regions.start_region - 1]))} m²"
        )
    if args.plot is not None:
        lines.append(f"wrote     {_write_map_plot(ground, args.plot)}")
    if regions.count > 1:
        print(
            f"lawnsim: warning: the start cannot reach {regions.unreachable_regions} of the {regions.count} lawn "
            f"regions ({_metres(regions.unreachable_area)} m², "
            f"{100 * regions.unreachable_area / ground.lawn_area:.1f} % of the lawn)",
            file=sys.stderr,
        )
    return "\n".join(lines)


def _metres(value) -> str:
    """A length or an area as printed: ints as they are, others to 2 decimals without trailing zeros."""
    import numpy as np

    if isinstance(value, (int, np.integer)):
        return str(value)
    return f"{value:.2f}".rstrip("0").rstrip(".")


def _write_map_plot(ground, directory: Path) -> Path:
    """Write ``directory/map.png`` (creating the folder) all at once or not at all (files.staged_files)."""
    from matplotlib.figure import Figure

    from .files import staged_files
    from .plotting import plot_map

    fig = Figure(figsize=(7, 7), layout="compressed")
    plot_map(ground, ax=fig.add_subplot())
    with staged_files(directory) as tmp:
        with open(tmp / "map.png", "wb") as handle:
            fig.savefig(handle, format="png", dpi=120, metadata={"Software": None})
    return directory / "map.png"


SCHEDULER_ENV = "LAWNSIM_SCHEDULER"  # dask scheduler address used when --scheduler is not given


def _add_sweep_command(commands) -> None:
    sweep = commands.add_parser(
        "sweep", help="run a parameter sweep from SPEC.toml (here, or on a dask cluster); resumable",
    )
    sweep.add_argument("spec", metavar="SPEC.toml", type=Path, help="the sweep's specification (docs/sweeps.md)")
    sweep.add_argument(
        "--scheduler", metavar="ADDRESS",
        help=f"dask scheduler, e.g. tcp://host:8786 (default ${SCHEDULER_ENV}; unset: run in this process)",
    )
    sweep.add_argument("--resume", metavar="DIR", type=Path, help="continue the sweep in this folder")
    _add_quiet_option(sweep)
    sweep.add_argument(
        "--out", metavar="DIR", type=Path,
        help="folder of a new sweep (default SPEC.sweep beside the spec); with --resume, where the tables go",
    )
    sweep.add_argument("--chunk-runs", type=_whole(1), metavar="R", help="runs per task (default: about 1 s of work)")
    sweep.add_argument(
        "--task-seconds", type=_positive("s"), default=1.0, metavar="S",
        help="work per task [s] when --chunk-runs is not given (default %(default)s; more for hundreds of workers)",
    )
    sweep.set_defaults(handler=_sweep)


def _sweep(args) -> str:
    import contextlib

    from . import sweep

    spec = sweep.load_spec(args.spec)
    if args.resume is not None:
        folder, out = args.resume, args.out
        if not (folder / "manifest.json").exists():
            raise UsageError(f"--resume {folder}: not a sweep folder (no manifest.json)")
    else:
        folder, out = args.out or args.spec.with_suffix(".sweep"), None
        if (folder / "manifest.json").exists():
            raise UsageError(f"{folder} already holds a sweep; continue it with --resume {folder}")
    address = args.scheduler or os.environ.get(SCHEDULER_ENV) or None
    progress = not args.quiet
    with contextlib.ExitStack() as stack:
        client = None
        if address is not None:
            client = stack.enter_context(_dask_client(address, args.scheduler is None))
            print(f"sweep: scheduler {address}, {len(client.nthreads())} workers, dashboard {client.dashboard_link}",
                  file=sys.stderr)
        try:
            result = sweep.execute(spec, folder, out=out, client=client, chunk_runs=args.chunk_runs,
                                   task_seconds=args.task_seconds, progress=progress)
        except KeyboardInterrupt:
            print(f"lawnsim: finished tasks are kept in {folder}; continue with --resume {folder}", file=sys.stderr)
            # the interpreter's last garbage collection of numba's compiled objects takes ~0.4 s; frozen
            # objects are skipped, so Ctrl-C ends the process well within a second
            import gc

            gc.freeze()
            raise
    tables = ", ".join(str(p) for p in (result.runs_path, result.curves_path) if p is not None)
    return (f"sweep: {len(spec.points)} points, {spec.total_runs} runs ({result.computed_runs} computed now, "
            f"{result.seconds:.1f} s); wrote {tables}")


def _dask_client(address: str, from_env: bool):
    """A ``distributed.Client`` connected to ``address``, closed at the end (a context manager)."""
    import contextlib

    return contextlib.contextmanager(_dask_client_body)(address, from_env)


def _dask_client_body(address: str, from_env: bool):
    where = f"${SCHEDULER_ENV}={address}" if from_env else f"--scheduler {address}"
    try:
        from distributed import Client
    except ImportError:
        raise UsageError(f"{where}: dask is not installed; pip install 'lawnsim[dask]'") from None
    try:
        client = Client(address)  # waits distributed.comm.timeouts.connect (dask config) for the scheduler
    except (OSError, TimeoutError, ValueError) as err:
        raise UsageError(f"{where}: cannot reach the scheduler: {_one_line(err)}") from None
    try:
        yield client
    finally:
        client.close(timeout=2)


# -- main --------------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``lawnsim`` console script; returns the exit status."""
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            return _main(sys.argv[1:] if argv is None else list(argv))
    except KeyboardInterrupt:
        print("lawnsim: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


def _main(argv: list[str]) -> int:
    from .first_use import ANNOUNCE
    from .maps import MapError
    from .inputs import TrappedError

    ANNOUNCE["on"] = _run_as_command() and not os.environ.get("LAWNSIM_NO_FIRST_USE_NOTICE")

    command = None
    try:
        parser = build_parser()
        joined = _join_negative_values(parser, argv)
        args = parser.parse_args(joined)
        command = args.command
        if getattr(args, "mower", None) is not None:
            _apply_mower(parser, joined, args)
        text = args.handler(args)
    except (UsageError, MapError) as err:  # a map's message names its file: leave it as it is
        return _error(_one_line(err))
    except (TrappedError, ValueError, TypeError) as err:
        return _error(_in_cli_terms(_one_line(err)))
    except MemoryError as err:
        return _error(_out_of_memory(err, command))
    except OSError as err:
        if isinstance(err, BrokenPipeError):
            return _stdout_gone()
        return _error(_os_error(err))
    except Exception as err:  # a bug: still one line (the traceback with LAWNSIM_TRACEBACK=1)
        if os.environ.get("LAWNSIM_TRACEBACK"):
            raise
        root = _root_cause(err)
        print(f"lawnsim: internal error: {type(root).__name__}: {_one_line(root)} "
              "(please report it with the command line; LAWNSIM_TRACEBACK=1 shows where)", file=sys.stderr)
        return EXIT_INTERNAL
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:
        return _stdout_gone()
    except OSError as err:
        _stdout_gone()
        return _error(f"cannot write the output: {err.strerror or err}")
    return 0


def _error(message: str) -> int:
    print(f"lawnsim: error: {message}", file=sys.stderr)
    return EXIT_USAGE


def _one_line(err: BaseException) -> str:
    text = str(err) or type(err).__name__
    if isinstance(err, KeyError) and err.args:
        text = f"KeyError {err.args[0]!r}"
    return " ".join(text.split())


def _root_cause(err: BaseException) -> BaseException:
    seen = {id(err)}
    while (err.__cause__ or err.__context__) is not None and id(err.__cause__ or err.__context__) not in seen:
        err = err.__cause__ or err.__context__
        seen.add(id(err))
    return err


_ADVICE = re.compile(r"\buse (?:a |an )?(?:smaller|larger|wider|shorter|longer)\b[^;)]*")
_PARAMETERS = {"cutting_width": "--cutting-width", "cutting_model": "--cutting-model", "checkpoints_s": "--checkpoints",
               "dt": "--dt", "v": "--v", "n": "--n", "runs": "--runs", "seed": "--seed"}


def _in_cli_terms(message: str) -> str:
    """A library message with the CLI's names: its advice ("use a smaller dt or v") names the
    options, and ``duration_s`` becomes the run's duration."""
    def options(match):
        return re.sub(r"\b(" + "|".join(_PARAMETERS) + r")\b", lambda m: _PARAMETERS[m.group(1)], match.group(0))

    message = _ADVICE.sub(options, message)
    return re.sub(r"\bduration_s\b", "the run's duration", message)


def _out_of_memory(err: MemoryError, command: str | None) -> str:
    size = re.search(r"allocate ([\d.]+ \w+)", str(err))
    what = f"an array of {size.group(1)}" if size else "this job"
    advice = {
        "simulate": "use fewer --runs or --checkpoints, a smaller --n, a shorter time or a larger --dt "
                    "(and --plot keeps the whole trace of one run)",
        "compare": "use fewer --runs or maps, a smaller --n, a shorter time or a larger --dt",
        "report": "are the tables in --data far larger than the notebooks write?",
    }.get(command, "use a smaller job")
    return f"not enough memory for {what}: {advice}"


def _os_error(err: OSError) -> str:
    if err.filename is not None and err.strerror:
        return f"{err.filename}: {err.strerror}"
    return _one_line(err)


def _stdout_gone() -> int:
    """stdout was closed (a pipe to ``head``) or cannot take more (:func:`lawnsim.files.stdout_gone`)."""
    from .files import stdout_gone

    stdout_gone()
    return EXIT_BROKEN_PIPE


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """Warnings in one line each, without the source line."""
    print(f"lawnsim: warning: {category.__name__}: {' '.join(str(message).split())}", file=sys.stderr)


def _sd(values) -> float:
    from .analysis import sample_sd

    return sample_sd(values)


def _clock(seconds: float) -> str:
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{int(hours)}:{int(minutes):02d}:{secs:04.1f}" if secs % 1 else f"{int(hours)}:{int(minutes):02d}:{int(secs):02d}"


def _in_larger_unit(seconds: float) -> str:
    """`` (10 min)`` for 600 s, `` (2 h)`` for 7200 s, nothing under a minute (``--minutes 10`` was ``0.167 h``)."""
    if seconds >= 3600:
        return f" ({seconds / 3600:.4g} h)"
    return f" ({seconds / 60:.4g} min)" if seconds >= 60 else ""


def _seed_line(s: dict) -> str:
    """How to repeat the runs from Python: ``--seed`` is the master seed, as ``run_many``'s (README, "Seeds")."""
    if s["runs"] == 1:
        return (f"repeat    lawnsim.simulate(..., seed={s['seeds'][0]}): this run's own seed "
                f"(--seed {s['seed']} is the master seed, as in lawnsim.run_many)")
    return (f"repeat    lawnsim.run_many(..., runs={s['runs']}, seed={s['seed']}); run i alone: "
            f"lawnsim.simulate(..., seed=lawnsim.run_seeds({s['seed']}, {s['runs']})[1][i])")


def _text_report(s: dict) -> str:
    lines = [
        f"map       {s['map']}: {s['width_m']} x {s['height_m']} m, {s['lawn_area_m2']} m² of lawn",
        *([f"mower     {s['mower_title']} (--mower {s['mower']}; options given on the command line override it)"]
          if s.get("mower") else []),
        f"model     {s['strategy']}, v {s['v']:g} m/s, "
        + ("exact motion" if s["dt"] is None else f"dt {s['dt']:g} s")
        + f", n {s['n']} pixels/m, "
        + ("point cutter" if s["cutting_model"] == "point" else f"disc cutter {s['cutting_width']:g} m")
        + ("" if s["battery"] is None else ", battery {:g} min / charge {:g} min".format(*s["battery"]))
        + (f", body radius {s['body_radius']:g} m" if s["body_radius"] else "")
        + (f", edge pass every {s['edge_every']} session(s)" if s["edge_every"] else "")
        + ("" if not s.get("driving_label") else f", {s['driving_label']}"),
        f"time      {s['duration_s']:g} s{_in_larger_unit(s['duration_s'])}, {s['runs']} run(s), seed {s['seed']}",
        _seed_line(s),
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


def _write_plots(result, directory: Path) -> list[Path]:
    """Write map.png, trace.png and coverage.png all together or not at all (files.staged_files)."""
    from matplotlib.figure import Figure

    from .files import staged_files
    from .plotting import plot_coverage, plot_map, plot_trace

    names = ("map.png", "trace.png", "coverage.png")
    try:
        with staged_files(directory) as tmp:
            for name, plot, arg in zip(names, (plot_map, plot_trace, plot_coverage),
                                       (result.ground, result, result)):
                fig = Figure(figsize=(7, 7), layout="compressed")  # constrained clipped the y label (issue 15)
                plot(arg, ax=fig.add_subplot())
                with open(tmp / name, "wb") as handle:
                    fig.savefig(handle, format="png", dpi=120, metadata={"Software": None})
    except OSError as err:
        raise UsageError(f"--plot {directory}: cannot write the plots: {err.strerror or err}") from None
    return [directory / name for name in names]


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
