"""Monte Carlo studies: the aircraft dispersed about its data, each run trimmed,
analysed and, where asked, simulated in parallel in Rust; the table the program's
``montecarlo --out FILE.csv`` writes."""

import numpy as np

from . import _sixdof

#: The text columns of a study's table.
TEXT_COLUMNS = ("status", "reason")


def frame(columns):
    """A pandas DataFrame of a study's columns (a dict of numpy arrays without pandas),
    one row per run in the order of their index."""
    columns = dict(columns)
    columns["turbulence_seed"] = np.asarray(columns["turbulence_seed"], dtype=object)
    columns["turbulence_seed"][columns["turbulence_seed"] == -1] = None
    for name in TEXT_COLUMNS:
        columns[name] = np.asarray(columns[name], dtype=object)
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


def montecarlo(aircraft, runs=100, *, seed=1, disperse=(), altitude=None, speed=None, mach=None,
               gamma=0.0, aircraft_class=None, category="B", duration=None, dt=0.01, inputs=(),
               turbulence=None, turbulence_model="dryden"):
    """A Monte Carlo study of ``runs`` runs: the aircraft dispersed by ``disperse``, each
    run trimmed at the condition (``altitude`` m, ``speed`` m/s or ``mach``, ``gamma``
    rad; default the aircraft's reference), analysed and, with ``duration`` (s), flown
    from its trim by RK4 at ``dt`` with ``inputs`` (the program's ``--input`` strings) and
    ``turbulence`` (``"light"``, ``"moderate"``, ``"severe"`` or an RMS speed in m/s;
    ``turbulence_model`` ``"dryden"`` or ``"von-karman"``) of the run's own seed.

    ``disperse`` is a list of the program's ``--disperse`` texts,
    ``QUANTITY:normal|uniform:SIZE``: ``"mass:normal:5%"``, ``"cg_x:uniform:0.05m"``,
    ``"Cm:normal:10%"``, ``"initial_q:normal:1deg/s"`` (docs/montecarlo.md lists the
    quantities). Run ``i`` draws from stream ``i`` of a generator seeded with ``seed``: its
    result depends on the seed and its index only.

    Returns a pandas DataFrame (a dict of numpy arrays without pandas), one row per run:
    ``run``, ``turbulence_seed``, the dispersed values, the trim, the modes, the handling
    level and, when simulated, the flight's extremes (SI, radians; NaN where a value is
    not there), ``status`` and ``reason``; the same as ``sixdof montecarlo --out``.
    """
    columns = _sixdof.montecarlo(aircraft, runs, seed, list(disperse), altitude, speed, mach,
                                 gamma, aircraft_class, category, duration, dt, list(inputs),
                                 turbulence, turbulence_model)
    return frame(columns)
