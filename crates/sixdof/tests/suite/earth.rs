//! Round-Earth equations of motion: hand values, conservation laws and the rates of a
//! body held still relative to the Earth.

use sixdof::simulate::{pack_in, quaternion_derivative, simulate_in, Method, Options, TimeHistory};
use sixdof::world::earth::{
    gravitational_potential, Ellipsoid, J2, MU_EARTH, OMEGA_EARTH, ROUND_EARTH_RADIUS, WGS84_A,
};
use sixdof::world::{Planet, RatesRelativeTo, World};
use sixdof::{Aircraft, Controls, State};

pub(super) fn sphere() -> Aircraft {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/examples/sphere.toml"
    );
    sixdof::aircraft::file::load(std::path::Path::new(path)).unwrap()
}

fn world(planet: Planet, latitude_deg: f64) -> World {
    World::default()
        .on(planet, latitude_deg.to_radians(), 0.0)
        .unwrap()
}

fn fly(world: &World, start: &State<f64>, duration: f64, dt: f64) -> TimeHistory {
    let options = Options {
        duration,
        dt,
        method: Method::Rk4,
        inputs: vec![],
    };
    simulate_in(&sphere(), world, start, &Controls::zero(), &options, None).unwrap()
}

#[test]
fn a_body_at_rest_on_the_rotating_equator_feels_gravitation_less_the_centrifugal_term() {
    // At rest relative to the Earth at latitude 0, height 0, level, heading north: body x
    // north, z down towards the centre. The Earth-relative acceleration is
    // mu/a^2 - Omega^2 a downwards (9.8143 - 0.0339 m/s^2, J2 adds 1.5 J2 mu/a^2 on the
    // equator), nothing else; rates 0 relative to the Earth are (Omega, 0, 0) inertial.
    let earth = world(Planet::Round { rotating: true }, 0.0);
    let x = State {
        altitude: 0.0,
        ..State::zero()
    };
    let omega = earth.inertial_rates(&x, RatesRelativeTo::Earth);
    assert!((omega[0] - OMEGA_EARTH).abs() < 1e-18 && omega[1].abs() < 1e-18);
    let start = State {
        p: omega[0],
        q: omega[1],
        r: omega[2],
        ..x
    };
    let y = pack_in(&earth, &start);
    let dy = quaternion_derivative(&sphere(), &earth, 0.0, &y, &Controls::zero());
    let r = ROUND_EARTH_RADIUS;
    let expected = MU_EARTH / (r * r) - OMEGA_EARTH * OMEGA_EARTH * r;
    assert!(
        (dy[2] - expected).abs() < 1e-12,
        "{} against {expected}",
        dy[2]
    );
    // (Zero to the rounding of the rotation of g into body axes, ~1e-16 of it.)
    assert!(dy[0].abs() < 1e-14 && dy[1].abs() < 1e-14, "{dy:?}");
    // The attitude holds relative to the Earth: q' = 0.
    assert!(
        dy[6..10].iter().all(|d| d.abs() < 1e-18),
        "{:?}",
        &dy[6..10]
    );

    let wgs = world(Planet::Wgs84, 0.0);
    let dy = quaternion_derivative(
        &sphere(),
        &wgs,
        0.0,
        &pack_in(&wgs, &start),
        &Controls::zero(),
    );
    let a = WGS84_A;
    let expected = MU_EARTH / (a * a) * (1.0 + 1.5 * J2) - OMEGA_EARTH * OMEGA_EARTH * a;
    assert!(
        (dy[2] - expected).abs() < 1e-12,
        "{} against {expected}",
        dy[2]
    );
}

#[test]
fn a_body_facing_east_held_level_turns_at_minus_omega_in_pitch() {
    // NASA check case 9: level, heading east on the equator, zero rotation relative to the
    // Earth is (p, q, r) = (0, -Omega, 0) relative to inertial space (the north axis, along
    // which the Earth turns, is body -y).
    let earth = world(Planet::Wgs84, 0.0);
    let x = State {
        psi: 90f64.to_radians(),
        ..State::zero()
    };
    let omega = earth.inertial_rates(&x, RatesRelativeTo::Earth);
    assert!(
        omega[0].abs() < 1e-18 && omega[2].abs() < 1e-18,
        "{omega:?}"
    );
    assert!((omega[1] + OMEGA_EARTH).abs() < 1e-18, "{omega:?}");
    // At 60 deg N, heading north: the Earth's rate has a down component -Omega sin(lat).
    let north = world(Planet::Wgs84, 60.0);
    let omega = north.inertial_rates(&State::zero(), RatesRelativeTo::Earth);
    let expected = [OMEGA_EARTH * 0.5, 0.0, -OMEGA_EARTH * 3f64.sqrt() / 2.0];
    for i in 0..3 {
        assert!((omega[i] - expected[i]).abs() < 1e-18, "{omega:?}");
    }
}

#[test]
fn moving_north_the_ned_frame_pitches_down_at_v_over_r() {
    // Flying north at 200 m/s at 1000 m over the non-rotating sphere, level: the local
    // vertical turns about the east axis at -v / (R + h), so holding level relative to NED
    // is a pitch rate q = -v / (R + h) relative to inertial space.
    let earth = world(Planet::Round { rotating: false }, 10.0);
    let x = State {
        u: 200.0,
        altitude: 1000.0,
        ..State::zero()
    };
    let omega = earth.inertial_rates(&x, RatesRelativeTo::Ned);
    let expected = -200.0 / (ROUND_EARTH_RADIUS + 1000.0);
    assert!((omega[1] - expected).abs() < 1e-15, "{omega:?}");
    assert!(omega[0].abs() < 1e-18 && omega[2].abs() < 1e-18);
}

#[test]
fn an_inertially_fixed_body_rolls_back_at_the_earth_rate() {
    // NASA check case 1: zero inertial rates at the equator, heading north: relative to
    // the local NED frame, which turns with the Earth about north, and about north again
    // by the longitude the Coriolis drift adds, the roll angle goes as -(Omega t + lon).
    let earth = world(Planet::Wgs84, 0.0);
    let start = State {
        altitude: 9144.0,
        ..State::zero()
    };
    let history = fly(&earth, &start, 30.0, 0.1);
    let last = history.samples.last().unwrap();
    let e = history.earth.last().unwrap();
    let expected = -(OMEGA_EARTH * 30.0 + e.geodetic.longitude);
    assert!(e.geodetic.longitude > 0.0, "drifts east: {:?}", e.geodetic);
    assert!(
        (last.state.phi - expected).abs() < 1e-14,
        "{} against {expected}",
        last.state.phi
    );
    assert!(
        (e.omega_earth[0] + OMEGA_EARTH).abs() < 1e-15,
        "{:?}",
        e.omega_earth
    );
}

/// `v_e^2/2 + U(r) - (Omega x r)^2 / 2` along a run, relative to its start.
fn jacobi_drift(planet: Planet, start: &State<f64>, latitude: f64) -> f64 {
    let earth = world(planet, latitude);
    let history = fly(&earth, start, 120.0, 0.05);
    let j2 = planet.j2();
    let a = planet.ellipsoid().unwrap().a;
    let w = planet.rotation_rate();
    let jacobi = |e: &sixdof::simulate::EarthSample| {
        let v2: f64 = e.velocity_ned.iter().map(|c| c * c).sum();
        let r = e.position;
        v2 / 2.0 + gravitational_potential(&r, j2, a) - w * w * (r[0] * r[0] + r[1] * r[1]) / 2.0
    };
    let first = jacobi(&history.earth[0]);
    history
        .earth
        .iter()
        .map(|e| (jacobi(e) - first).abs())
        .fold(0.0, f64::max)
}

#[test]
fn energy_is_conserved_without_drag_on_each_round_earth() {
    // A drag-free body thrown at 300 m/s, 30 deg up, heading north-east from 45 deg N:
    // on the non-rotating sphere v^2/2 - mu/r holds; on the rotating sphere and on the
    // rotating WGS-84 Earth with J2 the Jacobi integral holds (Coriolis forces do no
    // work). A sign error in the Coriolis or centrifugal term breaks them by ~1 J/kg
    // within the run; RK4 at 0.05 s keeps them to 1e-6 J/kg of ~6e7.
    let (speed, gamma) = (300.0, 30f64.to_radians());
    let start = State {
        u: speed * gamma.cos(),
        w: -speed * gamma.sin(),
        psi: 45f64.to_radians(),
        altitude: 2000.0,
        ..State::zero()
    };
    for planet in [
        Planet::Round { rotating: false },
        Planet::Round { rotating: true },
        Planet::Wgs84,
    ] {
        let drift = jacobi_drift(planet, &start, 45.0);
        assert!(drift < 1e-6, "{planet:?}: drifts by {drift} J/kg");
    }
}

#[test]
fn the_round_earth_start_is_where_it_was_asked_to_be() {
    // The first sample reports the start: latitude, longitude, height, the Euler angles
    // relative to NED, and the NED velocity of a body-axis velocity.
    let earth = World::default()
        .on(Planet::Wgs84, 36.0f64.to_radians(), -75.0f64.to_radians())
        .unwrap();
    let start = State {
        u: 100.0,
        theta: 0.1,
        phi: -0.2,
        psi: 2.0,
        altitude: 3000.0,
        ..State::zero()
    };
    let history = fly(&earth, &start, 0.1, 0.1);
    let (s, e) = (&history.samples[0], &history.earth[0]);
    assert!((s.state.theta - 0.1).abs() < 1e-14 && (s.state.phi + 0.2).abs() < 1e-14);
    assert!((s.state.psi - 2.0).abs() < 1e-14 && (s.state.altitude - 3000.0).abs() < 1e-8);
    assert!(s.state.north.abs() < 1e-8 && s.state.east.abs() < 1e-8);
    assert!((e.geodetic.latitude - 36f64.to_radians()).abs() < 1e-15);
    assert!((e.geodetic.longitude + 75f64.to_radians()).abs() < 1e-15);
    let expected = [
        100.0 * 0.1f64.cos() * 2f64.cos(),
        100.0 * 0.1f64.cos() * 2f64.sin(),
    ];
    assert!(
        (e.velocity_ned[0] - expected[0]).abs() < 1e-12,
        "{:?}",
        e.velocity_ned
    );
    assert!((e.velocity_ned[1] - expected[1]).abs() < 1e-12);
    assert!((e.velocity_ned[2] + 100.0 * 0.1f64.sin()).abs() < 1e-12);
    let back = Ellipsoid::WGS84.geodetic(&e.position);
    assert_eq!(back, e.geodetic);
}

#[test]
fn a_position_on_the_flat_earth_or_beyond_the_pole_is_refused() {
    assert!(World::default().on(Planet::Flat, 0.1, 0.0).is_err());
    assert!(World::default().on(Planet::Wgs84, 1.58, 0.0).is_err());
    assert!(World::default().on(Planet::Wgs84, f64::NAN, 0.0).is_err());
    let earth = world(Planet::Wgs84, 0.0);
    let start = State {
        north: 10.0,
        altitude: 100.0,
        ..State::zero()
    };
    let options = Options {
        duration: 1.0,
        dt: 0.1,
        method: Method::Rk4,
        inputs: vec![],
    };
    let refused = simulate_in(&sphere(), &earth, &start, &Controls::zero(), &options, None);
    assert!(refused
        .unwrap_err()
        .to_string()
        .contains("north and east must be 0"));
}

#[test]
fn the_check_case_spheres_drag_opposes_the_air_relative_velocity() {
    // NASA's sphere (cannonball_aero.dml, C_D = 0.1 along the wind axes): at any alpha
    // and beta the aerodynamic force is -qbar S C_D v / |v|, here at 100 m/s with the
    // air from ahead, below and the left.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../verification/nesc/models/sphere.toml"
    );
    let sphere = sixdof::aircraft::builtin::load(path).unwrap();
    let v: [f64; 3] = [60.0, -50.0, 62.44997998398398];
    let speed = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let flight = sixdof::eom::flight_state(&sphere, &v, &[0.0; 3], 1000.0, &[0.0; 3]);
    let loads = sphere.loads(
        &flight,
        &Controls::zero(),
        &[0.0; sixdof::state::MAX_INTERNAL_STATES],
    );
    let qs = flight.dynamic_pressure * 0.1963495 * 0.3048 * 0.3048;
    for (force, vi) in loads.force.iter().zip(v) {
        let expected = -qs * 0.1 * vi / speed;
        assert!((force - expected).abs() < 1e-12 * qs, "{:?}", loads.force);
    }
    assert!(
        loads.moment.iter().all(|m| m.abs() < 1e-12),
        "{:?}",
        loads.moment
    );
}

/// The sphere with a body force that reads where it is: `X = 10 north + 20 east` (N, m),
/// `Y = 1000 latitude + 2000 longitude` (N, rad).
fn navigating_sphere() -> Aircraft {
    use sixdof::aircraft::graph::{GraphAerodynamics, GraphOutputs};
    use sixdof::aircraft::{Aerodynamics, DataRange};
    use sixdof::graph::{Expr, GraphBuilder};
    let v = Expr::var;
    let mut g = GraphBuilder::new();
    g.input("north")
        .input("east")
        .input("latitude")
        .input("longitude")
        .define("X", v("north") * 10.0.into() + v("east") * 20.0.into())
        .define(
            "Y",
            v("latitude") * 1000.0.into() + v("longitude") * 2000.0.into(),
        )
        .define("Z", 0.0.into())
        .define("L", 0.0.into())
        .define("M", 0.0.into())
        .define("N", 0.0.into());
    let range = DataRange {
        alpha: [-1.0, 1.0],
        beta: [-1.0, 1.0],
        mach: [0.0, 1.0],
        alpha_extrapolation: 0.0,
    };
    let model =
        GraphAerodynamics::new(g.compile().unwrap(), GraphOutputs::BodyLoads, &[], range).unwrap();
    let aircraft = Aircraft {
        aerodynamics: Aerodynamics::Graph(model),
        ..sphere()
    };
    assert!(aircraft.reads_place());
    aircraft
}

#[test]
fn a_force_model_reads_the_position_north_and_east_of_the_start_and_the_latitude_and_longitude() {
    // The body level and heading north (body x north, y east) at rest relative to the
    // Earth: the place's force is the difference of u' and v' with and without it, times
    // the mass (the sphere's 1 slug).
    let (lat, lon) = (0.6, -1.3);
    let aircraft = navigating_sphere();
    let m = aircraft.mass.mass;
    // The flat Earth has no latitude or longitude: they read 0 there.
    for (w, place) in [
        (World::default(), 0.0),
        (
            World::default().on(Planet::Wgs84, lat, lon).unwrap(),
            1000.0 * lat + 2000.0 * lon,
        ),
    ] {
        let start = State {
            altitude: 3000.0,
            ..State::zero()
        };
        let y = pack_in(&w, &start);
        let with = quaternion_derivative(&aircraft, &w, 0.0, &y, &Controls::zero());
        let without = quaternion_derivative(&sphere(), &w, 0.0, &y, &Controls::zero());
        // At the start north = east = 0; latitude and longitude are the start's.
        // To the rounding of ECEF coordinates of 6e6 m (1e-9 m, 10 N/m).
        assert!(((with[0] - without[0]) * m).abs() < 1e-7);
        assert!(((with[1] - without[1]) * m - place).abs() < 1e-7);
    }
    // Over the flat Earth, 100 m north and 50 m east of the origin: X = 1000 + 1000 N.
    let flat = World::default();
    let moved = State {
        north: 100.0,
        east: 50.0,
        altitude: 3000.0,
        ..State::zero()
    };
    let y = pack_in(&flat, &moved);
    let with = quaternion_derivative(&aircraft, &flat, 0.0, &y, &Controls::zero());
    let without = quaternion_derivative(&sphere(), &flat, 0.0, &y, &Controls::zero());
    assert!(((with[0] - without[0]) * m - 2000.0).abs() < 1e-9);
    // Over the ellipsoid, 0.001 rad of latitude further north at the start's longitude,
    // the body's attitude kept relative to ECEF (its x and y axes the start's north and
    // east): north is the distance along the start's sea-level north axis
    // (-sin(lat0) cos(lon0), -sin(lat0) sin(lon0), cos(lat0)), in the meridian plane
    // -sin(lat0) (rho - rho0) + cos(lat0) (z - z0), with rho = (N + h) cos(lat),
    // z = (N (1 - e^2) + h) sin(lat), N = a / sqrt(1 - e^2 sin^2(lat)); east is 0.
    let round = World::default().on(Planet::Wgs84, lat, lon).unwrap();
    let e2 = Ellipsoid::WGS84.e2();
    let meridian = |phi: f64, h: f64| {
        let n = WGS84_A / (1.0 - e2 * phi.sin().powi(2)).sqrt();
        ((n + h) * phi.cos(), (n * (1.0 - e2) + h) * phi.sin())
    };
    let (rho0, z0) = meridian(lat, 0.0);
    let (rho, z) = meridian(lat + 0.001, 3000.0);
    let north = -lat.sin() * (rho - rho0) + lat.cos() * (z - z0);
    let r = Ellipsoid::WGS84.ecef(&sixdof::world::Geodetic {
        latitude: lat + 0.001,
        longitude: lon,
        height: 3000.0,
    });
    let start = State {
        altitude: 3000.0,
        ..State::zero()
    };
    let mut y = pack_in(&round, &start);
    y[10..13].copy_from_slice(&r);
    let with = quaternion_derivative(&aircraft, &round, 0.0, &y, &Controls::zero());
    let without = quaternion_derivative(&sphere(), &round, 0.0, &y, &Controls::zero());
    let x_force = (with[0] - without[0]) * m;
    let y_force = (with[1] - without[1]) * m;
    assert!(
        (6350.0..6380.0).contains(&north),
        "about (M + h) 0.001 rad: {north}"
    );
    assert!((x_force - 10.0 * north).abs() < 1e-6, "{x_force} {north}");
    assert!((y_force - (1000.0 * (lat + 0.001) + 2000.0 * lon)).abs() < 1e-6);
}
