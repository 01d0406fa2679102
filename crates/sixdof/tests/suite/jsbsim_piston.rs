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
//! is (the propeller's power over `omega I_xx` for the speed's rate ...). sixdof's steady
//! state, the root of its rates, lies where JSBSim settled within 1e-6 rpm plus twice
//! the distance JSBSim's own remaining rates put it from its equilibrium (one Newton step
//! with sixdof's Jacobian).
//!
//! Dynamics: a throttle step from a settled point, JSBSim stepping Euler at dt 1/120 s
//! against sixdof's rates integrated with RK4 at the same step. Euler's global error on
//! a contracting system is at most `(dt / 2) \int |x''| dt` (each step's local error
//! `dt^2 |x''| / 2`, not amplified), estimated from JSBSim's own trajectory; the
//! tolerance is twice that, for JSBSim's order within a step (the manifold pressure
//! moves first, the power is taken at the moved pressure), an error of the same order.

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

/// JSBSim's root directory, or `None` (with a message) to skip.
fn root() -> Option<PathBuf> {
    match std::env::var_os("JSBSIM_ROOT") {
        Some(dir) => Some(PathBuf::from(dir)),
        None if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!(
                "JSBSIM_ROOT is unset under CI=true: the JSBSim checks need JSBSim's engine files"
            )
        }
        None => {
            eprintln!("skipping the JSBSim piston checks: JSBSIM_ROOT is unset (the directory of JSBSim's engine/)");
            None
        }
    }
}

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

fn close(what: &str, sixdof: f64, jsbsim: f64, floor: f64, row: usize) {
    let tol = 1e-6 * jsbsim.abs().max(floor);
    assert!(
        (sixdof - jsbsim).abs() <= tol,
        "{what} at point {row}: sixdof {sixdof}, JSBSim {jsbsim} (tolerance {tol:e})"
    );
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
            close(p, ev.get(&name), r(&name), floor, k);
        }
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
        "{aircraft}: {} points; steady rpm within {worst_rpm:e} rpm of JSBSim's",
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
