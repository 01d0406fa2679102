"""The envelope sweep: a grid of one to three quantities, each point trimmed and
analysed in parallel in Rust; the table the program's ``sweep --out FILE.csv`` writes."""

import numbers

import numpy as np

from . import _sixdof

#: The quantities a sweep varies or holds, with their SI units.
VARIABLES = {
    "altitude": "m",
    "speed": "m/s",
    "mach": "1",
    "gamma": "rad",
    "bank": "rad",
    "load_factor": "1",
    "mass": "kg",
    "xcg": "1",
}


def grid(quantities):
    """The axes ``[(name, start, end, count)]`` and held values ``[(name, value)]`` of
    a sweep's keywords, in the program's order: a range is ``(start, end, count)``, a
    held value a number."""
    axes, fixed = [], []
    for name in quantities:
        if name not in VARIABLES:
            raise _sixdof.InputError(
                f"'{name}' is not a sweep variable ({', '.join(VARIABLES)})"
            )
    # The program's order of the quantities, whatever the keywords' order.
    for name in VARIABLES:
        given = quantities.get(name)
        if given is None:
            continue
        if isinstance(given, numbers.Real):
            fixed.append((name, float(given)))
            continue
        try:
            start, end, count = given
        except (TypeError, ValueError):
            raise _sixdof.InputError(
                f"{name}: give a value or a range (start, end, count), got {given!r}"
            ) from None
        if not isinstance(count, numbers.Integral) or isinstance(count, bool):
            raise _sixdof.InputError(f"{name}: the count of a range is a whole number, got {count!r}")
        if count < 1:
            raise _sixdof.InputError(f"{name}: a range has at least one point, got {count}")
        if count == 1:
            fixed.append((name, float(start)))
        else:
            axes.append((name, float(start), float(end), int(count)))
    return axes, fixed


def table(columns, axes):
    """A pandas DataFrame of the columns (a dict of numpy arrays without pandas), one
    row per point in row-major order of the axes; the point's number is dropped."""
    columns = dict(columns)
    columns.pop("index", None)
    for name in ("status", "reason", "limiting"):
        columns[name] = np.asarray(columns[name], dtype=object)
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


def sweep(aircraft, *, aircraft_class=None, category="B", **quantities):
    """Trims and analyses every point of a grid over the flight envelope, in parallel.

    Each of ``altitude`` (m), ``speed`` (m/s) or ``mach``, ``gamma`` (rad), ``bank``
    (rad) or ``load_factor`` (steady turns), ``mass`` (kg; inertias scale with it) and
    ``xcg`` (fraction of the chord) is a value held at every point or a range
    ``(start, end, count)``; one to three ranges. ``aircraft_class`` (MIL-F-8785C I,
    II-L, II-C, III, IV; default the aircraft's) and ``category`` (A, B, C) rate the
    handling qualities.

    Returns a pandas DataFrame (a dict of numpy arrays where pandas is not installed),
    one row per point, the columns of the program's sweep CSV: the swept quantities,
    ``status`` (``ok``, ``limit``, ``no_convergence``, ``invalid``), ``reason``,
    ``limiting`` and the trim, modes and handling level (SI, radians; NaN where the
    trim failed or the mode is not there).
    """
    axes, fixed = grid(quantities)
    columns = _sixdof.sweep(aircraft, axes, fixed, aircraft_class, category)
    return table(columns, axes)
