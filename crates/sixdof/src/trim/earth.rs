//! Trim over a round Earth: straight and level flight unaccelerated relative to the
//! rotating Earth, as NASA's F-16 check cases trim (NASA/TM-2015-218675, cases 11-15).
//!
//! At a point (latitude, longitude, geodetic height) and heading the trim holds fixed,
//! the local north-east-down frame turns at `omega_in = omega_ie + omega_en` (the Earth's
//! rate and the transport rate of the flight over it), and the body holds its attitude in
//! that frame: its inertial rates are `w_bi = C_bn omega_in`. The accelerations solved to
//! zero are those of the simulation over the same Earth ([`crate::simulate::earth`]):
//!
//! ```text
//! v_e' = F/m + C_bn g_n - (w_bi + C_bn omega_ie) x v_e     (g_n: gravitation + centrifugal, NED)
//! I w_bi' = M - w_bi x (I w_bi + h)
//! omega_ie = Omega [cos(lat), 0, -sin(lat)]
//! omega_en = [v_E / (N + h), -v_N / (M + h), -v_E tan(lat) / (N + h)]
//! ```
//!
//! with `M`, `N` the meridian and prime-vertical radii of curvature. The force models see
//! the rates relative to the Earth (and the still air), `w_bi - C_bn omega_ie`. NASA's
//! cases trim the longitudinal axis alone ([`EarthFrame::longitudinal_only`]).

use crate::aircraft::Place;
use crate::eom::{dynamics, Motion};
use crate::frames::{cross, euler_to_dcm, mul, mul_transpose, Vec3};
use crate::scalar::Scalar;
use crate::state::{Controls, State};
use crate::world::earth::ned_from_ecef;
use crate::world::{AirRelative, Geodetic, World};

/// The local frame of a trim over a round Earth: constant over the trim, whose point and
/// heading are fixed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthFrame {
    /// Heading `psi`, rad, relative to true north.
    pub heading: f64,
    /// Geodetic latitude, rad.
    pub latitude: f64,
    /// Longitude, rad, positive east.
    pub longitude: f64,
    /// Gravitation plus the centrifugal acceleration of the Earth's turning, NED, m/s^2.
    pub gravity: Vec3<f64>,
    /// The Earth's rate relative to inertial space, NED, rad/s.
    pub earth_rate: Vec3<f64>,
    /// The meridian and prime-vertical radii of curvature plus the height, `M + h`,
    /// `N + h`, m.
    pub radii: [f64; 2],
    /// Trim the longitudinal axis only, as NASA's check cases do: sideslip, aileron and
    /// rudder held at 0 and the lateral accelerations left as they come (the small side
    /// force and moments of the Earth's turning), with `theta`, elevator and throttle
    /// solving `u' = w' = q' = 0`. Otherwise (the default) all six are solved.
    pub longitudinal_only: bool,
}

impl EarthFrame {
    /// The frame at the start of `world` (its latitude and longitude), at geodetic height
    /// `height` (m) and `heading` (rad); none over the flat Earth.
    pub fn of(world: &World, height: f64, heading: f64) -> Option<Self> {
        let planet = world.planet;
        let ellipsoid = planet.ellipsoid()?;
        let (latitude, longitude) = (world.latitude, world.longitude);
        let r = ellipsoid.ecef(&Geodetic {
            latitude,
            longitude,
            height,
        });
        let omega = planet.rotation_rate();
        let g = planet.gravitation(&r);
        // Omega x (Omega x r) = -Omega^2 [x, y, 0]: its negative is the centrifugal term.
        let w2 = omega * omega;
        let apparent = [g[0] + w2 * r[0], g[1] + w2 * r[1], g[2]];
        let c_ne = ned_from_ecef(latitude, longitude);
        Some(Self {
            heading,
            latitude,
            longitude,
            gravity: mul(&c_ne, &apparent),
            earth_rate: mul(&c_ne, &[0.0, 0.0, omega]),
            radii: [
                ellipsoid.meridian_radius(latitude) + height,
                ellipsoid.prime_vertical_radius(latitude) + height,
            ],
            longitudinal_only: false,
        })
    }

    /// The body's inertial rates that hold its attitude in the local frame,
    /// `C_bn (omega_ie + omega_en)`, for a state whose velocity is relative to the Earth.
    pub fn frame_rates<T: Scalar>(&self, x: &State<T>) -> Vec3<T> {
        let c_bn = euler_to_dcm(x.phi, x.theta, x.psi);
        let v_n = mul_transpose(&c_bn, &[x.u, x.v, x.w]);
        let [m, n] = self.radii;
        let transport = [v_n[1] / n, -v_n[0] / m, -(v_n[1] * self.latitude.tan()) / n];
        let w = std::array::from_fn(|i| transport[i] + self.earth_rate[i]);
        mul(&c_bn, &w)
    }

    /// `[u' v' w' p' q' r']` and the internal states' rates of a state (velocity relative
    /// to the Earth, rates relative to inertial space) at the frame's point.
    pub fn accelerations<T: Scalar>(
        &self,
        aircraft: &crate::Aircraft,
        x: &State<T>,
        controls: &Controls<T>,
    ) -> crate::eom::Dynamics<T> {
        let c_bn = euler_to_dcm(x.phi, x.theta, x.psi);
        let velocity = [x.u, x.v, x.w];
        let omega = [x.p, x.q, x.r];
        let earth_rate = mul(&c_bn, &self.earth_rate.map(T::cst));
        let coriolis = cross(&earth_rate, &velocity);
        let gravity = mul(&c_bn, &self.gravity.map(T::cst));
        let motion = Motion {
            velocity,
            omega,
            air: AirRelative {
                velocity,
                omega: std::array::from_fn(|i| omega[i] - earth_rate[i]),
                velocity_rate_offset: [T::zero(); 3],
            },
            gravity: std::array::from_fn(|i| gravity[i] - coriolis[i]),
            altitude: x.altitude,
            attitude: [x.phi, x.theta, x.psi],
            place: Place {
                north: T::zero(),
                east: T::zero(),
                latitude: T::cst(self.latitude),
                longitude: T::cst(self.longitude),
            },
        };
        dynamics(
            aircraft,
            &aircraft.environment.atmosphere,
            &motion,
            &x.internal,
            controls,
        )
    }
}
