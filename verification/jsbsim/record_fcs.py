"""Records the outputs of JSBSim's flight control components for the aircraft that
`crates/sixdof/tests/suite/jsbsim_fcs.rs` checks sixdof's reading of `<flight_control>`
and `<system>` against.

Static: for each aircraft, 60 random flight states and pilot commands are set as the
initial condition, the flight is frozen (every integrator of `FGPropagate` set to none)
and JSBSim runs 40 s at its default step of 1/120 s, so that every kinematic, actuator
and filter has come to rest at its input. Recorded: the flight quantities, the pilot's
commands, and the value of every component (its name's property).

Dynamic: `fcs_test/aircraft/fcs-test/fcs-test.xml`, a body with one of each dynamic
component (actuator with lag and rate limit, one with incr/decr rate limits and bias,
kinematic, lag, washout, lead-lag and second-order filters, integrator, PID, sensor with
a lag), its flight frozen, driven by steps and doublets of the pilot's commands for 6 s
at JSBSim's step of 1/120 s: one row per step (`fcs_dynamic.csv`).

Regenerate (from the repository's root, with the PyPI package `jsbsim==1.3.3`):

    python3 -m venv /tmp/jsbsim-venv && /tmp/jsbsim-venv/bin/pip install jsbsim==1.3.3
    /tmp/jsbsim-venv/bin/python verification/jsbsim/record_fcs.py

which writes `verification/jsbsim/data/fcs_<aircraft>.csv`.
"""

import os
import random
import sys
import xml.etree.ElementTree as ET

import jsbsim

HERE = os.path.dirname(os.path.abspath(__file__))
AIRCRAFT = {
    "737": (200.0, 800.0),
    "T38": (200.0, 900.0),
    "pa28": (80.0, 250.0),
    "f16": (250.0, 1500.0),
}
STATES = 60
SETTLE_S = 40.0
FLIGHT = [
    "aero/alpha-rad",
    "aero/beta-rad",
    "aero/qbar-psf",
    "velocities/vt-fps",
    "velocities/mach",
    "velocities/p-aero-rad_sec",
    "velocities/q-aero-rad_sec",
    "velocities/r-aero-rad_sec",
    "position/h-sl-ft",
    "atmosphere/rho-slugs_ft3",
    "atmosphere/a-fps",
    "attitude/phi-rad",
    "attitude/theta-rad",
    "attitude/psi-rad",
]
# What an aircraft's flight control system reads of the loads, recorded as it reads
# them: the f16's pilot's load factors (sixdof's, a step late, come from its own loads).
LOADS_READ = {
    "f16": ["accelerations/n-pilot-y-norm", "accelerations/n-pilot-z-norm"],
}
COMMANDS = [
    ("fcs/elevator-cmd-norm", -1.0, 1.0),
    ("fcs/aileron-cmd-norm", -1.0, 1.0),
    ("fcs/rudder-cmd-norm", -1.0, 1.0),
    ("fcs/pitch-trim-cmd-norm", -1.0, 1.0),
    ("fcs/roll-trim-cmd-norm", -1.0, 1.0),
    ("fcs/yaw-trim-cmd-norm", -1.0, 1.0),
    ("fcs/flap-cmd-norm", 0.0, 1.0),
    ("fcs/speedbrake-cmd-norm", 0.0, 1.0),
    ("fcs/spoiler-cmd-norm", 0.0, 1.0),
    ("gear/gear-cmd-norm", 0.0, 1.0),
    ("fcs/throttle-cmd-norm", 0.0, 1.0),
    ("fcs/steer-cmd-norm", -1.0, 1.0),
]
FREEZE = [
    "simulation/integrator/rate/rotational",
    "simulation/integrator/rate/translational",
    "simulation/integrator/position/rotational",
    "simulation/integrator/position/translational",
]


def property_name(name):
    if "/" in name:
        return name.lstrip("/")
    return "fcs/" + name.strip().lower().replace(" ", "-")


def components(path):
    """The property of every component of the file's <flight_control>."""
    root = ET.parse(path).getroot()
    out = []
    for fcs in [*root.iter("flight_control"), *root.iter("system")]:
        for channel in fcs.iter("channel"):
            for c in channel:
                if c.get("name"):
                    out.append(property_name(c.get("name")))
                for o in c.findall("output"):
                    out.append(o.text.strip())
    return list(dict.fromkeys(out))


def record(name, root):
    v_lo, v_hi = AIRCRAFT[name]
    path = os.path.join(root, "aircraft", name, name + ".xml")
    fdm = jsbsim.FGFDMExec(root)
    fdm.set_debug_level(0)
    if not fdm.load_model(name):
        sys.exit(f"JSBSim cannot load {name}")
    for p in FREEZE:
        fdm[p] = 0
    comps = components(path)
    columns = FLIGHT + LOADS_READ.get(name, []) + [c for c, _, _ in COMMANDS] + comps
    rng = random.Random(f"sixdof-jsbsim-fcs-{name}")
    rows = []
    for _ in range(STATES):
        fdm["ic/h-sl-ft"] = rng.uniform(1000.0, 30000.0)
        fdm["ic/vt-fps"] = rng.uniform(v_lo, v_hi)
        fdm["ic/alpha-rad"] = rng.uniform(-0.2, 0.4)
        fdm["ic/beta-rad"] = rng.uniform(-0.2, 0.2)
        fdm["ic/phi-rad"] = rng.uniform(-0.5, 0.5)
        fdm["ic/theta-rad"] = rng.uniform(-0.2, 0.3)
        fdm["ic/p-rad_sec"] = rng.uniform(-0.5, 0.5)
        fdm["ic/q-rad_sec"] = rng.uniform(-0.3, 0.3)
        fdm["ic/r-rad_sec"] = rng.uniform(-0.5, 0.5)
        for p, lo, hi in COMMANDS:
            fdm[p] = rng.uniform(lo, hi)
        # The throttle moves every engine's together, as sixdof's throttle does.
        for i in range(1, fdm.get_propulsion().get_num_engines()):
            fdm[f"fcs/throttle-cmd-norm[{i}]"] = fdm["fcs/throttle-cmd-norm"]
        if not fdm.run_ic():
            sys.exit(f"{name}: run_ic failed")
        for _ in range(int(SETTLE_S / fdm.get_delta_t())):
            fdm.run()
        rows.append([fdm[p] for p in columns])
    out = os.path.join(HERE, "data", f"fcs_{name}.csv")
    with open(out, "w") as f:
        f.write(f"# JSBSim {jsbsim.__version__}, aircraft/{name}/{name}.xml, dt {fdm.get_delta_t()!r} s\n")
        f.write("# regenerate: python verification/jsbsim/record_fcs.py\n")
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    print(f"{name}: {len(rows)} states, {len(columns)} columns -> {out}")


# The dynamic check: commands in time (s) -> value, steps and doublets.
DYNAMIC_S = 6.0


def command_at(t):
    """The pilot's commands at time t: a step, a doublet and a ramp-free staircase."""
    return {
        "fcs/elevator-cmd-norm": 0.6 if 0.5 <= t < 2.5 else (-0.9 if 2.5 <= t < 4.0 else 0.0),
        "fcs/aileron-cmd-norm": 0.8 if 0.5 <= t < 2.0 else (-0.8 if 2.0 <= t < 3.5 else 0.2),
        "fcs/flap-cmd-norm": 0.8 if 0.5 <= t < 3.5 else 0.2,
        "fcs/rudder-cmd-norm": 1.0 if 0.5 <= t < 2.0 else (-1.0 if 2.0 <= t < 3.5 else 0.0),
        "fcs/pitch-trim-cmd-norm": 0.5 if 1.0 <= t < 3.0 else -0.25,
    }


DYNAMIC = [
    "fcs/elevator-actuator",
    "fcs/aileron-actuator",
    "fcs/flap-control",
    "fcs/rudder-lag",
    "fcs/rudder-washout",
    "fcs/rudder-lead-lag",
    "fcs/rudder-second-order",
    "fcs/trim-integrator",
    "fcs/roll-pid",
    "fcs/rudder-sensor",
]


def record_dynamic():
    """The components of fcs_test/aircraft/fcs-test in time, the flight frozen, JSBSim's
    step 1/120 s: a row per step, the commands applied before the step."""
    root = os.path.join(HERE, "fcs_test")
    fdm = jsbsim.FGFDMExec(root)
    fdm.set_debug_level(0)
    if not fdm.load_model("fcs-test"):
        sys.exit("JSBSim cannot load fcs-test")
    for p in FREEZE:
        fdm[p] = 0
    fdm["ic/h-sl-ft"] = 5000.0
    fdm["ic/vt-fps"] = 150.0
    for p, v in command_at(0.0).items():
        fdm[p] = v
    if not fdm.run_ic():
        sys.exit("fcs-test: run_ic failed")
    dt = fdm.get_delta_t()
    commands = list(command_at(0.0))
    columns = ["time"] + commands + DYNAMIC
    rows = [[0.0] + [fdm[p] for p in commands] + [fdm[p] for p in DYNAMIC]]
    for k in range(1, int(round(DYNAMIC_S / dt)) + 1):
        for p, v in command_at((k - 1) * dt).items():
            fdm[p] = v
        fdm.run()
        rows.append([k * dt] + [fdm[p] for p in commands] + [fdm[p] for p in DYNAMIC])
    out = os.path.join(HERE, "data", "fcs_dynamic.csv")
    with open(out, "w") as f:
        f.write(f"# JSBSim {jsbsim.__version__}, verification/jsbsim/fcs_test/aircraft/fcs-test/fcs-test.xml, dt {dt!r} s\n")
        f.write("# regenerate: python verification/jsbsim/record_fcs.py\n")
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    print(f"fcs-test: {len(rows)} steps -> {out}")


def main():
    root = jsbsim.get_default_root_dir()
    for name in sys.argv[1:] or list(AIRCRAFT):
        record(name, root)
    if not sys.argv[1:]:
        record_dynamic()


if __name__ == "__main__":
    main()
