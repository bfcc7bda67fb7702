"""The inputs of a run: parameters checked, the kernels' records built, the kernels called.

Shared by :func:`lawnsim.simulate` and :func:`lawnsim.run_many`, so that both check the
same things, in the same words, and give the kernels the same records
(:mod:`lawnsim._kernels.records`): lengths in cells of the map, times in seconds.
A kernel is called through :func:`call_kernel`, which runs it in a worker thread and
turns Ctrl-C into a stop flag that the kernel looks at, so an interrupt ends even a
long run within a fraction of a second.
"""

from __future__ import annotations

import math
import numbers
import os
import threading
from dataclasses import dataclass

import numpy as np

from ._kernels.records import Ground, Machine, Motion, Plan
from .battery import home_tree, no_home_tree
from .coverage import lawn_pixel_count, pixels_per_cell
from .defaults import MAX_MOVES, MAX_PIXELS, MAX_REDRAWS, MAX_STEPS
from .maps import GroundMap
from .mower import Mower

__all__ = [
    "MemoryLimitError", "Parameters", "TrappedError", "call_kernel", "check_memory", "check_parameters",
    "check_max_redraws", "ground_record", "machine_record", "motion_record", "plan_record", "trapped_error",
]

MIN_BATTERY_RUN_S = 1.0  # [s] a battery shorter than this would make a run of nothing but trips home
STOP_WAIT_S = 1.0  # [s] how long an interrupted call waits for its kernel to see the stop flag


class TrappedError(RuntimeError):
    """The robot found no free position at distance ``v*dt`` in any direction it drew."""


class MemoryLimitError(ValueError):
    """A run would need more memory than this machine can give it; nothing was allocated."""


def trapped_error(ground: GroundMap, position, step: float, max_redraws: int, seed: int | None = None) -> TrappedError:
    """The error for a robot stuck at ``position`` [m] (a run's seed named when given)."""
    run = f" (run seed {seed})" if seed is not None else ""
    return TrappedError(
        f"the robot is trapped at ({position[0]:.6g}, {position[1]:.6g}) on {ground.name!r}{run}: "
        f"{max_redraws} new headings in a row lead off the lawn within v*dt = {step:g} m "
        f"(use a smaller dt or v)"
    )


@dataclass(frozen=True)
class Parameters:
    """Checked parameters of a run: duration [s], time step [s] (``None``: exact motion), pixels per
    metre, speed [m/s], the number of steps ``K`` (``None`` when exact) and pixels per cell."""

    duration_s: float
    dt: float | None
    n: int
    v: float
    n_steps: int | None
    pixels_per_cell: int


def check_parameters(ground: GroundMap, duration_s, dt, n, v) -> Parameters:
    """Validate simulation parameters and return them normalised.

    Raises
    ------
    TypeError, ValueError
        With a message naming the parameter and its value.
    """
    if not isinstance(ground, GroundMap):
        raise TypeError(f"ground must be a GroundMap (see lawnsim.read_map), got {type(ground).__name__}")
    duration_s = _real("duration_s", duration_s)
    if duration_s < 0:
        raise ValueError(f"duration_s must be >= 0, got {duration_s}")
    if dt is not None:
        dt = _real("dt", dt)
        if dt <= 0:
            raise ValueError(f"dt must be > 0 (or None for exact motion), got {dt}")
    v = _real("v", v)
    if v <= 0:
        raise ValueError(f"v must be > 0, got {v}")
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise ValueError(f"n must be a whole number >= 1, got {n!r}")
    n = int(n)
    k = pixels_per_cell(ground, n)
    pixels = ground.free.size * k * k
    if pixels > MAX_PIXELS:
        raise ValueError(
            f"n = {n} gives a coverage map of {pixels:,} pixels for this "
            f"{ground.width} x {ground.height} m map; the limit is {MAX_PIXELS:,}"
        )
    if dt is None:
        return Parameters(duration_s, None, n, v, None, k)
    steps = duration_s / dt
    if not steps <= MAX_STEPS + 0.5:  # also catches an overflow to inf
        raise ValueError(f"duration_s / dt = {steps:.3g} steps; the limit is {MAX_STEPS:,} (use a larger dt)")
    return Parameters(duration_s, dt, n, v, round(steps), k)


def check_max_redraws(max_redraws) -> int:
    """``max_redraws`` as an int, or ValueError unless it is a whole number >= 1."""
    if isinstance(max_redraws, bool) or not isinstance(max_redraws, numbers.Integral) or max_redraws < 1:
        raise ValueError(f"max_redraws must be a whole number >= 1, got {max_redraws!r}")
    return int(max_redraws)


def _real(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def memory_limit_bytes() -> int:
    """What one call may allocate: half the machine's physical memory (``LAWNSIM_MAX_MEMORY_GB``
    overrides it)."""
    override = os.environ.get("LAWNSIM_MAX_MEMORY_GB")
    if override:
        return int(float(override) * 2**30)
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // 2
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not a POSIX system
        return 8 * 2**30


def check_memory(needs: dict[str, int], advice: str) -> None:
    """Raise :class:`MemoryLimitError` before allocating if the arrays in ``needs`` (name -> bytes)
    exceed :func:`memory_limit_bytes`; the message names the largest and gives ``advice``."""
    total = sum(needs.values())
    limit = memory_limit_bytes()
    if total > limit:
        largest = max(needs, key=needs.get)
        raise MemoryLimitError(
            f"this run needs {total / 2**30:.3g} GiB ({largest} {needs[largest] / 2**30:.3g} GiB), more than the "
            f"{limit / 2**30:.3g} GiB it may use: {advice}"
        )


# -- the kernels' records ---------------------------------------------------------------------


def ground_record(ground: GroundMap, mower: Mower) -> Ground:
    """The map as the kernels take it: cells, the station in cells, the way home with a battery."""
    c = ground.cell_size
    home = home_tree(ground) if mower.battery is not None else no_home_tree()
    return Ground(ground.free, ground.free, c, ground.start[0] / c, ground.start[1] / c, home)


def motion_record(ground: GroundMap, params: Parameters, max_redraws: int) -> Motion:
    """Speed in cells per second; steps (stepped) or the duration alone (exact)."""
    v = params.v / ground.cell_size
    if params.dt is None:
        return Motion(v, True, 0.0, 0, params.duration_s, max_redraws, MAX_MOVES)
    return Motion(v, False, params.dt, params.n_steps, params.duration_s, max_redraws, MAX_MOVES)


def machine_record(ground: GroundMap, params: Parameters, mower: Mower) -> Machine:
    """The cutter in cells and pixels per cell; the battery on the motion's clock (steps when stepped)."""
    radius = mower.radius / ground.cell_size
    run = charge = 0.0
    battery = mower.battery
    if battery is not None:
        if battery.run_s < MIN_BATTERY_RUN_S:
            raise ValueError(
                f"the battery's run time must be at least {MIN_BATTERY_RUN_S:g} s "
                f"({MIN_BATTERY_RUN_S / 60:.3g} min), got {battery.run_s:g} s"
            )
        if params.dt is None:
            run, charge = battery.run_s, battery.charge_s
        else:
            run, charge = float(max(1, round(battery.run_s / params.dt))), float(round(battery.charge_s / params.dt))
    return Machine(params.pixels_per_cell, radius, run, charge, 0.0)


def plan_record(ground: GroundMap, params: Parameters, mower: Mower) -> Plan:
    """The strategy's code, its route [cells] and its parameters by name."""
    c = ground.cell_size
    strategy = mower.strategy
    route = np.empty((0, 2), dtype=np.float64)
    if strategy.plan is not None:
        route = np.ascontiguousarray(strategy.plan(ground, mower.lane_spacing(params.n)), dtype=np.float64) / c
    swath = mower.swath(params.n, params.v, params.dt)
    spiral = strategy.rule == "spiral"
    greedy = strategy.rule == "greedy"
    return Plan(
        strategy.code,
        route,
        swath / c,
        int(strategy.parameter("bounces")) if spiral else 0,
        strategy.parameter("clearance_m") / c if spiral else 0.0,
        int(strategy.parameter("candidates")) if greedy else 0,
    )


def lawn_pixels_of(ground: GroundMap, params: Parameters) -> int:
    """Lawn pixels of the run's coverage map."""
    return lawn_pixel_count(ground, params.n)


# -- calling a kernel ---------------------------------------------------------------------------


def call_kernel(kernel, *args, stop: np.ndarray, poll=None):
    """Call ``kernel(*args)`` in a worker thread and return what it returns.

    The kernel must release the GIL (``nogil=True``) and look at ``stop`` (a uint8 array of
    one element that ``args`` also hand it) now and then. On Ctrl-C the call sets
    ``stop[0] = 1``, waits up to :data:`STOP_WAIT_S` for the kernel to return and raises
    ``KeyboardInterrupt``. A ``MemoryError`` inside the kernel comes out as
    :class:`MemoryLimitError`. ``poll``, if given, is called every 50 ms while the kernel
    runs (a progress bar reading a counter the kernel writes).
    """
    outcome: dict = {}

    def target():
        try:
            outcome["value"] = kernel(*args)
        except BaseException as err:  # handed to the calling thread below
            outcome["error"] = err

    worker = threading.Thread(target=target, name="lawnsim-kernel", daemon=True)
    worker.start()
    try:
        while worker.is_alive():
            worker.join(0.05)
            if poll is not None:
                poll()
    except KeyboardInterrupt:
        stop[0] = 1
        worker.join(STOP_WAIT_S)
        raise
    if "error" in outcome:
        error = outcome["error"]
        if isinstance(error, MemoryError):
            raise MemoryLimitError(f"out of memory in the simulation kernel: {error}") from None
        raise error
    return outcome["value"]
