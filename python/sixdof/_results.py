"""The results that are plain data: linear models, the linearization, modes, handling
qualities and time histories. Each pickles as its data and shows as a table in
Jupyter (``_repr_html_``)."""

import html

import numpy as np


def _cell(value):
    if value is None:
        return "&ndash;"
    if isinstance(value, complex):
        return f"{value.real:.6g} {'+' if value.imag >= 0 else '-'} {abs(value.imag):.6g}j"
    if isinstance(value, float):
        return f"{value:.6g}"
    return html.escape(str(value))


def _table(header, rows, caption=None):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join(
        "<tr>" + "".join(f"<td>{_cell(v)}</td>" for v in row) + "</tr>" for row in rows
    )
    cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
    return f"<table>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


class LinearModel:
    """A linear state-space model ``x' = A x + B u`` (SI units, radians).

    ``A`` and ``B`` are numpy arrays; ``states`` and ``inputs`` name their rows and
    columns, ``state_units`` and ``input_units`` give the units; ``eigenvalues`` are
    those of ``A`` (1/s), as sixdof computes them.
    """

    def __init__(self, name, states, state_units, inputs, input_units, A, B, eigenvalues):
        self.name = name
        self.states = list(states)
        self.state_units = list(state_units)
        self.inputs = list(inputs)
        self.input_units = list(input_units)
        self.A = np.asarray(A, dtype=float)
        self.B = np.asarray(B, dtype=float)
        self.eigenvalues = np.asarray(eigenvalues, dtype=complex)

    def to_control(self):
        """The model as a python-control ``StateSpace`` with its state, input and
        output names (the outputs are the states: ``C = I``, ``D = 0``)."""
        import control

        n, m = self.B.shape
        return control.ss(
            self.A,
            self.B,
            np.eye(n),
            np.zeros((n, m)),
            states=self.states,
            inputs=self.inputs,
            outputs=self.states,
            name=self.name,
        )

    def __repr__(self):
        return f"<sixdof.LinearModel {self.name}: states {self.states}, inputs {self.inputs}>"

    def _repr_html_(self):
        header = ["", *[f"{s} ({u})" for s, u in zip(self.states, self.state_units)],
                  *[f"{i} ({u})" for i, u in zip(self.inputs, self.input_units)]]
        rows = [[f"d{s}/dt", *self.A[k], *self.B[k]] for k, s in enumerate(self.states)]
        return _table(header, rows, f"{self.name}: A | B")


class Linearization:
    """The linearization at a trim point: the dimensional-derivative ledger
    (``derivatives[name]`` in SI, ``units[name]``), the small-disturbance models
    ``longitudinal``, ``longitudinal_alpha``, ``lateral``, ``lateral_beta`` and the
    ``full`` model in ``models``, and the coupling warnings (the decoupled models'
    assumptions that do not hold here), in words."""

    def __init__(self, trim, axes, derivatives, units, models, coupling):
        self.trim = trim
        self.axes = axes
        self.derivatives = dict(derivatives)
        self.units = dict(units)
        self.models = {
            name: m if isinstance(m, LinearModel) else LinearModel(**m)
            for name, m in models.items()
        }
        self.coupling = list(coupling)

    def __repr__(self):
        return f"<sixdof.Linearization ({self.axes} axes) of {self.trim!r}: models {list(self.models)}>"

    def _repr_html_(self):
        rows = [[n, v, self.units[n]] for n, v in self.derivatives.items()]
        return _table(["derivative", "value", "unit"], rows,
                      f"dimensional derivatives ({self.axes} axes)")


class Mode:
    """A mode: ``name`` (``short_period``, ``phugoid``, ``dutch_roll``, ``roll``,
    ``spiral``, ...), the ``model`` it is of, its ``eigenvalue`` (1/s) and what it has
    of natural frequency ``wn`` (rad/s), damping ratio ``zeta``, ``damped_frequency``
    (rad/s), ``period`` (s), ``time_constant`` (s), time to half ``t_half`` and to
    double ``t_double`` (s), cycles to half or double; None where the mode has not
    that (a real root has no period). ``shape``: each state's magnitude, phase (rad)
    and energy share."""

    FIELDS = ("name", "model", "kind", "eigenvalue", "oscillatory", "split", "wn", "zeta",
              "damped_frequency", "period", "time_constant", "t_half", "t_double",
              "cycles_to_half", "cycles_to_double", "shape")

    def __init__(self, **fields):
        for name in self.FIELDS:
            setattr(self, name, fields.get(name))

    def __reduce__(self):
        return (_mode, ({n: getattr(self, n) for n in self.FIELDS},))

    def __eq__(self, other):
        return isinstance(other, Mode) and all(
            getattr(self, n) == getattr(other, n) for n in self.FIELDS
        )

    def __repr__(self):
        e = self.eigenvalue
        return f"<sixdof.Mode {self.name} ({self.model}): {e.real:.6g}{e.imag:+.6g}j>"

    def _repr_html_(self):
        return modes_html([self])


def _mode(fields):
    return Mode(**fields)


def modes_html(modes):
    """The modes as one table."""
    rows = [[m.name, m.model, m.eigenvalue, m.wn, m.zeta, m.period, m.t_half, m.t_double]
            for m in modes]
    return _table(["mode", "model", "eigenvalue (1/s)", "wn (rad/s)", "zeta", "period (s)",
                   "t_half (s)", "t_double (s)"], rows)


class Handling:
    """The MIL-F-8785C handling qualities: the worst ``level`` (1, 2, 3; 4 is worse
    than Level 3; None where nothing could be rated, ``notes`` say why), the
    ``aircraft_class`` and ``category`` rated, ``n_alpha`` (g/rad), the control
    anticipation parameter ``cap`` (1/(g s^2)), and each criterion: its value, Level,
    boundary and signed margin to it (positive inside Level 1)."""

    def __init__(self, level, aircraft_class, category, n_alpha, cap, criteria, notes):
        self.level = level
        self.aircraft_class = aircraft_class
        self.category = category
        self.n_alpha = n_alpha
        self.cap = cap
        self.criteria = [dict(c) for c in criteria]
        self.notes = list(notes)

    def __repr__(self):
        return (f"<sixdof.Handling class {self.aircraft_class} category {self.category}: "
                f"level {self.level}, {len(self.criteria)} criteria>")

    def _repr_html_(self):
        rows = [[c["name"], c["mode"], c["value"], c["unit"], c["level"], c["boundary"],
                 c["margin"], c["paragraph"]] for c in self.criteria]
        return _table(["criterion", "mode", "value", "unit", "level", "boundary", "margin",
                       "paragraph"], rows,
                      f"MIL-F-8785C class {self.aircraft_class}, category {self.category}: "
                      f"level {self.level}")


class History:
    """A simulated time history: ``time`` (s) and every column by name (``h["q"]``):
    the states (m/s, rad/s, rad, m), the controls (rad, fractions) and the air data
    (alpha, beta rad; airspeed m/s; mach; dynamic_pressure Pa; load factors), numpy
    arrays. ``stop`` says why it ended early (None if it ran its duration; ``failed``
    where the solution diverged); ``warnings`` what its results rest on."""

    def __init__(self, columns, warnings, stop, failed):
        self.columns = {k: np.asarray(v) for k, v in columns.items()}
        self.warnings = list(warnings)
        self.stop = stop
        self.failed = failed

    @property
    def time(self):
        """Time, s."""
        return self.columns["time"]

    def __getitem__(self, name):
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"no column '{name}': the columns are {', '.join(self.columns)}") from None

    def __len__(self):
        return len(self.time)

    def keys(self):
        """The column names."""
        return self.columns.keys()

    def to_pandas(self):
        """The history as a pandas DataFrame, one row per sample."""
        import pandas

        return pandas.DataFrame(self.columns)

    def __repr__(self):
        end = f", {self.stop}" if self.stop else ""
        return f"<sixdof.History {len(self)} samples to t = {self.time[-1]:.3f} s{end}>"

    def _repr_html_(self):
        names = [n for n in ("time", "airspeed", "alpha", "q", "theta", "altitude") if n in self.columns]
        k = len(self) - 1
        rows = [[n, self.columns[n][0], self.columns[n][k]] for n in names]
        return _table(["quantity", "first", "last"], rows, repr(self))


class Modes(list):
    """A list of :class:`Mode` that shows as one table."""

    def __reduce__(self):
        return (Modes, (list(self),))

    def _repr_html_(self):
        return modes_html(self)


def trim_html(tp):
    """A trim point as a table: the condition, the air data, the attitude, the
    controls (angles in rad, with degrees beside them)."""
    import math

    rows = [["altitude", tp.altitude, "m", ""], ["airspeed", tp.airspeed, "m/s", ""],
            ["mach", tp.mach, "", ""],
            ["alpha", tp.alpha, "rad", f"{math.degrees(tp.alpha):.3f} deg"],
            ["beta", tp.beta, "rad", f"{math.degrees(tp.beta):.3f} deg"],
            ["theta", tp.state["theta"], "rad", f"{math.degrees(tp.state['theta']):.3f} deg"],
            ["phi", tp.state["phi"], "rad", f"{math.degrees(tp.state['phi']):.3f} deg"],
            ["flight-path angle", tp.flight_path_angle, "rad",
             f"{math.degrees(tp.flight_path_angle):.3f} deg"],
            ["load factor", tp.load_factor, "", ""]]
    units = dict(tp.aircraft.control_units)
    for name, value in tp.controls.items():
        deg = f"{math.degrees(value):.3f} deg" if units.get(name) == "rad" else ""
        rows.append([name, value, units.get(name, ""), deg])
    rows.append(["residual", tp.residual, "", ""])
    notes = "".join(f"<p>{html.escape(n)}</p>" for n in tp.notes)
    return _table(["quantity", "value", "unit", ""], rows,
                  f"{tp.aircraft.name}: {tp.condition['kind'].replace('_', ' ')} trim") + notes


class Report:
    """The analysis report at a trim point: ``trim``, ``linearization``, ``modes`` and
    ``handling``, as the program's ``analyze`` command gives them."""

    def __init__(self, trim, linearization, modes, handling):
        self.trim = trim
        self.linearization = linearization
        self.modes = modes
        self.handling = handling

    def __repr__(self):
        return f"<sixdof.Report at {self.trim!r}: {len(self.modes)} modes, level {self.handling.level}>"

    def _repr_html_(self):
        return (trim_html(self.trim) + self.linearization._repr_html_()
                + modes_html(self.modes) + self.handling._repr_html_())
