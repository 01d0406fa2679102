//! Flight in a wind: the air mass of a uniform, steady wind is an inertial frame of the
//! flat Earth, so a trim in still air is the same trim relative to it (Galilean
//! invariance), flown over a ground track displaced by `w t`; in a shear the angle of
//! attack changes at the rate the equations of motion give for it.

use sixdof::aircraft::builtin;
use sixdof::simulate::{default_ground, simulate, simulate_in, Method, Options, TimeHistory};
use sixdof::trim::{trim, Condition, Sideslip, TrimSpec, TurnBy};
use sixdof::units::DEGREE;
use sixdof::world::{Wind, WindProfile, World};
use sixdof::Aircraft;

fn options(duration: f64) -> Options {
    Options {
        duration,
        dt: 0.01,
        method: Method::Rk4,
        inputs: vec![],
    }
}

/// Simulates a trim in still air and, from the same air-relative state, in `world`.
fn still_and_windy(
    aircraft: &Aircraft,
    condition: Condition,
    world: &World,
    seconds: f64,
) -> (TimeHistory, TimeHistory) {
    let spec = TrimSpec {
        altitude: aircraft.reference.altitude.max(1000.0),
        airspeed: aircraft.reference.speed,
        condition,
    };
    let point = trim(aircraft, &spec).unwrap();
    let still = simulate(aircraft, &point.state, &point.controls, &options(seconds)).unwrap();
    let start = world.earth_relative(0.0, &point.state);
    let ground = default_ground(start.altitude);
    let windy = simulate_in(
        aircraft,
        world,
        &start,
        &point.controls,
        &options(seconds),
        ground,
    )
    .unwrap();
    assert!(still.stop.is_none() && windy.stop.is_none());
    (still, windy)
}

#[test]
fn a_trim_in_a_steady_wind_holds_relative_to_the_air_and_drifts_with_it() {
    // 12 m/s from 300 deg true: w_ned = -12 [cos 300, sin 300, 0] = [-6, +10.392, 0].
    let wind = [
        -12.0 * 300f64.to_radians().cos(),
        -12.0 * 300f64.to_radians().sin(),
        0.0,
    ];
    let world = builtin::get("navion")
        .unwrap()
        .world()
        .with_wind(Wind::from_direction(300.0 * DEGREE, 12.0));
    let conditions = [
        ("navion", Condition::WingsLevel { gamma: 0.0 }),
        (
            "b747",
            Condition::Turn {
                by: TurnBy::Bank(25.0 * DEGREE),
                gamma: 0.0,
                sideslip: Sideslip::Zero,
            },
        ),
        (
            "navion",
            Condition::Turn {
                by: TurnBy::Rate(6.0 * DEGREE),
                gamma: 2.0 * DEGREE,
                sideslip: Sideslip::Zero,
            },
        ),
    ];
    for (name, condition) in conditions {
        let aircraft = builtin::get(name).unwrap();
        let (still, windy) = still_and_windy(&aircraft, condition, &world, 30.0);
        for (a, b) in still.samples.iter().zip(&windy.samples) {
            let t = a.time;
            let o = (&a.outputs, &b.outputs);
            // Relative to the air, the same flight: air data, rates and attitude.
            assert!(
                (o.0.airspeed - o.1.airspeed).abs() < 1e-8,
                "{name} t {t}: airspeed"
            );
            assert!((o.0.alpha - o.1.alpha).abs() < 1e-10, "{name} t {t}: alpha");
            assert!((o.0.beta - o.1.beta).abs() < 1e-10, "{name} t {t}: beta");
            assert!(
                (o.0.alpha_dot - o.1.alpha_dot).abs() < 1e-9,
                "{name} t {t}: alpha'"
            );
            assert!((a.state.r - b.state.r).abs() < 1e-10, "{name} t {t}: r");
            assert!(
                (a.state.phi - b.state.phi).abs() < 1e-10,
                "{name} t {t}: phi"
            );
            // Over the ground, displaced by the wind: x_windy = x_still + w t.
            assert!(
                (b.state.north - a.state.north - wind[0] * t).abs() < 1e-6,
                "{name} t {t}"
            );
            assert!(
                (b.state.east - a.state.east - wind[1] * t).abs() < 1e-6,
                "{name} t {t}"
            );
            assert!(
                (b.state.altitude - a.state.altitude).abs() < 1e-6,
                "{name} t {t}"
            );
        }
    }
}

#[test]
fn in_a_shear_alpha_changes_at_the_rate_the_equations_give() {
    // A descent from 1000 m through a layer 60 m deep, from 990 m down to 930 m, in which
    // the headwind falls by 6 m/s and a downdraft of 5 m/s builds up: alpha changes, and
    // the alpha' the equations of motion solve for must equal the rate of the simulated
    // alpha (central differences, away from the layer's edges where alpha' jumps).
    let aircraft = builtin::get("navion").unwrap();
    let (top, bottom) = (990.0, 930.0);
    let shear = WindProfile::new(&[(bottom, [-4.0, 0.0, 5.0]), (top, [-10.0, 0.0, 0.0])]).unwrap();
    let world = aircraft.world().with_wind(Wind::Profile(shear));
    let descent = Condition::WingsLevel {
        gamma: -5.0 * DEGREE,
    };
    let (_, windy) = still_and_windy(&aircraft, descent, &world, 20.0);
    let s = &windy.samples;
    let largest = s
        .iter()
        .map(|x| x.outputs.alpha_dot.abs())
        .fold(0.0, f64::max);
    assert!(
        largest > 1e-3,
        "the shear must move alpha: largest alpha' {largest}"
    );
    let mut compared = 0;
    for k in 1..s.len() - 1 {
        let h = s[k].state.altitude;
        if (h - top).abs() < 1.0 || (h - bottom).abs() < 1.0 {
            continue;
        }
        let numeric =
            (s[k + 1].outputs.alpha - s[k - 1].outputs.alpha) / (s[k + 1].time - s[k - 1].time);
        let analytic = s[k].outputs.alpha_dot;
        assert!(
            (numeric - analytic).abs() < 1e-3 * largest,
            "t {}: d alpha/dt {numeric:.8} against alpha' {analytic:.8}",
            s[k].time
        );
        compared += 1;
    }
    assert!(compared > 1000);
}
