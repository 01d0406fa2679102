"""Records JSBSim's aerodynamic forces and moments and its mass properties for the
aircraft that `crates/sixdof/tests/suite/jsbsim.rs` checks the JSBSim reader against.

For each aircraft, 200 states spread over the data's range (angle of attack, sideslip,
body rates, airspeed, altitude including heights in ground effect, attitude, and the
pilot's surface, flap, speed-brake, spoiler and gear commands) are set as JSBSim's
initial condition. The state is then frozen (every integrator of `FGPropagate` set to
none) and JSBSim runs 25 s, so that its flight control system moves the surfaces,
flaps and gear to where the commands put them and every value computed from the
previous frame (`aero/cl-squared`, `aero/alphadot-rad_sec`) has settled. What is
recorded is what JSBSim then used, read back from its properties: the flight
quantities, every property the aircraft's `<aerodynamics>` reads, and the results
`forces/fb[xyz]-aero-lbs` and `moments/[lmn]-aero-lbsft` (body axes, moments about
the CG), with the mass properties `inertia/...` once per aircraft. Engines are not
started, so no fuel burns and the mass properties stay those of the file; the script
checks that.

Regenerate (from the repository's root, with the PyPI package `jsbsim==1.3.3`):

    python3 -m venv /tmp/jsbsim-venv && /tmp/jsbsim-venv/bin/pip install jsbsim==1.3.3
    /tmp/jsbsim-venv/bin/python verification/jsbsim/record.py

which writes `verification/jsbsim/data/<aircraft>.csv` (a `#` header with the JSBSim
version, the aircraft file and the mass properties, then one row per state).
"""

import math
import os
import random
import sys
import xml.etree.ElementTree as ET

import jsbsim

HERE = os.path.dirname(os.path.abspath(__file__))

# name: (airspeed range ft/s, highest altitude ft)
AIRCRAFT = {
    "737": ((200.0, 800.0), 35000.0),
    "B747": ((200.0, 850.0), 35000.0),
    "A320": ((200.0, 800.0), 35000.0),
    "c172p": ((60.0, 250.0), 12000.0),
    "c310": ((80.0, 350.0), 20000.0),
    "f16": ((250.0, 1600.0), 40000.0),
    "SGS": ((50.0, 200.0), 10000.0),
    "sgs233": ((50.0, 200.0), 10000.0),
}
STATES = int(os.environ.get("STATES", 200))
SETTLE_S = 25.0

FLIGHT = [
    "aero/alpha-rad",
    "aero/beta-rad",
    "aero/qbar-psf",
    "velocities/vt-fps",
    "velocities/mach",
    "velocities/p-aero-rad_sec",
    "velocities/q-aero-rad_sec",
    "velocities/r-aero-rad_sec",
    "aero/alphadot-rad_sec",
    "position/h-agl-ft",
    "attitude/phi-rad",
    "attitude/theta-rad",
    "atmosphere/rho-slugs_ft3",
    "aero/h_b-mac-ft",
    "aero/h_b-cg-ft",
]
OUTPUTS = [
    "forces/fbx-aero-lbs",
    "forces/fby-aero-lbs",
    "forces/fbz-aero-lbs",
    "moments/l-aero-lbsft",
    "moments/m-aero-lbsft",
    "moments/n-aero-lbsft",
]
MASS = [
    "inertia/mass-slugs",
    "inertia/weight-lbs",
    "inertia/empty-weight-lbs",
    "inertia/cg-x-in",
    "inertia/cg-y-in",
    "inertia/cg-z-in",
    "inertia/ixx-slugs_ft2",
    "inertia/iyy-slugs_ft2",
    "inertia/izz-slugs_ft2",
    "inertia/ixy-slugs_ft2",
    "inertia/ixz-slugs_ft2",
    "inertia/iyz-slugs_ft2",
]
COMMANDS = [
    ("fcs/elevator-cmd-norm", -1.0, 1.0),
    ("fcs/aileron-cmd-norm", -1.0, 1.0),
    ("fcs/rudder-cmd-norm", -1.0, 1.0),
    ("fcs/flap-cmd-norm", 0.0, 1.0),
    ("fcs/speedbrake-cmd-norm", 0.0, 1.0),
    ("fcs/spoiler-cmd-norm", 0.0, 1.0),
]
FREEZE = [
    "simulation/integrator/rate/rotational",
    "simulation/integrator/rate/translational",
    "simulation/integrator/position/rotational",
    "simulation/integrator/position/translational",
]


def aero_properties(path):
    """Every property the <aerodynamics> of the file reads, in first-use order."""
    aero = ET.parse(path).getroot().find("aerodynamics")
    names = []
    for e in aero.iter():
        if e.tag in ("property", "p", "independentVar"):
            name = e.text.strip().lstrip("-")
            if name not in names:
                names.append(name)
    return names


def record(name, root):
    (v_lo, v_hi), h_max = AIRCRAFT[name]
    path = os.path.join(root, "aircraft", name, name + ".xml")
    fdm = jsbsim.FGFDMExec(root)
    fdm.set_debug_level(0)
    if not fdm.load_model(name):
        sys.exit(f"JSBSim cannot load {name}")
    for p in FREEZE:
        fdm[p] = 0
    span = fdm["metrics/bw-ft"]
    read = [p for p in aero_properties(path) if p not in FLIGHT]
    columns = FLIGHT + read + OUTPUTS
    rng = random.Random(f"sixdof-jsbsim-{name}")
    rows = []
    mass = None
    fdm["ic/terrain-elevation-ft"] = 0.0
    for k in range(STATES):
        low = k % 3 == 0  # a third of the states in ground effect
        fdm["ic/h-agl-ft"] = rng.uniform(3.0, 1.5 * span) if low else rng.uniform(1000.0, h_max)
        fdm["ic/vt-fps"] = rng.uniform(v_lo, v_hi)
        fdm["ic/alpha-rad"] = rng.uniform(-0.25, 0.6)
        fdm["ic/beta-rad"] = rng.uniform(-0.3, 0.3)
        fdm["ic/phi-rad"] = rng.uniform(-0.5, 0.5)
        fdm["ic/theta-rad"] = rng.uniform(-0.2, 0.3)
        fdm["ic/p-rad_sec"] = rng.uniform(-1.0, 1.0)
        fdm["ic/q-rad_sec"] = rng.uniform(-0.5, 0.5)
        fdm["ic/r-rad_sec"] = rng.uniform(-1.0, 1.0)
        for p, lo, hi in COMMANDS:
            fdm[p] = rng.uniform(lo, hi)
        fdm["gear/gear-cmd-norm"] = rng.choice([0.0, 1.0])
        if not fdm.run_ic():
            sys.exit(f"{name}: run_ic failed")
        for _ in range(int(SETTLE_S / fdm.get_delta_t())):
            fdm.run()
        now = [fdm[p] for p in MASS]
        if mass is None:
            mass = now
        elif now != mass:
            sys.exit(f"{name}: the mass properties changed: {mass} -> {now}")
        rows.append([fdm[p] for p in columns])
    out = os.path.join(HERE, "data", name + ".csv")
    with open(out, "w") as f:
        f.write(f"# JSBSim {jsbsim.__version__}, aircraft/{name}/{name}.xml\n")
        f.write("# regenerate: python verification/jsbsim/record.py\n")
        for p, v in zip(MASS, mass):
            f.write(f"# {p} = {v!r}\n")
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    print(f"{name}: {len(rows)} states, {len(columns)} columns -> {out}")


def main():
    root = jsbsim.get_default_root_dir()
    names = sys.argv[1:] or list(AIRCRAFT)
    for name in names:
        record(name, root)


if __name__ == "__main__":
    main()
