//! Wind fields: the velocity of the air mass relative to the Earth, north-east-down, m/s.
//!
//! A wind's components point where the air goes: a wind *from* the west blows east and has
//! a positive east component. Fields are evaluated in any [`Scalar`], so trim and
//! linearization differentiate through a wind that varies with position (a shear enters
//! the Jacobian as `d w_ned / d altitude`).

use std::fmt;
use std::sync::Arc;

use crate::frames::Vec3;
use crate::scalar::Scalar;

/// A place in the local north-east-down frame of the flat Earth: north and east of the
/// origin (m) and the altitude above it (m, `-z_D`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position<T> {
    /// North of the origin, m.
    pub north: T,
    /// East of the origin, m.
    pub east: T,
    /// Altitude, m.
    pub altitude: T,
}

impl<T> Position<T> {
    /// The position `[north, east, altitude]`, m.
    pub fn new(north: T, east: T, altitude: T) -> Self {
        Self {
            north,
            east,
            altitude,
        }
    }
}

/// A wind field of the user's own, varying with position and time.
///
/// Object-safe, so a field can be held as `Arc<dyn WindField>` and written without knowing
/// about dual numbers: it gives the wind and its gradient at a point in `f64`, and
/// [`Wind::velocity`] carries the gradient into any [`Scalar`] exactly to first order
/// (`w(x) = w(x0) + G (x - x0)`, which is all a first-order dual number holds).
pub trait WindField: fmt::Debug + Send + Sync {
    /// The wind at time `t` (s) and position `[north, east, altitude]` (m).
    fn sample(&self, t: f64, position: [f64; 3]) -> WindSample;
}

/// A wind field's value at one place and time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindSample {
    /// The wind velocity north-east-down, m/s.
    pub velocity: Vec3<f64>,
    /// `gradient[i][j] = d velocity_i / d position_j`, the position in the order
    /// `[north, east, altitude]`, 1/s.
    pub gradient: [Vec3<f64>; 3],
    /// `d velocity / dt` at a fixed place, m/s^2.
    pub time_rate: Vec3<f64>,
}

/// The motion of the air mass.
#[derive(Debug, Clone, Default)]
#[non_exhaustive]
pub enum Wind {
    /// Still air.
    #[default]
    Calm,
    /// The same velocity everywhere and always, north-east-down, m/s.
    Steady(Vec3<f64>),
    /// A velocity varying with altitude (a wind shear).
    Profile(WindProfile),
    /// A field of position and time written by the user.
    Field(Arc<dyn WindField>),
}

impl Wind {
    /// A steady horizontal wind of `speed` (m/s) blowing from the true direction `from`
    /// (rad, clockwise from north: `3 pi / 2` is a wind from the west):
    /// `w_ned = -speed [cos(from), sin(from), 0]`.
    pub fn from_direction(from: f64, speed: f64) -> Self {
        let (s, c) = from.sin_cos();
        Wind::Steady([-speed * c, -speed * s, 0.0])
    }

    /// The wind velocity north-east-down (m/s) at time `t` (s) and `position`.
    pub fn velocity<T: Scalar>(&self, t: f64, position: &Position<T>) -> Vec3<T> {
        match self {
            Wind::Calm => [T::zero(); 3],
            Wind::Steady(w) => w.map(T::cst),
            Wind::Profile(profile) => profile.velocity(position.altitude),
            Wind::Field(field) => {
                let x = [position.north, position.east, position.altitude];
                let sample = field.sample(t, x.map(|xi| xi.value()));
                // The derivative parts of the position, carried through the gradient.
                let dx = x.map(|xi| xi - T::cst(xi.value()));
                std::array::from_fn(|i| {
                    (0..3).fold(T::cst(sample.velocity[i]), |sum, j| {
                        sum + dx[j] * sample.gradient[i][j]
                    })
                })
            }
        }
    }

    /// The rate of change of the wind met along a path, north-east-down, m/s^2:
    /// `dw/dt = dw/dt|place + G position'`, with `position_rate` the
    /// `[north', east', altitude']` of the path (m/s). The gradient is taken at the point's
    /// value: its own change with position (a field's curvature) is not differentiated.
    pub fn rate_along<T: Scalar>(
        &self,
        t: f64,
        position: &Position<T>,
        position_rate: &Vec3<T>,
    ) -> Vec3<T> {
        match self {
            Wind::Calm | Wind::Steady(_) => [T::zero(); 3],
            Wind::Profile(profile) => {
                let slope = profile.slope(position.altitude.value());
                slope.map(|s| position_rate[2] * s)
            }
            Wind::Field(field) => {
                let x = [position.north, position.east, position.altitude];
                let sample = field.sample(t, x.map(|xi| xi.value()));
                std::array::from_fn(|i| {
                    (0..3).fold(T::cst(sample.time_rate[i]), |sum, j| {
                        sum + position_rate[j] * sample.gradient[i][j]
                    })
                })
            }
        }
    }
}

/// A wind varying with altitude: linear between given altitudes, held constant above the
/// highest and below the lowest.
#[derive(Debug, Clone, PartialEq)]
pub struct WindProfile {
    /// Altitudes, m, strictly increasing.
    altitudes: Vec<f64>,
    /// The wind at each altitude, north-east-down, m/s.
    velocities: Vec<Vec3<f64>>,
}

/// Why a wind profile cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WindProfileError {
    /// No points at all.
    #[error("a wind profile needs at least one altitude")]
    Empty,
    /// A number that is not finite.
    #[error("point {index}: {what} is not a finite number")]
    NotFinite {
        /// Index of the point.
        index: usize,
        /// Which number.
        what: &'static str,
    },
    /// Altitudes out of order.
    #[error("point {index}: altitude {altitude} m is not above the one before, {previous} m")]
    NotIncreasing {
        /// Index of the point.
        index: usize,
        /// Its altitude, m.
        altitude: f64,
        /// The altitude before it, m.
        previous: f64,
    },
}

impl WindProfile {
    /// A profile through `(altitude m, [north, east, down] m/s)` points, altitudes strictly
    /// increasing.
    pub fn new(points: &[(f64, Vec3<f64>)]) -> Result<Self, WindProfileError> {
        if points.is_empty() {
            return Err(WindProfileError::Empty);
        }
        for (index, (altitude, w)) in points.iter().enumerate() {
            if !altitude.is_finite() {
                return Err(WindProfileError::NotFinite {
                    index,
                    what: "the altitude",
                });
            }
            if !w.iter().all(|c| c.is_finite()) {
                return Err(WindProfileError::NotFinite {
                    index,
                    what: "the wind velocity",
                });
            }
            if index > 0 && *altitude <= points[index - 1].0 {
                return Err(WindProfileError::NotIncreasing {
                    index,
                    altitude: *altitude,
                    previous: points[index - 1].0,
                });
            }
        }
        Ok(Self {
            altitudes: points.iter().map(|p| p.0).collect(),
            velocities: points.iter().map(|p| p.1).collect(),
        })
    }

    /// The wind at `altitude` (m), north-east-down, m/s. At a given altitude the derivative
    /// is the slope of the segment above it; beyond the ends it is zero.
    pub fn velocity<T: Scalar>(&self, altitude: T) -> Vec3<T> {
        let h = altitude.value();
        let last = self.altitudes.len() - 1;
        if h < self.altitudes[0] {
            return self.velocities[0].map(T::cst);
        }
        if h >= self.altitudes[last] {
            return self.velocities[last].map(T::cst);
        }
        // The segment [k, k+1] holding h: the first altitude above h, minus one.
        let k = self.segment(h);
        let (h0, h1) = (self.altitudes[k], self.altitudes[k + 1]);
        let fraction = (altitude - h0) / (h1 - h0);
        let (w0, w1) = (self.velocities[k], self.velocities[k + 1]);
        std::array::from_fn(|i| fraction * (w1[i] - w0[i]) + w0[i])
    }

    /// `dw/d altitude` at `altitude` (m), 1/s: the slope of the segment above a given
    /// altitude, zero beyond the ends.
    pub fn slope(&self, altitude: f64) -> Vec3<f64> {
        let last = self.altitudes.len() - 1;
        if !(altitude >= self.altitudes[0] && altitude < self.altitudes[last]) {
            return [0.0; 3];
        }
        let k = self.segment(altitude);
        let dh = self.altitudes[k + 1] - self.altitudes[k];
        std::array::from_fn(|i| (self.velocities[k + 1][i] - self.velocities[k][i]) / dh)
    }

    /// The segment `[k, k + 1]` holding an altitude inside the profile.
    fn segment(&self, altitude: f64) -> usize {
        self.altitudes.partition_point(|&a| a <= altitude) - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::FOOT;
    use num_dual::Dual64;

    #[test]
    fn a_wind_from_the_west_blows_east() {
        // NESC check case 7: 20 ft/s from due west, an eastward air velocity.
        let Wind::Steady(w) = Wind::from_direction(270f64.to_radians(), 20.0 * FOOT) else {
            unreachable!("from_direction gives a steady wind")
        };
        assert!(w[0].abs() < 1e-14 && (w[1] - 20.0 * FOOT).abs() < 1e-14 && w[2] == 0.0);
        let Wind::Steady(w) = Wind::from_direction(45f64.to_radians(), 2f64.sqrt()) else {
            unreachable!("from_direction gives a steady wind")
        };
        // From the north-east, towards the south-west.
        assert!((w[0] + 1.0).abs() < 1e-14 && (w[1] + 1.0).abs() < 1e-14);
    }

    /// NESC check case 8: `W_E(h) = -20 ft/s + 0.003 1/s h`, defined by the points
    /// (0 ft, -20 ft/s) and (30 000 ft, +70 ft/s).
    fn nesc_shear() -> WindProfile {
        WindProfile::new(&[
            (0.0, [0.0, -20.0 * FOOT, 0.0]),
            (30_000.0 * FOOT, [0.0, 70.0 * FOOT, 0.0]),
        ])
        .unwrap()
    }

    #[test]
    fn a_linear_shear_is_the_line_between_its_points() {
        let profile = nesc_shear();
        for h_ft in [0.0, 6_666.0 + 2.0 / 3.0, 16_291.0, 29_999.0] {
            let w = profile.velocity(h_ft * FOOT);
            let expected = (-20.0 + 0.003 * h_ft) * FOOT;
            assert!((w[1] - expected).abs() < 1e-12, "{h_ft} ft: {w:?}");
            assert_eq!((w[0], w[2]), (0.0, 0.0));
        }
        // The derivative with respect to altitude is the gradient, 0.003 1/s.
        let w = profile.velocity(Dual64::new(16_291.0 * FOOT, 1.0));
        assert!((w[1].eps - 0.003).abs() < 1e-15);
        // Beyond the ends the wind is held, with zero gradient.
        let above = profile.velocity(Dual64::new(40_000.0 * FOOT, 1.0));
        assert!((above[1].re - 70.0 * FOOT).abs() < 1e-12 && above[1].eps == 0.0);
        let below = profile.velocity(-100.0);
        assert!((below[1] + 20.0 * FOOT).abs() < 1e-12);
    }

    #[test]
    fn a_profile_with_three_points_bends_at_the_middle_one() {
        let profile = WindProfile::new(&[
            (0.0, [0.0; 3]),
            (100.0, [10.0, 0.0, 0.0]),
            (300.0, [10.0, 0.0, -2.0]),
        ])
        .unwrap();
        assert_eq!(profile.velocity(50.0), [5.0, 0.0, 0.0]);
        assert_eq!(profile.velocity(200.0), [10.0, 0.0, -1.0]);
        // At the middle point the derivative is the upper segment's.
        let w = profile.velocity(Dual64::new(100.0, 1.0));
        assert_eq!((w[0].eps, w[2].eps), (0.0, -0.01));
    }

    #[test]
    fn bad_profiles_are_refused_with_the_point() {
        assert_eq!(WindProfile::new(&[]), Err(WindProfileError::Empty));
        let e = WindProfile::new(&[(0.0, [0.0; 3]), (0.0, [1.0, 0.0, 0.0])]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("point 1: altitude 0 m is not above"),
            "{e}"
        );
        let e = WindProfile::new(&[(0.0, [f64::NAN, 0.0, 0.0])]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "point 0: the wind velocity is not a finite number"
        );
    }

    /// A downburst-like field: the air sinks faster near the ground and spreads out,
    /// `w = [k n, k e, -s - k' h]` (a made-up field with a hand gradient).
    #[derive(Debug)]
    struct Spreading;
    impl WindField for Spreading {
        fn sample(&self, t: f64, x: [f64; 3]) -> WindSample {
            let (k, sink) = (0.01, 2.0 + 0.1 * t);
            WindSample {
                velocity: [k * x[0], k * x[1], sink - 0.001 * x[2]],
                gradient: [[k, 0.0, 0.0], [0.0, k, 0.0], [0.0, 0.0, -0.001]],
                time_rate: [0.0, 0.0, 0.1],
            }
        }
    }

    #[test]
    fn a_users_field_is_differentiated_through_its_gradient() {
        let wind = Wind::Field(Arc::new(Spreading));
        let at = Position::new(
            Dual64::new(100.0, 1.0),
            Dual64::from(-50.0),
            Dual64::new(300.0, 2.0),
        );
        let w = wind.velocity(10.0, &at);
        assert_eq!(w[0].re, 1.0);
        assert_eq!(w[0].eps, 0.01);
        assert_eq!(w[1].re, -0.5);
        assert_eq!(w[1].eps, 0.0);
        assert!((w[2].re - (3.0 - 0.3)).abs() < 1e-12);
        assert!((w[2].eps + 0.002).abs() < 1e-15);
        // Along a path moving east at 10 m/s and climbing at 2 m/s:
        // dw/dt = [0, 0.01 * 10, 0.1 - 0.001 * 2].
        let rate = wind.rate_along(
            10.0,
            &Position::new(100.0_f64, -50.0, 300.0),
            &[0.0, 10.0, 2.0],
        );
        assert_eq!(rate[0], 0.0);
        assert!((rate[1] - 0.1).abs() < 1e-15 && (rate[2] - 0.098).abs() < 1e-15);
    }

    #[test]
    fn a_shear_met_while_climbing_changes_at_slope_times_climb_rate() {
        let wind = Wind::Profile(nesc_shear());
        let at = Position::new(0.0_f64, 0.0, 5000.0);
        let rate = wind.rate_along(0.0, &at, &[50.0, 0.0, 10.0]);
        // 0.003 1/s times 10 m/s, eastward.
        assert!((rate[1] - 0.03).abs() < 1e-15 && rate[0] == 0.0 && rate[2] == 0.0);
        assert_eq!(
            Wind::from_direction(0.0, 10.0).rate_along(0.0, &at, &[50.0, 0.0, 10.0]),
            [0.0; 3]
        );
    }
}
