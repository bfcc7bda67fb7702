"""lawnsim: simulate a robotic lawnmower on a ground map and measure the lawn it cuts.

>>> import lawnsim
>>> ground = lawnsim.read_map("maps/small_house.csv")    # doctest: +SKIP
>>> result = lawnsim.simulate(ground, 2 * 3600, seed=1)  # doctest: +SKIP
>>> result.coverage                                      # doctest: +SKIP
"""

from . import analysis
from .battery import Battery
from .defaults import MOWER_SPEED
from .experiments import compare_strategies, physical_bound_s, run_many
from .growth import Grass, Schedule, grow, hours_for_share
from .inputs import MemoryLimitError, TrappedError
from .maps import GroundMap, MapError, read_map
from .mower import Mower
from .result import SimulationResult
from .seeds import resolve_seed, run_seeds
from .simulation import simulate
from .strategies import STRATEGIES, Strategy, register

__all__ = [
    "MOWER_SPEED",
    "STRATEGIES",
    "Battery",
    "Grass",
    "GroundMap",
    "MapError",
    "MemoryLimitError",
    "Mower",
    "Schedule",
    "SimulationResult",
    "Strategy",
    "TrappedError",
    "compare_strategies",
    "grow",
    "hours_for_share",
    "physical_bound_s",
    "read_map",
    "register",
    "resolve_seed",
    "run_many",
    "run_seeds",
    "simulate",
]

__version__ = "0.1.0"

_PLOTTING = ("plot_map", "plot_trace", "plot_coverage", "animate_trace")
_GROWTH_PLOTTING = ("plot_height_map", "plot_height_distribution", "plot_share_within", "animate_heights")


def __getattr__(name):  # plotting is imported on first use: matplotlib is slow to import
    if name in _PLOTTING:
        from . import plotting

        return getattr(plotting, name)
    if name in _GROWTH_PLOTTING:
        from . import growth_plots

        return getattr(growth_plots, name)
    raise AttributeError(f"module 'lawnsim' has no attribute {name!r}")
