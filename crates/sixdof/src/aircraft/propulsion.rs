//! Propulsion: thrust as throttle times maximum thrust, with lapse in density and speed,
//!
//! ```text
//! T = throttle T_max (rho / rho_0)^n_rho (V / V_ref)^n_V
//! ```
//!
//! acting along a fixed line through a fixed point, so that a thrust line off the CG
//! gives a moment `r x F`. `n_V = -1` is constant power (a propeller at fixed
//! efficiency), `n_V = 0` constant thrust (a jet at low Mach). With `n_V < 0` the thrust
//! grows without bound as `V -> 0`; below [`MIN_LAPSE_AIRSPEED`] (so at rest) the speed
//! lapse is held at its value there, so that the thrust stays finite.

use super::{FlightState, ForceModel, Geometry, Loads};
use crate::frames::{cross, Vec3};
use crate::scalar::Scalar;
use crate::state::Controls;

/// The least airspeed (m/s) of the speed lapse of a negative exponent, 1 m/s, the least
/// reference speed an aircraft file may give: a constant-power thrust `P/V` is unbounded
/// at rest, where a propeller's static thrust is finite but not in the model's data.
pub const MIN_LAPSE_AIRSPEED: f64 = 1.0;

/// The thrust model's data.
#[derive(Debug, Clone, PartialEq)]
pub struct Thrust {
    /// Full-throttle thrust at sea-level density and the reference speed, N.
    pub max_thrust: f64,
    /// Exponent of the density ratio.
    pub density_exponent: f64,
    /// Exponent of the speed ratio.
    pub speed_exponent: f64,
    /// The speed of the speed ratio, m/s.
    pub reference_speed: f64,
    /// Sea-level density of the density ratio, kg/m^3.
    pub sea_level_density: f64,
    /// Point of application from the CG, body axes, m.
    pub position: Vec3<f64>,
    /// Unit vector along the thrust line, body axes.
    pub direction: Vec3<f64>,
}

impl Thrust {
    /// The model in a few lines for people.
    pub fn describe(&self) -> Vec<String> {
        let vector = |v: &Vec3<f64>| format!("[{}, {}, {}]", v[0], v[1], v[2]);
        vec![
            format!(
                "propulsion: max thrust {:.1} N x (rho/rho0)^{} x (V/{:.2} m/s)^{}",
                self.max_thrust, self.density_exponent, self.reference_speed, self.speed_exponent
            ),
            format!(
                "  at {} m from the CG, along {} (body axes)",
                vector(&self.position),
                vector(&self.direction)
            ),
        ]
    }
}

impl ForceModel for Thrust {
    fn loads<T: Scalar>(
        &self,
        _geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        _internal: &[T],
    ) -> Loads<T> {
        let airspeed = if self.speed_exponent < 0.0 && flight.airspeed.re() < MIN_LAPSE_AIRSPEED {
            T::cst(MIN_LAPSE_AIRSPEED)
        } else {
            flight.airspeed
        };
        let thrust = controls.throttle
            * self.max_thrust
            * lapse(
                flight.density / self.sea_level_density,
                self.density_exponent,
            )
            * lapse(airspeed / self.reference_speed, self.speed_exponent);
        let force = self.direction.map(|d| thrust * d);
        let arm = self.position.map(T::cst);
        Loads {
            force,
            moment: cross(&arm, &force),
            ..Loads::zero()
        }
    }

    fn internal_equilibrium<T: Scalar>(
        &self,
        _geometry: &Geometry,
        _flight: &FlightState<T>,
        _controls: &Controls<T>,
        _out: &mut [T],
    ) -> bool {
        true
    }
}

/// `ratio^exponent`, with the common exponents 0, 1 and -1 (constant thrust, thrust
/// proportional to density, constant power) as the multiply or division they are
/// rather than a general power; `0^exponent = 0` for a positive exponent, without the
/// infinite slope of a fractional power at 0.
fn lapse<T: Scalar>(ratio: T, exponent: f64) -> T {
    if exponent == 0.0 {
        T::one()
    } else if exponent > 0.0 && ratio.re() == 0.0 {
        T::zero()
    } else if exponent == 1.0 {
        ratio
    } else if exponent == -1.0 {
        ratio.recip()
    } else {
        ratio.powf(exponent)
    }
}
