"""Recording cuts (numba): the point cutter, the disc cutter, first-cut times and every pass.

A lawn pixel (side ``1/n`` cell) is cut once, at the first time the cutter reaches
it: :func:`mark` sets it in ``Tally.cut_map``, stores the time in
``Tally.first_cut`` (when kept) and appends it to ``Tally.cut_times``, from which the
coverage at any time and the time to any coverage level follow exactly.

- :func:`cut_point` is the seed model's cutter on a stepped path: the pixel
  ``(floor(x*n), floor(y*n))`` of each trace point.
- :func:`cut_path_pixels` is the point cutter on an exact path: every pixel the
  open segment passes through (the traversal of :func:`lawnsim._kernels.grid.ray_to_wall`
  at pixel scale); with ``count_only`` it counts the uncut lawn pixels instead (the
  ``greedy`` strategy's score).
- :func:`cut_capsule` is the disc cutter: every lawn pixel whose centre lies within
  ``r`` of the segment (the swept disc), row by row, by intersecting each pixel
  row's centre line with the capsule, so its cost is the rows plus the pixels marked.
- :func:`cut_capsule_passes` is the disc cutter of a grass-growth run: every pass over a
  pixel cuts it again (:mod:`lawnsim._kernels.growth` keeps its last-cut time), and the
  recording is split at the sample times.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np

from . import hot, kernel
from .grid import entered_square
from .growth import base_height, flush_samples, record_cut, take_sample
from .records import N_CUT

INF = math.inf

Segment = namedtuple("Segment", ["ax", "ay", "bx", "by", "t0", "t1"])
"""One straight move from ``(ax, ay)`` to ``(bx, by)`` [cells] over ``[t0, t1]`` [s]."""
Cuts = namedtuple("Cuts", ["cut_map", "first_cut", "cut_times", "counter"])
"""The fields of a :data:`lawnsim._kernels.records.Tally` the first-cut recorders write (:func:`mark`):
what :func:`cut_capsule` and :func:`cut_path_pixels` take, so that a call per move passes four
arrays by value rather than the whole tally (:func:`cuts_of`)."""


@hot
def mark(lawn, n, tally, px, py, t):
    """Mark pixel ``(px, py)`` cut at time ``t`` [s] if it is a lawn pixel not yet cut."""
    cut_map = tally.cut_map
    if px < 0 or py < 0 or py >= cut_map.shape[0] or px >= cut_map.shape[1]:
        return
    if cut_map[py, px] or not lawn[py // n, px // n]:
        return
    cut_map[py, px] = True
    if tally.first_cut.shape[0] > 0:
        tally.first_cut[py, px] = t
    k = tally.counter[N_CUT]
    tally.cut_times[k] = t
    tally.counter[N_CUT] = k + 1


@kernel
def _is_uncut_lawn(lawn, n, cut_map, px, py):
    """1 if pixel ``(px, py)`` is on the map, lawn and not cut yet, else 0."""
    if px < 0 or py < 0 or py >= cut_map.shape[0] or px >= cut_map.shape[1]:
        return 0
    return 0 if cut_map[py, px] or not lawn[py // n, px // n] else 1


@hot
def cut_point(lawn, n, tally, x, y, t):
    """The seed model's point cutter: the pixel of the free point ``(x, y)``, cut at ``t``.

    ``(floor(x*n), floor(y*n))``, clamped into the cell that holds the point:
    ``floor(x*n)`` can round up onto the cell's edge when ``x`` is a hair below it.
    """
    i = int(math.floor(x))
    j = int(math.floor(y))
    px = min(int(math.floor(x * n)), i * n + n - 1)
    py = min(int(math.floor(y * n)), j * n + n - 1)
    mark(lawn, n, tally, px, py, t)


@kernel
def cut_path_pixels(lawn, n, cuts, seg, speed, count_only):
    """The point cutter of exact motion: cut every pixel the open segment passes through.

    A pixel is cut at the time the mower enters it, ``t0 + distance / speed``;
    pixels are visited in the order the mower meets them, so ``cut_times`` stays
    sorted. With ``count_only`` nothing is marked and the number of lawn pixels on
    the segment not cut yet is returned (what a mower that remembers where it has
    been would gain by driving it).
    """
    dx = seg.bx - seg.ax
    dy = seg.by - seg.ay
    length = math.hypot(dx, dy)
    uncut = 0
    if length == 0.0:
        return uncut
    cut_map = cuts.cut_map
    ux = dx / length
    uy = dy / length
    # the traversal of ray_to_wall, in pixel units (side 1/n)
    sx = seg.ax * n
    sy = seg.ay * n
    px, py = entered_square(sx, sy, ux, uy)
    total = length * n
    rows, cols = cut_map.shape
    if count_only:
        uncut += _is_uncut_lawn(lawn, n, cut_map, px, py)
    else:
        mark(lawn, n, cuts, px, py, seg.t0)
    step_x = 1 if ux > 0.0 else -1
    step_y = 1 if uy > 0.0 else -1
    # distances (in pixel units) to the next vertical / horizontal pixel line, advanced incremencuts
    t_x = ((px + 1 if ux > 0.0 else px) - sx) / ux if ux != 0.0 else INF
    t_y = ((py + 1 if uy > 0.0 else py) - sy) / uy if uy != 0.0 else INF
    delta_x = abs(1.0 / ux) if ux != 0.0 else INF
    delta_y = abs(1.0 / uy) if uy != 0.0 else INF
    to_seconds = 1.0 / (n * speed)
    while True:
        t = min(t_x, t_y)
        if t >= total:
            return uncut
        move_x = t_x == t
        move_y = t_y == t  # both at once through a pixel corner
        if move_x:
            px += step_x
            t_x += delta_x
        if move_y:
            py += step_y
            t_y += delta_y
        if 0 <= py < rows and 0 <= px < cols and not cut_map[py, px]:  # most pixels are cut already
            if count_only:
                uncut += _is_uncut_lawn(lawn, n, cut_map, px, py)
            else:
                mark(lawn, n, cuts, px, py, seg.t0 + t * to_seconds)


@kernel
def _row_interval(seg, r, y):
    """The x-interval where the horizontal line at height ``y`` meets the capsule
    (the segment, radius ``r``); empty when ``lo > hi``."""
    ax = seg.ax
    ay = seg.ay
    bx = seg.bx
    by = seg.by
    lo = INF
    hi = -INF
    for cx, cy in ((ax, ay), (bx, by)):  # the two end discs
        d = y - cy
        if abs(d) <= r:
            half = math.sqrt(r * r - d * d)
            lo = min(lo, cx - half)
            hi = max(hi, cx + half)
    dx = bx - ax
    dy = by - ay
    length = math.hypot(dx, dy)
    if length > 0.0:  # the band |(p - a) . normal| <= r, 0 <= (p - a) . direction <= length
        ux = dx / length
        uy = dy / length
        # along: (x - ax) ux + (y - ay) uy in [0, length]; across: -(x - ax) uy + (y - ay) ux in [-r, r]
        band_lo = -INF
        band_hi = INF
        e = y - ay
        if ux != 0.0:
            p = -e * uy / ux
            q = (length - e * uy) / ux
            band_lo = max(band_lo, min(p, q))
            band_hi = min(band_hi, max(p, q))
        elif not (0.0 <= e * uy <= length):
            band_hi = -INF
        if uy != 0.0:
            p = (e * ux - r) / uy
            q = (e * ux + r) / uy
            band_lo = max(band_lo, min(p, q))
            band_hi = min(band_hi, max(p, q))
        elif abs(e * ux) > r:
            band_hi = -INF
        if band_lo <= band_hi:
            lo = min(lo, ax + band_lo)
            hi = max(hi, ax + band_hi)
    return lo, hi


@hot
def _capsule_rows(seg, r, n, rows):
    """The pixel rows ``(lo, hi)``, both included, whose centres the capsule (the segment, radius
    ``r`` [cells]) can reach on a map of ``rows`` pixel rows, ``n`` a cell."""
    lo = max(0, int(math.ceil((min(seg.ay, seg.by) - r) * n - 0.5)))
    hi = min(rows - 1, int(math.floor((max(seg.ay, seg.by) + r) * n - 0.5)))
    return lo, hi


@hot
def _row_columns(seg, r, n, yc, cols):
    """The pixel columns ``(lo, hi)``, both included, whose centres on the row at height ``yc``
    lie in the capsule; empty (``lo > hi``) when the row misses it."""
    lo, hi = _row_interval(seg, r, yc)
    if lo > hi:
        return 0, -1
    return max(0, int(math.ceil(lo * n - 0.5))), min(cols - 1, int(math.floor(hi * n - 0.5)))


@kernel
def _sort_tail(values, start, stop):
    """Sort ``values[start:stop]`` in place (insertion sort: the runs a capsule adds are short)."""
    for k in range(start + 1, stop):
        v = values[k]
        m = k - 1
        while m >= start and values[m] > v:
            values[m + 1] = values[m]
            m -= 1
        values[m + 1] = v


@kernel
def cut_capsule(lawn, n, cuts, seg, r, exact_times):
    """The disc cutter: cut every lawn pixel whose centre lies within ``r`` [cells] of the segment.

    With ``exact_times`` a pixel is cut when the disc first reaches its centre,
    ``t0 + (t1 - t0) * s / length`` for the first such arc length ``s``, and the
    times this call appends to ``cut_times`` are sorted; otherwise every pixel is
    cut at ``t1`` (the end of a time step).
    """
    cut_map = cuts.cut_map
    start = cuts.counter[N_CUT]
    ax = seg.ax
    ay = seg.ay
    dx = seg.bx - ax
    dy = seg.by - ay
    length = math.hypot(dx, dy)
    row_lo, row_hi = _capsule_rows(seg, r, n, cut_map.shape[0])
    for py in range(row_lo, row_hi + 1):
        yc = (py + 0.5) / n
        col_lo, col_hi = _row_columns(seg, r, n, yc, cut_map.shape[1])
        for px in range(col_lo, col_hi + 1):
            if cut_map[py, px] or not lawn[py // n, px // n]:
                continue
            t = _contact_time(seg, r, dx, dy, length, (px + 0.5) / n, yc) if exact_times else seg.t1
            mark(lawn, n, cuts, px, py, t)
    if exact_times:
        _sort_tail(cuts.cut_times, start, cuts.counter[N_CUT])


@kernel
def _contact_time(seg, r, dx, dy, length, xc, yc):
    """The time [s] at which a disc of radius ``r`` moving along ``seg`` (``(dx, dy)`` from its start
    to its end, ``length`` long) first covers ``(xc, yc)``, a point of the capsule:
    ``t0 + (t1 - t0) * s / length`` for the first such arc length ``s``."""
    ax = seg.ax
    ay = seg.ay
    if length > 0.0:
        ux = dx / length
        uy = dy / length
        along = (xc - ax) * ux + (yc - ay) * uy
        across = -(xc - ax) * uy + (yc - ay) * ux
        s = along - math.sqrt(max(0.0, r * r - across * across))
        s = min(max(s, 0.0), length)
        return seg.t0 + (seg.t1 - seg.t0) * s / length
    return seg.t0


@kernel
def _capsule_pass(lawn, n, tally, seg, r, after, until):
    """One pass of :func:`cut_capsule_passes`: the pixels of the capsule whose contact time ``t``
    has ``after < t <= until``, each cut again (:func:`lawnsim._kernels.growth.record_cut`) and,
    the first time, marked (:func:`mark`)."""
    cut_map = tally.cut_map
    sward = tally.sward
    start = tally.counter[N_CUT]
    dx = seg.bx - seg.ax
    dy = seg.by - seg.ay
    length = math.hypot(dx, dy)
    row_lo, row_hi = _capsule_rows(seg, r, n, cut_map.shape[0])
    for py in range(row_lo, row_hi + 1):
        yc = (py + 0.5) / n
        col_lo, col_hi = _row_columns(seg, r, n, yc, cut_map.shape[1])
        for px in range(col_lo, col_hi + 1):
            if not lawn[py // n, px // n]:
                continue
            t = _contact_time(seg, r, dx, dy, length, (px + 0.5) / n, yc)
            if t <= after or t > until:
                continue
            was_cut = cut_map[py, px]
            if not was_cut:
                mark(lawn, n, tally, px, py, t)
            record_cut(sward, px, py, base_height(sward.growth, was_cut), t)
    _sort_tail(tally.cut_times, start, tally.counter[N_CUT])


@kernel
def cut_capsule_passes(lawn, n, tally, seg, r):
    """The disc cutter of a growth run (exact motion): every pass over a pixel cuts it.

    Every lawn pixel whose centre lies within ``r`` of the segment is cut at its contact
    time (as :func:`cut_capsule` with exact times), also when it was cut before. A sample
    time ``ts`` inside ``[t0, t1)`` splits the recording, not the motion: the cuts at
    ``t <= ts`` first, then the sample (:func:`lawnsim._kernels.growth.take_sample`), then
    the rest, so a sample sees exactly the cuts up to its time and where the samples fall
    changes neither the path nor any cut.
    """
    sward = tally.sward
    flush_samples(lawn, n, tally.cut_map, sward, seg.t0)
    after = -INF
    while True:
        k = sward.next[0]
        if k < sward.sample_t.shape[0] and sward.sample_t[k] < seg.t1:
            until = sward.sample_t[k]
            _capsule_pass(lawn, n, tally, seg, r, after, until)
            take_sample(lawn, n, tally.cut_map, sward, k)
            sward.next[0] = k + 1
            after = until
        else:
            _capsule_pass(lawn, n, tally, seg, r, after, INF)
            return


@hot
def cuts_of(tally):
    """The :data:`Cuts` of ``tally``: what the cutters write, without the rest of the tally."""
    return Cuts(tally.cut_map, tally.first_cut, tally.cut_times, tally.counter)


@hot
def cut_disc(lawn, n, tally, seg, r, exact_times):
    """The disc cutter's cuts of one straight move (called from compiled kernels; a call per move).

    A tally whose ``sward`` records growth (``sward.last`` not empty: a growth run, which moves
    exactly) gives :func:`cut_capsule_passes` (every pass); any other (the empty
    :data:`lawnsim._kernels.records.NO_SWARD`) :func:`cut_capsule` (first cuts). The choice is
    made at run time, so one compiled walk serves both; :func:`cut_capsule` takes only the
    :data:`Cuts`, not the whole tally, whose sward's arrays a call would otherwise pass by value
    at every move (a ``Tally`` passed whole measured 0.79x the speed of a stepped disc walk).
    """
    if tally.sward.last.shape[0] > 0:
        cut_capsule_passes(lawn, n, tally, seg, r)
    else:
        cut_capsule(lawn, n, cuts_of(tally), seg, r, exact_times)


@hot
def cut_move(ground, motion, machine, tally, seg, speed):
    """Record the cuts of one straight move made at ``speed`` [cells/s] (``motion.v``, or a slip
    episode's speed): the disc (:func:`cut_disc`, which times its cuts from ``seg``'s times), or
    the point cutter of the motion (exact motion times its cuts from the speed)."""
    if machine.radius > 0.0:
        cut_disc(ground.lawn, machine.n, tally, seg, machine.radius, motion.exact)
    elif motion.exact:
        cut_path_pixels(ground.lawn, machine.n, cuts_of(tally), seg, speed, np.bool_(False))
    else:
        cut_point(ground.lawn, machine.n, tally, seg.bx, seg.by, seg.t1)
