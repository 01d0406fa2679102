//! Cost of the analyses of JSBSim's own aircraft files (read from `JSBSIM_ROOT`, the
//! directory holding JSBSim's `aircraft/`, `engine/` and `systems/`), each at the
//! condition `verification/jsbsim/record_flight.py` trims JSBSim at (level flight;
//! the 737 at its `cruise_init.xml`, 30 000 ft and 750 ft/s):
//!
//! - `jsbsim_trim/<aircraft>`: `trim::trim`, wings level, from its own starting guess;
//! - `jsbsim_jacobian/<aircraft>`: `linearize::full_model`, the exact Jacobians of every
//!   state (rigid body, flight control system and engines) and control, stability axes;
//! - `jsbsim_loads/<aircraft>`: the forces and moments at the trim (one evaluation of
//!   the aircraft's function graph: a quarter of a step's work);
//! - `jsbsim_rk4_step/<aircraft>`: one RK4 step of the simulator's quaternion form at
//!   JSBSim's step, 1/120 s;
//! - `jsbsim_simulate_60s/<aircraft>`: `simulate::simulate`, 60 s at 1/120 s with RK4
//!   (7200 steps) from the trim.
//!
//! Each aircraft's graph operations are printed by kind ([`sixdof::graph::Census`]) to
//! standard error first.
//!
//! `bench/jsbsim_vs_sixdof.py` runs these beside JSBSim's own trim, linearization and
//! step of the same files. Without `JSBSIM_ROOT` the benchmark says so and times
//! nothing. Run briefly with
//! `JSBSIM_ROOT=... cargo bench -p sixdof --bench jsbsim -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion};
use sixdof::aircraft::Aerodynamics;
use sixdof::eom::flight_state;
use sixdof::linearize::{full_model, Axes};
use sixdof::simulate::integrators::rk4_step;
use sixdof::simulate::{pack, quaternion_derivative, simulate, IntegratorState, Method, Options};
use sixdof::trim::{trim, Condition, TrimSpec};
use sixdof::Aircraft;

const FOOT: f64 = 0.3048;
const DT: f64 = 1.0 / 120.0;

/// The aircraft timed, with their condition: altitude (ft), true airspeed (ft/s).
const AIRCRAFT: [(&str, f64, f64); 3] = [
    ("737", 30000.0, 750.0),
    ("B747", 35000.0, 800.0),
    ("A320", 20000.0, 600.0),
];

fn load(root: &std::path::Path, name: &str) -> Aircraft {
    let path: PathBuf = root.join("aircraft").join(name).join(format!("{name}.xml"));
    sixdof::jsbsim::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn benches(c: &mut Criterion) {
    let Some(root) = std::env::var_os("JSBSIM_ROOT").map(PathBuf::from) else {
        eprintln!("JSBSIM_ROOT is unset (the directory of JSBSim's aircraft/): nothing timed");
        return;
    };
    let aircraft: Vec<(&str, Aircraft, TrimSpec)> = AIRCRAFT
        .iter()
        .map(|&(name, altitude, speed)| {
            let spec = TrimSpec {
                altitude: altitude * FOOT,
                airspeed: speed * FOOT,
                condition: Condition::WingsLevel { gamma: 0.0 },
            };
            (name, load(&root, name), spec)
        })
        .collect();

    let mut group = c.benchmark_group("jsbsim_trim");
    for (name, a, spec) in &aircraft {
        group.bench_function(*name, |b| {
            b.iter(|| trim(black_box(a), black_box(spec)).expect("a trim"))
        });
    }
    group.finish();

    let points: Vec<_> = aircraft
        .iter()
        .map(|(name, a, spec)| trim(a, spec).unwrap_or_else(|e| panic!("{name}: {e}")))
        .collect();

    let mut group = c.benchmark_group("jsbsim_jacobian");
    for ((name, a, _), point) in aircraft.iter().zip(&points) {
        group.bench_function(*name, |b| {
            b.iter(|| full_model(black_box(a), black_box(point), Axes::Stability))
        });
    }
    group.finish();

    for (name, a, _) in &aircraft {
        if let Aerodynamics::Graph(g) = &a.aerodynamics {
            eprintln!("{name}: {:?}", g.graph().census());
        }
    }

    let mut group = c.benchmark_group("jsbsim_loads");
    for ((name, a, _), point) in aircraft.iter().zip(&points) {
        let x = &point.state;
        let flight = flight_state(
            a,
            &[x.u, x.v, x.w],
            &[x.p, x.q, x.r],
            x.altitude,
            &[x.phi, x.theta, x.psi],
        );
        group.bench_function(*name, |b| {
            b.iter(|| {
                black_box(a).loads(
                    black_box(&flight),
                    black_box(&point.controls),
                    black_box(&x.internal),
                )
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("jsbsim_rk4_step");
    for ((name, a, _), point) in aircraft.iter().zip(&points) {
        let y = pack(&point.state);
        let world = a.world();
        let controls = point.controls;
        group.bench_function(*name, |b| {
            b.iter(|| {
                let a = black_box(a);
                let controls = black_box(&controls);
                let mut f =
                    |t: f64, y: &IntegratorState| quaternion_derivative(a, &world, t, y, controls);
                rk4_step(&mut f, black_box(0.0), black_box(&y), black_box(DT))
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("jsbsim_simulate_60s");
    group.sample_size(10);
    let options = Options {
        duration: 60.0,
        dt: DT,
        method: Method::Rk4,
        inputs: Vec::new(),
    };
    for ((name, a, _), point) in aircraft.iter().zip(&points) {
        let history = simulate(a, &point.state, &point.controls, &options).expect("a simulation");
        assert!(
            history.stop.is_none(),
            "{name}: the 60 s flight stopped early: {:?}",
            history.stop
        );
        group.bench_function(*name, |b| {
            b.iter(|| {
                simulate(
                    black_box(a),
                    black_box(&point.state),
                    black_box(&point.controls),
                    black_box(&options),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(jsbsim, benches);
criterion_main!(jsbsim);
