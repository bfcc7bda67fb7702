"""Multi-week grass-growth runs (numba): the parallel batch of :func:`lawnsim.grow`.

Each run is one :func:`lawnsim._kernels.walk.walk` (with the batch's driving behaviour,
``None`` for today's mower) under a mowing timer
(:data:`lawnsim._kernels.records.Schedule`) with a recording
:data:`lawnsim._kernels.records.Sward`, then :func:`lawnsim._kernels.growth.close_sward`
at the end of the run. Runs are spread over the threads with ``prange``; each reseeds the
generator of the thread it lands on, so the results do not depend on the number of
threads.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit, prange

from .growth import close_sward, start_sward
from .records import OK, Schedule, Sward, Tally
from .walk import count_lawn_pixels, walk

QUANTILE_BINS = 1024  # bins of the histogram that finds a sample's quantiles (growth.select_quantiles)

GrowthSpec = namedtuple("GrowthSpec", ["window", "sample_t", "thresholds", "quantiles", "snap"])
"""What every run of a batch records: the window start [s], the sample times [s], thresholds [mm],
quantiles and ``snap`` int64 (S,) (the frame index of a sample, or -1). (The grass, a ``Growth``,
is an argument of its own: numba's parallel loop cannot take a record nested in a record.)"""

GrowthOut = namedtuple(
    "GrowthOut",
    ["mean", "top", "above", "quant", "area", "peak", "maps", "events", "counter", "status", "final", "progress",
     "stop"],
)
"""A batch's outputs, run ``r`` in row ``r`` of each: ``mean``, ``top`` float64 (R, S) [mm];
``above`` (R, S, K); ``quant`` (R, S, Q) [mm]; ``area`` [mm s] and ``peak`` [mm] (R, rows*n,
cols*n), zero on entry; ``maps`` (R, M, rows*n, cols*n) [mm]; ``events`` (R, E, 2); ``counter``
int64 (R, 3) (``Tally.counter``); ``status`` int64 (R,); ``final`` (R, 2); ``progress`` int64 (R,)
(samples taken, readable while the batch runs); ``stop`` uint8 (1,)."""


@njit(cache=True, nogil=True)
def grow_one(ground, motion, machine, plan, behaviour, schedule, length, seed, growth, spec, out, r, lawn_pixels):
    """Run ``r`` of :func:`batch_grow`: its own maps, one walk, the end of its recording."""
    rows, cols = ground.lawn.shape
    n = machine.n
    sward = Sward(
        growth, np.zeros((rows * n, cols * n), dtype=np.float64), np.empty((rows * n, cols * n), dtype=np.float64),
        spec.window, out.area[r], out.peak[r], spec.sample_t, spec.thresholds, spec.quantiles, spec.snap, out.mean[r],
        out.top[r], out.above[r], out.quant[r], out.maps[r], np.empty(lawn_pixels, dtype=np.float64),
        np.empty(QUANTILE_BINS, dtype=np.int64), out.progress[r:r + 1],
    )
    start_sward(ground.lawn, n, sward)
    tally = Tally(
        np.zeros((rows * n, cols * n), dtype=np.bool_),
        np.empty((0, 0), dtype=np.float64),
        np.empty(lawn_pixels, dtype=np.float64),
        out.counter[r],
        out.events[r],
        np.empty((0, 2), dtype=np.float64),
        np.empty(0, dtype=np.float64),
        np.empty((2 * (rows * cols + 2), 2), dtype=np.float64),  # paths.path_buffer_size
        out.final[r],
        out.stop,
        sward,
    )
    timer = Schedule(schedule.on, schedule.start, length, schedule.days)
    status = walk(ground, motion, machine, plan, behaviour, tally, seed, timer)
    if status == OK:
        close_sward(ground.lawn, n, tally.cut_map, sward, motion.duration)
    return status


@njit(cache=True, nogil=True, parallel=True)
def batch_grow(ground, motion, machine, plan, behaviour, schedule, lengths, seeds, growth, spec, out):
    """Independent growth runs in parallel: run ``r`` has seed ``seeds[r]`` and a mowing window
    ``lengths[r]`` [s] long (``schedule`` gives the rest of the timer); each writes row ``r`` of
    the outputs ``out`` (:data:`GrowthOut`). ``behaviour`` is the driving options'
    :data:`lawnsim._kernels.records.Behaviour` or ``None`` (today's mower: numba then compiles
    the walk without the driving code, as for :func:`lawnsim.simulate`).

    Notes
    -----
    Jit-compiled with numba (``cache=True, nogil=True, parallel=True``).
    """
    lawn_pixels = count_lawn_pixels(ground.lawn, machine.n)
    status = out.status  # bound before the parallel loop (numba/numba#5872)
    for r in prange(seeds.shape[0]):
        status[r] = grow_one(ground, motion, machine, plan, behaviour, schedule, lengths[r], seeds[r], growth, spec,
                             out, r, lawn_pixels)
