//! An aircraft: mass properties, geometry, and the force models (aerodynamics and
//! propulsion) that give the body-axis forces and moments `X Y Z L M N` as functions of
//! the motion variables and the controls.

pub mod builtin;
pub mod derivatives;
pub mod f16;
pub mod file;
pub mod graph;
pub mod propulsion;
pub mod tables;

use crate::atmosphere::Atmosphere;
use crate::frames::Vec3;
use crate::scalar::Scalar;
use crate::state::{Controls, MAX_INTERNAL_STATES};
use crate::units::STANDARD_GRAVITY;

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
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    /// Wing reference area S, m^2.
    pub wing_area: f64,
    /// Wing span b, m.
    pub span: f64,
    /// Mean aerodynamic chord c, m.
    pub chord: f64,
}

/// Position limits of the controls: `[min, max]` in rad (surfaces) or 0..1 (throttle).
#[derive(Debug, Clone, PartialEq)]
pub struct ControlLimits {
    /// Elevator, rad.
    pub elevator: [f64; 2],
    /// Aileron, rad.
    pub aileron: [f64; 2],
    /// Rudder, rad.
    pub rudder: [f64; 2],
    /// Throttle, 0..1.
    pub throttle: [f64; 2],
}

impl ControlLimits {
    /// The limits in control order `elevator aileron rudder throttle`.
    pub fn to_array(&self) -> [[f64; 2]; 4] {
        [self.elevator, self.aileron, self.rudder, self.throttle]
    }

    /// The controls moved inside their limits.
    pub fn clamp(&self, c: &Controls<f64>) -> Controls<f64> {
        let limits = self.to_array();
        let mut x = c.to_array();
        for (xi, [lo, hi]) in x.iter_mut().zip(limits) {
            *xi = xi.clamp(lo, hi);
        }
        Controls::from_array(&x)
    }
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
}

impl<T: Scalar> FlightState<T> {
    /// Mach number.
    pub fn mach(&self) -> T {
        self.airspeed / self.speed_of_sound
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

/// A model of forces and moments on the airframe: aerodynamics or propulsion.
///
/// Written once for any [`Scalar`], so the same code gives simulation values and exact
/// Jacobians. A model may own internal states (an engine's power lag); it reads them
/// from `internal` and gives their time derivatives.
pub trait ForceModel {
    /// Names and units of this model's internal states.
    fn internal_states(&self) -> &'static [(&'static str, &'static str)] {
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
        _flight: &FlightState<T>,
        _controls: &Controls<T>,
        _internal: &[T],
        _out: &mut [T],
    ) {
    }

    /// Values of the internal states in equilibrium at these controls: the trim guess,
    /// and the quasi-steady response the small-disturbance derivatives use.
    fn internal_equilibrium<T: Scalar>(&self, _controls: &Controls<T>, _out: &mut [T]) {}
}

/// The aerodynamic model of an aircraft.
#[derive(Debug, Clone, PartialEq)]
pub enum Aerodynamics {
    /// Constant nondimensional stability and control derivatives (theory.md).
    Derivatives(DerivativeAerodynamics),
    /// The F-16 of Stevens & Lewis: lookup tables in body axes.
    F16(F16Aerodynamics),
    /// A function graph of the flight variables and controls.
    Graph(graph::GraphAerodynamics),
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
            Aerodynamics::Derivatives(a) => DataRange {
                alpha: a.alpha_range,
                beta: [-a.beta_limit(), a.beta_limit()],
                mach: [0.0, a.mach_limit()],
                alpha_extrapolation: 0.0,
            },
            Aerodynamics::F16(a) => a.data_range(),
            Aerodynamics::Graph(a) => a.data_range(),
        }
    }
}

impl ForceModel for Aerodynamics {
    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T> {
        match self {
            Aerodynamics::Derivatives(a) => a.loads(geometry, flight, controls, internal),
            Aerodynamics::F16(a) => a.loads(geometry, flight, controls, internal),
            Aerodynamics::Graph(a) => a.loads(geometry, flight, controls, internal),
        }
    }
}

/// The propulsion model of an aircraft.
#[derive(Debug, Clone, PartialEq)]
pub enum Propulsion {
    /// No engine (a glider, or a test body).
    None,
    /// Throttle times maximum thrust, with density and speed lapse.
    Thrust(Thrust),
    /// The F-16's engine of Stevens & Lewis: thrust tables and a power lag.
    F16Engine(F16Engine),
}

impl ForceModel for Propulsion {
    fn internal_states(&self) -> &'static [(&'static str, &'static str)] {
        match self {
            Propulsion::None => &[],
            Propulsion::Thrust(t) => t.internal_states(),
            Propulsion::F16Engine(e) => e.internal_states(),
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
        }
    }

    fn internal_derivatives<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        match self {
            Propulsion::None => {}
            Propulsion::Thrust(t) => t.internal_derivatives(flight, controls, internal, out),
            Propulsion::F16Engine(e) => e.internal_derivatives(flight, controls, internal, out),
        }
    }

    fn internal_equilibrium<T: Scalar>(&self, controls: &Controls<T>, out: &mut [T]) {
        match self {
            Propulsion::None => {}
            Propulsion::Thrust(t) => t.internal_equilibrium(controls, out),
            Propulsion::F16Engine(e) => e.internal_equilibrium(controls, out),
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
    /// Control position limits.
    pub limits: ControlLimits,
    /// Gravity and atmosphere.
    pub environment: Environment,
    /// The flight condition of the data (the default trim point).
    pub reference: ReferenceCondition,
    /// MIL-F-8785C aircraft class (`"I"` to `"IV"`), where the file gives it.
    pub class: Option<String>,
}

impl Aircraft {
    /// Names and units of the internal states, aerodynamics' first, then propulsion's.
    pub fn internal_states(&self) -> Vec<(&'static str, &'static str)> {
        let mut names = self.aerodynamics.internal_states().to_vec();
        names.extend_from_slice(self.propulsion.internal_states());
        names
    }

    /// Number of states: 12 rigid-body states plus the internal ones.
    pub fn state_count(&self) -> usize {
        crate::state::RIGID_BODY_STATES + self.internal_states().len()
    }

    /// The sum of aerodynamic and propulsive loads.
    pub fn loads<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> Loads<T> {
        let n_aero = self.aerodynamics.internal_states().len();
        let (aero_internal, prop_internal) = internal.split_at(n_aero);
        self.aerodynamics
            .loads(&self.geometry, flight, controls, aero_internal)
            .add(
                &self
                    .propulsion
                    .loads(&self.geometry, flight, controls, prop_internal),
            )
    }

    /// Time derivatives of the internal states.
    pub fn internal_derivatives<T: Scalar>(
        &self,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T; MAX_INTERNAL_STATES],
    ) -> [T; MAX_INTERNAL_STATES] {
        let mut out = [T::zero(); MAX_INTERNAL_STATES];
        let n_aero = self.aerodynamics.internal_states().len();
        let n_prop = self.propulsion.internal_states().len();
        let (aero_internal, prop_internal) = internal.split_at(n_aero);
        let (aero_out, prop_out) = out.split_at_mut(n_aero);
        self.aerodynamics
            .internal_derivatives(flight, controls, aero_internal, aero_out);
        self.propulsion.internal_derivatives(
            flight,
            controls,
            &prop_internal[..n_prop],
            &mut prop_out[..n_prop],
        );
        out
    }

    /// Equilibrium values of the internal states at these controls.
    pub fn internal_equilibrium<T: Scalar>(
        &self,
        controls: &Controls<T>,
    ) -> [T; MAX_INTERNAL_STATES] {
        let mut out = [T::zero(); MAX_INTERNAL_STATES];
        let n_aero = self.aerodynamics.internal_states().len();
        let (aero_out, prop_out) = out.split_at_mut(n_aero);
        self.aerodynamics.internal_equilibrium(controls, aero_out);
        self.propulsion.internal_equilibrium(controls, prop_out);
        out
    }

    /// A calm world of the aircraft's own gravity and atmosphere.
    pub fn world(&self) -> crate::world::World {
        crate::world::World::new(self.environment.gravity, self.environment.atmosphere)
    }

    /// Weight `m g`, N.
    pub fn weight(&self) -> f64 {
        self.mass.mass * self.environment.gravity
    }
}
