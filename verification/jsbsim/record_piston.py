"""Records JSBSim's piston engines with their propellers for the aircraft that
`crates/sixdof/tests/suite/jsbsim_piston.rs` checks sixdof's piston engine and
propeller against: the c172x (eng_io320, fixed-pitch prop_75in2f), the c310 (engIO470D,
constant-speed propC10v) and the pa28 (engIO360C, constant-speed propC8v).

steady (`piston_<aircraft>.csv`): at 100 points over the running range (airspeed,
altitude, angles of attack and sideslip, throttle, the governor's advance lever) the
flight is frozen
(every integrator of `FGPropagate` set to none), the engines are started
(`propulsion/set-running`) and JSBSim runs 40 s at dt 1/120 s so that the manifold
pressure, the propeller's speed and a governed propeller's blade angle settle. What
engine 0 holds before one more step (`*_before`: its states) and what it computed in
that step is recorded: in that step JSBSim first moves the manifold pressure, then
computes the power at that pressure and the propeller's speed before the step, then
steps the speed. The mixture is what the aircraft's own systems set. With the moments
of all engines about the CG (`moments/[lmn]-prop-lbsft`: the engine's torque, the
gyroscopic moment at the inertial body rates, the P-factor) and the CG. Points where
JSBSim's engine has stopped are left out.

turning (`piston_c172p_turning.csv`): the whole c172p's engine as its `<propulsion>`
places it, at 30 points with the flight frozen as above but turning (body rates p, q, r
up to 0.5 rad/s each): the moments of its engine about the CG (`moments/[lmn]-prop-lbsft`:
the torque, the thrust off the CG shifted by the P-factor, and the gyroscopic moment of
the propeller's angular momentum at the inertial rates) and the forces
(`forces/fb[xyz]-prop-lbs`), with the rates relative to the air
(`velocities/[pqr]-aero-rad_sec`; they differ from the inertial ones by the Earth's).

dynamics (`piston_<aircraft>_step.csv`): from a settled point at throttle 0.5, the
throttle steps to 1 (at t = 0) and JSBSim runs 8 s at dt 1/120 s; the states after
every fourth step are recorded, with the time.

Regenerate (from the repository's root, with the PyPI package `jsbsim==1.3.3`):

    python3 -m venv /tmp/jsbsim-venv && /tmp/jsbsim-venv/bin/pip install jsbsim==1.3.3
    /tmp/jsbsim-venv/bin/python verification/jsbsim/record_piston.py
"""

import os
import random
import sys

import jsbsim

HERE = os.path.dirname(os.path.abspath(__file__))

# name: (airspeed range kt, highest altitude ft)
AIRCRAFT = {
    "c172x": ((50.0, 140.0), 12000.0),
    "c310": ((80.0, 200.0), 18000.0),
    "pa28": ((55.0, 140.0), 12000.0),
}
POINTS = int(os.environ.get("POINTS", 100))
DT = 1.0 / 120.0
SETTLE_S = 40.0
STEP_S = 8.0

FREEZE = [
    "simulation/integrator/rate/rotational",
    "simulation/integrator/rate/translational",
    "simulation/integrator/position/rotational",
    "simulation/integrator/position/translational",
]
E = "propulsion/engine[0]/"
STATES = [E + "propeller-rpm", E + "map-pa", E + "blade-angle"]
INPUTS = [
    "fcs/throttle-pos-norm[0]",
    "fcs/mixture-pos-norm[0]",
    "fcs/advance-pos-norm[0]",
    "atmosphere/P-psf",
    "atmosphere/T-R",
    "atmosphere/rho-slugs_ft3",
    "atmosphere/a-fps",
    "propulsion/pt-lbs_sqft",
    "velocities/u-aero-fps",
    "velocities/v-aero-fps",
    "velocities/w-aero-fps",
    "velocities/mach",
    "velocities/pi-rad_sec",
    "velocities/qi-rad_sec",
    "velocities/ri-rad_sec",
    "inertia/cg-x-in",
    "inertia/cg-y-in",
    "inertia/cg-z-in",
]
OUTPUTS = [
    E + "power-hp",
    E + "map-inhg",
    E + "thrust-lbs",
    E + "propeller-torque-ftlb",
    E + "propeller-power-ftlbps",
    E + "advance-ratio",
    E + "thrust-coefficient",
    E + "helical-tip-Mach",
    E + "prop-induced-velocity_fps",
    E + "fuel-flow-rate-pps",
    E + "bsfc-lbs_hphr",
    "moments/l-prop-lbsft",
    "moments/m-prop-lbsft",
    "moments/n-prop-lbsft",
]


def start(name, rng=None):
    fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
    fdm.set_debug_level(0)
    if not fdm.load_model(name):
        sys.exit(f"JSBSim cannot load {name}")
    fdm.set_dt(DT)
    return fdm


def settle(fdm, seconds):
    for _ in range(int(round(seconds / DT))):
        fdm.run()


def place(fdm, kts, h, alpha, beta, throttle, advance):
    fdm["ic/h-sl-ft"] = h
    fdm["ic/vc-kts"] = kts
    fdm["ic/alpha-deg"] = alpha
    fdm["ic/beta-deg"] = beta
    for p in ["ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"]:
        fdm[p] = 0.0
    if not fdm.run_ic():
        sys.exit("run_ic failed")
    for p in FREEZE:
        fdm[p] = 0
    fdm["propulsion/fuel_freeze"] = 1
    fdm["propulsion/set-running"] = -1
    for i in range(2):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = throttle
        fdm[f"fcs/advance-cmd-norm[{i}]"] = advance


def header(f, name, what):
    f.write(f"# JSBSim {jsbsim.__version__}, aircraft/{name}/{name}.xml, {what}\n")
    f.write(f"# dt = {DT!r} s; regenerate: python verification/jsbsim/record_piston.py\n")


def steady(name):
    (v_lo, v_hi), h_max = AIRCRAFT[name]
    rng = random.Random(f"sixdof-piston-{name}")
    fdm = start(name)
    rows = []
    tries = 0
    while len(rows) < POINTS:
        tries += 1
        if tries > 4 * POINTS:
            sys.exit(f"{name}: too many points where the engine stops")
        place(
            fdm,
            rng.uniform(v_lo, v_hi),
            rng.uniform(0.0, h_max),
            rng.uniform(-4.0, 12.0),
            rng.uniform(-10.0, 10.0),
            rng.uniform(0.15, 1.0),
            rng.uniform(0.0, 1.0),
        )
        settle(fdm, SETTLE_S)
        before = [fdm[p] for p in STATES]
        fdm.run()
        if fdm[E + "set-running"] < 0.5:
            continue
        rows.append(before + [fdm[p] for p in STATES] + [fdm[p] for p in INPUTS + OUTPUTS])
    columns = [p + "_before" for p in STATES] + STATES + INPUTS + OUTPUTS
    out = os.path.join(HERE, "data", f"piston_{name}.csv")
    with open(out, "w") as f:
        header(f, name, "engine 0 settled with the flight frozen")
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    print(f"{name}: {len(rows)} points ({tries} tried) -> {out}")


def step(name):
    (v_lo, v_hi), h_max = AIRCRAFT[name]
    fdm = start(name)
    place(fdm, 0.5 * (v_lo + v_hi), 0.3 * h_max, 2.0, 0.0, 0.5, 1.0)
    settle(fdm, SETTLE_S)
    columns = ["t"] + STATES + INPUTS + [E + "power-hp", E + "thrust-lbs"]
    rows = [[0.0] + [fdm[p] for p in columns[1:]]]
    for i in range(2):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = 1.0
    for k in range(int(round(STEP_S / DT))):
        fdm.run()
        if fdm[E + "set-running"] < 0.5:
            sys.exit(f"{name}: the engine stopped in the step")
        rows.append([(k + 1) * DT] + [fdm[p] for p in columns[1:]])
    out = os.path.join(HERE, "data", f"piston_{name}_step.csv")
    with open(out, "w") as f:
        header(f, name, "throttle 0.5 to 1 at t = 0, flight frozen; the states at time t")
        f.write(",".join(columns) + "\n")
        for r in rows[::4]:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    print(f"{name}: step, {len(rows)} steps -> {out}")


TURNING = [
    "velocities/p-aero-rad_sec",
    "velocities/q-aero-rad_sec",
    "velocities/r-aero-rad_sec",
    E + "propeller-rpm",
    "forces/fbx-prop-lbs",
    "forces/fby-prop-lbs",
    "forces/fbz-prop-lbs",
]


def turning(name="c172p", points=30):
    rng = random.Random(13)
    fdm = start(name)
    columns = STATES + INPUTS + TURNING[:3] + OUTPUTS + TURNING[4:]
    rows = []
    while len(rows) < points:
        kts = rng.uniform(60.0, 130.0)
        h = rng.uniform(0.0, 10000.0)
        place(fdm, kts, h, rng.uniform(-4.0, 12.0), rng.uniform(-8.0, 8.0),
              rng.uniform(0.3, 1.0), 1.0)
        for p in ["ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"]:
            fdm[p] = rng.uniform(-0.5, 0.5)
        if not fdm.run_ic():
            sys.exit("run_ic failed")
        for p in FREEZE:
            fdm[p] = 0
        fdm["propulsion/set-running"] = -1
        settle(fdm, SETTLE_S)
        if fdm[E + "set-running"] == 0 or fdm[E + "engine-rpm"] < 500:
            continue
        rows.append([fdm[c] for c in columns])
    out = os.path.join(HERE, "data", f"piston_{name}_turning.csv")
    with open(out, "w") as f:
        header(f, name, "engine 0 settled with the flight frozen, turning")
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    print(f"{name}: turning, {len(rows)} points -> {out}")


def main():
    names = sys.argv[1:] or list(AIRCRAFT) + ["turning"]
    for name in names:
        if name == "turning":
            turning()
            continue
        steady(name)
        step(name)


if __name__ == "__main__":
    main()
