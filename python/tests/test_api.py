"""Every call of the API, its physics checked by relations that hold whatever the
model (a wrong sign or unit breaks them), and its numbers against the program's."""

import cmath
import json
import math
import subprocess

import numpy as np
import pytest

import sixdof

G = 9.80665


@pytest.fixture(scope="module")
def navion():
    return sixdof.Aircraft.builtin("navion")


@pytest.fixture(scope="module")
def tp(navion):
    return navion.trim(altitude=1000.0, speed=55.0)


def test_aircraft(navion):
    assert navion.name == "navion"
    assert navion.controls[:4] == ["elevator", "aileron", "rudder", "throttle"]
    assert navion.states[:12] == ["u", "v", "w", "p", "q", "r", "phi", "theta", "psi",
                                  "north", "east", "altitude"]
    assert set(sixdof.BUILTIN) >= {"navion", "b747", "f16"}
    assert sixdof.Aircraft.load("navion").mass == navion.mass


def test_level_trim_balances_and_agrees_with_its_own_state(tp):
    assert tp.residual < 1e-9
    # Level flight: the body velocity is the airspeed rotated by alpha, lift = weight.
    s = tp.state
    assert s["u"] == pytest.approx(55.0 * math.cos(tp.alpha), rel=1e-12)
    assert s["w"] == pytest.approx(55.0 * math.sin(tp.alpha), rel=1e-12)
    assert tp.load_factor == pytest.approx(1.0, abs=1e-9)
    # Wings level and gamma 0: theta = alpha.
    assert s["theta"] == pytest.approx(tp.alpha, abs=1e-12)
    assert tp.controls["elevator"] == tp.controls["elevator"]
    assert 0.0 < tp.controls["throttle"] < 1.0
    assert tp.condition == {"kind": "wings_level", "altitude": 1000.0, "airspeed": 55.0,
                            "gamma": 0.0}


def test_trim_equals_the_program(tp, program):
    out = subprocess.run([program, "trim", "--aircraft", "navion", "--altitude", "1000m",
                          "--speed", "55m/s", "--json"], capture_output=True, text=True,
                         check=True)
    doc = json.loads(out.stdout)
    assert tp.alpha == doc["alpha"]
    assert tp.state == doc["state"]
    assert tp.controls == doc["controls"]
    assert tp.residual == doc["residual"]


def test_turn_balances_weight_and_turns_at_its_rate(navion):
    # A level turn with the lift banked by mu (the wind-axis roll angle): the force
    # perpendicular to the velocity, n_z along wind -z and n_y along y (per weight),
    # holds the weight up and pulls the path round: n_z cos mu - n_y sin mu = 1 and
    # n_z sin mu + n_y cos mu = V psi' / g.
    for phi in (0.2, math.radians(30.0), 0.8):
        t = navion.trim(altitude=1000.0, speed=55.0, bank=phi)
        nz, ny, mu = t.load_factor, t.lateral_load_factor, t.bank_angle
        assert t.state["phi"] == pytest.approx(phi, abs=1e-12)
        assert abs(mu - phi) < math.radians(1.0)
        assert nz * math.cos(mu) - ny * math.sin(mu) == pytest.approx(1.0, abs=1e-9)
        assert nz * math.sin(mu) + ny * math.cos(mu) == pytest.approx(
            55.0 * t.turn_rate / G, rel=1e-9)
        assert t.turn_rate > 0 and t.condition["kind"] == "turn"


def test_climb_and_other_conditions(navion):
    level = navion.trim(speed=55.0)
    climb = navion.trim(speed=55.0, gamma=math.radians(3.0))
    assert climb.flight_path_angle == pytest.approx(math.radians(3.0), abs=1e-9)
    assert climb.controls["throttle"] > level.controls["throttle"]
    pull = navion.trim(speed=55.0, pull_up_rate=math.radians(5.0))
    assert pull.instantaneous and pull.condition["kind"] == "pull_up"
    # A pull-up at q needs more lift: n = 1 + V q / g.
    assert pull.load_factor == pytest.approx(1 + 55.0 * math.radians(5.0) / G, rel=1e-3)
    roll = navion.trim(speed=55.0, roll_rate=math.radians(10.0))
    assert roll.condition["kind"] == "roll"
    assert navion.trim(speed=55.0, load_factor=1.5, pull_up=True).condition["kind"] == "pull_up"
    glide = navion.trim(speed=55.0, throttle=0.0)
    assert glide.fixed_throttle == 0.0 and glide.flight_path_angle < 0
    assert navion.trim(mach=0.16).airspeed == pytest.approx(0.16 * 340.294, rel=1e-4)


def test_linearize_models_and_ledger(tp):
    lin = tp.linearize()
    assert set(lin.models) == {"longitudinal", "longitudinal_alpha", "lateral",
                               "lateral_beta", "full"}
    m = lin.models["longitudinal"]
    assert m.states == ["u", "w", "q", "theta"] and m.inputs == ["elevator", "throttle"]
    assert m.A.shape == (4, 4) and m.B.shape == (4, 2)
    assert isinstance(m.A, np.ndarray)
    # theta' = q, and u' = ... - g cos(theta0) theta, theta0 of the stability axes
    # being the flight-path angle (0 here).
    assert list(m.A[3]) == [0.0, 0.0, 1.0, 0.0]
    assert m.A[0, 3] == pytest.approx(-G * math.cos(tp.flight_path_angle), rel=1e-12)
    # Pitch damping is negative (a stable aircraft), its unit 1/s; M_q is the A entry
    # the seed's longitudinal model carries, plus M_wdot Z_q (theory.md).
    assert lin.derivatives["m_q"] < 0 and lin.units["m_q"] == "1/s"
    assert lin.models["full"].A.shape[0] >= 12
    assert lin.axes == "stability"
    assert tp.linearize("body").axes == "body"


def test_to_control_poles_equal_the_eigenvalues(tp):
    control = pytest.importorskip("control")
    linalg = pytest.importorskip("scipy.linalg")
    for model in tp.linearize().models.values():
        sys = model.to_control()
        assert isinstance(sys, control.StateSpace)
        assert list(sys.state_labels) == model.states
        assert list(sys.input_labels) == model.inputs
        assert list(sys.output_labels) == model.states
        assert np.array_equal(sys.A, model.A) and np.array_equal(sys.B, model.B)
        poles = sorted(sys.poles(), key=lambda z: (round(z.real, 6), z.imag))
        ours = sorted(model.eigenvalues, key=lambda z: (round(z.real, 6), z.imag))
        # Two eigen-solvers each find a root to within its condition number times the
        # rounding of A (Wilkinson: |d lambda| <= |dA| / |y^H x| for unit right and left
        # eigenvectors x, y). The full model's zero root of heading, north and east,
        # threefold and defective, has no bounded condition: it is found to about the
        # cube root of the rounding, and the roots beside it (the spiral, 0.008 1/s)
        # are moved by it, as their condition says.
        values, left, right = linalg.eig(model.A, left=True, right=True)
        norm = np.linalg.norm(model.A, 2)
        rounding = 1e3 * np.finfo(float).eps * norm
        zero = np.finfo(float).eps ** (1 / 3) * norm
        for p, e in zip(poles, ours, strict=True):
            if abs(e) < zero:
                assert abs(p) < zero
                continue
            k = int(np.argmin(abs(values - e)))
            condition = 1.0 / abs(np.vdot(left[:, k], right[:, k]))
            tolerance = 1e-8 * abs(e) + condition * rounding
            assert abs(p - e) <= tolerance, (model.name, p, e, condition)


def test_modes_characteristics_follow_from_the_eigenvalue(tp):
    modes = tp.modes()
    names = [m.name for m in modes]
    assert names == ["short_period", "phugoid", "dutch_roll", "roll", "spiral"]
    for m in modes:
        lam = m.eigenvalue
        if m.oscillatory:
            assert m.wn == pytest.approx(abs(lam), rel=1e-12)
            assert m.zeta == pytest.approx(-lam.real / abs(lam), rel=1e-12)
            assert m.period == pytest.approx(2 * math.pi / abs(lam.imag), rel=1e-12)
        else:
            assert m.period is None
        if lam.real < 0:
            assert m.t_half == pytest.approx(math.log(2) / -lam.real, rel=1e-12)
            assert m.t_double is None
    # The decoupled models' roots are eigenvalues of the longitudinal/lateral models.
    lin = tp.linearize()
    eig = list(lin.models["longitudinal"].eigenvalues) + list(lin.models["lateral"].eigenvalues)
    for m in modes:
        assert min(abs(m.eigenvalue - e) for e in eig) < 1e-9
    full = tp.modes("full")
    assert all(m.model == "full" for m in full)


def test_handling(tp):
    h = tp.handling()
    assert h.aircraft_class == "I" and h.category == "B"
    assert h.level == max(c["level"] for c in h.criteria)
    for c in h.criteria:
        if c["margin"] is not None and c["margin"] > 0:
            assert c["level"] == 1
    assert tp.handling(aircraft_class="IV", category="A").aircraft_class == "IV"


def test_simulate_holds_the_trim_and_a_doublet_pitches_nose_down_first(navion, tp):
    still = navion.simulate(duration=5.0, dt=0.01, trim=tp)
    assert len(still) == 501 and still.time[-1] == pytest.approx(5.0)
    assert np.max(np.abs(still["q"])) < 1e-6
    assert np.max(np.abs(still["altitude"] - 1000.0)) < 1e-3
    h = navion.simulate(duration=20.0, dt=0.01, trim=tp, inputs=["elevator:doublet:2deg:1s:1s"])
    assert isinstance(h.time, np.ndarray) and isinstance(h["q"], np.ndarray)
    k = int(np.searchsorted(h.time, 1.5))
    # Trailing edge down (positive elevator) pitches the nose down.
    assert h["elevator"][k] == pytest.approx(tp.controls["elevator"] + math.radians(2.0))
    assert h["q"][k] < 0
    assert h.stop is None and not h.failed
    df = h.to_pandas()
    assert list(df["q"]) == list(h["q"]) and "time" in df.columns
    dp = navion.simulate(duration=2.0, dt=0.05, trim=tp, method="dp45")
    assert len(dp) == 41


def test_reprs(tp):
    lin = tp.linearize()
    for obj in (tp, lin, lin.models["lateral"], tp.modes(), tp.handling(), tp.analyze(),
                tp.aircraft.simulate(duration=1.0, trim=tp)):
        text = obj._repr_html_()
        assert text.startswith("<table>") and "</table>" in text
    assert "navion" in repr(tp)
