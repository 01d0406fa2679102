"""sixdof: six-degree-of-freedom flight dynamics of an aircraft.

SI units inside and out (m, kg, s, rad, N); angles in radians. The calls give the same
numbers and the same error messages as the ``sixdof`` program's commands.

    >>> import sixdof
    >>> ac = sixdof.Aircraft.builtin("navion")
    >>> tp = ac.trim(altitude=1000.0, speed=55.0)
    >>> lin = tp.linearize()
    >>> df = sixdof.sweep(ac, altitude=(0.0, 3000.0, 4), speed=(40.0, 80.0, 5))
"""

from ._sixdof import (
    BUILTIN,
    Aircraft,
    FileError,
    InputError,
    ModesError,
    SimulationError,
    SixdofError,
    TrimError,
    TrimPoint,
)
from ._results import Handling, History, Linearization, LinearModel, Mode, Modes, Report
from ._montecarlo import montecarlo
from ._sweep import sweep

__all__ = [
    "BUILTIN",
    "Aircraft",
    "TrimPoint",
    "Linearization",
    "LinearModel",
    "Mode",
    "Modes",
    "Report",
    "Handling",
    "History",
    "sweep",
    "montecarlo",
    "SixdofError",
    "FileError",
    "InputError",
    "TrimError",
    "ModesError",
    "SimulationError",
]


def _restore_aircraft(state):
    """Remakes a pickled :class:`Aircraft` (from its source texts and settings)."""
    return Aircraft._restore(state)


def _restore_trim(aircraft, kwargs):
    """Remakes a pickled :class:`TrimPoint` by trimming again (deterministic)."""
    return aircraft.trim(**kwargs)
