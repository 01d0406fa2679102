"""Records JSBSim's turbine engines, for `crates/sixdof/tests/suite/jsbsim_engines.rs`.

Five aircraft with turbine engines and the `direct` thruster: the 737 (two CFM56), the
B747 (four GE-CF6-80C2-B1F), the A320 (two CFM56_5), the T38 (two J85-GE-5, with
afterburner) and JSBSim's f16 (one F100-PW-229, with afterburner).

`engines_steady.csv`: for each aircraft, 100 (Mach, altitude, throttle) points spread
over the engine tables' range and a little past it, the afterburner included (each
engine its own throttle). JSBSim is put at the point (`ic/mach`, `ic/h-sl-ft`), the
engines are started (`propulsion/set-running`), the flight is frozen (the four
integrators of `FGPropagate` set to none), the fuel too (`propulsion/fuel_freeze`),
and JSBSim steps at 120 Hz until every spool stands still (its `Seek` reaches the
target exactly). One row per engine: the flight, the throttle position the engine
read, N1, N2, `thrust-lbs`, and the whole propulsion's `forces/fb[xyz]-prop-lbs` and
`moments/[lmn]-prop-lbsft` (body axes, about the CG).

`engines_spool.csv`: the 737 and the f16 at a held flight, their spools settled at one
throttle, then the throttle stepped up at t = 0 and down at t = 8 s; every second step
of 1/120 s recorded for 16 s (engine 0).

Regenerate (from the repository's root, with the PyPI package `jsbsim==1.3.3`):

    /tmp/jsbsim-venv/bin/python verification/jsbsim/record_engines.py
"""

import os

import jsbsim

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(jsbsim.__file__)
DT = 1.0 / 120.0

# aircraft: (engines, highest Mach, highest altitude ft, highest throttle command)
AIRCRAFT = {
    "737": (2, 1.0, 45000.0, 1.0),
    "B747": (4, 1.0, 45000.0, 1.0),
    "A320": (2, 1.0, 45000.0, 1.0),
    "T38": (2, 1.6, 55000.0, 1.0),
    "f16": (1, 2.2, 55000.0, 1.0),
}
POINTS = 100
FLIGHT = [
    "velocities/mach",
    "position/h-sl-ft",
    "atmosphere/rho-slugs_ft3",
    "atmosphere/density-altitude",
    "atmosphere/sigma",
]
LOADS = [
    "forces/fbx-prop-lbs",
    "forces/fby-prop-lbs",
    "forces/fbz-prop-lbs",
    "moments/l-prop-lbsft",
    "moments/m-prop-lbsft",
    "moments/n-prop-lbsft",
]
CG = ["inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in"]


def halton(i, base):
    f, r = 1.0, 0.0
    while i > 0:
        f /= base
        r += f * (i % base)
        i //= base
    return r


def fdm_for(name):
    fdm = jsbsim.FGFDMExec(ROOT)
    fdm.set_debug_level(0)
    fdm.load_model(name)
    fdm.set_dt(DT)
    return fdm


def freeze(fdm):
    for p in ("rate/rotational", "rate/translational", "position/rotational",
              "position/translational"):
        fdm["simulation/integrator/" + p] = 0
    fdm["propulsion/fuel_freeze"] = 1


def place(fdm, mach, h_ft, commands):
    fdm["ic/h-sl-ft"] = h_ft
    fdm["ic/mach"] = mach
    fdm["ic/gamma-deg"] = 0.0
    for i, c in enumerate(commands):
        fdm["fcs/throttle-cmd-norm[%d]" % i] = c
    fdm.run_ic()
    freeze(fdm)
    fdm["propulsion/set-running"] = -1


def spools(fdm, n):
    return [(fdm["propulsion/engine[%d]/n1" % i], fdm["propulsion/engine[%d]/n2" % i])
            for i in range(n)]


def settle(fdm, n):
    last = None
    for _ in range(20000):
        fdm.run()
        now = spools(fdm, n)
        if now == last:
            return
        last = now
    raise RuntimeError("the spools did not settle")


def header(f, what):
    f.write("# JSBSim %s, %s\n" % (jsbsim.__version__, what))
    f.write("# regenerate: python verification/jsbsim/record_engines.py\n")


def steady(out):
    header(out, "turbine engines at steady spools, flight and fuel frozen, dt 1/120 s")
    cols = (["aircraft", "point", "engine", "mach", "h_ft", "rho_slug_ft3",
             "density_altitude_ft", "sigma", "throttle_pos", "n1", "n2", "thrust_lbs"]
            + ["cg_x_in", "cg_y_in", "cg_z_in"]
            + ["fbx_lbs", "fby_lbs", "fbz_lbs", "l_lbsft", "m_lbsft", "n_lbsft"])
    out.write(",".join(cols) + "\n")
    for name, (n, mach_hi, h_hi, cmd_hi) in AIRCRAFT.items():
        fdm = fdm_for(name)
        for k in range(POINTS):
            mach = 0.02 + mach_hi * halton(k + 1, 2)
            h = -1000.0 + (h_hi + 1000.0) * halton(k + 1, 3)
            base = cmd_hi * halton(k + 1, 5)
            # Every tenth point at a throttle's ends, exactly.
            if k % 10 == 3:
                base = 0.0
            elif k % 10 == 7:
                base = cmd_hi
            commands = [min(cmd_hi, max(0.0, base - 0.03 * i)) for i in range(n)]
            place(fdm, mach, h, commands)
            settle(fdm, n)
            flight = [fdm[p] for p in FLIGHT]
            cg = [fdm[p] for p in CG]
            loads = [fdm[p] for p in LOADS]
            for i in range(n):
                e = "propulsion/engine[%d]/" % i
                row = ([name, k, i] + flight
                       + [fdm["fcs/throttle-pos-norm[%d]" % i], fdm[e + "n1"], fdm[e + "n2"],
                          fdm[e + "thrust-lbs"]] + cg + loads)
                out.write(",".join(x if isinstance(x, str) else "%.15g" % x for x in row))
                out.write("\n")


# aircraft: (Mach, altitude ft, command before, after the step up, after the step down)
SPOOL = {
    "737": (0.4, 10000.0, 0.2, 0.9, 0.3),
    "f16": (0.6, 20000.0, 0.25, 0.75, 0.1),
}


def spool(out):
    header(out, "a throttle step at t = 0 and at t = 8 s, flight and fuel frozen, dt 1/120 s")
    out.write("aircraft,t,mach,h_ft,rho_slug_ft3,density_altitude_ft,sigma,"
              "throttle_pos,n1,n2,thrust_lbs\n")
    for name, (mach, h, before, up, down) in SPOOL.items():
        n = AIRCRAFT[name][0]
        fdm = fdm_for(name)
        place(fdm, mach, h, [before] * n)
        settle(fdm, n)

        def row(t):
            e = "propulsion/engine[0]/"
            vals = ([t] + [fdm[p] for p in FLIGHT]
                    + [fdm["fcs/throttle-pos-norm[0]"], fdm[e + "n1"], fdm[e + "n2"],
                       fdm[e + "thrust-lbs"]])
            out.write(name + "," + ",".join("%.15g" % x for x in vals) + "\n")

        row(0.0)
        steps = int(round(16.0 / DT))
        for s in range(1, steps + 1):
            cmd = up if s <= steps // 2 else down
            for i in range(n):
                fdm["fcs/throttle-cmd-norm[%d]" % i] = cmd
            fdm.run()
            if s % 2 == 0:
                row(s * DT)


def main():
    data = os.path.join(HERE, "data")
    with open(os.path.join(data, "engines_steady.csv"), "w") as out:
        steady(out)
    with open(os.path.join(data, "engines_spool.csv"), "w") as out:
        spool(out)


if __name__ == "__main__":
    main()
