"""The mowing timer (numba): when the daily mowing windows open and close.

A :data:`lawnsim._kernels.records.Schedule` gives one window a day, ``[d*DAY + start,
d*DAY + start + length)`` s, on each day ``d`` of the run whose bit ``d % 7`` is set in
``days`` (day 0 begins at ``t = 0``). ``length <= DAY``, so a window can run past midnight
but never into the next day's window; windows that touch (``length == DAY`` on
consecutive mowing days) are one window. The walk (:func:`lawnsim._kernels.walk.walk`)
mows only inside a window: at its end the mower drives home and parks at the station
(phase ``PARKED``) until the next one opens.
"""

from __future__ import annotations

import math

from . import kernel
from .growth import DAY

WEEK_DAYS = 7


@kernel
def mows_on(schedule, d):
    """Whether day ``d`` (``>= 0``) of the run has a mowing window."""
    return d >= 0 and (schedule.days >> (d % WEEK_DAYS)) & 1 == 1


@kernel
def window_end(schedule, t):
    """The end [s] of the mowing window that holds ``t`` (``inf`` if it never ends), or -1 when
    ``t`` lies outside every window."""
    d = int(math.floor(t / DAY))
    for day in (d - 1, d):
        if not mows_on(schedule, day):
            continue
        opens = day * DAY + schedule.start
        closes = opens + schedule.length
        if opens <= t < closes:
            for _ in range(WEEK_DAYS + 1):  # merge with the next day's window when they touch
                day += 1
                if mows_on(schedule, day) and day * DAY + schedule.start <= closes:
                    closes = day * DAY + schedule.start + schedule.length
                else:
                    return closes
            return math.inf  # every day, around the clock
    return -1.0


@kernel
def next_opening(schedule, t):
    """The first time [s] ``>= t`` at which a mowing window opens; ``inf`` if none ever does."""
    d = int(math.floor(t / DAY))
    for day in range(d, d + WEEK_DAYS + 2):
        opens = day * DAY + schedule.start
        if opens >= t and mows_on(schedule, day):
            return opens
    return math.inf
