"""Grass growth (numba): each pixel's height from its last-cut time, and what a growth run records.

The grass of every lawn pixel grows at the rate of the day, ``Growth.rate[d]`` [mm/s] on
day ``d`` (``[d*DAY, (d+1)*DAY)`` s; the last day's rate holds after it), from the cutting
height ``h_cut`` after a cut (from ``h_start`` at ``t = 0`` before the first one), capped at
``h_max``. With ``G(t)`` the growth from 0 to ``t`` (piecewise linear, exact for a rate that
is constant within each day), a pixel last cut at ``t_c`` is, at ``t >= t_c``,
``min(h_max, h_cut + G(t) - G(t_c))`` tall. Heights are never stepped: the recorder keeps
each pixel's last-cut time (:data:`lawnsim._kernels.records.Sward`) and computes heights and
their time-integrals from it exactly.

- :func:`record_cut` — a cut of one pixel at ``t``: adds the integral and the maximum of its
  height over the part of ``[t_c, t]`` inside the recording window, then ``t_c = t``. The
  cutters call it for every pass (:func:`lawnsim._kernels.cutting.cut_capsule_passes`).
- :func:`take_sample` — the lawn at a sample time: mean, maximum, the fraction above each
  threshold, quantiles (exact: the sorted heights) and optionally the whole height map.
- :func:`flush_samples` / :func:`close_sward` — samples due before a time, and the end of a
  run (the remaining samples, the open intervals closed at the end of the run).
"""

from __future__ import annotations

import math

import numpy as np

from . import kernel

DAY = 86400.0  # [s]


@kernel
def recording(sward):
    """Whether ``sward`` records growth: ``False`` for :data:`lawnsim._kernels.records.NO_SWARD` (no room)."""
    return sward.last.shape[0] > 0


@kernel
def growth_to(growth, t):
    """``G(t)`` [mm]: the growth from ``t = 0`` to ``t`` [s] (``t >= 0``)."""
    last = growth.rate.shape[0] - 1
    if last == 0:  # one rate for the whole run
        return growth.rate[0] * t
    d = min(int(t / DAY), last)
    return growth.rise[d] + growth.rate[d] * (t - d * DAY)


@kernel
def _same_rate(growth, t0, t1):
    """Whether the growth rate is the same all through ``[t0, t1]`` (one day, or one rate for the run)."""
    last = growth.rate.shape[0] - 1
    return last == 0 or min(int(t0 / DAY), last) == min(int(t1 / DAY), last)


@kernel
def base_height(growth, cut):
    """The height [mm] a pixel grows from: ``h_cut`` once cut, ``h_start`` before."""
    return growth.h_cut if cut else growth.h_start


@kernel
def height(growth, base, t_cut, t):
    """Height [mm] at ``t`` of a pixel ``base`` mm tall at ``t_cut <= t``."""
    return min(growth.h_max, base + growth_to(growth, t) - growth_to(growth, t_cut))


@kernel
def height_integral(growth, base, t_cut, lo, hi):
    """``integral over [lo, hi] of the height [mm s]`` of a pixel ``base`` mm tall at ``t_cut <= lo <= hi``.

    Exact for a rate constant within each day: day by day, the height is linear in time
    until it meets the cap ``h_max`` and constant after.
    """
    if hi <= lo:
        return 0.0
    room = growth.h_max - base  # growth left before the cap [mm]
    rise = growth_to(growth, lo) - growth_to(growth, t_cut)
    if rise >= room:
        return growth.h_max * (hi - lo)
    last = growth.rate.shape[0] - 1
    d = min(int(lo / DAY), last)
    s = lo
    total = 0.0
    while s < hi:
        e = hi if d == last else min(hi, (d + 1) * DAY)
        rho = growth.rate[d]
        tau = e - s
        if rise + rho * tau <= room:
            total += tau * (rise + 0.5 * rho * tau)
            rise += rho * tau
        else:  # the cap is reached inside this piece (rho > 0 here), and held to hi
            tc = (room - rise) / rho
            total += tc * (rise + 0.5 * rho * tc) + room * (hi - s - tc)
            break
        s = e
        d += 1
    return base * (hi - lo) + total


@kernel
def record_cut(sward, px, py, base, t):
    """Pixel ``(px, py)``, ``base`` mm tall at its last cut, is cut at ``t`` [s]: its height over the
    recording window is added to ``area`` and ``peak``, and its last-cut time becomes ``t``.

    The common case, one linear piece (no change of rate, no cap) from the last cut to ``t``
    inside the window, is the trapezoid ``(t - t_cut) * (base + rise / 2)``, exact for a
    linear height; otherwise :func:`height_integral` walks the pieces.
    """
    growth = sward.growth
    g_t = growth_to(growth, t)
    if t >= sward.window:
        t_cut = sward.last[py, px]
        rise = g_t - (sward.key[py, px] + base)  # G(t) - G(t_cut): the key holds G(t_cut) - base
        h = min(growth.h_max, base + rise)
        if t_cut >= sward.window and h < growth.h_max and _same_rate(growth, t_cut, t):
            sward.area[py, px] += (t - t_cut) * (base + 0.5 * rise)
        else:
            sward.area[py, px] += height_integral(growth, base, t_cut, max(t_cut, sward.window), t)
        if h > sward.peak[py, px]:
            sward.peak[py, px] = h
    sward.last[py, px] = t
    sward.key[py, px] = g_t - growth.h_cut


@kernel
def start_sward(lawn, n, sward):
    """Every lawn pixel ``h_start`` tall at ``t = 0`` (``last`` 0, ``key = -h_start``); ``key`` NaN off the lawn."""
    rows, cols = sward.key.shape
    for py in range(rows):
        for px in range(cols):
            sward.last[py, px] = 0.0
            sward.key[py, px] = -sward.growth.h_start if lawn[py // n, px // n] else math.nan


@kernel
def _sift_down(values, start, stop):
    root = start
    while True:
        child = 2 * root + 1
        if child >= stop:
            return
        if child + 1 < stop and values[child + 1] > values[child]:
            child += 1
        if values[root] >= values[child]:
            return
        values[root], values[child] = values[child], values[root]
        root = child


@kernel
def heapsort(values, m):
    """Sort ``values[:m]`` in place, ascending (O(m log m), no allocation)."""
    for start in range(m // 2 - 1, -1, -1):
        _sift_down(values, start, m)
    for end in range(m - 1, 0, -1):
        values[0], values[end] = values[end], values[0]
        _sift_down(values, np.int64(0), end)


@kernel
def _bin_of(h, lo, scale, last):
    return min(last, int((h - lo) * scale))


@kernel
def _rank(quantiles, j, m):
    """The ``j``-th order statistic (0-based rank) the quantiles need: ``floor(q (m - 1))`` for even
    ``j``, the next one for odd ``j``, of quantile ``j // 2``; ascending in ``j`` for sorted quantiles."""
    return min(int(math.floor(quantiles[j // 2] * (m - 1))) + j % 2, m - 1)


@kernel
def select_quantiles(values, m, lo, hi, quantiles, bins, out):
    """The sorted ``quantiles`` of ``values[:m]`` (all in ``[lo, hi]``) into ``out``: exact, interpolated
    linearly between order statistics (NumPy's default ``method="linear"``).

    A histogram of ``bins.shape[0]`` equal bins over ``[lo, hi]`` finds the bins that hold
    the order statistics needed; only those bins' values are gathered (to the front of
    ``values``, which is reordered) and sorted, so a sample costs a few passes over the
    lawn and two over the bins instead of a sort of the lawn.
    """
    n_q = quantiles.shape[0]
    if n_q == 0 or m == 0:
        return
    if hi <= lo:
        for i in range(n_q):
            out[i] = lo
        return
    n_bins = bins.shape[0]
    last = n_bins - 1
    scale = n_bins / (hi - lo)
    for b in range(n_bins):
        bins[b] = 0
    for i in range(m):
        bins[_bin_of(values[i], lo, scale, last)] += 1
    # flag (bins[b] = -count - 1) the bins that hold the ranks, in one pass: the ranks ascend
    j = np.int64(0)
    seen = np.int64(0)
    for b in range(n_bins):
        count = bins[b]
        while j < 2 * n_q and _rank(quantiles, j, m) < seen + count:
            bins[b] = -count - 1
            j += 1
        seen += count
    gathered = np.int64(0)
    for i in range(m):
        if bins[_bin_of(values[i], lo, scale, last)] < 0:
            values[gathered], values[i] = values[i], values[gathered]
            gathered += 1
    heapsort(values, gathered)
    # read the ranks from the gathered values, again in one pass over the bins
    j = np.int64(0)
    seen = np.int64(0)  # values in the bins before b
    before = np.int64(0)  # gathered values (of flagged bins) before b
    for b in range(n_bins):
        flagged = bins[b] < 0
        count = -bins[b] - 1 if flagged else bins[b]
        while j < 2 * n_q and _rank(quantiles, j, m) < seen + count:
            value = values[before + _rank(quantiles, j, m) - seen]
            i = j // 2
            if j % 2 == 0:
                out[i] = value
            else:  # interpolate between order statistics k and k + 1
                position = quantiles[i] * (m - 1)
                out[i] = out[i] + (value - out[i]) * (position - math.floor(position))
            j += 1
        seen += count
        if flagged:
            before += count


@kernel
def take_sample(lawn, n, cut_map, sward, k):
    """Sample ``k`` of the lawn at ``sward.sample_t[k]``: mean, maximum, fractions above the
    thresholds, quantiles and (if ``snap[k] >= 0``) the height map."""
    growth = sward.growth
    h_max = growth.h_max
    g_ts = growth_to(growth, sward.sample_t[k])
    key = sward.key
    rows, cols = key.shape
    thresholds = sward.thresholds
    n_thr = thresholds.shape[0]
    keep = sward.quantiles.shape[0] > 0
    snap = sward.snap[k]
    above = sward.above
    scratch = sward.scratch
    for j in range(n_thr):
        above[k, j] = 0.0
    first = thresholds[0] if n_thr > 0 else math.inf
    over_first = 0  # pixels above the first threshold, counted in a register (the common case: one threshold)
    total = 0.0
    top = -math.inf
    low = math.inf
    m = np.int64(0)
    for py in range(rows):
        for px in range(cols):
            key_p = key[py, px]
            if key_p != key_p:  # NaN: not lawn
                if snap >= 0:
                    sward.maps[snap, py, px] = math.nan
                continue
            h = min(h_max, g_ts - key_p)
            total += h
            top = max(top, h)
            low = min(low, h)
            over_first += 1 if h > first else 0
            for j in range(1, n_thr):
                if h > thresholds[j]:
                    above[k, j] += 1.0
            if keep:
                scratch[m] = h
            if snap >= 0:
                sward.maps[snap, py, px] = h
            m += 1
    if m == 0:
        return
    sward.mean[k] = total / m
    sward.top[k] = top
    if n_thr > 0:
        above[k, 0] = over_first
    for j in range(n_thr):
        above[k, j] /= m
    if keep:
        select_quantiles(scratch, m, low, top, sward.quantiles, sward.bins, sward.quant[k])


@kernel
def flush_samples(lawn, n, cut_map, sward, t):
    """Take every sample due strictly before ``t`` [s]: the cuts recorded so far are all it sees."""
    k = sward.next[0]
    while k < sward.sample_t.shape[0] and sward.sample_t[k] < t:
        take_sample(lawn, n, cut_map, sward, k)
        k += 1
        sward.next[0] = k


@kernel
def close_sward(lawn, n, cut_map, sward, t_end):
    """The end of a run at ``t_end`` [s]: the samples not taken yet (all at or before ``t_end``), and
    every lawn pixel's height since its last cut added to ``area`` and ``peak``."""
    if not recording(sward):
        return
    k = sward.next[0]
    while k < sward.sample_t.shape[0]:
        take_sample(lawn, n, cut_map, sward, k)
        k += 1
        sward.next[0] = k
    if t_end < sward.window:
        return
    rows, cols = cut_map.shape
    for py in range(rows):
        for px in range(cols):
            if lawn[py // n, px // n]:
                record_cut(sward, px, py, base_height(sward.growth, cut_map[py, px]), t_end)

