"""Bit-identity of this checkout against an earlier commit, over many configurations.

Usage::

    python benchmarks/bit_identity.py --before 08a5158      # any git ref

The earlier commit is checked out into a temporary git worktree, and the same script runs
in a fresh process of each version: ``simulate`` over three maps, four strategies, stepped
(dt 0.1 and 0.5 s) and exact motion, the point and the disc cutter, with and without a
battery, two seeds each (a hash of the trace, its times, the first-cut map, the events and
the final position), ``run_many`` tables (disc, checkpoints; the seed model; a battery) and a
``compare_strategies`` table (a hash of each CSV); the driving options, a body with the edge
pass, and ``grow`` (with and without driving options). It prints how many fingerprints agree and
names those that do not. Only the public API is used, which both versions share. A change
meant to leave today's numbers alone must report no difference.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

FINGERPRINTS = r"""
import hashlib, json
import numpy as np
import lawnsim
from lawnsim import Battery

maps = {name: lawnsim.read_map(f"{maps_dir}/{name}.csv") for name in ("simple", "small_house", "my_map")}

def digest(*arrays):
    m = hashlib.sha256()
    for a in arrays:
        if a is None:
            m.update(b"none")
            continue
        a = np.ascontiguousarray(a)
        m.update(str(a.dtype).encode()); m.update(str(a.shape).encode()); m.update(a.tobytes())
    return m.hexdigest()[:16]

def table_digest(table):
    return hashlib.sha256(table.to_csv(index=False).encode()).hexdigest()[:16]

out = {}
for name, g in maps.items():
    for strategy in ("random", "greedy", "spiral", "boustrophedon"):
        for dt in (0.1, 0.5, None):
            if dt is None and strategy == "spiral":
                continue
            for model in ("point", "disc"):
                for battery in (None, Battery(10, 5)):
                    for seed in (1, 7):
                        r = lawnsim.simulate(g, 2400 if dt is not None else 5400, dt=dt, seed=seed,
                                             strategy=strategy, cutting_model=model, battery=battery)
                        key = f"simulate/{name}/{strategy}/{dt}/{model}/{battery is not None}/{seed}"
                        out[key] = digest(r.trace, r.trace_times, r.first_cut, r.events, np.array(r.final_position))
    for dt in (0.1, None):
        for strategy in ("random", "greedy"):
            t = lawnsim.run_many(g, 3600, runs=6, dt=dt, seed=3, strategy=strategy, cutting_model="disc",
                                 checkpoints_s=[600, 1800, 3600], progress=False)
            out[f"run_many/{name}/{strategy}/{dt}"] = table_digest(t)
    out[f"run_many/{name}/seed model"] = table_digest(lawnsim.run_many(g, 1800, runs=8, seed=5, progress=False))
    out[f"run_many/{name}/battery"] = table_digest(
        lawnsim.run_many(g, 3600, runs=4, dt=None, seed=5, battery=Battery(10, 5), progress=False))
out["compare_strategies/simple"] = table_digest(
    lawnsim.compare_strategies(maps["simple"], 3600, runs=4, seed=2, dt=None, progress=False))
house = maps["small_house"]
driving = {"reflect": dict(bounce="reflect", bounce_jitter=30, turn_speed=90),
           "turn-slip": dict(bounce="turn", turn_range=(30, 120), turn_rate=0.05, slip=(0.02, 0.5, 0.5)),
           "drift": dict(curvature=0.02, heading_noise=0.05)}
for label, options in driving.items():
    for dt in (0.1, None):
        for strategy in ("random", "greedy"):
            r = lawnsim.simulate(house, 2400, dt=dt, seed=3, strategy=strategy, cutting_model="disc",
                                 battery=Battery(10, 5), **options)
            out[f"driving/{label}/{dt}/{strategy}"] = digest(r.trace, r.trace_times, r.first_cut, r.events,
                                                              np.array(r.final_position))
for strategy in ("random", "boustrophedon"):
    r = lawnsim.simulate(house, 3600, dt=None, seed=2, strategy=strategy, cutting_model="disc", n=10,
                         body_radius=0.2, edge_every=1, battery=Battery(10, 5))
    out[f"body+edge/{strategy}"] = digest(r.trace, r.trace_times, r.first_cut, r.events, np.array(r.final_position))
from lawnsim.growth import DAY_S, Schedule
for label, options in {"today": {}, "reflect": dict(bounce="reflect", heading_noise=0.05)}.items():
    g = lawnsim.grow(house, 2 * DAY_S, schedule=Schedule(4, days="mon"), runs=2, seed=4, progress=False,
                     quantiles=(0.5, 0.9), frame_times_s=[DAY_S], **options)
    out[f"grow/{label}"] = table_digest(g.samples) + digest(g.mean_height_mm, g.max_height_mm, g.frames_mm,
                                                            g.final_positions, *g.events)
print(json.dumps(out))
"""


def fingerprints(package: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(package)}
    code = FINGERPRINTS.replace("{maps_dir}", str(ROOT / "maps"))
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True,
                          cwd=tempfile.gettempdir())
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", required=True, help="git ref of the earlier version")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        before = Path(scratch) / "before"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(before), args.before],
                       check=True)
        try:
            old, new = fingerprints(before), fingerprints(ROOT)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(before)], check=False)
    differ = [key for key in old if old[key] != new.get(key)]
    print(f"# before = {args.before}, after = this checkout: {len(old) - len(differ)} of {len(old)} fingerprints "
          f"bit-identical")
    for key in differ:
        print(f"differs: {key}")
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
