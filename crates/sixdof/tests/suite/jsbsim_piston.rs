//! JSBSim's piston engine and propeller against JSBSim itself
//! (`verification/jsbsim/record_piston.py` recorded JSBSim 1.3.3 in
//! `verification/jsbsim/data/piston_*.csv`): the c172x (eng_io320, fixed-pitch
//! prop_75in2f), the c310 (engIO470D, constant-speed propC10v) and the pa28 (engIO360C,
//! constant-speed propC8v).
//!
//! Each engine's graph is built from the engine alone, with a resolver that makes every
//! property it reads (throttle, mixture, advance lever, the atmosphere, the air's
//! velocity at the propeller) a graph input, set to what JSBSim used.
//!
//! Steady: at 100 settled points per aircraft, what JSBSim computed in one step from its
//! states (the propeller's speed, the manifold pressure, the blade angle) equals sixdof's
//! at the same states to 1e-6, and the states' rates equal JSBSim's steps over `dt`. The
//! floor of each comparison is 1e-6 of the size of the terms whose difference the value
//! is (the propeller's power over `omega I_xx` for the speed's rate ...). For the
//! single-engine c172x and pa28 the engine's moments about the CG follow from the
//! torque, the angular momentum and the P-factor shift as `<propulsion>` places them,
//! against JSBSim's `moments/[lmn]-prop-lbsft`. sixdof's steady
//! state, the root of its rates, lies where JSBSim settled within 1e-6 rpm plus twice
//! the distance JSBSim's own remaining rates put it from its equilibrium (one Newton step
//! with sixdof's Jacobian).
//!
//! Dynamics: a throttle step from a settled point, JSBSim stepping at dt 1/120 s against
//! sixdof's rates integrated with RK4 at the same step. JSBSim's step is Euler's, except
//! that it moves the manifold pressure first and the blade angle next and steps the
//! propeller's speed at the moved ones. Euler's global error on a contracting system is
//! at most `(dt / 2) \int |x''| dt` (each step's local error `dt^2 |x''| / 2`, not
//! amplified); the order within the step adds `dt \int |(d rate_x / d y) y'| dt` for
//! each `y` moved before `x`. Both are estimated from JSBSim's own trajectory (with
//! sixdof's Jacobian), and the tolerance is twice their sum (RK4's own error is smaller
//! by orders).
//!
//! Bad input: a propeller table whose rows do not match its breakpoints, a missing
//! thruster file and an unknown engine element are refused with `file:line`.

use std::path::PathBuf;

use sixdof::graph::{Expr, Graph, GraphBuilder};
use sixdof::jsbsim::engine::EngineModel;
use sixdof::jsbsim::piston::{self, FileRef, Installation, PistonEngine};
use sixdof::jsbsim::propeller::Propeller;
use sixdof::jsbsim::JsbsimError;
use sixdof::units::{FOOT, POUND_FORCE};

const E: &str = "propulsion/engine[0]/";

/// The properties the engine reads, each a graph input of the same name.
const READS: [&str; 8] = [
    "fcs/throttle-pos-norm[0]",
    "fcs/mixture-pos-norm[0]",
    "fcs/advance-pos-norm[0]",
    "atmosphere/P-psf",
    "atmosphere/T-R",
    "atmosphere/rho-slugs_ft3",
    "atmosphere/a-fps",
    "propulsion/pt-lbs_sqft",
];
const VELOCITY: [&str; 3] = [
    "velocities/u-aero-fps",
    "velocities/v-aero-fps",
    "velocities/w-aero-fps",
];

use super::jsbsim::root;

struct Record {
    dt: f64,
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Record {
    fn read(name: &str) -> Self {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../verification/jsbsim/data")
            .join(format!("{name}.csv"));
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.starts_with("# JSBSim 1.3.3,"), "{}", path.display());
        let mut dt = None;
        let mut lines = text.lines();
        let mut columns = Vec::new();
        for line in lines.by_ref() {
            if let Some(rest) = line.strip_prefix("# dt = ") {
                dt = Some(rest.split_whitespace().next().unwrap().parse().unwrap());
            } else if !line.starts_with('#') {
                columns = line.split(',').map(str::to_string).collect();
                break;
            }
        }
        let rows = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        Self {
            dt: dt.expect("a dt line"),
            columns,
            rows,
        }
    }

    fn at(&self, row: &[f64], column: &str) -> f64 {
        let i = self
            .columns
            .iter()
            .position(|c| c == column)
            .unwrap_or_else(|| panic!("no column {column}"));
        row[i]
    }
}

/// The aircraft's engine and propeller with its `<thruster>`'s sense and p-factor.
fn installation(root: &std::path::Path, aircraft: &str) -> Installation {
    let (engine, prop, sense, p_factor) = match aircraft {
        "c172x" => ("eng_io320", "prop_75in2f", -1.0, 10.0),
        "c310" => ("engIO470D", "propC10v", 1.0, 0.1),
        _ => ("engIO360C", "propC8v", 1.0, 10.0),
    };
    let file = |name: &str, element: &str| FileRef {
        path: root.join("engine").join(format!("{name}.xml")),
        file: format!("aircraft/{aircraft}/{aircraft}.xml"),
        line: 1,
        element: format!("{element} file=\"{name}\""),
    };
    Installation {
        index: 0,
        engine: file(engine, "engine"),
        thruster: file(prop, "thruster"),
        sense,
        p_factor,
        velocity: VELOCITY.map(Expr::var),
    }
}

/// The structural location (in) of a single-engine aircraft's thruster.
fn location(aircraft: &str) -> Option<[f64; 3]> {
    match aircraft {
        "c172x" => Some([-37.7, 0.0, 26.6]),
        "pa28" => Some([4.0, 0.0, 0.0]),
        _ => None,
    }
}

/// The engine's graph, with `thrust_N` and `torque_Nm` defined.
fn build(at: &Installation) -> Result<(Graph, EngineModel), JsbsimError> {
    let mut resolve = |name: &str| -> Result<Expr, String> {
        if READS.contains(&name) {
            Ok(Expr::var(name))
        } else {
            Err(format!("the test gives no '{name}'"))
        }
    };
    let model = piston::read(at, &mut resolve)?;
    let mut b = GraphBuilder::new();
    for n in READS.iter().chain(&VELOCITY) {
        b.input(n);
    }
    for s in &model.states {
        b.input(&s.input);
    }
    for (n, e) in &model.definitions {
        b.define(n, e.clone());
    }
    b.define("thrust_N", model.thrust.clone());
    b.define("torque_Nm", model.torque.clone());
    Ok((b.compile().unwrap(), model))
}

/// Evaluates the graph at `inputs` (by name); `get` reads a value.
struct Eval<'g> {
    graph: &'g Graph,
    work: sixdof::graph::Workspace<f64>,
}

impl<'g> Eval<'g> {
    fn new(graph: &'g Graph) -> Self {
        Self {
            graph,
            work: graph.workspace(),
        }
    }

    fn at(&mut self, inputs: &dyn Fn(&str) -> f64) {
        let x: Vec<f64> = self.graph.inputs().iter().map(|n| inputs(n)).collect();
        self.graph.eval(&x, &mut self.work);
    }

    fn get(&self, name: &str) -> f64 {
        self.work.value(self.graph.index(name).unwrap())
    }
}

/// The graph input holding a state, for JSBSim's property `name`.
fn state_input(model: &EngineModel, name: &str) -> Option<String> {
    model
        .states
        .iter()
        .find(|s| s.name == format!("{E}{name}"))
        .map(|s| s.input.clone())
}

/// Checks `sixdof` against `jsbsim` to 1e-6 of `max(|jsbsim|, floor)`; the error as a
/// fraction of that scale.
fn close(what: &str, sixdof: f64, jsbsim: f64, floor: f64, row: usize) -> f64 {
    let tol = 1e-6 * jsbsim.abs().max(floor);
    assert!(
        (sixdof - jsbsim).abs() <= tol,
        "{what} at point {row}: sixdof {sixdof}, JSBSim {jsbsim} (tolerance {tol:e})"
    );
    (sixdof - jsbsim).abs() / jsbsim.abs().max(floor)
}

fn steady(aircraft: &str) {
    let Some(root) = root() else { return };
    let at = installation(&root, aircraft);
    let (graph, model) = build(&at).unwrap();
    let propeller = Propeller::read(&at.thruster.path).unwrap();
    let engine = PistonEngine::read(&at.engine.path).unwrap();
    let rec = Record::read(&format!("piston_{aircraft}"));
    let dt = rec.dt;
    let rpm_in = state_input(&model, "propeller-rpm").unwrap();
    let map_in = state_input(&model, "map-pa").unwrap();
    let pitch_in = state_input(&model, "blade-angle");
    assert_eq!(pitch_in.is_some(), propeller.governor.is_some());
    let mut ev = Eval::new(&graph);
    let mut worst_rpm: f64 = 0.0;
    let mut worst: f64 = 0.0;
    for (k, row) in rec.rows.iter().enumerate() {
        let r = |c: &str| rec.at(row, c);
        let flight = |n: &str| -> Option<f64> {
            (READS.contains(&n) || VELOCITY.contains(&n)).then(|| r(n))
        };
        // The state `n` holds, as JSBSim's property.
        let property = |n: &str| {
            if n == rpm_in {
                "propeller-rpm"
            } else if n == map_in {
                "map-pa"
            } else {
                "blade-angle"
            }
        };
        // The loads: JSBSim's speed before the step, the pressure and angle after it.
        let after = |n: &str| {
            flight(n).unwrap_or_else(|| match property(n) {
                "propeller-rpm" => r(&format!("{E}propeller-rpm_before")),
                p => r(&format!("{E}{p}")),
            })
        };
        ev.at(&after);
        close(
            "power-hp",
            ev.get(&format!("{E}power-hp")),
            r(&format!("{E}power-hp")),
            engine.max_hp,
            k,
        );
        for (p, floor) in [
            ("thrust-lbs", 1.0),
            ("propeller-torque-ftlb", 1.0),
            ("propeller-power-ftlbps", 550.0),
            ("advance-ratio", 1.0),
            ("thrust-coefficient", 0.01),
            ("helical-tip-Mach", 1.0),
            ("prop-induced-velocity_fps", 1.0),
            ("fuel-flow-rate-pps", 0.001),
            ("map-inhg", 1.0),
        ] {
            let name = format!("{E}{p}");
            worst = worst.max(close(p, ev.get(&name), r(&name), floor, k));
        }
        // The fuel consumption JSBSim derives where the file gives none.
        worst = worst.max(close(
            "bsfc",
            engine.isfc,
            r(&format!("{E}bsfc-lbs_hphr")),
            1.0,
            k,
        ));
        close(
            "thrust (N)",
            ev.get("thrust_N"),
            r(&format!("{E}thrust-lbs")) * POUND_FORCE,
            POUND_FORCE,
            k,
        );
        close(
            "torque (N m)",
            ev.get("torque_Nm"),
            r(&format!("{E}propeller-torque-ftlb")) * POUND_FORCE * FOOT,
            POUND_FORCE * FOOT,
            k,
        );
        // A single engine's moments about the CG, as `<propulsion>` will place it (the
        // thruster along the body's x axis at its structural location): the torque, the
        // gyroscopic moment at the inertial rates and the thrust at its shifted point.
        if let Some([x, y, z]) = location(aircraft) {
            let thrust = ev.get(&format!("{E}thrust-lbs"));
            let h = ev.get(&format!("{E}angular-momentum-slugft2_sec"));
            let sy = ev.get(&format!("{E}p-factor-shift-y-in"));
            let sz = ev.get(&format!("{E}p-factor-shift-z-in"));
            // JSBSim's inchtoft.
            let k_in = 0.083_333_33;
            let arm = |at: f64, cg: &str| (at - r(cg)) * k_in;
            let l = ev.get(&format!("{E}propeller-torque-ftlb"));
            let m = r("velocities/ri-rad_sec") * h - arm(z + sz, "inertia/cg-z-in") * thrust;
            let n = -r("velocities/qi-rad_sec") * h - arm(y + sy, "inertia/cg-y-in") * thrust;
            let scale = thrust.abs() * (x * x + y * y + z * z).sqrt() * k_in + l.abs();
            for (what, s, j) in [
                ("l-prop", l, r("moments/l-prop-lbsft")),
                ("m-prop", m, r("moments/m-prop-lbsft")),
                ("n-prop", n, r("moments/n-prop-lbsft")),
            ] {
                worst = worst.max(close(what, s, j, scale, k));
            }
        }
        // The speed's rate: JSBSim's Euler step over dt, against the terms it differs.
        let rpm0 = r(&format!("{E}propeller-rpm_before"));
        let rate = (r(&format!("{E}propeller-rpm")) - rpm0) / dt;
        let omega = (rpm0 / 60.0 * 2.0 * std::f64::consts::PI).max(0.01);
        let terms = ev.get(&format!("{E}propeller-power-ftlbps")) / (omega * propeller.ixx) * 60.0
            / (2.0 * std::f64::consts::PI);
        let sixdof_rate = ev.get(&format!("{E}propeller-rpm-rate"));
        let tol = 1e-6 * terms.abs() + 1e-12 * rpm0 / dt;
        assert!(
            (sixdof_rate - rate).abs() <= tol,
            "rpm rate at point {k}: sixdof {sixdof_rate}, JSBSim {rate} (tolerance {tol:e})"
        );
        // The pressure's and the angle's rates, at the states before the step.
        let before =
            |n: &str| flight(n).unwrap_or_else(|| r(&format!("{E}{}_before", property(n))));
        ev.at(&before);
        let map0 = r(&format!("{E}map-pa_before"));
        let map_rate = (r(&format!("{E}map-pa")) - map0) / dt;
        let tol = 1e-6 * map0 / engine.map_lag + 1e-12 * map0 / dt;
        let s = ev.get(&format!("{E}map-pa-rate"));
        assert!(
            (s - map_rate).abs() <= tol,
            "MAP rate at point {k}: sixdof {s}, JSBSim {map_rate} (tolerance {tol:e})"
        );
        if pitch_in.is_some() {
            let p0 = r(&format!("{E}blade-angle_before"));
            let pitch_rate = (r(&format!("{E}blade-angle")) - p0) / dt;
            let s = ev.get(&format!("{E}blade-angle-rate"));
            let tol = 1e-6 * rpm0 + 1e-12 * 90.0 / dt;
            assert!(
                (s - pitch_rate).abs() <= tol,
                "blade angle rate at point {k}: sixdof {s}, JSBSim {pitch_rate} (tolerance {tol:e})"
            );
        }
        // The steady state: the root of sixdof's rates near where JSBSim settled.
        let [lo, hi] = propeller.pitch;
        let p_after = r(&format!("{E}blade-angle"));
        let free_pitch = pitch_in.is_some() && p_after > lo && p_after < hi;
        let mut names = vec![rpm_in.clone(), map_in.clone()];
        let mut rates = vec![format!("{E}propeller-rpm-rate"), format!("{E}map-pa-rate")];
        if free_pitch {
            names.push(pitch_in.clone().unwrap());
            rates.push(format!("{E}blade-angle-rate"));
        }
        let x0: Vec<f64> = names.iter().map(|n| after(n)).collect();
        let jsbsim_rates = {
            let mut v = vec![rate, (r(&format!("{E}map-pa")) - map0) / dt];
            if free_pitch {
                v.push((p_after - r(&format!("{E}blade-angle_before"))) / dt);
            }
            v
        };
        let mut residual = |x: &[f64], ev: &mut Eval| -> Vec<f64> {
            ev.at(&|n: &str| match names.iter().position(|m| m == n) {
                Some(i) => x[i],
                None => after(n),
            });
            rates.iter().map(|q| ev.get(q)).collect()
        };
        let jacobian =
            |x: &[f64], ev: &mut Eval, residual: &mut dyn FnMut(&[f64], &mut Eval) -> Vec<f64>| {
                let f0 = residual(x, ev);
                let n = x.len();
                let mut j = nalgebra::DMatrix::zeros(n, n);
                for c in 0..n {
                    let h = 1e-6 * x[c].abs().max(1.0);
                    let mut xp = x.to_vec();
                    xp[c] += h;
                    let f = residual(&xp, ev);
                    for i in 0..n {
                        j[(i, c)] = (f[i] - f0[i]) / h;
                    }
                }
                (j, f0)
            };
        let (j0, _) = jacobian(&x0, &mut ev, &mut residual);
        let distance = j0
            .clone()
            .lu()
            .solve(&nalgebra::DVector::from_vec(jsbsim_rates))
            .expect("a regular Jacobian")[0]
            .abs();
        let mut x = x0.clone();
        for _ in 0..50 {
            let (j, f) = jacobian(&x, &mut ev, &mut residual);
            let step = j
                .lu()
                .solve(&nalgebra::DVector::from_vec(f))
                .expect("a regular Jacobian");
            for i in 0..x.len() {
                x[i] -= step[i];
            }
            if step[0].abs() < 1e-10 * x[0] {
                break;
            }
        }
        let settled = r(&format!("{E}propeller-rpm"));
        let tol = 1e-6 + 2.0 * distance;
        assert!(
            (x[0] - settled).abs() <= tol,
            "steady rpm at point {k}: sixdof {}, JSBSim settled at {settled} (tolerance {tol:e})",
            x[0]
        );
        worst_rpm = worst_rpm.max((x[0] - settled).abs());
    }
    eprintln!(
        "{aircraft}: {} points; the loads within {worst:e} of JSBSim's (relative); steady rpm within {worst_rpm:e} rpm",
        rec.rows.len()
    );
}

#[test]
fn the_c172x_engine_and_propeller_equal_jsbsims() {
    steady("c172x");
}

#[test]
fn the_c310_engine_and_governed_propeller_equal_jsbsims() {
    steady("c310");
}

#[test]
fn the_pa28_engine_and_governed_propeller_equal_jsbsims() {
    steady("pa28");
}

/// A throttle step from 0.5 to 1 (module docs): sixdof's states integrated with RK4 at
/// JSBSim's step against JSBSim's Euler steps.
fn step(aircraft: &str) {
    let Some(root) = root() else { return };
    let at = installation(&root, aircraft);
    let (graph, model) = build(&at).unwrap();
    let rec = Record::read(&format!("piston_{aircraft}_step"));
    let dt = rec.dt;
    let start = &rec.rows[0];
    let r0 = |c: &str| rec.at(start, c);
    // The states, their JSBSim properties and rates.
    let states: Vec<(String, String, String)> = model
        .states
        .iter()
        .map(|s| {
            let property = s.name.clone();
            (s.input.clone(), property, s.derivative.clone())
        })
        .collect();
    let mut ev = Eval::new(&graph);
    let mut rates = |x: &[f64]| -> Vec<f64> {
        ev.at(&|n: &str| {
            if let Some(i) = states.iter().position(|s| s.0 == n) {
                x[i]
            } else if n == "fcs/throttle-pos-norm[0]" {
                1.0
            } else {
                r0(n)
            }
        });
        states.iter().map(|s| ev.get(&s.2)).collect()
    };
    let mut x: Vec<f64> = states.iter().map(|s| r0(&s.1)).collect();
    let n = x.len();
    // JSBSim moves the manifold pressure first and the blade angle next, and steps the
    // propeller's speed at the moved ones: the speed's step differs from Euler's by
    // dt^2 (d rate / d y) y' for each y moved before it.
    let order = |name: &str| match name.rsplit('/').next().unwrap() {
        "map-pa" => 0,
        "blade-angle" => 1,
        _ => 2,
    };
    let mut t = 0.0;
    let h = rec.at(&rec.rows[1], "t") - rec.at(&rec.rows[0], "t");
    let mut bound = vec![0.0; n];
    let mut worst = vec![0.0f64; n];
    for (k, row) in rec.rows.iter().enumerate().skip(1) {
        let time = rec.at(row, "t");
        while t < time - 0.5 * dt {
            let k1 = rates(&x);
            let mid = |k: &[f64], f: f64| -> Vec<f64> {
                x.iter().zip(k).map(|(a, b)| a + f * dt * b).collect()
            };
            let k2 = rates(&mid(&k1, 0.5));
            let k3 = rates(&mid(&k2, 0.5));
            let k4 = rates(&mid(&k3, 1.0));
            for i in 0..n {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            t += dt;
        }
        let jsbsim = |j: usize, i: usize| rec.at(&rec.rows[j], &states[i].1);
        if k + 1 < rec.rows.len() {
            // sixdof's Jacobian at JSBSim's state, by central differences.
            let here: Vec<f64> = (0..n).map(|i| jsbsim(k, i)).collect();
            let mut jac = vec![vec![0.0; n]; n];
            for c in 0..n {
                let d = 1e-4 * here[c].abs().max(1.0);
                let (mut up, mut down) = (here.clone(), here.clone());
                up[c] += d;
                down[c] -= d;
                let (fu, fd) = (rates(&up), rates(&down));
                for i in 0..n {
                    jac[i][c] = (fu[i] - fd[i]) / (2.0 * d);
                }
            }
            for i in 0..n {
                let second = (jsbsim(k + 1, i) - 2.0 * jsbsim(k, i) + jsbsim(k - 1, i)) / (h * h);
                let mut b = dt / 2.0 * second.abs();
                for y in 0..n {
                    if order(&states[y].1) < order(&states[i].1) {
                        let rate = (jsbsim(k + 1, y) - jsbsim(k - 1, y)) / (2.0 * h);
                        b += dt * (jac[i][y] * rate).abs();
                    }
                }
                bound[i] += b * h;
            }
        }
        for i in 0..n {
            let j = jsbsim(k, i);
            let tol = 2.0 * bound[i] + 1e-6 * j.abs();
            let error = (x[i] - j).abs();
            assert!(
                error <= tol,
                "{} at t = {time} s: sixdof {}, JSBSim {j} (tolerance {tol:e})",
                states[i].1,
                x[i]
            );
            worst[i] = worst[i].max(error / tol);
        }
    }
    let first = &rec.rows[0];
    let last = rec.rows.last().unwrap();
    for (i, s) in states.iter().enumerate() {
        eprintln!(
            "{aircraft}: {} from {} to {}; the largest error {:.2} of its tolerance",
            s.1,
            rec.at(first, &s.1),
            rec.at(last, &s.1),
            worst[i]
        );
    }
}

#[test]
fn the_c172x_engine_follows_a_throttle_step_as_jsbsims() {
    step("c172x");
}

#[test]
fn the_c310_engine_follows_a_throttle_step_as_jsbsims() {
    step("c310");
}

#[test]
fn the_pa28_engine_follows_a_throttle_step_as_jsbsims() {
    step("pa28");
}

/// A fixed-pitch propeller with constant coefficients, in a file.
fn constant_propeller(ct: f64, cp: f64) -> String {
    format!(
        r#"<?xml version="1.0"?>
<propeller name="test">
  <ixx> 2.0 </ixx>
  <diameter unit="IN"> 72 </diameter>
  <numblades> 2 </numblades>
  <minpitch> 20 </minpitch>
  <maxpitch> 20 </maxpitch>
  <table name="C_THRUST" type="internal">
    <tableData>
      0.0 {ct}
      5.0 {ct}
    </tableData>
  </table>
  <table name="C_POWER" type="internal">
    <tableData>
      0.0 {cp}
      5.0 {cp}
    </tableData>
  </table>
</propeller>
"#
    )
}

/// The propeller's graph alone, with the engine's shaft power a graph input `power`.
fn propeller_graph(p: &Propeller, sense: f64) -> Graph {
    let air = sixdof::jsbsim::propeller::Air {
        velocity: VELOCITY.map(Expr::var),
        density: Expr::var("rho"),
        sound: Expr::var("a"),
    };
    let (defs, states) = p.model(0, &air, Expr::var("power"), None, sense, 0.0, 1000.0);
    let mut b = GraphBuilder::new();
    for n in VELOCITY.iter().chain(&["rho", "a", "power"]) {
        b.input(n);
    }
    for s in &states {
        b.input(&s.input);
    }
    for (n, e) in defs {
        b.define(&n, e);
    }
    b.compile().unwrap()
}

#[test]
fn a_propeller_gives_thrust_power_and_torque_as_its_coefficients_say() {
    // D = 6 ft at 2400 rpm (n = 40 /s), rho = 0.002377 slug/ft^3, 100 ft/s:
    // J = 100 / (40 6) = 0.41667; T = 0.1 40^2 6^4 0.002377 = 492.93 lbf;
    // P = 0.05 40^3 6^5 0.002377 = 295 715 ft lbf/s.
    let p = Propeller::parse(&constant_propeller(0.1, 0.05), "test.xml").unwrap();
    let g = propeller_graph(&p, -1.0);
    let mut ev = Eval::new(&g);
    let engine = 300_000.0;
    ev.at(&|n: &str| match n {
        "velocities/u-aero-fps" => 100.0,
        "rho" => 0.002377,
        "a" => 1116.0,
        "power" => engine,
        "propulsion/engine[0]/propeller-rpm" => 2400.0,
        _ => 0.0,
    });
    let get = |q: &str| ev.get(&format!("{E}{q}"));
    assert!((get("advance-ratio") - 100.0 / 240.0).abs() < 1e-15);
    let thrust = 0.1 * 1600.0 * 1296.0 * 0.002377;
    assert!((get("thrust-lbs") - thrust).abs() < 1e-9 * thrust);
    let power = 0.05 * 64_000.0 * 7776.0 * 0.002377;
    assert!((get("propeller-power-ftlbps") - power).abs() < 1e-9 * power);
    // The engine gives more than the propeller takes: the propeller speeds up at
    // (P_e - P) / (omega I_xx), in rpm/s 60 / (2 pi) of it.
    let omega = 80.0 * std::f64::consts::PI;
    let rate = (engine - power) / (omega * 2.0) * 60.0 / (2.0 * std::f64::consts::PI);
    assert!(rate > 0.0);
    assert!((get("propeller-rpm-rate") - rate).abs() < 1e-9 * rate.abs());
    // Turning counter-clockwise (sense -1), the engine's reaction on the airframe is
    // positive about the thruster's axis: -sense P_e / omega.
    assert!((get("propeller-torque-ftlb") - engine / omega).abs() < 1e-9 * engine / omega);
    // Momentum theory: T = 2 rho A v_i (V + v_i).
    let vi = get("prop-induced-velocity_fps");
    let area = std::f64::consts::PI * 9.0;
    let momentum = 2.0 * 0.002377 * area * vi * (100.0 + vi);
    assert!(
        (momentum - thrust).abs() < 1e-9 * thrust,
        "{momentum} {thrust}"
    );
    // The other sense turns the reaction around.
    let g = propeller_graph(&p, 1.0);
    let mut ev = Eval::new(&g);
    ev.at(&|n: &str| match n {
        "velocities/u-aero-fps" => 100.0,
        "rho" => 0.002377,
        "a" => 1116.0,
        "power" => engine,
        "propulsion/engine[0]/propeller-rpm" => 2400.0,
        _ => 0.0,
    });
    assert!((ev.get(&format!("{E}propeller-torque-ftlb")) + engine / omega).abs() < 1e-6);
}

#[test]
fn a_propeller_table_whose_rows_do_not_match_is_refused_with_its_line() {
    let text = constant_propeller(0.1, 0.05).replace("      5.0 0.05\n", "      5.0 0.05 0.07\n");
    let e = Propeller::parse(&text, "bad_prop.xml")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("bad_prop.xml:17: <tableData>"), "{e}");
    assert!(e.contains("a breakpoint and a value, got 3 numbers"), "{e}");
    // A variable pitch wants a column per blade angle.
    let text = constant_propeller(0.1, 0.05)
        .replace("<maxpitch> 20", "<maxpitch> 30")
        .replace("</maxpitch>", "</maxpitch>\n  <maxrpm> 2700 </maxrpm>");
    let e = Propeller::parse(&text, "bad_prop.xml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("bad_prop.xml:"), "{e}");
    assert!(e.contains("column breakpoints"), "{e}");
}

#[test]
fn a_missing_thruster_file_is_refused_at_the_aircraft_line() {
    let dir = std::env::temp_dir().join(format!("sixdof-piston-{}", std::process::id()));
    // A directory left by an earlier run with the same process id holds its files.
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let engine = dir.join("eng.xml");
    std::fs::write(
        &engine,
        "<piston_engine name=\"test\">\n  <displacement unit=\"IN3\"> 320 </displacement>\n</piston_engine>\n",
    )
    .unwrap();
    let file = |path: PathBuf, line: u32, element: &str| FileRef {
        path,
        file: "aircraft/test/test.xml".into(),
        line,
        element: element.into(),
    };
    let at = Installation {
        index: 0,
        engine: file(engine, 40, "engine file=\"eng\""),
        thruster: file(
            dir.join("no_such_prop.xml"),
            43,
            "thruster file=\"no_such_prop\"",
        ),
        sense: 1.0,
        p_factor: 0.0,
        velocity: VELOCITY.map(Expr::var),
    };
    let e = build(&at).unwrap_err().to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        e.starts_with("aircraft/test/test.xml:43: <thruster file=\"no_such_prop\">: cannot read"),
        "{e}"
    );
    assert!(e.contains("no_such_prop.xml"), "{e}");
}

#[test]
fn an_unknown_engine_element_is_refused_with_its_line() {
    let text = "<piston_engine name=\"test\">\n  <maxhp> 160 </maxhp>\n  <turbocharger> 1 </turbocharger>\n</piston_engine>\n";
    let e = PistonEngine::parse(text, "bad_engine.xml")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with(
            "bad_engine.xml:3: <turbocharger>: 'turbocharger' is not an element of <piston_engine>"
        ),
        "{e}"
    );
    let text = text.replace(
        "<turbocharger> 1 </turbocharger>",
        "<numboostspeeds> 1 </numboostspeeds>",
    );
    let e = PistonEngine::parse(&text, "bad_engine.xml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad_engine.xml:3:") && e.contains("supercharging is not read"),
        "{e}"
    );
}

#[test]
fn the_atmosphere_properties_an_engine_reads_equal_jsbsims() {
    use sixdof::jsbsim::properties::{standard, Property, Reference};
    use sixdof::units::SLUG;
    let reference = Reference {
        wing_area: 1.0,
        span: 1.0,
        chord: 1.0,
        incidence: 0.0,
        tail: [None; 4],
        rp_body: [0.0; 3],
        mass: 1.0,
        empty_mass: 1.0,
        cg: [0.0; 3],
        inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        eyepoint: [0.0; 3],
    };
    let mut b = GraphBuilder::new();
    b.input("density").input("speed_of_sound").input("mach");
    for p in [
        "atmosphere/P-psf",
        "atmosphere/T-R",
        "propulsion/pt-lbs_sqft",
    ] {
        match standard(p, &reference) {
            Some(Property::Flight(e, _)) => b.define(p, e),
            other => panic!("{p}: {other:?}"),
        };
    }
    let g = b.compile().unwrap();
    let mut ev = Eval::new(&g);
    // JSBSim 1.3.3's gas constant R* / M_air with M_air = 28.9645 kg/kmol against
    // sixdof's (US 1976, 28.9644): the temperature from the speed of sound differs by
    // their ratio, 3.5e-6.
    let jsbsim_r: f64 = 8314.32 / 28.9645;
    let sixdof_r = 8314.32 / 28.9644;
    let gas = (jsbsim_r / sixdof_r - 1.0).abs();
    for aircraft in ["c172x", "c310", "pa28"] {
        let rec = Record::read(&format!("piston_{aircraft}"));
        for (k, row) in rec.rows.iter().enumerate() {
            let r = |c: &str| rec.at(row, c);
            ev.at(&|n: &str| match n {
                "density" => r("atmosphere/rho-slugs_ft3") * SLUG / FOOT.powi(3),
                "speed_of_sound" => r("atmosphere/a-fps") * FOOT,
                _ => r("velocities/mach"),
            });
            close(
                "P-psf",
                ev.get("atmosphere/P-psf"),
                r("atmosphere/P-psf"),
                1.0,
                k,
            );
            close(
                "pt",
                ev.get("propulsion/pt-lbs_sqft"),
                r("propulsion/pt-lbs_sqft"),
                1.0,
                k,
            );
            let t = r("atmosphere/T-R");
            let tol = (gas + 1e-12) * t;
            assert!(
                (ev.get("atmosphere/T-R") - t).abs() <= tol,
                "T-R at {k}: {} {t} {tol}",
                ev.get("atmosphere/T-R")
            );
        }
    }
}

#[test]
fn the_air_at_a_propeller_adds_the_bodys_rotation() {
    // A thruster 2 m ahead of and 1 m below the CG, along the body's x axis: at 50 m/s,
    // alpha 0.1, pitching up at q = 0.5 rad/s, the air meets it at u + q z along the
    // shaft and w - q x across it; yawed 90 degrees (its x along the body's y), the
    // shaft sees the body's v.
    let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let yawed = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let inputs = ["airspeed", "alpha", "beta", "p", "q", "r"];
    let value = |n: &str| match n {
        "airspeed" => 50.0,
        "alpha" => 0.1,
        "beta" => 0.05,
        "q" => 0.5,
        _ => 0.0,
    };
    for (axes, expect) in [
        (
            identity,
            [
                50.0 * 0.1f64.cos() * 0.05f64.cos() + 0.5,
                50.0 * 0.05f64.sin(),
                50.0 * 0.1f64.sin() * 0.05f64.cos() - 1.0,
            ],
        ),
        (
            yawed,
            [
                50.0 * 0.05f64.sin(),
                -(50.0 * 0.1f64.cos() * 0.05f64.cos() + 0.5),
                50.0 * 0.1f64.sin() * 0.05f64.cos() - 1.0,
            ],
        ),
    ] {
        let velocity = sixdof::jsbsim::propeller::inflow([2.0, 0.0, 1.0], axes);
        let mut b = GraphBuilder::new();
        for n in inputs {
            b.input(n);
        }
        for (k, e) in velocity.into_iter().enumerate() {
            b.define(&format!("v{k}"), e);
        }
        let g = b.compile().unwrap();
        let mut ev = Eval::new(&g);
        ev.at(&value);
        for (k, want) in expect.iter().enumerate() {
            let got = ev.get(&format!("v{k}")) * FOOT;
            assert!((got - want).abs() < 1e-12, "{k}: {got} {want}");
        }
    }
}

#[test]
fn every_shipped_piston_engine_and_propeller_is_read_or_refused_with_its_line() {
    let Some(root) = root() else { return };
    let mut read = [0, 0];
    let mut refused = Vec::new();
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("engine"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    files.sort();
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        let result = if text.contains("<piston_engine") {
            read[0] += 1;
            PistonEngine::read(&path).map(|_| ())
        } else if text.contains("<propeller") {
            read[1] += 1;
            Propeller::read(&path).map(|_| ())
        } else {
            continue;
        };
        if let Err(e) = result {
            let e = e.to_string();
            let name = path.display().to_string();
            assert!(e.starts_with(&format!("{name}:")), "{e}");
            refused.push(e);
        }
    }
    assert!(read[0] >= 3 && read[1] >= 3, "{read:?}");
    eprintln!(
        "{} piston engines and {} propellers; refused: {refused:#?}",
        read[0], read[1]
    );
}

/// The c172p's engine as its aircraft's `<propulsion>` places it
/// (`sixdof::jsbsim::propulsion::read_file`, the loads the whole aircraft adds): at 30
/// settled points of a frozen flight turning at up to 0.5 rad/s about each axis, the
/// engine's forces and its moments about the CG (the torque, the thrust off the CG
/// shifted by the P-factor, the gyroscopic moment `pqr x h`) equal JSBSim's
/// `forces/fb[xyz]-prop-lbs` and `moments/[lmn]-prop-lbsft` to 1e-6 of their terms'
/// size. sixdof's graph takes one set of body rates, the air's (the propeller's inflow
/// reads them), where JSBSim takes the gyroscopic moment at the inertial ones: they
/// differ by the Earth's rate, and the moments' tolerance adds `|h| |w_i - w_air|`, the
/// most that difference changes `w x h` by (0.03 ft lbf against gyroscopic moments of up
/// to 300 ft lbf here: a sign error in any of its terms is caught).
#[test]
fn the_c172ps_engine_loads_in_a_turn_equal_jsbsims() {
    let Some(root) = root() else { return };
    let rec = Record::read("piston_c172p_turning");
    let file = root.join("aircraft/c172p/c172p.xml");
    let engine_dir = sixdof::jsbsim::propulsion::default_engine_dir(&file);
    const BODY: [&str; 6] = ["alpha", "beta", "airspeed", "p", "q", "r"];
    let mut worst = 0.0f64;
    for (k, row) in rec.rows.iter().enumerate() {
        let at = |c: &str| rec.at(row, c);
        // The CG in the structural frame, m.
        let cg = ["x", "y", "z"].map(|a| at(&format!("inertia/cg-{a}-in")) * 0.0254);
        let mut resolve = |name: &str| -> Result<Expr, String> {
            if READS.contains(&name) {
                Ok(Expr::var(name))
            } else {
                Err(format!("the test gives no '{name}'"))
            }
        };
        let prop = sixdof::jsbsim::propulsion::read_file(&file, &engine_dir, cg, &mut resolve)
            .unwrap_or_else(|e| panic!("{e}"));
        let engine = &prop.engines[0];
        let mut b = GraphBuilder::new();
        for n in READS.iter().chain(&BODY) {
            b.input(n);
        }
        for s in &engine.states {
            b.input(&s.input);
        }
        for (n, e) in &engine.definitions {
            b.define(n, e.clone());
        }
        let loads = ["X", "Y", "Z", "L", "M", "N"];
        for (n, e) in loads.iter().zip(&prop.loads) {
            b.define(n, e.clone());
        }
        let graph = b.compile().unwrap();
        let [u, v, w] = ["u", "v", "w"].map(|a| at(&format!("velocities/{a}-aero-fps")));
        let speed = (u * u + v * v + w * w).sqrt();
        let air_rates = ["p", "q", "r"].map(|a| at(&format!("velocities/{a}-aero-rad_sec")));
        let inertial = ["p", "q", "r"].map(|a| at(&format!("velocities/{a}i-rad_sec")));
        let states: Vec<(String, f64)> = ["propeller-rpm", "map-pa"]
            .iter()
            .filter_map(|n| Some((state_input(engine, n)?, at(&format!("{E}{n}")))))
            .collect();
        let mut ev = Eval::new(&graph);
        ev.at(&|n: &str| match n {
            "alpha" => w.atan2(u),
            "beta" => (v / speed).asin(),
            "airspeed" => speed * FOOT,
            "p" => air_rates[0],
            "q" => air_rates[1],
            "r" => air_rates[2],
            _ => states
                .iter()
                .find(|(s, _)| s == n)
                .map_or_else(|| at(n), |(_, x)| *x),
        });
        let h = ev.get(&format!("{E}angular-momentum-slugft2_sec")).abs();
        let dw = (0..3)
            .map(|i| (inertial[i] - air_rates[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        let rate = inertial.iter().map(|x| x * x).sum::<f64>().sqrt();
        let thrust = at(&format!("{E}thrust-lbs")).abs();
        let torque = at(&format!("{E}propeller-torque-ftlb")).abs();
        // The size of the moments' terms: the torque, the thrust with an arm of the
        // order of a foot, the gyroscopic moment.
        let size = torque + thrust + h * rate;
        for (i, axis) in ["x", "y", "z"].iter().enumerate() {
            let sixdof = ev.get(loads[i]) / POUND_FORCE;
            let jsbsim = at(&format!("forces/fb{axis}-prop-lbs"));
            let err = (sixdof - jsbsim).abs();
            assert!(
                err <= 1e-6 * thrust.max(1.0),
                "row {k}: force {axis}: sixdof {sixdof} lbf, JSBSim {jsbsim} lbf"
            );
        }
        for (i, axis) in ["l", "m", "n"].iter().enumerate() {
            let sixdof = ev.get(loads[3 + i]) / (POUND_FORCE * FOOT);
            let jsbsim = at(&format!("moments/{axis}-prop-lbsft"));
            let err = (sixdof - jsbsim).abs();
            let tol = 1e-6 * size + h * dw;
            worst = worst.max(err / tol);
            assert!(
                err <= tol,
                "row {k}: moment {axis}: sixdof {sixdof} ft lbf, JSBSim {jsbsim} ft lbf, tolerance {tol:.2e}"
            );
        }
    }
    eprintln!("c172p engine loads in a turn: worst moment error {worst:.2} of its tolerance");
}
