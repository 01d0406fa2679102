"""Records JSBSim's guidance components (in `systems/GNCUtilities.xml`) on the c172x:
the `<angle>` to the selected heading, which `crates/sixdof/tests/suite/jsbsim_fcs.rs`
checks sixdof's reading against, with the `<waypoint_heading>` it reads (which sixdof
does not compute: JSBSim solves the geodesic on the ellipsoid) and the
`<waypoint_distance>`.

At 40 places spread over the Earth (geodetic latitude -80 to 80 deg, any longitude) with
targets near and far, and an actual and a specified heading anywhere in the circle,
JSBSim's state is set and frozen (every integrator of `FGPropagate` set to none) and
its flight control system runs one step. What is recorded is what the components read
(`position/lat-geod-rad`, `position/long-gc-rad`, the target and the headings) and what
they gave.

Regenerate (from the repository's root, with the PyPI package `jsbsim==1.3.3`):

    /tmp/jsbsim-venv/bin/python verification/jsbsim/record_guidance.py

which writes `verification/jsbsim/data/guidance_c172x.csv`.
"""

import math
import os
import random

import jsbsim

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(jsbsim.__file__)
INTEGRATORS = [
    "simulation/integrator/rate/rotational",
    "simulation/integrator/rate/translational",
    "simulation/integrator/position/rotational",
    "simulation/integrator/position/translational",
]
READ = [
    "position/lat-geod-rad",
    "position/long-gc-rad",
    "guidance/target_wp_latitude_rad",
    "guidance/target_wp_longitude_rad",
    "navigation/actual-heading-rad",
    "guidance/specified-heading-rad",
    "guidance/heading-selector-switch",
]
GAVE = ["guidance/wp-heading-rad", "guidance/wp-distance", "guidance/angle-to-heading-rad"]


def main():
    rng = random.Random(13)
    fdm = jsbsim.FGFDMExec(ROOT, None)
    fdm.set_debug_level(0)
    fdm.load_model("c172x")
    rows = []
    for k in range(40):
        lat = math.radians(rng.uniform(-80.0, 80.0))
        lon = math.radians(rng.uniform(-180.0, 180.0))
        # Half the targets within a degree, half anywhere.
        spread = 0.02 if k % 2 == 0 else 1.4
        target_lat = max(-1.5, min(1.5, lat + rng.uniform(-spread, spread)))
        target_lon = lon + rng.uniform(-spread, spread) * (1.0 if k % 2 == 0 else 2.0)
        fdm["ic/lat-geod-rad"] = lat
        fdm["ic/long-gc-rad"] = lon
        fdm["ic/h-sl-ft"] = 4000.0
        fdm["ic/vt-fps"] = 160.0
        fdm.run_ic()
        for i in INTEGRATORS:
            fdm[i] = 0
        fdm["guidance/target_wp_latitude_rad"] = target_lat
        fdm["guidance/target_wp_longitude_rad"] = target_lon
        fdm["navigation/actual-heading-rad"] = rng.uniform(-math.pi, 2.0 * math.pi)
        fdm["guidance/specified-heading-rad"] = rng.uniform(-math.pi, 2.0 * math.pi)
        fdm["guidance/heading-selector-switch"] = k % 3 == 0
        fdm.run()
        rows.append([fdm[p] for p in READ + GAVE])
    path = os.path.join(HERE, "data", "guidance_c172x.csv")
    with open(path, "w") as f:
        f.write(f"# JSBSim {jsbsim.__version__}, aircraft/c172x/c172x.xml with systems/GNCUtilities.xml\n")
        f.write(",".join(READ + GAVE) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    print(f"{len(rows)} rows -> {path}")


if __name__ == "__main__":
    main()
