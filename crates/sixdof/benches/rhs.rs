//! Cost of the right-hand side and of simulation, for each built-in aircraft:
//!
//! - `rhs/<aircraft>`: one `eom::state_derivative` (Euler-angle form) at the aircraft's
//!   reference speed and altitude, wings level, throttle 0.5;
//! - `rk4_step/<aircraft>`: one RK4 step of the simulator's quaternion form (four
//!   `simulate::quaternion_derivative` calls), same condition, h = 0.01 s;
//! - `rk4_step_earth/{flat,wgs84}`: the RK4 step of `f16-nesc` over the flat Earth and
//!   over the rotating WGS-84 Earth with J2 gravitation (at NASA's check case 11 start,
//!   36.019 deg N, 75.674 deg W), same state and controls;
//! - `simulate_60s/<aircraft>`: `simulate::simulate`, 60 s at dt = 0.01 s with RK4
//!   (6000 steps and 6001 samples) of wings-level flight trimmed at the reference speed
//!   1000 m above the reference altitude (the trim is not timed).
//!
//! Run briefly with
//! `cargo bench -p sixdof --bench rhs -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use sixdof::aircraft::builtin;
use sixdof::simulate::integrators::rk4_step;
use sixdof::simulate::{
    pack, pack_in, quaternion_derivative, simulate, IntegratorState, Method, Options,
};
use sixdof::trim::{trim, Condition, TrimSpec};
use sixdof::world::{Planet, RatesRelativeTo};
use sixdof::{eom, Aircraft, Controls, State};

/// Throttle 0.5, surfaces neutral.
fn controls() -> Controls<f64> {
    Controls::new(0.0, 0.0, 0.0, 0.5)
}

/// Wings level at the reference speed and altitude, internal states in equilibrium.
fn reference_state(aircraft: &Aircraft, controls: &Controls<f64>) -> State<f64> {
    let x = State {
        u: aircraft.reference.speed,
        altitude: aircraft.reference.altitude,
        ..State::zero()
    };
    let flight =
        sixdof::eom::flight_state(aircraft, &[x.u, 0.0, 0.0], &[0.0; 3], x.altitude, &[0.0; 3]);
    State {
        internal: aircraft
            .internal_equilibrium(&flight, controls, &x.internal)
            .0,
        ..x
    }
}

fn benches(c: &mut Criterion) {
    let aircraft: Vec<(&str, Aircraft)> = builtin::names()
        .into_iter()
        .map(|name| (name, builtin::get(name).expect("a built-in aircraft")))
        .collect();
    let controls = controls();

    let mut group = c.benchmark_group("rhs");
    for (name, a) in &aircraft {
        let x = reference_state(a, &controls);
        group.bench_function(*name, |b| {
            b.iter(|| eom::state_derivative(black_box(a), black_box(&x), black_box(&controls)))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("rk4_step");
    for (name, a) in &aircraft {
        let y = pack(&reference_state(a, &controls));
        let world = a.world();
        group.bench_function(*name, |b| {
            b.iter(|| {
                let a = black_box(a);
                let controls = black_box(&controls);
                let mut f =
                    |t: f64, y: &IntegratorState| quaternion_derivative(a, &world, t, y, controls);
                rk4_step(&mut f, black_box(0.0), black_box(&y), black_box(0.01))
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("rk4_step_earth");
    let f16 = builtin::get("f16-nesc").expect("the built-in f16-nesc");
    let x = reference_state(&f16, &controls);
    let flat = f16.world();
    let wgs84 = f16
        .world()
        .on(
            Planet::Wgs84,
            36.019_166_67f64.to_radians(),
            -75.674_444_44f64.to_radians(),
        )
        .expect("a latitude within +-90 deg");
    for (name, world) in [("flat", &flat), ("wgs84", &wgs84)] {
        let [p, q, r] = world.inertial_rates(&x, RatesRelativeTo::Earth);
        let y = pack_in(world, &State { p, q, r, ..x });
        group.bench_function(name, |b| {
            b.iter(|| {
                let a = black_box(&f16);
                let controls = black_box(&controls);
                let mut f =
                    |t: f64, y: &IntegratorState| quaternion_derivative(a, world, t, y, controls);
                rk4_step(&mut f, black_box(0.0), black_box(&y), black_box(0.01))
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("simulate_60s");
    group.sample_size(10);
    let options = Options {
        duration: 60.0,
        dt: 0.01,
        method: Method::Rk4,
        inputs: Vec::new(),
    };
    for (name, a) in &aircraft {
        let spec = TrimSpec {
            altitude: a.reference.altitude + 1000.0,
            airspeed: a.reference.speed,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let point = trim(a, &spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (x, controls) = (point.state, point.controls);
        // Measure only whole flights: a run that stops early would time less work.
        let history = simulate(a, &x, &controls, &options).expect("a simulation");
        assert!(
            history.stop.is_none() && history.samples.len() == 6001,
            "{name}: the 60 s benchmark flight stopped early: {:?}",
            history.stop
        );
        group.bench_function(*name, |b| {
            b.iter(|| {
                simulate(
                    black_box(a),
                    black_box(&x),
                    black_box(&controls),
                    black_box(&options),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(rhs, benches);
criterion_main!(rhs);
