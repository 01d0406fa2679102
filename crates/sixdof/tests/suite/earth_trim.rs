//! Trim over the rotating WGS-84 Earth, as NASA's F-16 check cases trim
//! (NASA/TM-2015-218675; the values below are the first rows of their simulations' time
//! histories): the pitch attitude of the DAVE-ML F-16 lies between NASA's simulations
//! 04 and 05, the inertial rates that hold the attitude in the local frame are theirs,
//! and the simulation over the same Earth starts from it unaccelerated.

use sixdof::aircraft::{builtin, Aircraft};
use sixdof::simulate::{simulate_in, Method, Options};
use sixdof::trim::{trim_over, Condition, EarthFrame, TrimPoint, TrimSpec};
use sixdof::world::{Planet, World};

const FOOT: f64 = 0.3048;

/// A check-case start: latitude, longitude, heading (deg), height (ft), ground speed
/// north and east (ft/s).
struct Start {
    latitude: f64,
    longitude: f64,
    heading: f64,
    height: f64,
    v_north: f64,
    v_east: f64,
}

/// NASA's F-16; for case 12 with its Mach range opened to 2.1: NASA flies it at Mach 2,
/// where its aerodynamics (which have no Mach number) and its engine's tables (held at
/// their Mach-1 values) still give their numbers.
fn f16(start: &Start) -> Aircraft {
    if start.v_north < 1000.0 {
        return builtin::get("f16-nesc").unwrap();
    }
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/f16-nesc/f16-nesc.toml"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let text = text.replace("mach = [0.0, 1.0]", "mach = [0.0, 2.1]");
    assert!(text.contains("mach = [0.0, 2.1]"));
    sixdof::aircraft::file::parse(&text, path).unwrap()
}

fn world(s: &Start) -> World {
    builtin::get("f16-nesc")
        .unwrap()
        .world()
        .on(
            Planet::Wgs84,
            s.latitude.to_radians(),
            s.longitude.to_radians(),
        )
        .unwrap()
}

/// The trim of a start, longitudinal only as NASA's or in all six axes.
fn trim_of(s: &Start, longitudinal_only: bool) -> (TrimPoint, EarthFrame) {
    let f16 = f16(s);
    let mut frame = EarthFrame::of(&world(s), s.height * FOOT, s.heading.to_radians()).unwrap();
    frame.longitudinal_only = longitudinal_only;
    let spec = TrimSpec {
        altitude: s.height * FOOT,
        airspeed: s.v_north.hypot(s.v_east) * FOOT,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    (trim_over(&f16, &spec, &frame).unwrap(), frame)
}

/// NASA's trim: sideslip, aileron and rudder 0; theta, stick and throttle solved.
fn trimmed(s: &Start) -> (TrimPoint, EarthFrame) {
    trim_of(s, true)
}

/// Case 11: lat 36.01916667, lon -75.67444444, 10 013 ft, V_N = V_E = 400 ft/s.
const CASE_11: Start = Start {
    latitude: 36.019_166_67,
    longitude: -75.674_444_44,
    heading: 45.0,
    height: 10_013.0,
    v_north: 400.0,
    v_east: 400.0,
};

/// Case 12: the same point at 30 013 ft and 2000 ft/s.
const CASE_12: Start = Start {
    height: 30_013.0,
    v_north: 1_414.213_562_373,
    v_east: 1_414.213_562_373,
    ..CASE_11
};

/// Case 15: 3 nmi from the north pole, flying east at 563.643 ft/s.
const CASE_15: Start = Start {
    latitude: 89.95,
    longitude: -45.0,
    heading: 90.0,
    height: 10_000.0,
    v_north: 0.0,
    v_east: 563.643,
};

#[test]
fn the_pitch_attitude_lies_between_nasas_simulations() {
    // theta at t = 0 of sims 04 and 05 (deg): sixdof's distance to the range they span is
    // within that range's width, NASA's own spread (the rule of the time-history checks,
    // crates/sixdof-cli/tests/nesc).
    for (name, start, sim04, sim05) in [
        ("11", &CASE_11, 2.638_726_396_f64, 2.638_926_115),
        ("12", &CASE_12, -0.741_575, -0.741_576),
        ("15", &CASE_15, 2.687_099, 2.687_221),
    ] {
        let (point, _) = trimmed(start);
        let theta = point.state.theta.to_degrees();
        let (lo, hi) = (sim04.min(sim05), sim04.max(sim05));
        let distance = (lo - theta).max(theta - hi).max(0.0);
        assert!(
            distance <= (hi - lo).max(1e-6),
            "case {name}: theta {theta:.7} deg, NASA {sim04} and {sim05}"
        );
        assert!(point.state.phi.abs() < 1e-12 && point.residual < 1e-9);
    }
}

#[test]
fn the_attitude_is_held_at_nasas_inertial_rates() {
    // sim_05's t = 0 body rates relative to inertial space, deg/s ("zero relative to the
    // local NED frame"): the Earth's rate and the transport rate in body axes.
    for (name, start, rates) in [
        (
            "11",
            &CASE_11,
            [0.002_533_320_383_f64, -0.003_939_291_66, -0.003_138_617_073],
        ),
        ("12", &CASE_12, [0.002_309_2, -0.007_863_5, -0.005_295_3]),
        ("15", &CASE_15, [0.082_791, -0.001_541, -1.763_947]),
    ] {
        let (point, _) = trimmed(start);
        let x = &point.state;
        let ours = [x.p, x.q, x.r].map(f64::to_degrees);
        for i in 0..3 {
            // NASA's values to their printed digits, and the attitude's spread.
            let tolerance = 2e-6 * rates[i].abs().max(1.0);
            assert!(
                (ours[i] - rates[i]).abs() < tolerance,
                "case {name}: rates {ours:?} deg/s, NASA {rates:?}"
            );
        }
    }
}

#[test]
fn the_simulation_over_the_same_earth_starts_unaccelerated() {
    // The simulation's own equations (Earth-centred, quaternion) from the trim: after 2 s
    // the velocity relative to the Earth and the attitude have moved only by the slow
    // drift of a point moving over a curved, turning Earth.
    let f16 = builtin::get("f16-nesc").unwrap();
    let (point, _) = trim_of(&CASE_11, false);
    let options = Options {
        duration: 2.0,
        dt: 0.01,
        method: Method::Rk4,
        inputs: Vec::new(),
    };
    let history = simulate_in(
        &f16,
        &world(&CASE_11),
        &point.state,
        &point.controls,
        &options,
        None,
    )
    .unwrap();
    let (first, last) = (&history.samples[0], history.samples.last().unwrap());
    assert!((last.outputs.airspeed - first.outputs.airspeed).abs() < 1e-4);
    assert!((last.state.theta - first.state.theta).abs() < 1e-6);
    assert!((last.state.phi - first.state.phi).abs() < 1e-6);
    assert!((last.state.altitude - first.state.altitude).abs() < 1e-3);
    // A flat-Earth trim at the same point is not steady there: it drifts by more.
    let flat = sixdof::trim::trim(&f16, &point.spec).unwrap();
    let mut start = flat.state;
    start.psi = point.state.psi;
    let drift = simulate_in(
        &f16,
        &world(&CASE_11),
        &start,
        &flat.controls,
        &options,
        None,
    )
    .unwrap();
    let end = drift.samples.last().unwrap();
    assert!(
        (end.state.theta - start.theta).abs() > 10.0 * (last.state.theta - first.state.theta).abs()
    );
}
