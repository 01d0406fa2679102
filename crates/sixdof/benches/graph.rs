//! Cost of the F-16's aerodynamic loads, built-in (hand-written) against the same model
//! as a function graph (`F16Aerodynamics::graph`), in `f64` and in the 17-direction dual
//! numbers of a full Jacobian (13 states and 4 controls).
//!
//! Run with `cargo bench -p sixdof --bench graph`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use num_dual::DualSVec64;
use sixdof::aircraft::builtin::{self, F16Options};
use sixdof::aircraft::{Aerodynamics, FlightState, ForceModel};
use sixdof::{Controls, Scalar};

/// A point inside the tables' cells, 3000 m, 150 m/s, with rates and deflections.
fn condition<T: Scalar>(seed: impl Fn(usize, f64) -> T) -> (FlightState<T>, Controls<T>) {
    let density = T::cst(0.909);
    let airspeed = seed(0, 150.0);
    let flight = FlightState {
        airspeed,
        alpha: seed(1, 0.13),
        beta: seed(2, 0.04),
        omega: [seed(3, 0.1), seed(4, -0.05), seed(5, 0.08)],
        altitude: T::cst(3000.0),
        density,
        speed_of_sound: T::cst(328.6),
        dynamic_pressure: density * airspeed * airspeed * 0.5,
        attitude: [T::zero(); 3],
        place: sixdof::aircraft::Place::zero(),
    };
    let controls = Controls::new(seed(6, -0.05), seed(7, 0.04), seed(8, -0.07), T::cst(0.5));
    (flight, controls)
}

fn loads(c: &mut Criterion) {
    let aircraft = builtin::f16(&F16Options::default());
    let Aerodynamics::F16(f16) = &aircraft.aerodynamics else {
        panic!("the f16 has table aerodynamics");
    };
    let graph = f16.graph();
    let geometry = &aircraft.geometry;

    let (flight, controls) = condition(|_, x| x);
    c.bench_function("f16_loads_f64/builtin", |b| {
        b.iter(|| f16.loads(geometry, black_box(&flight), black_box(&controls), &[]))
    });
    c.bench_function("f16_loads_f64/graph", |b| {
        b.iter(|| graph.loads(geometry, black_box(&flight), black_box(&controls), &[]))
    });

    let (flight, controls) = condition(|i, x| DualSVec64::<17>::from_re(x).derivative(i));
    c.bench_function("f16_loads_dual17/builtin", |b| {
        b.iter(|| f16.loads(geometry, black_box(&flight), black_box(&controls), &[]))
    });
    c.bench_function("f16_loads_dual17/graph", |b| {
        b.iter(|| graph.loads(geometry, black_box(&flight), black_box(&controls), &[]))
    });
}

criterion_group!(benches, loads);
criterion_main!(benches);
