//! Whole JSBSim aircraft (aerodynamics, flight control system, engines) read by sixdof
//! against JSBSim 1.3.3 flying the same files: its full trim (`do_trim(1)`), its
//! linearization (`FGLinearization`) and a 30 s elevator doublet, recorded by
//! `verification/jsbsim/record_flight.py` in `verification/jsbsim/data/flight_*.json`.
//!
//! The condition is JSBSim's: level flight at the recorded altitude and true airspeed,
//! heading north at latitude 0 and longitude 0 over the rotating WGS-84 Earth, which
//! sixdof's round-Earth trim (`trim_over`) and simulation fly too.
//!
//! - **Trim:** alpha within 0.02 deg, the elevator's position within 0.05 deg and the
//!   throttle within 0.005 of JSBSim's converged point (JSBSim stops once its residual
//!   accelerations are below its tolerances, recorded beside the point; sixdof's trim
//!   solves to 1e-9).
//! - **Linearization:** the eigenvalues of the rigid-body block
//!   `[V, alpha, theta, q, beta, phi, p, r]` (heading, position and altitude left out,
//!   as their roots are 0 or nearly) within 2 % of JSBSim's. JSBSim's derivative is a
//!   fourth-order central difference of step 1e-4 in each state's unit (ft/s, rad,
//!   rad/s). At each perturbed state `FGStateSpace` re-initializes the model from it
//!   (`FGFDMExec::Initialize`, which runs every model once), then brings the engines to
//!   their steady state (`GetSteadyState`) and runs once more with the trim status on,
//!   integration suspended (dt 0); the sum of its states, which nothing integrates, has
//!   then stopped changing, so it reads the derivatives after that second run. Its
//!   models run in the order flight control system, FGAuxiliary, engines and forces,
//!   FGAccelerations: the flight control system reads what FGAuxiliary computed in the
//!   run before, and FGAuxiliary computes alpha-dot, beta-dot and the load factors from
//!   the accelerations of the run before. So its matrix has two kinds of rows, and
//!   sixdof's exact full model is reduced to each (`jsbsims_matrix`):
//!   - Vt-dot, q-dot, p-dot, r-dot (FGAccelerations of the second run) and the Euler
//!     rates: actuators and kinematics at their input (the trim status skips their lag
//!     and rate limit), the engines at their steady state: sixdof eliminates those
//!     states quasi-steadily (`x_i = -A_ii^-1 A_ir x_r`). What the flight control
//!     system takes from the run before is at trim: the load factors (FGAuxiliary's of
//!     the first run, from the accelerations of the run at the trimmed state before
//!     it) and a PID's previous input (the first run's, which read FGAuxiliary's values
//!     of the trimmed state), so a PID's derivative `(u - u_prev) / dt` acts on the
//!     whole perturbation: sixdof holds those states at trim. Integrators are held (no
//!     root of their own; the f16's PID triggers stop them in flight).
//!   - alpha-dot and beta-dot (FGAuxiliary's in the second run, from FGAccelerations of
//!     the first): the internal states as the run at the trimmed state left them, as
//!     that first run reads FGAuxiliary's trimmed values and moves no engine (dt 0):
//!     sixdof holds every internal state.
//!
//!   The f16 misses (`ROOTS_KNOWN_MISSES`) by beta-dot alone: its rudder, which its yaw
//!   PID writes and a kinematic moves on within the same step, is no state of sixdof's
//!   model, so it follows the yaw rate in sixdof's beta-dot where it stays at trim in
//!   JSBSim's (beta-dot's derivative in r -0.870 against -0.994 /s); with JSBSim's
//!   beta-dot row in place of sixdof's, each of the f16's roots is within 0.21 %. That
//!   rudder stays at trim because JSBSim's yaw PID reads FGAuxiliary's
//!   `velocities/r-aero-rad_sec` as the run before computed it, where sixdof's flight
//!   control system reads the yaw rate fresh (docs/jsbsim.md).
//! - **Doublet:** from JSBSim's trimmed state, `elevator` (the pilot's
//!   `fcs/elevator-cmd-norm`) +0.1 from 1 s to 2 s and -0.1 from 2 s to 3 s; sixdof flies
//!   RK4 at 1/120 s over the same Earth. JSBSim integrates with fourth-order
//!   Adams-Bashforth at 1/960 s (`record_flight.py` says why: at 1/120 s its error at the
//!   doublet's jumps, of first order in the step, is 1 % of the pitch rate) and runs its
//!   flight control system's filters in discrete time at that step; the f16's at 1/120 s,
//!   the step its flight control system's step-defined parts are modelled at. Every 0.1 s the
//!   airspeed, alpha, theta, q and the altitude are within 0.5 % of JSBSim's, each
//!   measured against the size of its own motion (module-level `DOUBLET_TOLERANCE`).
//!
//!   The run starts from JSBSim's trimmed state, not sixdof's, because the two trims
//!   are different steady states over the round Earth. JSBSim's holds the body's rates
//!   at zero relative to the Earth, and its lift balances the weight along a straight
//!   path tangent to the Earth: the attitude then rises against the local horizon at
//!   V/R (0.06 deg in 30 s for the 737). sixdof's trim flies level around the Earth: it
//!   pitches at -V/R, and its lift falls short of the weight by the centripetal m V^2/R,
//!   which is its 0.004 deg less alpha. From sixdof's own trim, theta drifts apart by
//!   that V/R (1.2 % of its size in 30 s) while the rest agrees. JSBSim's state is its
//!   trim's alpha, theta and airspeed with the rates zero relative to the Earth, and its
//!   commands (elevator, pitch trim, aileron, rudder, throttle); the internal states are
//!   sixdof's trim's, which are at rest within the commands' differences.

use std::path::PathBuf;

use nalgebra::DMatrix;
use serde_json::Value;
use sixdof::aircraft::Aerodynamics;
use sixdof::linearize::{full_model, Axes};
use sixdof::lti::eigen::eigenvalues;
use sixdof::simulate::inputs::{Control, Input, Shape};
use sixdof::simulate::{simulate_in, Method, Options};
use sixdof::state::{Controls, CONTROLS};
use sixdof::trim::{trim_over, Condition, EarthFrame, TrimPoint, TrimSpec};
use sixdof::world::{Planet, RatesRelativeTo, World};
use sixdof::{Aircraft, State};

use super::jsbsim::root;

const FOOT: f64 = 0.3048;

/// The aircraft compared, as `record_flight.py` names them.
const AIRCRAFT: [&str; 5] = ["737", "B747", "A320", "f16", "c172p"];

/// The doublet's tolerance: 0.5 % of each state's size in JSBSim's run (its largest
/// magnitude).
const DOUBLET_TOLERANCE: f64 = 0.005;

/// sixdof's step in the doublet, s (RK4; JSBSim's is the record's `doublet_dt`).
const SIXDOF_DT: f64 = 1.0 / 120.0;

/// The states that miss the doublet's tolerance, by aircraft: the test fails on a new
/// miss and on a listed one that stops missing (module docs). The f16's pitch rate
/// misses by 0.92 %, 0.1 to 0.2 s after each jump of the command: its flight control
/// system reads the pitch rate and alpha a step late in JSBSim and fresh in sixdof, and
/// another difference of that size and the opposite sign in the pitch loop is not yet
/// found (docs/jsbsim.md).
const KNOWN_MISSES: [(&str, &str); 1] = [("f16", "q")];

/// The aircraft whose rigid-body roots miss the 2 %: the f16's roll and spiral roots are
/// 11.2 and 11.6 % from JSBSim's, the others within 0.95 %, by its rudder in beta-dot
/// (module docs). The test fails on a new miss and when a listed aircraft's roots all
/// agree.
const ROOTS_KNOWN_MISSES: [&str; 1] = ["f16"];

fn record(name: &str) -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../verification/jsbsim/data")
        .join(format!("flight_{name}.json"));
    let text = std::fs::read_to_string(&path).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["jsbsim"], "1.3.3", "{}", path.display());
    v
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn load(root: &std::path::Path, name: &str) -> Aircraft {
    let path = root.join("aircraft").join(name).join(format!("{name}.xml"));
    sixdof::jsbsim::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn world(aircraft: &Aircraft) -> World {
    aircraft.world().on(Planet::Wgs84, 0.0, 0.0).unwrap()
}

/// sixdof's round-Earth trim at the record's condition, all six axes as JSBSim's full
/// trim solves them.
fn trimmed(aircraft: &Aircraft, rec: &Value) -> (TrimPoint, EarthFrame) {
    let c = &rec["condition"];
    let altitude = num(&c["altitude_ft"]) * FOOT;
    let frame = EarthFrame::of(&world(aircraft), altitude, 0.0).unwrap();
    let spec = TrimSpec {
        altitude,
        airspeed: num(&c["vt_fps"]) * FOOT,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let point = trim_over(aircraft, &spec, &frame).unwrap_or_else(|e| panic!("{e}"));
    (point, frame)
}

/// The value a JSBSim aircraft's graph gives a property at a trim point.
fn observed(aircraft: &Aircraft, point: &TrimPoint, property: &str) -> f64 {
    let Aerodynamics::Graph(model) = &aircraft.aerodynamics else {
        panic!("a JSBSim aircraft is a function graph")
    };
    let x = &point.state;
    let flight = sixdof::eom::flight_state(
        aircraft,
        &[x.u, x.v, x.w],
        &[x.p, x.q, x.r],
        x.altitude,
        &[x.phi, x.theta, x.psi],
    );
    let internal = &x.internal[..aircraft.internal_count()];
    model
        .observe(&aircraft.geometry, &flight, &point.controls, internal)
        .into_iter()
        .find(|(name, _)| *name == property)
        .unwrap_or_else(|| panic!("{property} is not observed"))
        .1
}

#[test]
fn trim_agrees_with_jsbsims_full_trim() {
    let Some(root) = root() else { return };
    for name in AIRCRAFT {
        let rec = record(name);
        let t = &rec["trim"];
        let aircraft = load(&root, name);
        let (point, _) = trimmed(&aircraft, &rec);
        let alpha = point.outputs.alpha.to_degrees();
        let elevator = observed(&aircraft, &point, "fcs/elevator-pos-rad").to_degrees();
        let throttle = point.controls.throttle;
        let (j_alpha, j_elevator, j_throttle) = (
            num(&t["aero/alpha-deg"]),
            num(&t["fcs/elevator-pos-rad"]).to_degrees(),
            num(&t["fcs/throttle-cmd-norm"]),
        );
        eprintln!(
            "{name}: alpha {alpha:.4} deg (JSBSim {j_alpha:.4}), elevator {elevator:.4} deg \
             ({j_elevator:.4}), throttle {throttle:.5} ({j_throttle:.5})"
        );
        assert!((alpha - j_alpha).abs() <= 0.02, "{name}: alpha");
        assert!((elevator - j_elevator).abs() <= 0.05, "{name}: elevator");
        assert!((throttle - j_throttle).abs() <= 0.005, "{name}: throttle");
    }
}

#[test]
fn the_f16s_load_factor_at_trim_is_jsbsims_but_for_the_path_over_the_round_earth() {
    // JSBSim's f16 reads the pilot's normal load factor (here a state a step late,
    // resting at its value): at the trims, the lift and thrust over the mass and
    // standard gravity. sixdof's trim flies level around the Earth, its path curved
    // with radius R (the WGS-84 equatorial radius plus the altitude), so it needs
    // V^2 / R less lift; JSBSim's trimmed point flies straight (it needs the full
    // weight, less the Earth's turning): the two differ by V^2 / (R g0) = 5.34e-4.
    // Tolerance 1e-5: JSBSim's residual wdot (1e-6 g), the thrust's share of the lift
    // moving with the trims' 0.002 deg of alpha (7e-6), and the meridian's radius of
    // curvature (0.7 % smaller, 4e-6).
    let Some(root) = root() else { return };
    let rec = record("f16");
    let aircraft = load(&root, "f16");
    let (point, _) = trimmed(&aircraft, &rec);
    let k = aircraft
        .internal_states()
        .iter()
        .position(|(n, _)| *n == "accelerations/n-pilot-z-norm")
        .expect("the f16 reads its pilot's normal load factor");
    let nz = point.state.internal[k];
    let theirs = num(&rec["trim"]["accelerations/n-pilot-z-norm"]);
    let v = num(&rec["condition"]["vt_fps"]) * FOOT;
    let r = 6_378_137.0 + num(&rec["condition"]["altitude_ft"]) * FOOT;
    let curvature = v * v / (r * 9.806_65);
    eprintln!("f16: n-pilot-z-norm {nz:.6} (JSBSim {theirs:.6}, V^2 / (R g0) {curvature:.3e})");
    assert!((nz - theirs - curvature).abs() < 1e-5, "{nz} vs {theirs}");
}

/// The rigid-body block `[u v w p q r phi theta]` of sixdof's full model (body axes),
/// reduced as JSBSim's run leaves the internal states (module docs): those `held` keep
/// their trim value, the others with a root of their own are eliminated quasi-steadily
/// (`x_i = -A_ii^-1 A_ir x_r`), integrators (no root of their own) are held.
fn rigid_block(
    aircraft: &Aircraft,
    point: &TrimPoint,
    held: &dyn Fn(&str) -> bool,
) -> DMatrix<f64> {
    let model = full_model(aircraft, point, Axes::Body);
    let a = &model.a;
    let names = aircraft.internal_states();
    let rigid: Vec<usize> = (0..8).collect();
    let internal: Vec<usize> = (12..a.nrows())
        .filter(|&k| a[(k, k)].abs() > 1e-9 && !held(names[k - 12].0))
        .collect();
    let pick = |rows: &[usize], cols: &[usize]| {
        DMatrix::from_fn(rows.len(), cols.len(), |r, c| a[(rows[r], cols[c])])
    };
    let arr = pick(&rigid, &rigid);
    if internal.is_empty() {
        return arr;
    }
    let aii = pick(&internal, &internal);
    let inv = aii
        .try_inverse()
        .expect("the internal states' block is invertible");
    arr - pick(&rigid, &internal) * inv * pick(&internal, &rigid)
}

/// Whether sixdof's internal state `name` stands for a value JSBSim takes from its
/// previous run: a PID's previous input (`.../previous`, its derivative's
/// `(u - u_prev) / dt`) and the accelerations its flight control system reads
/// (`accelerations/...`), which FGAuxiliary computes from FGAccelerations' previous run.
fn from_the_previous_run(name: &str) -> bool {
    name.ends_with("/previous") || name.starts_with("accelerations/")
}

/// `d[Vt alpha theta q beta phi p r] / d[u v w p q r phi theta]` at the body velocity
/// `(u, v, w)` (m/s): JSBSim's states (Vt in ft/s, `alpha = atan2(w, u)`,
/// `beta = atan2(v, sqrt(u^2 + w^2))`) against sixdof's.
fn to_jsbsims_states(u: f64, v: f64, w: f64) -> DMatrix<f64> {
    let vt2 = u * u + v * v + w * w;
    let vt = vt2.sqrt();
    let uw2 = u * u + w * w;
    let uw = uw2.sqrt();
    let mut t = DMatrix::zeros(8, 8);
    t[(0, 0)] = u / vt / FOOT;
    t[(0, 1)] = v / vt / FOOT;
    t[(0, 2)] = w / vt / FOOT;
    t[(1, 0)] = -w / uw2;
    t[(1, 2)] = u / uw2;
    t[(2, 7)] = 1.0;
    t[(3, 4)] = 1.0;
    t[(4, 0)] = -u * v / (vt2 * uw);
    t[(4, 1)] = uw / vt2;
    t[(4, 2)] = -w * v / (vt2 * uw);
    t[(5, 6)] = 1.0;
    t[(6, 3)] = 1.0;
    t[(7, 5)] = 1.0;
    t
}

/// sixdof's counterpart of JSBSim's system matrix over `[Vt, alpha, theta, q, beta, phi,
/// p, r]` (module docs): the rows JSBSim reads from its last run (Vt-dot, q-dot, p-dot,
/// r-dot from FGAccelerations, the Euler rates from the state) with the values of the
/// previous run held and the rest of the internal states eliminated; alpha-dot and
/// beta-dot, which FGAuxiliary computes from the run before (the re-initialization's),
/// with every internal state held.
fn jsbsims_matrix(aircraft: &Aircraft, point: &TrimPoint) -> DMatrix<f64> {
    let x = &point.state;
    let t = to_jsbsims_states(x.u, x.v, x.w);
    let t_inv = t
        .clone()
        .try_inverse()
        .expect("the change of states is invertible");
    let last = &t * rigid_block(aircraft, point, &from_the_previous_run) * &t_inv;
    let first = &t * rigid_block(aircraft, point, &|_| true) * &t_inv;
    DMatrix::from_fn(8, 8, |r, c| {
        if r == 1 || r == 4 {
            first[(r, c)]
        } else {
            last[(r, c)]
        }
    })
}

/// JSBSim's recorded system matrix over `[Vt, alpha, theta, q, beta, phi, p, r]`.
fn recorded_matrix(rec: &Value) -> DMatrix<f64> {
    let lin = &rec["linearization"];
    let names: Vec<&str> = lin["x_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    let keep: Vec<usize> = ["Vt", "Alpha", "Theta", "Q", "Beta", "Phi", "P", "R"]
        .iter()
        .map(|s| names.iter().position(|n| n == s).unwrap())
        .collect();
    let a: Vec<Vec<f64>> = lin["A"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| row.as_array().unwrap().iter().map(num).collect())
        .collect();
    DMatrix::from_fn(8, 8, |r, c| a[keep[r]][keep[c]])
}

/// How many of the roots of `jsbsim` have no root of `ours` within 2 % of their
/// magnitude, each printed with its nearest distance.
fn roots_missed(name: &str, ours: &DMatrix<f64>, jsbsim: &DMatrix<f64>) -> usize {
    let ours = eigenvalues(ours);
    eprintln!(
        "{name}: sixdof's roots {}",
        ours.iter()
            .map(|s| format!("{:.5}{:+.5}i", s.re, s.im))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut missed = 0;
    for j in eigenvalues(jsbsim) {
        let nearest = ours
            .iter()
            .map(|s| (s - j).norm())
            .fold(f64::INFINITY, f64::min);
        eprintln!(
            "{name}: JSBSim {:.5}{:+.5}i, nearest sixdof root {:.2} % away",
            j.re,
            j.im,
            100.0 * nearest / j.norm()
        );
        if nearest > 0.02 * j.norm() {
            missed += 1;
        }
    }
    missed
}

#[test]
fn the_rigid_body_roots_agree_with_jsbsims_linearization() {
    let Some(root) = root() else { return };
    for name in AIRCRAFT {
        let rec = record(name);
        let aircraft = load(&root, name);
        let (point, _) = trimmed(&aircraft, &rec);
        let missed = roots_missed(
            name,
            &jsbsims_matrix(&aircraft, &point),
            &recorded_matrix(&rec),
        );
        let known = ROOTS_KNOWN_MISSES.contains(&name);
        assert_eq!(
            missed > 0,
            known,
            "{name}: {missed} roots miss the 2 %{}",
            if known { " (listed as missing)" } else { "" }
        );
    }
}

#[test]
fn the_f16s_roots_miss_by_beta_dot_alone() {
    // The f16's beta-dot row is the one sixdof cannot reduce as JSBSim's first run
    // leaves it (module docs): with JSBSim's row there, the other seven rows of
    // sixdof's reduction give all eight roots within 2 % (measured: 0.21 %). With
    // every internal state eliminated in every row instead, the short period, roll and
    // spiral roots miss by 4.9, 6.7 and 8.4 %.
    let Some(root) = root() else { return };
    let rec = record("f16");
    let aircraft = load(&root, "f16");
    let (point, _) = trimmed(&aircraft, &rec);
    let jsbsim = recorded_matrix(&rec);
    let mut ours = jsbsims_matrix(&aircraft, &point);
    ours.set_row(4, &jsbsim.row(4));
    assert_eq!(roots_missed("f16 (JSBSim's beta-dot)", &ours, &jsbsim), 0);
}

/// JSBSim's trimmed state and commands, on sixdof's trim `point` (module docs): its
/// alpha, sideslip, bank, theta and airspeed, the body's rates zero relative to the
/// Earth, and its pilot's commands.
fn jsbsims_trim(
    aircraft: &Aircraft,
    world: &World,
    point: &TrimPoint,
    trim: &Value,
) -> (State<f64>, Controls<f64>) {
    let alpha = num(&trim["aero/alpha-deg"]).to_radians();
    let beta = num(&trim["aero/beta-deg"]).to_radians();
    let speed = num(&trim["velocities/vt-fps"]) * FOOT;
    let level = State {
        u: speed * alpha.cos() * beta.cos(),
        v: speed * beta.sin(),
        w: speed * alpha.sin() * beta.cos(),
        p: 0.0,
        q: 0.0,
        r: 0.0,
        phi: num(&trim["attitude/phi-deg"]).to_radians(),
        theta: num(&trim["attitude/theta-deg"]).to_radians(),
        ..point.state
    };
    // Rates zero relative to the Earth are the Earth's own rotation relative to space.
    let [p, q, r] = world.inertial_rates(&level, RatesRelativeTo::Earth);
    let mut controls = point.controls;
    controls.elevator = num(&trim["fcs/elevator-cmd-norm"]);
    controls.aileron = num(&trim["fcs/aileron-cmd-norm"]);
    controls.rudder = num(&trim["fcs/rudder-cmd-norm"]);
    controls.throttle = num(&trim["fcs/throttle-cmd-norm"]);
    if let Ok(def) = aircraft.controls.get("pitch_trim") {
        controls.other[def.slot() - CONTROLS] = num(&trim["fcs/pitch-trim-cmd-norm"]);
    }
    (State { p, q, r, ..level }, controls)
}

#[test]
fn an_elevator_doublet_flies_as_in_jsbsim() {
    let Some(root) = root() else { return };
    let mut failures = 0;
    for name in AIRCRAFT {
        let rec = record(name);
        let h = &rec["doublet_history"];
        let series =
            |key: &str| -> Vec<f64> { h[key].as_array().unwrap().iter().map(num).collect() };
        let aircraft = load(&root, name);
        let (point, _) = trimmed(&aircraft, &rec);
        let world = world(&aircraft);
        let (start, controls) = jsbsims_trim(&aircraft, &world, &point, &rec["trim"]);
        let dt = SIXDOF_DT;
        let amplitude = num(&rec["doublet"]["amplitude"]);
        let pulse = |amplitude: f64, start: f64| Input {
            control: Control::Elevator,
            shape: Shape::Pulse {
                amplitude,
                start,
                width: 1.0,
            },
        };
        let options = Options {
            duration: 30.0,
            dt,
            method: Method::Rk4,
            inputs: vec![pulse(amplitude, 1.0), pulse(-amplitude, 2.0)],
        };
        let history = simulate_in(&aircraft, &world, &start, &controls, &options, None)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(history.stop.is_none(), "{name}: {:?}", history.stop);
        let times = series("t");
        let earth_q = |x: &State<f64>| {
            let rest = State {
                p: 0.0,
                q: 0.0,
                r: 0.0,
                ..*x
            };
            x.q - world.inertial_rates(&rest, RatesRelativeTo::Earth)[1]
        };
        let ours = |f: &dyn Fn(&sixdof::simulate::Sample) -> f64| -> Vec<f64> {
            times
                .iter()
                .map(|&t| {
                    let k = (t / dt).round() as usize;
                    let s = &history.samples[k];
                    assert!((s.time - t).abs() < 1e-9);
                    f(s)
                })
                .collect()
        };
        let checks: [(&str, Vec<f64>, Vec<f64>); 5] = [
            (
                "airspeed (ft/s)",
                series("velocities/vt-fps"),
                ours(&|s| s.outputs.airspeed / FOOT),
            ),
            (
                "alpha (deg)",
                series("aero/alpha-deg"),
                ours(&|s| s.outputs.alpha.to_degrees()),
            ),
            (
                "theta (deg)",
                series("attitude/theta-deg"),
                ours(&|s| s.state.theta.to_degrees()),
            ),
            (
                "q (rad/s)",
                series("velocities/q-rad_sec"),
                ours(&|s| earth_q(&s.state)),
            ),
            (
                "altitude (ft)",
                series("position/h-sl-ft"),
                ours(&|s| s.state.altitude / FOOT),
            ),
        ];
        for (what, jsbsim, sixdof) in &checks {
            // 0.5 % of the state's size: its largest value in JSBSim's run.
            let size = jsbsim.iter().map(|x| x.abs()).fold(0.0, f64::max);
            let worst = jsbsim
                .iter()
                .zip(sixdof)
                .map(|(j, s)| (j - s).abs())
                .fold(0.0, f64::max);
            let missed = worst > DOUBLET_TOLERANCE * size;
            eprintln!(
                "{name}: {what}: largest difference {worst:.3e}, {:.3} % of its size {size:.4e}{}",
                100.0 * worst / size,
                if missed { " (missed)" } else { "" }
            );
            let known = KNOWN_MISSES.contains(&(name, what.split(' ').next().unwrap()));
            if missed != known {
                failures += 1;
                eprintln!(
                    "  {name}: {what}: {}",
                    if missed {
                        "a new miss"
                    } else {
                        "no longer missed"
                    }
                );
            }
        }
    }
    assert_eq!(failures, 0);
}
