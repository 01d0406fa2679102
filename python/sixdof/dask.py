"""Sweeps and Monte Carlo studies split into chunks on a ``dask.distributed``
cluster: a ``LocalCluster`` or any cluster by its scheduler address, the same code::

    from dask.distributed import Client
    client = Client("tcp://scheduler:8786")      # or Client(LocalCluster(...))
    df = sixdof.dask.sweep(client, ac, altitude=(0.0, 12000.0, 25), speed=(60.0, 260.0, 41))

Each chunk is computed on a worker by the same Rust function as :func:`sixdof.sweep`
and the chunks are put back in order, so the result equals the single-process call's
exactly. The aircraft travels to the workers pickled (a file's text with it), so the
workers need the package but not the aircraft's files.
"""

import numpy as np

from . import _sixdof
from ._montecarlo import TEXT_COLUMNS, frame
from ._sweep import grid, table


def _chunk(lines, aircraft, axes, fixed, aircraft_class, category):
    """The columns of lines ``lines = (start, end)`` of a sweep's grid (on a worker)."""
    return _sixdof.sweep(aircraft, axes, fixed, aircraft_class, category, lines)


def chunks(line_count, point_count, chunk_size):
    """The ranges of lines ``(start, end)`` of chunks of about ``chunk_size`` points.

    A sweep walks each line of its grid (along the speed or Mach axis, else the first)
    from a cold start outwards, each point starting from its neighbour's solution, so a
    chunk is made of whole lines: that is what keeps the result equal to the whole
    sweep's."""
    if not isinstance(chunk_size, int) or isinstance(chunk_size, bool) or chunk_size < 1:
        raise _sixdof.InputError(f"chunk_size must be a positive whole number of points, got {chunk_size!r}")
    per_line = point_count // line_count
    step = max(1, chunk_size // per_line)
    return [(start, min(start + step, line_count)) for start in range(0, line_count, step)]


def sweep(client, aircraft, *, chunk_size=20_000, aircraft_class=None, category="B", **quantities):
    """:func:`sixdof.sweep` on a ``dask.distributed`` client: the grid split into
    chunks of about ``chunk_size`` points (whole lines of the grid), each computed on a
    worker, reassembled in order by the point's index. Same keywords, same result."""
    axes, fixed = grid(quantities)
    line_count, point_count = _sixdof.sweep_size(aircraft, axes, fixed)
    ranges = chunks(line_count, point_count, chunk_size)
    futures = client.map(
        _chunk,
        ranges,
        aircraft=aircraft,
        axes=axes,
        fixed=fixed,
        aircraft_class=aircraft_class,
        category=category,
        pure=False,
    )
    parts = client.gather(futures)
    columns = {}
    for name in parts[0]:
        pieces = [np.asarray(p[name], dtype=object if name in ("status", "reason", "limiting") else None)
                  for p in parts]
        columns[name] = np.concatenate(pieces)
    order = np.argsort(columns["index"], kind="stable")
    columns = {name: values[order] for name, values in columns.items()}
    return table(columns, axes)


def _runs(span, aircraft, runs, keywords):
    """The columns of runs ``span = (start, end)`` of a study (on a worker)."""
    k = keywords
    return _sixdof.montecarlo(aircraft, runs, k["seed"], list(k["disperse"]), k["altitude"],
                              k["speed"], k["mach"], k["gamma"], k["aircraft_class"],
                              k["category"], k["duration"], k["dt"], list(k["inputs"]),
                              k["turbulence"], k["turbulence_model"], span)


def montecarlo(client, aircraft, runs=100, *, chunk_size=1000, seed=1, disperse=(), altitude=None,
               speed=None, mach=None, gamma=0.0, aircraft_class=None, category="B", duration=None,
               dt=0.01, inputs=(), turbulence=None, turbulence_model="dryden"):
    """:func:`sixdof.montecarlo` on a ``dask.distributed`` client: the runs split into
    chunks of ``chunk_size`` consecutive runs, each computed on a worker, put back in
    order. A run's draws depend on the study's seed and its index only, so the result
    equals the single-process call's exactly."""
    if not isinstance(chunk_size, int) or isinstance(chunk_size, bool) or chunk_size < 1:
        raise _sixdof.InputError(f"chunk_size must be a positive whole number of runs, got {chunk_size!r}")
    keywords = dict(seed=seed, disperse=tuple(disperse), altitude=altitude, speed=speed, mach=mach,
                    gamma=gamma, aircraft_class=aircraft_class, category=category,
                    duration=duration, dt=dt, inputs=tuple(inputs), turbulence=turbulence,
                    turbulence_model=turbulence_model)
    # The whole study is checked here, before any chunk goes out.
    _runs((0, 0), aircraft, runs, keywords)
    spans = [(start, min(start + chunk_size, runs)) for start in range(0, runs, chunk_size)]
    futures = client.map(_runs, spans, aircraft=aircraft, runs=runs, keywords=keywords, pure=False)
    parts = client.gather(futures)
    columns = {}
    for name in parts[0]:
        kind = object if name in TEXT_COLUMNS or name == "turbulence_seed" else None
        columns[name] = np.concatenate([np.asarray(p[name], dtype=kind) for p in parts])
    return frame(columns)
