//! What continuous turbulence adds to the simulator's RK4 step (h = 0.01 s), for the
//! navion and the b747 trimmed level at their reference condition:
//!
//! - `turbulence_step/<aircraft>/calm`: the step of the simulator's state (aircraft and
//!   turbulence filter states) in still air;
//! - `.../dryden`, `.../von_karman`: the same in moderate turbulence, with the noise made
//!   for each step as the simulation makes it (the time advancing by h each iteration).
//!
//! Run briefly with
//! `cargo bench -p sixdof --bench turbulence -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use sixdof::aircraft::builtin;
use sixdof::simulate::integrators::rk4_step;
use sixdof::simulate::{pack, turbulent_derivative, TurbulentState, INTEGRATOR_STATES};
use sixdof::trim::{trim, Condition, TrimSpec};
use sixdof::world::turbulence::{Noise, StepTurbulence, TURBULENCE_STATES};
use sixdof::world::{Intensity, Turbulence, TurbulenceModel};

fn benches(c: &mut Criterion) {
    let h = 0.01;
    let mut group = c.benchmark_group("turbulence_step");
    for name in ["navion", "b747"] {
        let aircraft = builtin::get(name).expect("a built-in aircraft");
        let spec = TrimSpec {
            altitude: aircraft.reference.altitude,
            airspeed: aircraft.reference.speed,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let point = trim(&aircraft, &spec).expect("the reference condition trims");
        let mut y: TurbulentState = [0.0; INTEGRATOR_STATES + TURBULENCE_STATES];
        y[..INTEGRATOR_STATES].copy_from_slice(&pack(&point.state));
        let controls = point.controls;
        let calm = aircraft.world();
        group.bench_function(format!("{name}/calm"), |b| {
            b.iter(|| {
                let mut f = |t: f64, y: &TurbulentState| {
                    turbulent_derivative(&aircraft, &calm, None, t, y, &controls)
                };
                rk4_step(&mut f, black_box(0.0), black_box(&y), black_box(h))
            })
        });
        for (label, model) in [
            ("dryden", TurbulenceModel::Dryden),
            ("von_karman", TurbulenceModel::VonKarman),
        ] {
            let turbulence = Turbulence::new(model, Intensity::Moderate, 1).unwrap();
            let world = aircraft.world().with_turbulence(turbulence.clone());
            let mut noise = Noise::new(1);
            let mut t = 0.0;
            group.bench_function(format!("{name}/{label}"), |b| {
                b.iter(|| {
                    noise.prepare(t, t + h);
                    let step = StepTurbulence::new(&turbulence, &noise);
                    let mut f = |s: f64, y: &TurbulentState| {
                        turbulent_derivative(&aircraft, &world, Some(&step), s, y, &controls)
                    };
                    let next = rk4_step(&mut f, black_box(t), black_box(&y), black_box(h));
                    t += h;
                    next
                })
            });
        }
    }
    group.finish();
}

criterion_group!(turbulence, benches);
criterion_main!(turbulence);
