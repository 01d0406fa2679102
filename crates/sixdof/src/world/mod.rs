//! The world beside the vehicle: gravity, the atmosphere, the wind and the planet.
//!
//! The right-hand side of the equations of motion is `x' = f(t, x, u, world)`: the vehicle
//! (mass, force models) is one argument, the world it flies in another, so the same aircraft
//! flies in still air or in a wind field, over the flat Earth or (later) a round one.
//! Force models never see the wind: they see the motion relative to the air mass,
//! computed once in [`World::air_relative`]:
//!
//! ```text
//! v_air     = v - C_bn w_ned           (body axes, m/s)
//! omega_air = omega - C_bn omega_wind  (body axes, rad/s)
//! ```
//!
//! with `C_bn` the rotation from north-east-down to body axes, `w_ned` the velocity of the
//! air mass relative to the Earth and `omega_wind` its rotation. The fields here carry no
//! rotation of their own: the half-curl of a shear is left out, as JSBSim and the NESC
//! check cases leave it out.
//!
//! Discrete gusts ([`gust`]) add to the wind: one along a north-east-down axis adds to
//! `w_ned`, one along a body axis to `C_bn w_ned` (it is fixed to the aircraft, so it
//! does not turn with it: `v_air = v - C_bn w_ned - g_body`).
//!
//! The body-axis rate of change of the air-relative velocity differs from the inertial
//! one by the turning of the wind vector in body axes and the wind's own change along the
//! path: `v_air' = v' + omega x (C_bn w_ned) - C_bn dw_ned/dt`. The equations of motion
//! need it for `alpha'`; a body-axis gust adds `-g_body'` to it.

pub mod earth;
pub mod gust;
pub mod turbulence;
pub mod wind;

use crate::atmosphere::Atmosphere;
use crate::frames::{cross, euler_to_dcm, mul, Mat3, Vec3};
use crate::scalar::Scalar;
use crate::state::State;
use crate::units::STANDARD_GRAVITY;

pub use earth::{Ellipsoid, Geodetic, PlanetError, RatesRelativeTo};
pub use gust::{Gust, GustAxis, GustError};
pub use turbulence::{Intensity, Turbulence, TurbulenceModel};
pub use wind::{Position, Wind, WindField, WindProfile, WindProfileError, WindSample};

/// The planet under the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Planet {
    /// A flat, non-rotating Earth with uniform gravity (theory.md): position in a local
    /// north-east-down frame, the Euler angles relative to it.
    #[default]
    Flat,
    /// A sphere of radius [`earth::ROUND_EARTH_RADIUS`] with inverse-square gravitation
    /// `mu / r^2`, turning at [`earth::OMEGA_EARTH`] about its axis if `rotating`.
    Round {
        /// Whether the sphere turns relative to inertial space.
        rotating: bool,
    },
    /// The WGS-84 ellipsoid turning at [`earth::OMEGA_EARTH`], with J2 gravitation.
    Wgs84,
}

/// Where the vehicle flies: gravity, atmosphere, wind and planet.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct World {
    /// Acceleration of gravity, m/s^2, along north-east-down +z.
    pub gravity: f64,
    /// The atmosphere model.
    pub atmosphere: Atmosphere,
    /// The motion of the air mass relative to the Earth.
    pub wind: Wind,
    /// Discrete gusts added to the wind.
    pub gusts: Vec<Gust>,
    /// Continuous turbulence, whose filter states the simulation integrates; the
    /// right-hand side on its own ([`World::air_relative`]) does not see it.
    pub turbulence: Option<Turbulence>,
    /// The planet.
    pub planet: Planet,
    /// On a round Earth, the geodetic latitude (rad) of the point `north = east = 0`
    /// where a simulation starts; 0 and not read on the flat one.
    pub latitude: f64,
    /// On a round Earth, the longitude (rad, +east) of that point.
    pub longitude: f64,
}

impl Default for World {
    /// Standard gravity, US 1976, still air, flat Earth.
    fn default() -> Self {
        Self::new(STANDARD_GRAVITY, Atmosphere::Us1976)
    }
}

/// The motion of the vehicle relative to the air mass, body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirRelative<T> {
    /// `v_air = v - C_bn w_ned`, m/s.
    pub velocity: Vec3<T>,
    /// `omega_air = omega - C_bn omega_wind`, rad/s.
    pub omega: Vec3<T>,
    /// `v_air' - v'`, body axes: `omega x (C_bn w_ned) - C_bn dw_ned/dt`, m/s^2.
    pub velocity_rate_offset: Vec3<T>,
}

impl World {
    /// A flat Earth in still air with this gravity (m/s^2) and atmosphere.
    pub fn new(gravity: f64, atmosphere: Atmosphere) -> Self {
        Self {
            gravity,
            atmosphere,
            wind: Wind::Calm,
            gusts: Vec::new(),
            turbulence: None,
            planet: Planet::Flat,
            latitude: 0.0,
            longitude: 0.0,
        }
    }

    /// The same world over `planet`, a round one starting at this geodetic latitude and
    /// longitude (rad); a latitude beyond +-90 deg or a position on the flat Earth is
    /// refused.
    pub fn on(self, planet: Planet, latitude: f64, longitude: f64) -> Result<Self, PlanetError> {
        earth::check_position(planet, latitude, longitude)?;
        Ok(Self {
            planet,
            latitude,
            longitude,
            ..self
        })
    }

    /// The same world with another wind.
    pub fn with_wind(self, wind: Wind) -> Self {
        Self { wind, ..self }
    }

    /// The same world with these discrete gusts added to its wind.
    pub fn with_gusts(self, gusts: Vec<Gust>) -> Self {
        Self { gusts, ..self }
    }

    /// The same world with continuous turbulence.
    pub fn with_turbulence(self, turbulence: Turbulence) -> Self {
        Self {
            turbulence: Some(turbulence),
            ..self
        }
    }

    /// The gusts' velocity and its rate at time `t` (s) along the axes of their frame,
    /// body axes or (`body` false) north-east-down, m/s and m/s^2.
    fn gusts_at(&self, t: f64, body: bool) -> ([f64; 3], [f64; 3]) {
        let (mut v, mut rate) = ([0.0; 3], [0.0; 3]);
        for gust in &self.gusts {
            let (gv, grate) = gust.components(t, body);
            for i in 0..3 {
                v[i] += gv[i];
                rate[i] += grate[i];
            }
        }
        (v, rate)
    }

    /// A state given relative to the air mass at time `t` (s) (a trim point, whose `u v w`
    /// is its airspeed) made relative to the Earth: `[u, v, w] + C_bn w_ned`, the rest
    /// unchanged. In a uniform, steady wind the air mass is an inertial frame of the flat
    /// Earth, so a trim in still air is the same trim relative to the air mass; only the
    /// track over the ground differs.
    pub fn earth_relative(&self, t: f64, x: &State<f64>) -> State<f64> {
        let c_bn = euler_to_dcm(x.phi, x.theta, x.psi);
        let position = Position::new(x.north, x.east, x.altitude);
        let (gust_ned, _) = self.gusts_at(t, false);
        let (gust_body, _) = self.gusts_at(t, true);
        let w_ned = self.wind.velocity(t, &position);
        let wind = mul(&c_bn, &std::array::from_fn(|i| w_ned[i] + gust_ned[i]));
        State {
            u: x.u + wind[0] + gust_body[0],
            v: x.v + wind[1] + gust_body[1],
            w: x.w + wind[2] + gust_body[2],
            ..*x
        }
    }

    /// The vehicle's velocity and rates relative to the air mass (module docs), from its
    /// inertial body-axis velocity `velocity` (m/s) and rates `omega` (rad/s), the rotation
    /// `c_bn` from north-east-down to body axes, the time `t` (s), the position and its
    /// rate `[north', east', altitude']` (m/s).
    pub fn air_relative<T: Scalar>(
        &self,
        t: f64,
        position: &Position<T>,
        position_rate: &Vec3<T>,
        c_bn: &Mat3<T>,
        velocity: &Vec3<T>,
        omega: &Vec3<T>,
    ) -> AirRelative<T> {
        if matches!(self.wind, Wind::Calm) && self.gusts.is_empty() {
            return AirRelative {
                velocity: *velocity,
                omega: *omega,
                velocity_rate_offset: [T::zero(); 3],
            };
        }
        let (gust_ned, gust_ned_rate) = self.gusts_at(t, false);
        let (gust_body, gust_body_rate) = self.gusts_at(t, true);
        let w_ned = self.wind.velocity(t, position);
        let w_ned_rate = self.wind.rate_along(t, position, position_rate);
        let wind_body = mul(c_bn, &std::array::from_fn(|i| w_ned[i] + gust_ned[i]));
        let rate_body = mul(
            c_bn,
            &std::array::from_fn(|i| w_ned_rate[i] + gust_ned_rate[i]),
        );
        let turning = cross(omega, &wind_body);
        AirRelative {
            velocity: std::array::from_fn(|i| velocity[i] - wind_body[i] - gust_body[i]),
            omega: *omega,
            velocity_rate_offset: std::array::from_fn(|i| {
                turning[i] - rate_body[i] - gust_body_rate[i]
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::euler_to_dcm;

    #[test]
    fn a_headwind_adds_to_the_airspeed_and_a_tailwind_takes_from_it() {
        // Flying north at 50 m/s, wings level: a 10 m/s wind from the north (blowing south)
        // is a headwind, 60 m/s of air past the nose; from the south, 40 m/s.
        let c_bn = euler_to_dcm(0.0, 0.0, 0.0);
        let at = Position::new(0.0_f64, 0.0, 1000.0);
        for (from, expected) in [(0.0_f64, 60.0), (std::f64::consts::PI, 40.0)] {
            let world = World::default().with_wind(Wind::from_direction(from, 10.0));
            let air = world.air_relative(
                0.0,
                &at,
                &[50.0, 0.0, 0.0],
                &c_bn,
                &[50.0, 0.0, 0.0],
                &[0.0; 3],
            );
            assert!((air.velocity[0] - expected).abs() < 1e-12, "{air:?}");
            assert!(air.velocity[1].abs() < 1e-12 && air.velocity[2].abs() < 1e-12);
        }
    }

    #[test]
    fn a_crosswind_from_the_left_is_sideslip_to_the_left() {
        // Heading north, wind from the west (blowing east): the air comes at the aircraft
        // from its left, v_air = -w along body y, a negative sideslip.
        let c_bn = euler_to_dcm(0.0, 0.0, 0.0);
        let world =
            World::default().with_wind(Wind::from_direction(1.5 * std::f64::consts::PI, 5.0));
        let air = world.air_relative(
            0.0,
            &Position::new(0.0_f64, 0.0, 0.0),
            &[50.0, 0.0, 0.0],
            &c_bn,
            &[50.0, 0.0, 0.0],
            &[0.0; 3],
        );
        assert!((air.velocity[1] + 5.0).abs() < 1e-12, "{air:?}");
    }

    #[test]
    fn the_wind_is_rotated_into_body_axes() {
        // Heading east (psi = 90 deg), nose up 10 deg: an eastward wind W has body
        // components C_bn [0, W, 0] = W [cos(theta), 0, sin(theta)].
        let (theta, w) = (10f64.to_radians(), 7.0);
        let c_bn = euler_to_dcm(0.0, theta, 90f64.to_radians());
        let world = World::default().with_wind(Wind::Steady([0.0, w, 0.0]));
        let air = world.air_relative(
            0.0,
            &Position::new(0.0_f64, 0.0, 0.0),
            &[0.0; 3],
            &c_bn,
            &[0.0; 3],
            &[0.1, 0.2, 0.3],
        );
        let expected = [-w * theta.cos(), 0.0, -w * theta.sin()];
        for (got, expected) in air.velocity.iter().zip(expected) {
            assert!((got - expected).abs() < 1e-12, "{air:?}");
        }
        assert_eq!(air.omega, [0.1, 0.2, 0.3]);
    }

    #[test]
    fn the_air_relative_velocity_rate_is_its_derivative_along_the_motion() {
        // Cross-check of the offset against a finite difference in time: a body turning
        // at omega through a sheared wind, climbing, v_air(t) = v(t) - C_bn(t) w(h(t)),
        // with v held in inertial space (v' = -omega x v in body axes).
        let world = World::default().with_wind(Wind::Profile(
            WindProfile::new(&[(0.0, [2.0, -3.0, 0.0]), (2000.0, [12.0, 5.0, 1.0])]).unwrap(),
        ));
        let omega = [0.05, -0.1, 0.2];
        let v_ned = [40.0, 10.0, -8.0];
        let (phi0, theta0, psi0) = (0.2, 0.1, -0.4);
        let air_at = |t: f64| {
            // C_bn' = -[omega]x C_bn at constant omega: C_bn(t) = exp(-[omega t]x) C_bn(0).
            let c0 = euler_to_dcm(phi0, theta0, psi0);
            let c = crate::frames::matmul(&rotation(&omega, t), &c0);
            let v_body = mul(&c, &v_ned);
            let position = Position::new(0.0, 0.0, 1000.0 - v_ned[2] * t);
            world.air_relative(
                t,
                &position,
                &[v_ned[0], v_ned[1], -v_ned[2]],
                &c,
                &v_body,
                &omega,
            )
        };
        let dt = 1e-4;
        let (before, now, after) = (air_at(-dt), air_at(0.0), air_at(dt));
        let c0 = euler_to_dcm(phi0, theta0, psi0);
        let v_body = mul(&c0, &v_ned);
        let v_dot = cross(&v_body, &omega); // -omega x v
        for (i, v_dot) in v_dot.iter().enumerate() {
            let numeric = (after.velocity[i] - before.velocity[i]) / (2.0 * dt);
            let analytic = v_dot + now.velocity_rate_offset[i];
            assert!(
                (numeric - analytic).abs() < 1e-6,
                "{i}: {numeric} against {analytic}"
            );
        }
    }

    #[test]
    fn a_body_gust_follows_its_formula_and_does_not_turn_with_the_aircraft() {
        // A w gust of 5 m/s over 2 s from t = 1 s on an aircraft pitched 10 deg, rolling:
        // v_air = v - g_body, v_air' - v' = -g_body' (no omega x g term), at every sample.
        let gust = Gust::new(GustAxis::BodyZ, 1.0, 2.0, 5.0).unwrap();
        let world = World::default().with_gusts(vec![gust]);
        let c_bn = euler_to_dcm(0.3, 10f64.to_radians(), 1.0);
        let v = [60.0, 1.0, 4.0];
        for t in [0.5, 1.0, 1.4, 2.0, 2.7, 3.0, 3.5] {
            let air = world.air_relative(
                t,
                &Position::new(0.0_f64, 0.0, 500.0),
                &[60.0, 0.0, 0.0],
                &c_bn,
                &v,
                &[0.2, 0.1, -0.1],
            );
            let elapsed = t - 1.0;
            let pi = std::f64::consts::PI;
            let (g, g_rate) = if (0.0..=2.0).contains(&elapsed) {
                (
                    2.5 * (1.0 - (pi * elapsed).cos()),
                    2.5 * pi * (pi * elapsed).sin(),
                )
            } else {
                (0.0, 0.0)
            };
            assert!((air.velocity[2] - (4.0 - g)).abs() < 1e-12, "{t}: {air:?}");
            assert_eq!((air.velocity[0], air.velocity[1]), (60.0, 1.0));
            assert!((air.velocity_rate_offset[2] + g_rate).abs() < 1e-12, "{t}");
            assert_eq!(air.velocity_rate_offset[..2], [0.0, 0.0]);
        }
    }

    #[test]
    fn a_north_east_down_gust_adds_to_the_wind() {
        // An east gust on an aircraft heading east is a tailwind: at its peak of 4 m/s on a
        // 6 m/s wind from the west, the air past the nose is 50 - 10 m/s.
        let gust = Gust::new(GustAxis::East, 0.0, 1.0, 4.0).unwrap();
        let world = World::default()
            .with_wind(Wind::from_direction(1.5 * std::f64::consts::PI, 6.0))
            .with_gusts(vec![gust]);
        let c_bn = euler_to_dcm(0.0, 0.0, 0.5 * std::f64::consts::PI);
        let air = world.air_relative(
            0.5,
            &Position::new(0.0_f64, 0.0, 0.0),
            &[0.0, 50.0, 0.0],
            &c_bn,
            &[50.0, 0.0, 0.0],
            &[0.0; 3],
        );
        assert!((air.velocity[0] - 40.0).abs() < 1e-12, "{air:?}");
        let start = world.earth_relative(
            0.5,
            &State {
                u: 40.0,
                psi: 0.5 * std::f64::consts::PI,
                ..State::zero()
            },
        );
        assert!((start.u - 50.0).abs() < 1e-12);
    }

    /// `exp(-[omega t]x) = I - sin(a) K + (1 - cos(a)) K^2` (Rodrigues), `a = |omega| t`,
    /// `K` the cross-product matrix of the unit axis.
    fn rotation(omega: &Vec3<f64>, t: f64) -> Mat3<f64> {
        let norm = (omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2]).sqrt();
        let axis = omega.map(|w| w / norm);
        let angle = norm * t;
        let (s, c) = angle.sin_cos();
        let k = [
            [0.0, -axis[2], axis[1]],
            [axis[2], 0.0, -axis[0]],
            [-axis[1], axis[0], 0.0],
        ];
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let identity = if i == j { 1.0 } else { 0.0 };
                let k2 = (0..3).map(|m| k[i][m] * k[m][j]).sum::<f64>();
                identity - s * k[i][j] + (1.0 - c) * k2
            })
        })
    }
}
