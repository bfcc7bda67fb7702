"""Progress of a long job: a tqdm bar on a terminal or in Jupyter, a line every 10 s anywhere else.

:func:`progress_bar` is what ``run_many``, ``grow`` and sweeps show. On a terminal it is a
tqdm bar (in Jupyter tqdm's widget); when stderr is not a terminal (piped, redirected, CI) a
bar's redrawing would be noise, so it writes one line every :data:`LINE_EVERY_S` seconds
instead: what is done of the total, the time elapsed and an estimate of the time left::

    lawnsim: small_house, 1000 runs: 412/1000 runs (41 %), 20 s elapsed, about 29 s left

Both appear only once the job has run for ``delay`` seconds, and ``TQDM_DISABLE=1`` in the
environment turns both off (the notebooks' scripted runs set it).
"""

from __future__ import annotations

import os
import sys
import time

__all__ = ["LINE_EVERY_S", "ProgressLines", "progress_bar"]

LINE_EVERY_S = 10.0  # [s] between two progress lines off a terminal


def _duration(seconds: float) -> str:
    seconds = round(seconds)
    if seconds < 60:
        return f"{seconds} s"
    minutes, seconds = divmod(seconds, 60)
    if minutes < 60:
        return f"{minutes} min {seconds:02d} s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes:02d} min"


class ProgressLines:
    """A progress report for a stream that is not a terminal: a line every ``every`` seconds.

    It has the part of tqdm's interface the package uses: ``n``, ``update``, ``close`` and
    use as a context manager.
    """

    def __init__(self, total: int, desc: str, unit: str, *, initial: int = 0, delay: float = 0.0,
                 every: float = LINE_EVERY_S, file=None, clock=time.monotonic):
        self.total, self.desc, self.unit, self.n = total, desc, unit, initial
        self.every, self.file, self.clock = every, file, clock
        self.start = clock()
        self.initial = initial
        self.next_line = self.start + max(delay, every)

    def update(self, n: int = 1) -> None:
        self.n += n
        now = self.clock()
        if now >= self.next_line and self.n < self.total:
            self.next_line = now + self.every
            print(self.line(now), file=self.file or sys.stderr, flush=True)

    def line(self, now: float) -> str:
        """``lawnsim: DESC: DONE/TOTAL UNIT (P %), T elapsed, about T left``."""
        elapsed = now - self.start
        done = self.n - self.initial
        left = f", about {_duration(elapsed * (self.total - self.n) / done)} left" if done > 0 else ""
        share = 100 * self.n / self.total if self.total else 100.0
        return (f"lawnsim: {self.desc}: {self.n:,}/{self.total:,} {self.unit}s ({share:.0f} %), "
                f"{_duration(elapsed)} elapsed{left}")

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def _in_jupyter() -> bool:
    """Whether this runs in a Jupyter kernel (where tqdm.auto shows its widget), as tqdm itself tells."""
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None and hasattr(ipython, "get_ipython") else None
    return shell is not None and "IPKernelApp" in getattr(shell, "config", {})


def progress_bar(total: int, enabled: bool, desc: str, unit: str, *, initial: int = 0, delay: float = 2.0,
                 file=None, **tqdm_options):
    """A tqdm bar on a terminal or in Jupyter, :class:`ProgressLines` elsewhere; off when not ``enabled``."""
    from tqdm.auto import tqdm  # imported here: inside Jupyter it loads the widget machinery

    stream = file or sys.stderr
    disabled = not enabled or os.environ.get("TQDM_DISABLE", "").lower() not in ("", "0", "false")
    if disabled or _in_jupyter() or getattr(stream, "isatty", lambda: False)():
        return tqdm(total=total, initial=initial, desc=desc, unit=unit, delay=delay, disable=disabled, file=file,
                    **tqdm_options)
    return ProgressLines(total, desc, unit, initial=initial, delay=delay, file=stream)
