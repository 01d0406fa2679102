//! The simulation's kinematics over the flat Earth and over a round one.
//!
//! Flat Earth (theory.md): the integrator's slots 6-9 are the quaternion from NED to
//! body axes, 10-12 `north east altitude` (m), `u v w` and `p q r` relative to the
//! (inertial) Earth, uniform gravity `g` along NED down.
//!
//! Round Earth ([`Planet::Round`], [`Planet::Wgs84`]), the same 13 slots: `u v w` the
//! velocity relative to the Earth in body axes (m/s: air data, wind and force models read
//! it as over the flat Earth), `p q r` the body rates relative to inertial space (rad/s:
//! Euler's equation `I w' = M - w x (I w + h)` unchanged), the quaternion from ECEF to
//! body axes, and the ECEF position `x y z` (m). With `Omega` the Earth's rate, `w_ei`
//! its components in body axes, `g(r)` the gravitation (Stevens & Lewis, *Aircraft
//! Control and Simulation*, 3rd ed., 2016, section 1.7):
//!
//! ```text
//! v_e' = F/m + C_be g(r) - (w_bi + w_ei) x v_e - C_be (Omega x (Omega x r))
//! q'   = (1/2) Omega(w_be) q,   w_be = w_bi - C_be [0, 0, Omega]
//! r'   = C_be^T v_e
//! ```
//!
//! The dynamic equations ([`crate::eom::dynamics`]) add `F/m`, their gravity vector and
//! `-w_bi x v_e`; the gravity vector handed to them here carries the rest,
//! `C_be (g - Omega x (Omega x r)) - w_ei x v_e`. The force models see the rates
//! relative to the air mass, which turns with the Earth: `w_be`. The Euler angles are
//! those of the body relative to the local geodetic NED frame, `C_bn = C_be C_ne^T`, the
//! altitude is the geodetic height, and `north east` are the coordinates of the position
//! along the north and east axes of the NED frame at the start's latitude and longitude
//! at sea level (m).

use crate::aircraft::Place;
use crate::frames::{cross, dcm_to_euler, matmul, mul, mul_transpose, transpose, Mat3, Vec3};
use crate::state::State;
use crate::world::earth::{ned_from_ecef, ned_from_trig, quaternion_of};
use crate::world::{Ellipsoid, Geodetic, Planet, Position, Wind, World};

use super::IntegratorState;
use crate::eom::{gravity_body, navigation};
use crate::frames::{euler_to_dcm, Quaternion};

/// What the equations of motion need of the integrator's state beyond its velocity and
/// rates, on either Earth.
#[derive(Debug, Clone, Copy)]
pub(super) struct Kinematics {
    /// `C_bn`: NED (local geodetic on a round Earth) to body axes.
    pub c_bn: Mat3<f64>,
    /// Altitude (geodetic height), m.
    pub altitude: f64,
    /// The position the wind is taken at (on a round Earth in calm air, north and east 0:
    /// nothing reads them).
    pub position: Position<f64>,
    /// `[north', east', altitude']`, m/s.
    pub position_rate: Vec3<f64>,
    /// The gravity vector the dynamic equations add, body axes, m/s^2 (module docs).
    pub gravity: Vec3<f64>,
    /// Body rates relative to the Earth (and the air mass), rad/s.
    pub omega_earth: Vec3<f64>,
    /// The rates of slots 10-12: `[north', east', altitude']` or `r'`.
    pub navigation_rate: Vec3<f64>,
    /// Geodetic latitude and longitude, rad (0 over the flat Earth, which has none).
    pub latitude_longitude: [f64; 2],
}

/// The quaternion of the integrator's slots 6-9.
pub(super) fn attitude(y: &IntegratorState) -> Quaternion<f64> {
    Quaternion {
        q: [y[6], y[7], y[8], y[9]],
    }
}

/// The [`Kinematics`] of an integrator state in `world`.
pub(super) fn kinematics(world: &World, y: &IntegratorState) -> Kinematics {
    let velocity = [y[0], y[1], y[2]];
    let omega = [y[3], y[4], y[5]];
    let dcm = attitude(y).dcm();
    let Some(ellipsoid) = world.planet.ellipsoid() else {
        let position_rate = navigation(&dcm, &velocity);
        return Kinematics {
            c_bn: dcm,
            altitude: y[12],
            position: Position::new(y[10], y[11], y[12]),
            position_rate,
            gravity: gravity_body(&dcm, world.gravity),
            omega_earth: omega,
            navigation_rate: position_rate,
            latitude_longitude: [world.latitude, world.longitude],
        };
    };
    let c_be = dcm;
    let r = [y[10], y[11], y[12]];
    let (point, trig) = ellipsoid.geodetic_and_trig(&r);
    let c_ne = ned_from_trig(trig);
    let c_bn = matmul(&c_be, &transpose(&c_ne));
    let big_omega = world.planet.rotation_rate();
    let earth_rate = [
        c_be[0][2] * big_omega,
        c_be[1][2] * big_omega,
        c_be[2][2] * big_omega,
    ];
    let g = world.planet.gravitation(&r);
    // Omega x (Omega x r) = -Omega^2 [x, y, 0].
    let w2 = big_omega * big_omega;
    let apparent = [g[0] + w2 * r[0], g[1] + w2 * r[1], g[2]];
    let apparent_body = mul(&c_be, &apparent);
    let coriolis = cross(&earth_rate, &velocity);
    let v_ned = mul_transpose(&c_bn, &velocity);
    Kinematics {
        c_bn,
        altitude: point.height,
        position: if matches!(world.wind, Wind::Calm) && world.gusts.is_empty() {
            Position::new(0.0, 0.0, point.height)
        } else {
            tangent_position(world, &ellipsoid, &r, point.height)
        },
        position_rate: [v_ned[0], v_ned[1], -v_ned[2]],
        gravity: std::array::from_fn(|i| apparent_body[i] - coriolis[i]),
        omega_earth: std::array::from_fn(|i| omega[i] - earth_rate[i]),
        navigation_rate: mul_transpose(&c_be, &velocity),
        latitude_longitude: [point.latitude, point.longitude],
    }
}

/// Where the vehicle of integrator state `y` (of kinematics `k`) is, as the force models
/// read it ([`Place`]).
pub(super) fn place(world: &World, y: &IntegratorState, k: &Kinematics) -> Place<f64> {
    let [latitude, longitude] = k.latitude_longitude;
    let (north, east) = match world.planet.ellipsoid() {
        None => (y[10], y[11]),
        Some(e) => {
            let p = tangent_position(world, &e, &[y[10], y[11], y[12]], k.altitude);
            (p.north, p.east)
        }
    };
    Place {
        north,
        east,
        latitude,
        longitude,
    }
}

/// The wind's position of an ECEF point at geodetic height `height`: north and east in
/// the sea-level NED frame of the start (module docs), the height.
fn tangent_position(
    world: &World,
    ellipsoid: &Ellipsoid,
    r: &Vec3<f64>,
    height: f64,
) -> Position<f64> {
    let origin = ellipsoid.ecef(&Geodetic {
        latitude: world.latitude,
        longitude: world.longitude,
        height: 0.0,
    });
    let c = ned_from_ecef(world.latitude, world.longitude);
    let d = [r[0] - origin[0], r[1] - origin[1], r[2] - origin[2]];
    let ned = mul(&c, &d);
    Position::new(ned[0], ned[1], height)
}

/// The integrator's state of a [`State`] in `world`. On a round Earth the state's Euler
/// angles are relative to the local NED frame, `u v w` relative to the Earth, `p q r`
/// relative to inertial space, its altitude the geodetic height at the world's latitude
/// and longitude; its `north` and `east` must be 0 (the caller checks).
pub fn pack_in(world: &World, x: &State<f64>) -> IntegratorState {
    let mut y = super::pack(x);
    let Some(ellipsoid) = world.planet.ellipsoid() else {
        return y;
    };
    let point = Geodetic {
        latitude: world.latitude,
        longitude: world.longitude,
        height: x.altitude,
    };
    let c_bn = euler_to_dcm(x.phi, x.theta, x.psi);
    let c_be = matmul(&c_bn, &ned_from_ecef(point.latitude, point.longitude));
    y[6..10].copy_from_slice(&quaternion_of(&c_be));
    y[10..13].copy_from_slice(&ellipsoid.ecef(&point));
    y
}

/// The [`State`] of an integrator state in `world` (the inverse of [`pack_in`], with
/// `north east` as the module docs say on a round Earth).
pub fn unpack_in(world: &World, y: &IntegratorState) -> State<f64> {
    if world.planet == Planet::Flat {
        return super::unpack(y);
    }
    let k = kinematics(world, y);
    let (phi, theta, psi) = dcm_to_euler(&k.c_bn);
    let position = match world.planet.ellipsoid() {
        Some(e) => tangent_position(world, &e, &[y[10], y[11], y[12]], k.altitude),
        None => k.position,
    };
    // The velocity, rates and internal states are in the same slots on either Earth.
    State {
        phi,
        theta,
        psi,
        north: position.north,
        east: position.east,
        altitude: k.altitude,
        ..super::unpack(y)
    }
}

/// Where a vehicle is over a round Earth and how it moves relative to it, at one sample.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthSample {
    /// Geodetic latitude, longitude (rad) and height (m).
    pub geodetic: Geodetic,
    /// Position in ECEF, m.
    pub position: Vec3<f64>,
    /// Velocity relative to the Earth in local NED axes, m/s.
    pub velocity_ned: Vec3<f64>,
    /// Body rates relative to the Earth, `w_be = w_bi - C_be [0, 0, Omega]`, body axes,
    /// rad/s (the state's `p q r` are relative to inertial space).
    pub omega_earth: Vec3<f64>,
    /// Magnitude of the gravitation (no centrifugal term), m/s^2.
    pub gravitation: f64,
}

/// The [`EarthSample`] of an integrator state on a round Earth; none on the flat one.
pub(super) fn earth_sample(world: &World, y: &IntegratorState) -> Option<EarthSample> {
    let ellipsoid = world.planet.ellipsoid()?;
    let r = [y[10], y[11], y[12]];
    let k = kinematics(world, y);
    let g = world.planet.gravitation(&r);
    Some(EarthSample {
        geodetic: ellipsoid.geodetic(&r),
        position: r,
        velocity_ned: mul_transpose(&k.c_bn, &[y[0], y[1], y[2]]),
        omega_earth: k.omega_earth,
        gravitation: (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt(),
    })
}
