"""Records JSBSim's trim, linearization and a 30 s elevator doublet of whole aircraft
(aerodynamics, flight control system, engines), which `crates/sixdof/tests/suite/
jsbsim_flight.rs` checks sixdof's reading of the same files against.

For each aircraft of `CONDITIONS`, at its stated altitude and true airspeed in level
flight (flight path angle 0, heading north, at latitude 0 and longitude 0 over JSBSim's
WGS-84 Earth, which rotates), with the engines running and the fuel frozen:

- **trim:** `FGFDMExec.do_trim(1)` (JSBSim's full trim: alpha, the throttles, the pitch
  trim, beta, phi, the aileron and the rudder). What is recorded is JSBSim's converged
  point: alpha, theta, the surface positions and commands, the throttle, the engines'
  spools or propeller speeds, and the residual accelerations at which JSBSim stopped.
- **linearization:** `jsbsim.FGLinearization` at that trim: its state and input names
  and its system matrix (the whole of it, row by row).
- **doublet:** from the trim, `fcs/elevator-cmd-norm` is +0.1 from 1 s to 2 s and -0.1
  from 2 s to 3 s, then 0, and JSBSim flies 30 s at a step of 1/960 s (`DOUBLET_DT`) with
  every integrator of `FGPropagate` set to fourth-order Adams-Bashforth (`INTEGRATOR`);
  the flight is recorded every 0.1 s. The step is finer than JSBSim's usual 1/120 s
  because its error at the doublet's steps in command is of first order in the step
  (the same with second-order Adams-Bashforth: a timing of one step, not the
  integrator's order): on the 737, the pitch
  rate 0.1 s after the reversal is -0.016677, -0.016442 and -0.016325 rad/s at 1/120,
  1/240 and 1/480 s, differences that halve with the step, towards -0.01621. At 1/960 s
  it is -0.01627, 6e-5 rad/s (0.13 % of the pitch rate's largest value) from that limit.
  The f16 flies its doublet at 1/120 s (`DOUBLET_DT_OF`): its flight control system has
  parts whose law is JSBSim's step (a PID's derivative, a kinematic's rate limit, the
  load factors read a step late), which sixdof models at 1/120 s.

Regenerate (from the repository's root, with the PyPI package `jsbsim==1.3.3`):

    python3 -m venv /tmp/jsbsim-venv && /tmp/jsbsim-venv/bin/pip install jsbsim==1.3.3 numpy
    /tmp/jsbsim-venv/bin/python verification/jsbsim/record_flight.py

which writes `verification/jsbsim/data/flight_<aircraft>.json`.
"""

import json
import math
import os
import sys

import jsbsim
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(jsbsim.__file__)

# aircraft: (altitude ft, true airspeed ft/s), level flight. The 737's is its own
# `cruise_init.xml`, the c172x's its `reset01.xml` (4000 ft, 100 kt); the c172p flies
# the c172x's (its own `reset01.xml` is a 3 deg climb at 2000 ft, which this level
# flight does not hold); the others are conditions where JSBSim's full trim converges.
CONDITIONS = {
    "737": (30000.0, 750.0),
    "c172x": (4000.0, 168.78),
    "c172p": (4000.0, 168.78),
    "f16": (10000.0, 600.0),
    "B747": (35000.0, 800.0),
    "A320": (20000.0, 600.0),
    "T38": (20000.0, 700.0),
    "pa28": (3000.0, 150.0),
}
DT = 1.0 / 120.0
DOUBLET_DT = 1.0 / 960.0
# Aircraft whose flight control system JSBSim runs in steps that sixdof's model takes
# at JSBSim's usual 1/120 s (the f16's PID derivatives, its kinematic rate limits and
# the load factors it reads a step late): their doublet is flown at that step.
DOUBLET_DT_OF = {"f16": DT}
# FGPropagate's eAdamsBashforth4.
INTEGRATOR = 5
INTEGRATORS = [
    "simulation/integrator/rate/rotational",
    "simulation/integrator/rate/translational",
    "simulation/integrator/position/rotational",
    "simulation/integrator/position/translational",
]
DOUBLET = 0.1
DURATION = 30.0
EVERY = 12  # steps between records: 0.1 s

TRIM = [
    "aero/alpha-deg",
    "aero/beta-deg",
    "attitude/theta-deg",
    "attitude/phi-deg",
    "velocities/vt-fps",
    "position/h-sl-ft",
    "atmosphere/rho-slugs_ft3",
    "accelerations/gravity-ft_sec2",
    "inertia/weight-lbs",
    "fcs/elevator-cmd-norm",
    "fcs/pitch-trim-cmd-norm",
    "fcs/aileron-cmd-norm",
    "fcs/rudder-cmd-norm",
    "fcs/elevator-pos-rad",
    "fcs/left-aileron-pos-rad",
    "fcs/rudder-pos-rad",
    "fcs/throttle-cmd-norm",
    "accelerations/udot-ft_sec2",
    "accelerations/vdot-ft_sec2",
    "accelerations/wdot-ft_sec2",
    "accelerations/pdot-rad_sec2",
    "accelerations/qdot-rad_sec2",
    "accelerations/rdot-rad_sec2",
]
# What an aircraft's flight control system holds at the trim beyond TRIM: the f16's
# pitch and yaw PIDs (output and input: their integrals are output - kp input), which
# JSBSim's trim leaves where its iterations put them, and what its channels read.
TRIM_FCS = {
    "f16": [
        "fcs/g-load-pid",
        "fcs/pitch-trim-error",
        "fcs/yaw-load-pid",
        "fcs/yaw-trim-error",
        "fcs/elevator-pos-norm",
        "accelerations/n-pilot-z-norm",
        "velocities/vc-kts",
        "velocities/vg-fps",
        "inertia/mass-slugs",
        "inertia/cg-x-in",
        "inertia/cg-z-in",
    ],
}
ENGINE = ["n1", "n2", "engine-rpm", "thrust-lbs"]
FLIGHT = [
    "velocities/vt-fps",
    "aero/alpha-deg",
    "aero/beta-deg",
    "attitude/theta-deg",
    "attitude/phi-deg",
    "attitude/psi-deg",
    "velocities/p-rad_sec",
    "velocities/q-rad_sec",
    "velocities/r-rad_sec",
    "position/h-sl-ft",
    "fcs/elevator-pos-rad",
]


def start(name, altitude, speed):
    fdm = jsbsim.FGFDMExec(ROOT, None)
    fdm.set_debug_level(0)
    if not fdm.load_model(name):
        sys.exit(f"{name}: JSBSim did not load it")
    fdm.set_dt(DT)
    for k, v in {
        "ic/h-sl-ft": altitude,
        "ic/vt-fps": speed,
        "ic/gamma-deg": 0.0,
        "ic/psi-true-deg": 0.0,
        "ic/lat-geod-deg": 0.0,
        "ic/long-gc-deg": 0.0,
        "ic/beta-deg": 0.0,
        "ic/phi-deg": 0.0,
    }.items():
        fdm[k] = v
    for k in INTEGRATORS:
        fdm[k] = INTEGRATOR
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["propulsion/fuel_freeze"] = 1
    fdm.run()
    fdm.do_trim(1)
    return fdm


def engines(fdm):
    out = []
    i = 0
    while fdm.get_property_manager().hasNode(f"propulsion/engine[{i}]/thrust-lbs"):
        out.append(
            {
                k: fdm[f"propulsion/engine[{i}]/{k}"]
                for k in ENGINE
                if fdm.get_property_manager().hasNode(f"propulsion/engine[{i}]/{k}")
            }
        )
        i += 1
    return out


def record(name, altitude, speed):
    fdm = start(name, altitude, speed)
    trim = {k: fdm[k] for k in TRIM + TRIM_FCS.get(name, [])}
    trim["engines"] = engines(fdm)
    lin = jsbsim.FGLinearization(fdm)
    a = np.array(lin.system_matrix)
    linear = {
        "x_names": list(lin.x_names),
        "x_units": list(lin.x_units),
        "u_names": list(lin.u_names),
        "A": a.tolist(),
        "B": np.array(lin.input_matrix).tolist(),
        "x0": list(lin.x0),
    }
    # A fresh trim for the run: the linearization moves JSBSim's state.
    fdm = start(name, altitude, speed)
    doublet_dt = DOUBLET_DT_OF.get(name, DOUBLET_DT)
    fdm.set_dt(doublet_dt)
    steps = int(round(DURATION / doublet_dt))
    every = int(round(EVERY * DT / doublet_dt))
    history = {k: [] for k in ["t"] + FLIGHT}
    for n in range(steps + 1):
        t = n * doublet_dt
        if n % every == 0:
            history["t"].append(round(t, 6))
            for k in FLIGHT:
                history[k].append(fdm[k])
        if n == steps:
            break
        # The command for the step from t to t + dt, as sixdof's simulation holds a
        # step input from its time on (switching at the 1 s and 2 s and 3 s marks).
        mid = t + 0.5 * doublet_dt
        cmd = DOUBLET if 1.0 <= mid < 2.0 else -DOUBLET if 2.0 <= mid < 3.0 else 0.0
        fdm["fcs/elevator-cmd-norm"] = cmd
        fdm.run()
    return {
        "jsbsim": jsbsim.__version__,
        "aircraft": f"aircraft/{name}/{name}.xml",
        "condition": {
            "altitude_ft": altitude,
            "vt_fps": speed,
            "gamma_deg": 0.0,
            "psi_deg": 0.0,
            "latitude_deg": 0.0,
            "longitude_deg": 0.0,
        },
        "dt": DT,
        "doublet_dt": doublet_dt,
        "integrators": {k.rsplit("/", 2)[-2] + "/" + k.rsplit("/", 1)[-1]: INTEGRATOR
                        for k in INTEGRATORS},
        "doublet": {"property": "fcs/elevator-cmd-norm", "amplitude": DOUBLET,
                    "up": [1.0, 2.0], "down": [2.0, 3.0]},
        "trim": trim,
        "linearization": linear,
        "doublet_history": history,
    }


def main():
    names = sys.argv[1:] or list(CONDITIONS)
    for name in names:
        altitude, speed = CONDITIONS[name]
        data = record(name, altitude, speed)
        path = os.path.join(HERE, "data", f"flight_{name}.json")
        with open(path, "w") as f:
            json.dump(data, f, indent=1)
            f.write("\n")
        eig = np.linalg.eigvals(np.array(data["linearization"]["A"]))
        big = sorted((e for e in eig if abs(e) > 1e-6), key=lambda e: -abs(e))
        print(f"{name}: alpha {data['trim']['aero/alpha-deg']:.4f} deg, throttle "
              f"{data['trim']['fcs/throttle-cmd-norm']:.4f}, roots "
              + ", ".join(f"{e.real:.4f}{e.imag:+.4f}j" for e in big[:6]))
        assert all(math.isfinite(x) for x in data["doublet_history"]["aero/alpha-deg"])


if __name__ == "__main__":
    main()
