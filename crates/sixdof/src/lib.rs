//! # sixdof
//!
//! Six-degree-of-freedom rigid-body flight dynamics of an aircraft, and the classic
//! small-disturbance analysis built on them. The equations are those of
//! `theory.md` (in `docs/theory.md`), in SI units with angles in radians throughout.
//!
//! The vocabulary:
//!
//! - [`Aircraft`]: mass properties, geometry and force models, loaded from a TOML file
//!   ([`aircraft::file`]) or built in ([`aircraft::builtin`]); every file is read
//!   through [`io::read_capped`], with a size cap. It declares its controls
//!   ([`aircraft::ControlSet`]: name, unit, limits, role) and its models their internal
//!   states ([`aircraft::InternalState`]); a force model of one's own implements
//!   [`aircraft::ForceModel`] and flies as an [`aircraft::CustomModel`].
//! - [`State`] and [`Controls`]: the 12 rigid-body states `u v w p q r phi theta psi
//!   north east altitude` (plus any internal states of the force models) and the
//!   controls `elevator aileron rudder throttle` with a role, then the further ones.
//! - [`eom::rhs`]: `x' = f(t, x, u, world)`, written once for any [`Scalar`] so that
//!   dual numbers give exact Jacobians from the same code; [`eom::state_derivative`] is
//!   it in still air.
//! - [`world`]: what the vehicle flies in: gravity, the atmosphere, the wind (steady,
//!   varying with altitude, or a field of the user's own) and the planet; the motion
//!   relative to the air mass, which the force models see, computed in one place.
//! - [`simulate`]: time simulation (RK4 or Dormand-Prince 5(4)) with quaternion attitude
//!   and control inputs (step, doublet, pulse, ramp, sine, table).
//! - [`trim`]: every steady condition (wings level, turn, pull-up, roll) solved at once,
//!   each internal state its own unknown, further controls held at their settings; a
//!   trim that cannot be met names the limit ([`trim::limits`]).
//! - [`lti`]: the linear state-space model [`lti::LinearModel`] and the eigen-solver
//!   ([`lti::eigen()`], [`lti::eigenvalues`]) that the modules below share; it depends on
//!   none of them.
//! - [`linearize`]: the exact Jacobians of the full model, the dimensional-derivative
//!   ledger and the seed's four small-disturbance models, compared.
//! - [`modes`]: eigen-analysis, mode identification, literal approximations and
//!   MIL-F-8785C handling qualities; [`analysis`] puts a trim point's report together.
//! - [`response`]: transfer functions of the linear models, their exact time responses,
//!   the nonlinear simulation beside them ([`response::compare`]) and the linearity check
//!   over increasing input amplitudes ([`response::linearity`]).
//! - [`sweep`]: a grid over the flight envelope, trimmed and analysed in parallel.
//!
//! ```
//! use sixdof::{aircraft::builtin, eom, State, Controls};
//! let navion = builtin::get("navion").unwrap();
//! let x = State { u: 53.6, altitude: 1000.0, ..State::zero() };
//! let xdot = eom::state_derivative(&navion, &x, &Controls::new(0.0, 0.0, 0.0, 0.5));
//! // Wings level at zero attitude, the aircraft moves north at u.
//! assert_eq!(xdot.north, 53.6);
//! assert_eq!(xdot.altitude, 0.0);
//! ```

/// Serialises each type as its `Display` text (with the `serde` feature): notes and
/// warnings are sentences in the JSON, the same words the program prints.
macro_rules! serialize_as_text {
    ($($t:ty),* $(,)?) => {
        $(
            #[cfg(feature = "serde")]
            impl serde::Serialize for $t {
                fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                    s.collect_str(self)
                }
            }
        )*
    };
}

pub mod aircraft;
pub mod analysis;
pub mod atmosphere;
pub mod daveml;
pub mod eom;
pub mod frames;
pub mod graph;
pub mod io;
pub mod jsbsim;
pub mod linearize;
pub mod lti;
pub mod modes;
pub mod montecarlo;
pub mod response;
pub mod scalar;
pub mod simulate;
pub mod state;
pub mod sweep;
pub mod trim;
pub mod units;
pub mod world;

pub use aircraft::Aircraft;
pub use scalar::Scalar;
pub use state::{Controls, State};
