//! An aircraft: mass properties, geometry, and the force models (aerodynamics and
//! propulsion) that give the body-axis forces and moments `X Y Z L M N` as functions of
//! the motion variables and the controls.

pub mod adjustment;
pub mod builtin;
pub mod controls;
pub mod custom;
pub mod daveml;
pub mod derivatives;
pub mod f16;
pub mod file;
pub mod graph;
pub mod propulsion;
pub mod tables;

use crate::atmosphere::Atmosphere;
use crate::frames::Vec3;
use crate::scalar::Scalar;
use std::borrow::Cow;

use crate::state::{Controls, MAX_INTERNAL_STATES};
use crate::units::STANDARD_GRAVITY;

pub use adjustment::{LoadAdjustment, COEFFICIENTS};
pub use controls::{ControlDef, ControlError, ControlRole, ControlSet, ControlUnit};
pub use custom::{CustomModel, DynForceModel};
pub use derivatives::DerivativeAerodynamics;
pub use f16::{F16Aerodynamics, F16Engine};
pub use propulsion::Thrust;

/// Mass and inertia about the CG, in the axes the aerodynamic data are given in.
#[derive(Debug, Clone, PartialEq)]
pub struct MassProperties {
    /// Mass, kg.
    pub mass: f64,
    /// Moment of inertia about x, kg m^2.
    pub ixx: f64,
    /// Moment of inertia about y, kg m^2.
    pub iyy: f64,
    /// Moment of inertia about z, kg m^2.
    pub izz: f64,
    /// Product of inertia `integral of x z dm`, kg m^2 (`Ixy = Iyz = 0` by symmetry).
    pub ixz: f64,
    /// Angular momentum of spinning rotors (engine, propeller), body axes, kg m^2/s.
    /// Adds the gyroscopic moment `-omega x h` to the moment equations.
    pub rotor_momentum: Vec3<f64>,
}

/// Masses a file may give, kg: from a 1 g micro air vehicle to 1e7 kg, fifteen times
/// the heaviest aircraft flown (An-225, 6.4e5 kg).
pub const MASS_RANGE: [f64; 2] = [1e-3, 1e7];

/// Moments of inertia a file may give, kg m^2: from 1e-9 (a gram a millimetre from its
/// axis) to 1e12, ten thousand times a heavy transport's (about 1e8); within these
/// products such as `Ixx Izz` and the primed derivatives stay far from overflow.
pub const INERTIA_RANGE: [f64; 2] = [1e-9, 1e12];

/// The inertia tensor is refused as not positive definite when `Ixx Izz - Ixz^2` is
/// within this fraction of `Ixx Izz`: the primed derivatives divide by
/// `1 - Ixz^2/(Ixx Izz)`, which rounding leaves meaningless there.
pub const POSITIVE_DEFINITE_MARGIN: f64 = 1e-9;

impl MassProperties {
    /// Why these mass properties cannot belong to a rigid body, if they cannot:
    /// `(field, reason)`. The mass must lie in [`MASS_RANGE`]; the inertias as in
    /// [`MassProperties::check_inertia`].
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        within("mass", self.mass, MASS_RANGE, "a mass", "kg")?;
        Self::check_inertia(self.ixx, Some(self.iyy), self.izz, self.ixz)
    }

    /// Why these moments and product of inertia (kg m^2) cannot belong to a rigid body,
    /// if they cannot: `(field, reason)`. Each moment in [`INERTIA_RANGE`]; the tensor
    /// positive definite with [`POSITIVE_DEFINITE_MARGIN`] (`Ixz^2 < Ixx Izz`); the
    /// triangle inequality on the diagonal where `iyy` is known.
    pub fn check_inertia(
        ixx: f64,
        iyy: Option<f64>,
        izz: f64,
        ixz: f64,
    ) -> Result<(), (&'static str, String)> {
        let moments = [("ixx", Some(ixx)), ("iyy", iyy), ("izz", Some(izz))];
        for (name, value) in moments {
            if let Some(value) = value {
                within(name, value, INERTIA_RANGE, "a moment of inertia", "kg m^2")?;
            }
        }
        let hi = INERTIA_RANGE[1];
        if !(ixz.is_finite() && ixz.abs() <= hi) {
            return Err((
                "ixz",
                format!(
                    "the product of inertia must lie within +-{hi:e} kg m^2, got {} kg m^2",
                    file::number(ixz)
                ),
            ));
        }
        let determinant = ixx * izz - ixz * ixz;
        if determinant <= POSITIVE_DEFINITE_MARGIN * ixx * izz {
            return Err((
                "ixz",
                format!(
                    "the inertia tensor is not positive definite: Ixz^2 = {:.6e} must be less \
                     than Ixx Izz = {:.6e} by more than rounding",
                    ixz * ixz,
                    ixx * izz
                ),
            ));
        }
        // Ixx + Iyy = integral of (x^2 + y^2 + 2 z^2) dm >= Izz, and so on: the triangle
        // inequality holds for the diagonal of any real body's inertia tensor.
        let Some(iyy) = iyy else {
            return Ok(());
        };
        let slack = 1e-9 * (ixx + iyy + izz);
        for (name, a, b, c) in [
            ("izz", ixx, iyy, izz),
            ("iyy", ixx, izz, iyy),
            ("ixx", iyy, izz, ixx),
        ] {
            if a + b + slack < c {
                return Err((
                    name,
                    format!(
                        "no rigid body has these moments of inertia: {name} = {c} kg m^2 exceeds \
                         the sum of the other two, {} kg m^2",
                        a + b
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// `value` (of `field`, `what`, in `unit`) refused unless finite, positive and in `range`.
fn within(
    field: &'static str,
    value: f64,
    [lo, hi]: [f64; 2],
    what: &str,
    unit: &str,
) -> Result<(), (&'static str, String)> {
    let shown = file::number(value);
    let reason = if !value.is_finite() {
        format!("{value} is not a finite number")
    } else if value <= 0.0 {
        format!("{what} must be positive, got {shown} {unit}")
    } else if !(lo..=hi).contains(&value) {
        format!("{what} must lie within {lo:e} to {hi:e} {unit}, got {shown} {unit}")
    } else {
        return Ok(());
    };
    Err((field, reason))
}

/// Reference geometry for the aerodynamic coefficients.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Geometry {
    /// Wing reference area S, m^2.
    pub wing_area: f64,
    /// Wing span b, m.
    pub span: f64,
    /// Mean aerodynamic chord c, m.
    pub chord: f64,
}

/// Where the aircraft flies: gravity and atmosphere.
#[derive(Debug, Clone, PartialEq)]
pub struct Environment {
    /// Acceleration of gravity, m/s^2, along NED +z.
    pub gravity: f64,
    /// The atmosphere model.
    pub atmosphere: Atmosphere,
}

impl Default for Environment {
    fn default() -> Self {
        Self {
            gravity: STANDARD_GRAVITY,
            atmosphere: Atmosphere::Us1976,
        }
    }
}

/// The flight condition an aircraft's data belong to (its default trim point).
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceCondition {
    /// Altitude, m.
    pub altitude: f64,
    /// True airspeed, m/s.
    pub speed: f64,
    /// Published trim angle of attack there, rad, where the source gives it.
    pub alpha: Option<f64>,
    /// Published trim lift coefficient there, where the source gives it.
    pub lift_coefficient: Option<f64>,
}

/// Below this airspeed (m/s), 1 micrometre per second, the nondimensional rates
/// `p b / 2V` ... are taken as 0 ([`FlightState::half_over_airspeed`]).
pub const RATE_TERMS_MIN_AIRSPEED: f64 = 1e-6;

/// Everything a force model may depend on at one instant, SI units.
#[derive(Debug, Clone, Copy)]
pub struct FlightState<T> {
    /// True airspeed V, m/s.
    pub airspeed: T,
    /// Angle of attack, rad.
    pub alpha: T,
    /// Sideslip, rad.
    pub beta: T,
    /// Body rates `[p, q, r]`, rad/s.
    pub omega: Vec3<T>,
    /// Altitude, m.
    pub altitude: T,
    /// Air density, kg/m^3.
    pub density: T,
    /// Speed of sound, m/s.
    pub speed_of_sound: T,
    /// Dynamic pressure `rho V^2 / 2`, Pa.
    pub dynamic_pressure: T,
    /// Euler angles `[phi, theta, psi]` of the body axes relative to the local
    /// north-east-down frame, rad (control laws feed them back). The quaternion
    /// simulation fills them only for an aircraft that reads them
    /// ([`Aircraft::reads_attitude`]); elsewhere they may be zero.
    pub attitude: Vec3<T>,
    /// Where the vehicle is (control laws that navigate read it). The simulation and the
    /// trims fill it only for an aircraft that reads it ([`Aircraft::reads_place`]);
    /// elsewhere it is zero.
    pub place: Place<T>,
}

/// Where a vehicle is, as a control law that navigates reads it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Place<T> {
    /// Position north of the origin, m: over the flat Earth the state's `north`; over a
    /// round Earth the position along the north axis of the NED frame at sea level below
    /// the start ([`crate::simulate::earth`]).
    pub north: T,
    /// Position east of the origin, m, as `north`.
    pub east: T,
    /// Geodetic latitude, rad; 0 over the flat Earth, which has none.
    pub latitude: T,
    /// Longitude, rad, positive east; 0 over the flat Earth.
    pub longitude: T,
}

impl<T: Scalar> Place<T> {
    /// All zero: the origin of a flat Earth at latitude and longitude 0.
    pub fn zero() -> Self {
        Self {
            north: T::zero(),
            east: T::zero(),
            latitude: T::zero(),
            longitude: T::zero(),
        }
    }
}

impl<T: Scalar> FlightState<T> {
    /// Mach number.
    pub fn mach(&self) -> T {
        self.airspeed / self.speed_of_sound
    }

    /// `1 / 2V`, s/m: the factor of the nondimensional rates `p b / 2V`, `q c / 2V`,
    /// `r b / 2V` and `alpha' c / 2V`. Taken as 0 below [`RATE_TERMS_MIN_AIRSPEED`] (so at
    /// rest), where the rates have no airflow to act through and `1 / V` would overflow
    /// into `inf * 0 = NaN`; the forces they feed scale with the dynamic pressure, below
    /// 1e-12 Pa there.
    pub fn half_over_airspeed(&self) -> T {
        if self.airspeed.re() < RATE_TERMS_MIN_AIRSPEED {
            T::zero()
        } else {
            self.airspeed.recip() * 0.5
        }
    }
}

/// Body-axis forces (N) and moments about the CG (N m), affine in the rate of change
/// of the angle of attack: `F = force + force_per_alpha_dot * alpha'`. Keeping the
/// `alpha'` part apart lets the equations of motion solve for it exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads<T> {
    /// `[X, Y, Z]` without the `alpha'` part, N.
    pub force: Vec3<T>,
    /// `[L, M, N]` without the `alpha'` part, N m.
    pub moment: Vec3<T>,
    /// `d[X, Y, Z]/d alpha'`, N s/rad.
    pub force_per_alpha_dot: Vec3<T>,
    /// `d[L, M, N]/d alpha'`, N m s/rad.
    pub moment_per_alpha_dot: Vec3<T>,
}

impl<T: Scalar> Loads<T> {
    /// No force, no moment.
    pub fn zero() -> Self {
        let z = [T::zero(); 3];
        Self {
            force: z,
            moment: z,
            force_per_alpha_dot: z,
            moment_per_alpha_dot: z,
        }
    }

    /// The sum of two sets of loads.
    pub fn add(&self, other: &Self) -> Self {
        let sum = |a: &Vec3<T>, b: &Vec3<T>| [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
        Self {
            force: sum(&self.force, &other.force),
            moment: sum(&self.moment, &other.moment),
            force_per_alpha_dot: sum(&self.force_per_alpha_dot, &other.force_per_alpha_dot),
            moment_per_alpha_dot: sum(&self.moment_per_alpha_dot, &other.moment_per_alpha_dot),
        }
    }
}

/// An internal state a force model declares.
#[derive(Debug, Clone, PartialEq)]
pub struct InternalState {
    /// Name (`power`, `elevator_actuator`).
    pub name: Cow<'static, str>,
    /// Its SI unit, or the unit the model keeps it in (`percent`).
    pub unit: Cow<'static, str>,
    /// Value a simulation starts from where no trim gives one.
    pub initial: f64,
}

impl InternalState {
    /// A state with a fixed name and unit.
    pub const fn new(name: &'static str, unit: &'static str, initial: f64) -> Self {
        Self {
            name: Cow::Borrowed(name),
            unit: Cow::Borrowed(unit),
            initial,
        }
    }
}

/// A model of forces and moments on the airframe: aerodynamics or propulsion.
///
/// Written once for any [`Scalar`], so the same code gives simulation values and exact
/// Jacobians. A model may own internal states (an engine's power lag, an actuator); it
/// reads them from `internal` and gives their time derivatives. To fly a model of one's
/// own, wrap it in a [`CustomModel`].
pub trait ForceModel {
    /// This model's internal states.
    fn internal_states(&self) -> &[InternalState] {
        &[]
    }

    /// The forces and moments at one instant.
    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T>;

    /// Time derivatives of the internal states (writes `out`, one per internal state).
    fn internal_derivatives<T: Scalar>(
        &self,
        _geometry: &Geometry,
        _flight: &FlightState<T>,
        _controls: &Controls<T>,
        _internal: &[T],
        _out: &mut [T],
    ) {
    }

    /// What trim asks to vanish for each internal state (writes `out`): its rate, or
    /// where the model knows the value the state rests at, that value less the state
    /// (the same zero, and smooth where a rate limit makes the rate flat).
    fn internal_residuals<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        self.internal_derivatives(geometry, flight, controls, internal, out)
    }

    /// [`ForceModel::loads`] and [`ForceModel::internal_derivatives`] at once, for a
    /// model that computes both from one evaluation (a function graph).
    fn loads_and_derivatives<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) -> Loads<T> {
        self.internal_derivatives(geometry, flight, controls, internal, out);
        self.loads(geometry, flight, controls, internal)
    }

    /// [`ForceModel::loads_and_derivatives`] and [`ForceModel::internal_residuals`] (into
    /// `residuals`) at once, for a model that computes them from one evaluation.
    fn loads_rates_and_residuals<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        rates: &mut [T],
        residuals: &mut [T],
    ) -> Loads<T> {
        self.internal_residuals(geometry, flight, controls, internal, residuals);
        self.loads_and_derivatives(geometry, flight, controls, internal, rates)
    }

    /// Where the model determines its internal states' steady values from the flight
    /// state and the controls (an engine's power settles at the commanded power), writes
    /// them to `out` and returns `true`: trim then uses them, and the small-disturbance
    /// derivatives take the states as following the controls quasi-steadily. `false`
    /// (the default) makes each internal state an unknown of trim, solved for a zero rate.
    fn internal_equilibrium<T: Scalar>(
        &self,
        _geometry: &Geometry,
        _flight: &FlightState<T>,
        _controls: &Controls<T>,
        _out: &mut [T],
    ) -> bool {
        false
    }
}

/// The aerodynamic model of an aircraft.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Aerodynamics {
    /// None: a rigid body under gravity (an aircraft file with `[mass]` alone). No force,
    /// no moment, no data range to leave; trim has nothing to balance the weight with.
    None,
    /// Constant nondimensional stability and control derivatives (theory.md).
    Derivatives(DerivativeAerodynamics),
    /// The F-16 of Stevens & Lewis: lookup tables in body axes.
    F16(F16Aerodynamics),
    /// A function graph of the flight variables and controls.
    Graph(graph::GraphAerodynamics),
    /// A model written by the user.
    Custom(CustomModel),
}

/// The ranges over which a model's data hold; outside them results are extrapolation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DataRange {
    /// Angle of attack, rad.
    pub alpha: [f64; 2],
    /// Sideslip, rad.
    pub beta: [f64; 2],
    /// Mach number.
    pub mach: [f64; 2],
    /// How far past the alpha data (rad) a trim may still go, as extrapolation with a
    /// note; beyond it the trim is refused. Zero for models without extrapolation.
    pub alpha_extrapolation: f64,
}

impl DataRange {
    /// What lies outside the range at this flight state, in words (empty if nothing).
    pub fn violations(&self, alpha: f64, beta: f64, mach: f64) -> Vec<String> {
        [
            self.alpha_violation(alpha),
            self.beta_violation(beta),
            self.mach_violation(mach),
        ]
        .into_iter()
        .flatten()
        .collect()
    }

    /// Alpha (rad) outside the data, in words.
    pub fn alpha_violation(&self, alpha: f64) -> Option<String> {
        let [lo, hi] = self.alpha.map(f64::to_degrees);
        let a = alpha.to_degrees();
        (a < lo || a > hi).then(|| {
            format!("alpha {a:.2} deg is outside the model's data ({lo:.1} to {hi:.1} deg): extrapolated")
        })
    }

    /// Sideslip (rad) outside the data, in words.
    pub fn beta_violation(&self, beta: f64) -> Option<String> {
        let [lo, hi] = self.beta.map(f64::to_degrees);
        let b = beta.to_degrees();
        (b < lo || b > hi).then(|| {
            format!("beta {b:.2} deg is outside the model's data ({lo:.1} to {hi:.1} deg): extrapolated")
        })
    }

    /// Mach outside the data, in words.
    pub fn mach_violation(&self, mach: f64) -> Option<String> {
        let [lo, hi] = self.mach;
        (mach < lo || mach > hi).then(|| {
            format!("Mach {mach:.3} is outside the model's data ({lo} to {hi}): extrapolated")
        })
    }
}

impl Aerodynamics {
    /// The ranges over which the model's data hold.
    pub fn data_range(&self) -> DataRange {
        match self {
            Aerodynamics::None => DataRange {
                alpha: [-std::f64::consts::PI, std::f64::consts::PI],
                beta: [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2],
                mach: [0.0, f64::INFINITY],
                alpha_extrapolation: 0.0,
            },
            Aerodynamics::Derivatives(a) => DataRange {
                alpha: a.alpha_range,
                beta: [-a.beta_limit(), a.beta_limit()],
                mach: [0.0, a.mach_limit()],
                alpha_extrapolation: 0.0,
            },
            Aerodynamics::F16(a) => a.data_range(),
            Aerodynamics::Graph(a) => a.data_range(),
            Aerodynamics::Custom(a) => a.data_range(),
        }
    }
}

impl Aerodynamics {
    /// The model's kind as `aircraft show --json` names it.
    pub fn kind(&self) -> &'static str {
        match self {
            Aerodynamics::None => "none",
            Aerodynamics::Derivatives(_) => "derivatives",
            Aerodynamics::F16(_) => "f16_tables",
            Aerodynamics::Graph(_) => "function_graph",
            Aerodynamics::Custom(_) => "custom",
        }
    }

    /// The model in a few lines for people (`aircraft show`), its further controls by
    /// their names in `controls`.
    pub fn describe(&self, controls: &ControlSet) -> Vec<String> {
        match self {
            Aerodynamics::None => vec!["aerodynamics: none (a rigid body under gravity)".into()],
            Aerodynamics::Derivatives(d) => d.describe(controls),
            Aerodynamics::F16(f) => f.describe(),
            Aerodynamics::Graph(g) => g.describe(),
            Aerodynamics::Custom(_) => vec!["aerodynamics: a user-written model".into()],
        }
    }
}

impl ForceModel for Aerodynamics {
    fn internal_states(&self) -> &[InternalState] {
        match self {
            Aerodynamics::Custom(a) => a.internal_states(),
            Aerodynamics::Graph(a) => a.internal_states(),
            _ => &[],
        }
    }

    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T> {
        match self {
            Aerodynamics::None => Loads::zero(),
            Aerodynamics::Derivatives(a) => a.loads(geometry, flight, controls, internal),
            Aerodynamics::F16(a) => a.loads(geometry, flight, controls, internal),
            Aerodynamics::Graph(a) => a.loads(geometry, flight, controls, internal),
            Aerodynamics::Custom(a) => a.loads(geometry, flight, controls, internal),
        }
    }

    fn internal_derivatives<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        match self {
            Aerodynamics::Custom(a) => {
                a.internal_derivatives(geometry, flight, controls, internal, out)
            }
            Aerodynamics::Graph(a) => {
                a.internal_derivatives(geometry, flight, controls, internal, out)
            }
            _ => {}
        }
    }

    fn internal_residuals<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        match self {
            Aerodynamics::Graph(a) => {
                a.internal_residuals(geometry, flight, controls, internal, out)
            }
            _ => self.internal_derivatives(geometry, flight, controls, internal, out),
        }
    }

    fn loads_and_derivatives<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) -> Loads<T> {
        match self {
            Aerodynamics::Graph(a) => {
                a.loads_and_derivatives(geometry, flight, controls, internal, out)
            }
            Aerodynamics::Custom(a) => {
                a.loads_and_derivatives(geometry, flight, controls, internal, out)
            }
            _ => self.loads(geometry, flight, controls, internal),
        }
    }

    fn loads_rates_and_residuals<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        rates: &mut [T],
        residuals: &mut [T],
    ) -> Loads<T> {
        match self {
            Aerodynamics::Graph(a) => {
                a.loads_rates_and_residuals(geometry, flight, controls, internal, rates, residuals)
            }
            _ => {
                self.internal_residuals(geometry, flight, controls, internal, residuals);
                self.loads_and_derivatives(geometry, flight, controls, internal, rates)
            }
        }
    }

    fn internal_equilibrium<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        out: &mut [T],
    ) -> bool {
        match self {
            Aerodynamics::Custom(a) => a.internal_equilibrium(geometry, flight, controls, out),
            Aerodynamics::Graph(a) => a.internal_equilibrium(geometry, flight, controls, out),
            _ => true,
        }
    }
}

/// The propulsion model of an aircraft.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Propulsion {
    /// No engine (a glider, or a test body).
    None,
    /// Throttle times maximum thrust, with density and speed lapse.
    Thrust(Thrust),
    /// The F-16's engine of Stevens & Lewis: thrust tables and a power lag.
    F16Engine(F16Engine),
    /// A model written by the user.
    Custom(CustomModel),
}

impl Propulsion {
    /// The model's kind as `aircraft show --json` names it.
    pub fn kind(&self) -> &'static str {
        match self {
            Propulsion::None => "none",
            Propulsion::Thrust(_) => "thrust",
            Propulsion::F16Engine(_) => "f16_engine",
            Propulsion::Custom(_) => "custom",
        }
    }

    /// The model in a few lines for people (`aircraft show`).
    pub fn describe(&self) -> Vec<String> {
        match self {
            Propulsion::None => vec!["propulsion: none".into()],
            Propulsion::Thrust(t) => t.describe(),
            Propulsion::F16Engine(e) => e.describe(),
            Propulsion::Custom(_) => vec!["propulsion: a user-written model".into()],
        }
    }
}

impl ForceModel for Propulsion {
    fn internal_states(&self) -> &[InternalState] {
        match self {
            Propulsion::None => &[],
            Propulsion::Thrust(t) => t.internal_states(),
            Propulsion::F16Engine(e) => e.internal_states(),
            Propulsion::Custom(m) => m.internal_states(),
        }
    }

    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T> {
        match self {
            Propulsion::None => Loads::zero(),
            Propulsion::Thrust(t) => t.loads(geometry, flight, controls, internal),
            Propulsion::F16Engine(e) => e.loads(geometry, flight, controls, internal),
            Propulsion::Custom(m) => m.loads(geometry, flight, controls, internal),
        }
    }

    fn internal_derivatives<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        match self {
            Propulsion::None => {}
            Propulsion::Thrust(t) => {
                t.internal_derivatives(geometry, flight, controls, internal, out)
            }
            Propulsion::F16Engine(e) => {
                e.internal_derivatives(geometry, flight, controls, internal, out)
            }
            Propulsion::Custom(m) => {
                m.internal_derivatives(geometry, flight, controls, internal, out)
            }
        }
    }

    fn internal_equilibrium<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        out: &mut [T],
    ) -> bool {
        match self {
            Propulsion::None => true,
            Propulsion::Thrust(t) => t.internal_equilibrium(geometry, flight, controls, out),
            Propulsion::F16Engine(e) => e.internal_equilibrium(geometry, flight, controls, out),
            Propulsion::Custom(m) => m.internal_equilibrium(geometry, flight, controls, out),
        }
    }
}

/// An aircraft: mass properties, geometry, force models, control limits and the
/// environment it flies in.
#[derive(Debug, Clone, PartialEq)]
pub struct Aircraft {
    /// Short name used on the command line.
    pub name: String,
    /// Where the data come from (book or report, table or page).
    pub source: String,
    /// One line on the aircraft and its flight condition.
    pub description: String,
    /// Mass and inertia.
    pub mass: MassProperties,
    /// Reference geometry.
    pub geometry: Geometry,
    /// Aerodynamic model.
    pub aerodynamics: Aerodynamics,
    /// Propulsion model.
    pub propulsion: Propulsion,
    /// The controls: names, units, limits, roles, and the settings trim holds.
    pub controls: ControlSet,
    /// Gravity and atmosphere.
    pub environment: Environment,
    /// The flight condition of the data (the default trim point).
    pub reference: ReferenceCondition,
    /// MIL-F-8785C aircraft class (`"I"` to `"IV"`), where the file gives it.
    pub class: Option<String>,
    /// A displaced CG and factors on the aerodynamic coefficients (a study's; the
    /// identity for an aircraft as its data give it).
    pub adjustment: LoadAdjustment,
}

/// A vehicle parameter: a number of the aircraft's model that a user may set
/// (`--set NAME=VALUE`), such as a CG position.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Name.
    pub name: String,
    /// Unit (`1` for a fraction or a plain number).
    pub unit: &'static str,
    /// What it is, in words.
    pub description: String,
    /// Its value now.
    pub value: f64,
}

/// A setting the aircraft cannot take.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SetError {
    /// A control that cannot be held there.
    #[error(transparent)]
    Control(#[from] ControlError),
    /// Neither a control nor a parameter of this aircraft.
    #[error("{aircraft} has no control or parameter '{name}'{why}; {known}")]
    Unknown {
        /// The aircraft.
        aircraft: String,
        /// The name asked for.
        name: String,
        /// Why the model has no such parameter, where it says (`: ...`), else empty.
        why: String,
        /// What it does have, in words.
        known: String,
    },
    /// A parameter value the model cannot take.
    #[error("{name} = {value}: {reason}")]
    Value {
        /// The parameter.
        name: String,
        /// The value asked for.
        value: f64,
        /// Why not.
        reason: String,
    },
}

impl Aircraft {
    /// Names and units of the internal states, aerodynamics' first, then propulsion's.
    pub fn internal_states(&self) -> Vec<(&str, &str)> {
        self.internal_state_defs()
            .map(|s| (s.name.as_ref(), s.unit.as_ref()))
            .collect()
    }

    /// The internal states as the force models declare them, aerodynamics' first.
    pub fn internal_state_defs(&self) -> impl Iterator<Item = &InternalState> {
        self.aerodynamics
            .internal_states()
            .iter()
            .chain(self.propulsion.internal_states())
    }

    /// Number of internal states.
    pub fn internal_count(&self) -> usize {
        self.aerodynamics.internal_states().len() + self.propulsion.internal_states().len()
    }

    /// Number of states: 12 rigid-body states plus the internal ones.
    pub fn state_count(&self) -> usize {
        crate::state::RIGID_BODY_STATES + self.internal_count()
    }

    /// The declared initial values of the internal states.
    pub fn initial_internal(&self) -> [f64; MAX_INTERNAL_STATES] {
        let mut out = [0.0; MAX_INTERNAL_STATES];
        for (o, s) in out.iter_mut().zip(self.internal_state_defs()) {
            *o = s.initial;
        }
        out
    }

    /// How many of the internal-state slots the aerodynamics and the propulsion use: their
    /// counts, cut to the room there is (an aircraft with more is refused by
    /// [`Aircraft::check_shape`] before it flies).
    fn internal_split(&self) -> (usize, usize) {
        let n_aero = self
            .aerodynamics
            .internal_states()
            .len()
            .min(MAX_INTERNAL_STATES);
        let n_prop = self
            .propulsion
            .internal_states()
            .len()
            .min(MAX_INTERNAL_STATES - n_aero);
        (n_aero, n_prop)
    }

    /// Why this aircraft cannot be flown, if it cannot: more internal states than a
    /// state has room for.
    pub fn check_shape(&self) -> Result<(), String> {
        let n = self.internal_count();
        if n > MAX_INTERNAL_STATES {
            return Err(format!(
                "{} has {n} internal states; at most {MAX_INTERNAL_STATES} are supported",
                self.name
            ));
        }
        Ok(())
    }

    /// The sum of aerodynamic and propulsive loads (about the CG, with the
    /// [`LoadAdjustment`] applied).
    pub fn loads<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> Loads<T> {
        let (n_aero, n_prop) = self.internal_split();
        let (aero_internal, prop_internal) = internal.split_at(n_aero);
        let prop_internal = &prop_internal[..n_prop];
        let aero = self
            .aerodynamics
            .loads(&self.geometry, flight, controls, aero_internal);
        let prop = self
            .propulsion
            .loads(&self.geometry, flight, controls, prop_internal);
        if self.adjustment.is_identity() {
            return aero.add(&prop);
        }
        let adjustment = &self.adjustment;
        adjustment.about_cg(adjustment.aerodynamic(aero).add(&prop))
    }

    /// [`Aircraft::loads`] and [`Aircraft::internal_derivatives`] together, each model
    /// evaluated once.
    pub fn loads_and_internal_derivatives<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> (Loads<T>, [T; MAX_INTERNAL_STATES]) {
        let (loads, rates, _) = self.loads_and_internal(flight, controls, internal, false);
        (loads, rates)
    }

    /// [`Aircraft::loads_and_internal_derivatives`] and [`Aircraft::internal_residuals`]
    /// together, each model evaluated once where it can.
    pub fn loads_internal_derivatives_and_residuals<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> (Loads<T>, [T; MAX_INTERNAL_STATES], [T; MAX_INTERNAL_STATES]) {
        self.loads_and_internal(flight, controls, internal, true)
    }

    /// The loads, the internal states' rates and, where `residuals`, trim's residuals of
    /// them (else zeros).
    fn loads_and_internal<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
        residuals: bool,
    ) -> (Loads<T>, [T; MAX_INTERNAL_STATES], [T; MAX_INTERNAL_STATES]) {
        let mut out = [T::zero(); MAX_INTERNAL_STATES];
        let mut res = [T::zero(); MAX_INTERNAL_STATES];
        let (n_aero, n_prop) = self.internal_split();
        let (aero_internal, prop_internal) = internal.split_at(n_aero);
        let prop_internal = &prop_internal[..n_prop];
        let (aero_out, prop_out) = out.split_at_mut(n_aero);
        let prop_out = &mut prop_out[..n_prop];
        let (aero_res, prop_res) = res.split_at_mut(n_aero);
        let prop_res = &mut prop_res[..n_prop];
        let g = &self.geometry;
        let (aero, prop) = if residuals {
            (
                self.aerodynamics.loads_rates_and_residuals(
                    g,
                    flight,
                    controls,
                    aero_internal,
                    aero_out,
                    aero_res,
                ),
                self.propulsion.loads_rates_and_residuals(
                    g,
                    flight,
                    controls,
                    prop_internal,
                    prop_out,
                    prop_res,
                ),
            )
        } else {
            (
                self.aerodynamics.loads_and_derivatives(
                    g,
                    flight,
                    controls,
                    aero_internal,
                    aero_out,
                ),
                self.propulsion
                    .loads_and_derivatives(g, flight, controls, prop_internal, prop_out),
            )
        };
        let loads = if self.adjustment.is_identity() {
            aero.add(&prop)
        } else {
            let adjustment = &self.adjustment;
            adjustment.about_cg(adjustment.aerodynamic(aero).add(&prop))
        };
        (loads, out, res)
    }

    /// What trim asks to vanish for each internal state ([`ForceModel::internal_residuals`]).
    pub fn internal_residuals<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> [T; MAX_INTERNAL_STATES] {
        self.per_state(flight, controls, internal, true)
    }

    /// Time derivatives of the internal states.
    pub fn internal_derivatives<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> [T; MAX_INTERNAL_STATES] {
        self.per_state(flight, controls, internal, false)
    }

    /// The internal states' rates, or trim's residuals of them, from each model's share.
    fn per_state<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
        residuals: bool,
    ) -> [T; MAX_INTERNAL_STATES] {
        let mut out = [T::zero(); MAX_INTERNAL_STATES];
        let (n_aero, n_prop) = self.internal_split();
        let (aero_internal, prop_internal) = internal.split_at(n_aero);
        let (aero_out, prop_out) = out.split_at_mut(n_aero);
        let (prop_internal, prop_out) = (&prop_internal[..n_prop], &mut prop_out[..n_prop]);
        let g = &self.geometry;
        if residuals {
            self.aerodynamics
                .internal_residuals(g, flight, controls, aero_internal, aero_out);
            self.propulsion
                .internal_residuals(g, flight, controls, prop_internal, prop_out);
        } else {
            self.aerodynamics
                .internal_derivatives(g, flight, controls, aero_internal, aero_out);
            self.propulsion
                .internal_derivatives(g, flight, controls, prop_internal, prop_out);
        }
        out
    }

    /// Steady values of the internal states at this flight state and these controls,
    /// and which of them the models determine ([`ForceModel::internal_equilibrium`]);
    /// the others are left at `internal`.
    pub fn internal_equilibrium<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> ([T; MAX_INTERNAL_STATES], [bool; MAX_INTERNAL_STATES]) {
        let mut out = *internal;
        let mut known = [false; MAX_INTERNAL_STATES];
        let (n_aero, n_prop) = self.internal_split();
        let (aero_out, prop_out) = out.split_at_mut(n_aero);
        if self
            .aerodynamics
            .internal_equilibrium(&self.geometry, flight, controls, aero_out)
        {
            known[..n_aero].fill(true);
        }
        if self.propulsion.internal_equilibrium(
            &self.geometry,
            flight,
            controls,
            &mut prop_out[..n_prop],
        ) {
            known[n_aero..n_aero + n_prop].fill(true);
        }
        (out, known)
    }

    /// The vehicle parameters the models declare.
    pub fn parameters(&self) -> Vec<Parameter> {
        match &self.aerodynamics {
            Aerodynamics::F16(a) => vec![a.xcg_parameter()],
            Aerodynamics::Graph(g) => g
                .parameters()
                .map(|(name, value)| Parameter {
                    name: name.to_string(),
                    unit: "1",
                    description: g.parameter_description(name).map_or_else(
                        || format!("parameter {name} of the aerodynamic model"),
                        str::to_string,
                    ),
                    value,
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// Why `name` is neither a control nor a parameter of this aircraft, if it is not.
    pub fn unknown_setting(&self, name: &str) -> Option<SetError> {
        if self.controls.get(name).is_ok() || self.parameters().iter().any(|p| p.name == name) {
            return None;
        }
        let parameters: Vec<String> = self.parameters().into_iter().map(|p| p.name).collect();
        let p: Vec<&str> = parameters.iter().map(String::as_str).collect();
        let others: Vec<&str> = self
            .controls
            .defs()
            .iter()
            .filter(|d| d.role.is_none())
            .map(|d| d.name.as_str())
            .collect();
        let list = |v: &[&str]| {
            if v.is_empty() {
                "none".to_string()
            } else {
                v.join(", ")
            }
        };
        let why = match (&self.aerodynamics, name) {
            (Aerodynamics::Derivatives(_), "xcg") => {
                ": its derivatives belong to one CG position".to_string()
            }
            _ => String::new(),
        };
        Some(SetError::Unknown {
            aircraft: self.name.clone(),
            name: name.into(),
            why,
            known: format!(
                "its parameters are {}, its controls held in trim {}",
                list(&p),
                list(&others)
            ),
        })
    }

    /// Sets a control's trim setting (in its unit: rad or 0..1) or a vehicle parameter,
    /// by name.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), SetError> {
        if let Some(error) = self.unknown_setting(name) {
            return Err(error);
        }
        if self.controls.get(name).is_ok() {
            return Ok(self.controls.set(name, value)?);
        }
        let reason = match &mut self.aerodynamics {
            Aerodynamics::F16(a) => a.set_xcg(value).err(),
            Aerodynamics::Graph(g) => g.set_parameter(name, value).err().map(|e| e.to_string()),
            _ => None,
        };
        match reason {
            None => Ok(()),
            Some(reason) => Err(SetError::Value {
                name: name.into(),
                value,
                reason,
            }),
        }
    }

    /// A calm world of the aircraft's own gravity and atmosphere.
    pub fn world(&self) -> crate::world::World {
        crate::world::World::new(self.environment.gravity, self.environment.atmosphere)
    }

    /// Whether the aircraft has thrust: a propulsion model, or aerodynamics that give
    /// forces of the throttle themselves (a DAVE-ML vehicle's engine).
    pub fn has_thrust(&self) -> bool {
        match (&self.propulsion, &self.aerodynamics) {
            (Propulsion::None, Aerodynamics::Graph(g)) => g.graph().input("throttle").is_ok(),
            (Propulsion::None, _) => false,
            _ => true,
        }
    }

    /// Whether a force model reads the attitude ([`FlightState::attitude`]): a graph
    /// with an Euler-angle input, or a user's model.
    pub fn reads_attitude(&self) -> bool {
        matches!(self.aerodynamics, Aerodynamics::Custom(_))
            || matches!(self.propulsion, Propulsion::Custom(_))
            || matches!(&self.aerodynamics, Aerodynamics::Graph(g) if g.reads_attitude())
    }

    /// Whether a force model reads where the vehicle is ([`FlightState::place`]): a graph
    /// with a `north`, `east`, `latitude` or `longitude` input.
    pub fn reads_place(&self) -> bool {
        matches!(&self.aerodynamics, Aerodynamics::Graph(g) if g.reads_place())
    }

    /// Refuses a flight over the flat Earth for an aircraft that reads the latitude or
    /// longitude (a navigator), which the flat Earth has not: it would read 0 there.
    pub fn check_round_earth_needs(&self, planet: crate::world::Planet) -> Result<(), String> {
        let reads = matches!(&self.aerodynamics, Aerodynamics::Graph(g) if g.reads_geodetic());
        if reads && planet == crate::world::Planet::Flat {
            return Err(format!(
                "{} reads the latitude and longitude, which the flat Earth has not: fly it over a round Earth",
                self.name
            ));
        }
        Ok(())
    }

    /// Weight `m g`, N.
    pub fn weight(&self) -> f64 {
        self.mass.mass * self.environment.gravity
    }
}
