"""The mower's options, each declared once: name, unit, range, default, help, CLI flag, table column.

Every option of the realistic mower that a run takes by value — the cutter, the body, the edge
pass and the driving options of ``docs/model.md`` — is one :class:`Option` in :data:`OPTIONS`.
From that one declaration come:

- the check of a value, in one message style that names the option as the caller spelled it
  (``body_radius must lie in [0, 100], got -1`` from Python, ``argument --body-radius: must lie
  in [0, 100], got -1`` from the command line, ``grid.body_radius: must lie ...`` from a sweep
  spec): :meth:`Option.check`, :meth:`Option.parse` for the text of a CLI flag;
- the CLI flags (``--body-radius R``) with their help, metavar and default (:func:`add_cli_options`);
- the keys a sweep spec takes, the options a preset sets (:data:`MOWER_OPTIONS`,
  :data:`DRIVING_OPTIONS`), and the result tables' option columns, their order and their
  defaults (:data:`OPTION_COLUMNS`);
- the table of options in ``docs/options.md`` (:func:`markdown_table`; a test keeps it current).

How each option becomes a kernel field (cells, radians, seconds) is
:mod:`lawnsim.inputs`' ``machine_record``/``plan_record``/``behaviour_record``. Ranges keep
every derived number in range: a cutting width or a body of at most 100 m, an edge pass at
most every 10^6 sessions. Rules that join two options (a jitter only with ``bounce =
"reflect"``, no cutting width for the point cutter) are checked where the options meet:
:func:`lawnsim.driving.driving_settings`, :func:`lawnsim.mower.mower_settings`.

Adding an option with one parameter is one entry here plus its kernel code (and its field in
the kernels' record): ``docs/options.md`` shows a toy one.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
from dataclasses import dataclass
from typing import Any, Callable

from .units import WITH_UNIT

__all__ = [
    "DRIVING_OPTIONS", "MOWER_OPTIONS", "OPTIONS", "OPTION_COLUMNS", "Option", "OptionError", "OptionTypeError",
    "Slip", "add_cli_options", "markdown_table", "option_columns", "takes_driving_options",
]

MAX_WIDTH_M = 100.0  # [m] a cutting width or body radius beyond any mower; keeps pixel radii in int range
MAX_EDGE_EVERY = 10**6  # sessions: an edge pass less often than this is never in practice
MAX_TURN_SPEED = 1e6  # [deg/s] a turn in microseconds: instant in effect
MAX_SLIP_LENGTH_M = 1e6  # [m] an episode of a thousand kilometres
MAX_CURVATURE = 10.0  # [1/m] a turning radius of 0.1 m, smaller than any mower
MAX_HEADING_NOISE = 10.0  # [rad/sqrt(m)] a heading fully random within centimetres
MAX_RATE = 100.0  # [1/m] a random turn or a slip episode every centimetre


_UNIT_WORDS = {"m": "metres", "deg": "degrees", "1/m": "per metre", "deg/s": "degrees a second"}  # the options' units


class OptionError(ValueError):
    """A value outside an option's range; the message names the option as the caller spelled it."""


class OptionTypeError(OptionError, TypeError):
    """A value of the wrong kind for an option (not a number, not a whole number): a ``TypeError``, and an
    :class:`OptionError` (a ``ValueError``) like every other refused value, so that either ``except`` catches it."""


def shown(value) -> str:
    """A value as the user gave it, never rounded: ``20`` for 20.0, ``24.0000001``, ``'a'``."""
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e16:
        return f"{value:.0f}"
    if isinstance(value, float):
        return repr(float(value))  # 24.0000001, not np.float64(24.0000001)
    from .seeds import short_repr  # here: it imports NumPy, and the CLI imports this module first thing

    return short_repr(value)


def _bound(value: float) -> str:
    """A bound as the docs write it: ``-10``, ``0.5``, ``1,000,000``, ``inf``."""
    if not math.isfinite(value):
        return "inf" if value > 0 else "-inf"
    return f"{int(value):,}" if float(value).is_integer() else f"{value:g}"


@dataclass(frozen=True)
class Range:
    """A closed or half-open interval of numbers ``[low, high]``; ``whole`` asks for an integer."""

    low: float = -math.inf
    high: float = math.inf
    low_open: bool = False
    high_open: bool = False
    whole: bool = False

    def text(self) -> str:
        left = "(" if self.low_open or self.low == -math.inf else "["
        right = ")" if self.high_open or self.high == math.inf else "]"
        return f"{left}{_bound(self.low)}, {_bound(self.high)}{right}"

    def check(self, value, typed: str | None = None) -> float | int:
        """``value`` as a float (an int when ``whole``), or the predicate that it breaks (``typed``: the
        value as the user typed it, for the message)."""
        if self.whole:
            if isinstance(value, bool) or not isinstance(value, numbers.Integral):
                raise OptionTypeError(f"must be a whole number in {self.text()}, got {shown(value)}")
            value = int(value)
        else:
            if isinstance(value, bool) or not isinstance(value, numbers.Real):
                raise OptionTypeError(f"must be a number, got {shown(value)}")
            try:
                value = float(value)
            except OverflowError:  # an int beyond the float range
                raise OptionError(f"must be finite, got {shown(value)}") from None
            if not math.isfinite(value):
                raise OptionError(f"must be finite, got {shown(value)}")
        if (value < self.low or value > self.high or (self.low_open and value == self.low)
                or (self.high_open and value == self.high)):
            raise OptionError(f"must {'be a whole number in' if self.whole else 'lie in'} {self.text()}, "
                              f"got {typed or shown(value)}")
        return value


@dataclass(frozen=True)
class Option:
    """One option of the mower.

    Attributes
    ----------
    name : str
        The keyword of ``simulate``, ``run_many``, ``compare_strategies`` and ``grow``, and the
        key of a sweep spec.
    group : str
        ``"cutter"``, ``"body"``, ``"edge"`` or ``"driving"``.
    unit : str
        Its unit (``""`` for none).
    help : str
        One line for ``--help`` and the docs, with the unit in brackets, without the default
        (unless the default needs words: "default 0.22 with the disc").
    default : object
        Its default: the seed model's behaviour, under which nothing changes.
    values : Range or tuple of str or callable
        What it takes: a numeric :class:`Range`, the names it takes, or a function that turns a
        value into the checked one (or raises ``ValueError`` with a predicate).
    metavar : str
        The CLI flag's argument (``R``, ``DEG``).
    column : str or None
        The result tables' column, when the option is not at its default; ``None``: the option
        has no column of its own (or several, written by its owner).
    none : bool
        Whether ``None`` is a value (with the meaning in ``help``).
    """

    name: str
    group: str
    unit: str
    help: str
    default: Any
    values: Range | tuple | Callable
    metavar: str = ""
    column: str | None = None
    none: bool = False

    @property
    def flag(self) -> str:
        """The CLI flag: ``--body-radius``."""
        return "--" + self.name.replace("_", "-")

    def check(self, value, spelled: str | None = None):
        """``value`` checked and normalised (floats as floats, whole numbers as ints).

        Raises
        ------
        OptionError, OptionTypeError
            ``"{spelled} {predicate}"``: ``spelled`` is the option as the caller named it
            (default :attr:`name`).
        """
        try:
            return self._check(value)
        except (TypeError, ValueError) as err:
            kind = OptionTypeError if isinstance(err, TypeError) else OptionError
            raise kind(f"{spelled or self.name} {err}") from None

    def _check(self, value):
        if value is None and self.none:
            return None
        if isinstance(self.values, Range):
            return self.values.check(value)
        if isinstance(self.values, tuple):
            if value not in self.values:
                raise OptionError(f"must be one of {', '.join(self.values)}; got {shown(value)}")
            return value
        return self.values(value)

    def parse(self, text: str):
        """The value of the CLI flag's text, checked; ``ValueError`` with the predicate (argparse names the flag)."""
        text = text.strip()
        if isinstance(self.values, Range):
            try:
                number = int(text) if self.values.whole else float(text)
            except ValueError:  # the CLI's words for text that is no number
                hint = ""
                if self.unit in _UNIT_WORDS and WITH_UNIT.match(text):
                    hint = f" (give the number alone: the unit is {_UNIT_WORDS[self.unit]})"
                raise OptionError(f"not a {'whole ' if self.values.whole else ''}number: {shown(text)}{hint}") from None
            if not math.isfinite(number):
                raise OptionError(f"must be finite, got {shown(text)}")
            return self.values.check(number, typed=text)
        return self._check(text)

    def range_text(self) -> str:
        """The values it takes, for the docs: ``[0, 100]``, ``uniform, reflect, turn``."""
        if isinstance(self.values, Range):
            return self.values.text()
        if isinstance(self.values, tuple):
            return ", ".join(self.values)
        return (self.values.__doc__ or "").strip().splitlines()[0]


def _turn_range(value) -> tuple[float, float]:
    """a pair LO,HI of angles [deg], 0 <= LO <= HI <= 360"""
    if isinstance(value, str):
        parts = [p.strip() for p in value.split(",")]
        try:
            value = tuple(float(p) for p in parts)
        except ValueError:
            raise OptionError(f"must be LO,HI in degrees (e.g. 90,270), got {shown(value)}") from None
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise OptionError(f"must be a pair LO,HI in degrees (e.g. 90,270), got {shown(value)}") from None
    angle = Range(0.0, 360.0)
    lo, hi = angle.check(lo), angle.check(hi)
    if lo > hi:
        raise OptionError(f"must have LO <= HI, got {lo:g},{hi:g}")
    return lo, hi


@dataclass(frozen=True)
class Slip:
    """Slip episodes: ``rate_per_m`` [1/m] (episodes a metre driven outside one), ``length_m`` [m] (the
    ground an episode covers) and ``factor`` (the fraction of the speed made good during one, in (0, 1])."""

    rate_per_m: float
    length_m: float
    factor: float

    def __post_init__(self):
        for name, part, bounds in (("rate_per_m", "rate", Range(0.0, MAX_RATE, low_open=True)),
                                   ("length_m", "length", Range(0.0, MAX_SLIP_LENGTH_M, low_open=True)),
                                   ("factor", "factor", Range(0.0, 1.0, low_open=True))):
            try:
                object.__setattr__(self, name, bounds.check(getattr(self, name)))
            except (TypeError, ValueError) as err:
                raise type(err)(f"slip {part} {err}") from None

    @classmethod
    def parse(cls, text: str) -> "Slip":
        """``"RATE_PER_M,LENGTH_M,FACTOR"``, e.g. ``"0.01,2,0.5"``."""
        parts = [p.strip() for p in str(text).split(",")]
        if len(parts) != 3:
            raise ValueError(f"slip must be RATE_PER_M,LENGTH_M,FACTOR (e.g. 0.01,2,0.5), got {text!r}")
        try:
            values = [float(p) for p in parts]
        except ValueError:
            raise ValueError(f"slip must be three numbers RATE_PER_M,LENGTH_M,FACTOR, got {text!r}") from None
        return cls(*values)

    def label(self) -> str:
        return f"{self.rate_per_m:g},{self.length_m:g},{self.factor:g}"


def _slip(value):
    """RATE,LENGTH,FACTOR: episodes a metre in (0, 100], their length [m] in (0, 1,000,000], the speed kept in (0, 1]"""
    if isinstance(value, Slip):
        return value
    if isinstance(value, (bytes, dict)) or not isinstance(value, str) and (not hasattr(value, "__len__")
                                                                        or len(value) != 3):
        raise OptionError(f"must be (rate_per_m, length_m, factor), got {shown(value)}")
    try:
        return Slip.parse(value) if isinstance(value, str) else Slip(*value)
    except (TypeError, ValueError) as err:  # "slip factor must lie in (0, 1], got 1.5": the option's own name
        raise OptionError(str(err).removeprefix("slip ")) from None


def _turn_speed(value):
    """(0, 1,000,000] deg/s, or 0 or None for instant turns"""
    if isinstance(value, str):  # a CLI flag's text
        try:
            value = float(value)
        except ValueError:
            raise OptionError(f"not a number: {shown(value)}") from None
    speed = Range(0.0, MAX_TURN_SPEED).check(value)
    return None if speed == 0.0 else speed


_OPTIONS = (
    Option("cutting_model", "cutter", "", "point: the pixel of each trace point (the seed model); disc: every "
           "pixel whose centre comes within cutting_width/2 of the path", "point", ("point", "disc"),
           column="cutting_model"),
    Option("cutting_width", "cutter", "m", "width [m] of the disc cutter (default 0.22 with the disc; none with "
           "the point cutter)", None, Range(0.0, MAX_WIDTH_M, low_open=True), "W", "cutting_width", none=True),
    Option("body_radius", "body", "m", "radius [m] of the mower's body, a disc that never overlaps an "
           "obstacle (0: a point); its centre keeps within one pixel (1/n m) of where the body would touch", 0.0,
           Range(0.0, MAX_WIDTH_M), "R", "body_radius"),
    Option("edge_every", "edge", "sessions", "an edge pass along the boundary of the reachable lawn opens the "
           "first session and every K-th after it (a session starts at each departure from the station; 0: never)",
           0, Range(0, MAX_EDGE_EVERY, whole=True), "K", "edge_every"),
    Option("bounce", "driving", "", "new heading at an obstacle: uniform (a random heading, the seed model), "
           "reflect (mirrored in the wall, plus --bounce-jitter), turn (turned left or right by an angle in "
           "--turn-range)", "uniform", ("uniform", "reflect", "turn"), column="bounce"),
    Option("bounce_jitter", "driving", "deg", "uniform jitter [deg] either way of the reflect bounce (default 0)", None,
           Range(0.0, 180.0), "DEG", "bounce_jitter_deg", none=True),
    Option("turn_range", "driving", "deg", "turn angle range [deg] of the turn bounce, left or right (default 90,270)",
           None, _turn_range, "LO,HI", "turn_range_deg", none=True),
    Option("turn_rate", "driving", "1/m", "random turns [1/m] while driving: a uniform new heading after an "
           "exponential distance (0: none)", 0.0, Range(0.0, MAX_RATE), "PER_M", "turn_rate_per_m"),
    Option("curvature", "driving", "1/m", "wheel imbalance [1/m]: the heading turns by this many radians a "
           "metre, positive to the left", 0.0, Range(-MAX_CURVATURE, MAX_CURVATURE), "PER_M", "curvature_per_m"),
    Option("heading_noise", "driving", "rad/sqrt(m)", "heading diffusion [rad/sqrt(m)]: the heading's variance grows by "
           "its square a metre", 0.0, Range(0.0, MAX_HEADING_NOISE), "RAD_PER_SQRT_M", "heading_noise_rad_per_sqrt_m"),
    Option("slip", "driving", "", "slip episodes: RATE per metre [1/m], LENGTH of ground each [m], at FACTOR of "
           "the speed, e.g. 0.01,2,0.5 (default none)", None, _slip, "RATE,LENGTH,FACTOR", none=True),
    Option("turn_speed", "driving", "deg/s", "rotation speed [deg/s] of turns at bounces and random turns, which "
           "then take time standing still (default: instant)", None, _turn_speed, "DEG_PER_S", "turn_speed_deg_s",
           none=True),
)
OPTIONS: dict[str, Option] = {option.name: option for option in _OPTIONS}
"""Every option by its name, in the order of the docs and of ``--help``."""

DRIVING_OPTIONS = tuple(o.name for o in _OPTIONS if o.group == "driving")
"""The driving options (:mod:`lawnsim.driving`), in their order."""

MOWER_OPTIONS = ("body_radius", "edge_every", *DRIVING_OPTIONS)
"""The options added to the realistic mower after the first tables: in a sweep's digest and a table's
columns only where they are not at their defaults, so that the tables without them stay what they were."""

# the result tables' columns of MOWER_OPTIONS, in run_many's order (the driving options' first, as
# lawnsim.driving.Driving.columns writes them; slip writes three), with their defaults
OPTION_COLUMNS: dict[str, Any] = {
    "bounce": "uniform", "bounce_jitter_deg": None, "turn_range_deg": None, "turn_rate_per_m": 0.0,
    "curvature_per_m": 0.0, "heading_noise_rad_per_sqrt_m": 0.0, "slip_rate_per_m": None, "slip_length_m": None,
    "slip_factor": None, "turn_speed_deg_s": None, "body_radius": 0.0, "edge_every": 0,
}


def option_columns(body_radius: float, edge_every: int, driving) -> dict:
    """The table columns of :data:`MOWER_OPTIONS` not at their defaults (none for today's mower)."""
    columns = driving.columns()
    if body_radius != OPTIONS["body_radius"].default:
        columns["body_radius"] = body_radius
    if edge_every != OPTIONS["edge_every"].default:
        columns["edge_every"] = edge_every
    return columns


def takes_driving_options(function):
    """Give ``function(..., **driving)`` the driving options as keywords, from :data:`OPTIONS`.

    ``function`` declares ``**driving`` last; it is called with every driving option (those not
    given at their defaults), and its signature (``help()``, ``inspect.signature``, an IDE)
    lists each one as a keyword-only parameter with its default. Any other keyword the
    function does not take is a ``TypeError``, as Python's own.
    """
    signature = inspect.signature(function)
    named = [p for p in signature.parameters.values() if p.kind is not inspect.Parameter.VAR_KEYWORD]
    taken = {p.name for p in named}
    driving = [inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=OPTIONS[name].default)
               for name in DRIVING_OPTIONS]
    defaults = {name: OPTIONS[name].default for name in DRIVING_OPTIONS}

    @functools.wraps(function)
    def with_driving_options(*args, **keywords):
        unknown = [key for key in keywords if key not in taken and key not in defaults]
        if unknown:
            raise TypeError(f"{function.__name__}() got an unexpected keyword argument {unknown[0]!r}")
        return function(*args, **{**defaults, **keywords})

    with_driving_options.__signature__ = signature.replace(parameters=[*named, *driving])
    return with_driving_options


def add_cli_options(parser, names, *, defaults: dict | None = None) -> None:
    """Add the CLI flags of the options ``names`` to an argparse parser or group.

    Each flag's ``type`` is :meth:`Option.parse`, so that argparse names the flag in the message
    (``argument --body-radius: must lie in [0, 100], got -1``); its default is the option's
    (or ``defaults[name]``), shown in the help.
    """
    import argparse

    for name in names:
        option = OPTIONS[name]
        default = (defaults or {}).get(name, option.default)

        def parse(text, _option=option):
            try:
                return _option.parse(text)
            except (ValueError, TypeError) as err:
                raise argparse.ArgumentTypeError(str(err)) from None

        parse.__name__ = option.name  # argparse's "invalid <name> value" (unused: ArgumentTypeError wins)
        text = option.help
        if default is not None and "default" not in text:
            text += f" (default {default if isinstance(default, str) else shown(default)})"
        if isinstance(option.values, tuple):
            parser.add_argument(option.flag, choices=option.values, default=default, help=text)
        else:
            parser.add_argument(option.flag, type=parse, default=default, metavar=option.metavar, help=text)


def markdown_table() -> str:
    """The options as a Markdown table, for ``docs/options.md``."""
    rows = ["| option | CLI flag | unit | values | default | table column | what it does |",
            "| --- | --- | --- | --- | --- | --- | --- |"]
    for option in _OPTIONS:
        column = option.column or ("slip_rate_per_m, slip_length_m, slip_factor" if option.name == "slip" else "")
        default = "none" if option.default is None else shown(option.default).strip("'")
        flag = f"{option.flag} {option.metavar}".strip()
        rows.append(f"| `{option.name}` | `{flag}` | {option.unit} | {option.range_text()} | {default} | "
                    f"{f'`{column}`' if column else ''} | {option.help} |")
    return "\n".join(rows) + "\n"
