//! Force models written by the user, held behind a trait object.
//!
//! [`ForceModel`] is generic over [`Scalar`] and so cannot be a trait object. Its
//! object-safe companion [`DynForceModel`] evaluates a model in `f64` and, when asked,
//! with the Jacobian of its outputs by its inputs (the `eom` / `dual_eom` pair of nyx's
//! force models). [`CustomModel::generic`] takes any [`ForceModel`] that is
//! `Debug + Send + Sync`, its Jacobian computed with dual numbers; [`CustomModel::new`]
//! takes a model that implements [`DynForceModel`] directly, with a Jacobian of its own.
//!
//! [`CustomModel`] holds one and is a [`ForceModel`] again: for a dual-number scalar it
//! evaluates the model once with its Jacobian `J` and forms each output as
//! `y + J (x - x0)`, where `x - x0` is the dual part of the inputs. That is the chain
//! rule, so trim and linearization get exact first derivatives through it.

use std::any::TypeId;
use std::fmt;
use std::sync::Arc;

use num_dual::DualSVec64;

use super::{DataRange, FlightState, ForceModel, Geometry, InternalState, Loads};
use crate::scalar::Scalar;
use crate::state::{Controls, MAX_CONTROLS, MAX_INTERNAL_STATES};

/// Number of model inputs: `airspeed alpha beta p q r altitude density speed_of_sound
/// dynamic_pressure phi theta psi` (SI, body axes, Euler angles), the control slots, the
/// internal states.
pub const INPUTS: usize = CONTROL_INPUTS + MAX_CONTROLS + MAX_INTERNAL_STATES;
/// Index of the first control slot among the inputs.
pub const CONTROL_INPUTS: usize = 13;
/// Index of the first internal state among the inputs.
pub const INTERNAL_INPUTS: usize = CONTROL_INPUTS + MAX_CONTROLS;
/// Number of model outputs: the loads `X Y Z L M N`, their `alpha'` parts, the internal
/// states' rates, and their steady values.
pub const OUTPUTS: usize = 12 + 2 * MAX_INTERNAL_STATES;
/// Index of the first internal-state rate among the outputs.
pub const RATE_OUTPUTS: usize = 12;
/// Index of the first steady internal-state value among the outputs.
pub const STEADY_OUTPUTS: usize = RATE_OUTPUTS + MAX_INTERNAL_STATES;

/// What one evaluation of a [`DynForceModel`] gives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// The outputs in the order of [`OUTPUTS`].
    pub outputs: [f64; OUTPUTS],
    /// Whether the model determines its internal states' steady values
    /// ([`ForceModel::internal_equilibrium`]).
    pub steady_known: bool,
}

/// A force model as a trait object (module docs).
pub trait DynForceModel: fmt::Debug + Send + Sync {
    /// The model's internal states.
    fn internal_states(&self) -> &[InternalState];

    /// The ranges over which the model's data hold (everything, unless it says).
    fn data_range(&self) -> DataRange {
        DataRange {
            alpha: [-std::f64::consts::PI, std::f64::consts::PI],
            beta: [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2],
            mach: [0.0, f64::INFINITY],
            alpha_extrapolation: 0.0,
        }
    }

    /// The outputs at `inputs` (layout of [`INPUTS`]); with `jacobian`, also
    /// `d outputs / d inputs` written there, row per output.
    fn evaluate(
        &self,
        geometry: &Geometry,
        inputs: &[f64; INPUTS],
        jacobian: Option<&mut [[f64; INPUTS]; OUTPUTS]>,
    ) -> Evaluation;
}

/// The inputs of a model as one array (layout of [`INPUTS`]).
fn pack<T: Scalar>(flight: &FlightState<T>, controls: &Controls<T>, internal: &[T]) -> [T; INPUTS] {
    let mut x = [T::zero(); INPUTS];
    let [p, q, r] = flight.omega;
    x[..CONTROL_INPUTS].copy_from_slice(&[
        flight.airspeed,
        flight.alpha,
        flight.beta,
        p,
        q,
        r,
        flight.altitude,
        flight.density,
        flight.speed_of_sound,
        flight.dynamic_pressure,
        flight.attitude[0],
        flight.attitude[1],
        flight.attitude[2],
    ]);
    x[CONTROL_INPUTS..INTERNAL_INPUTS].copy_from_slice(&controls.to_slots());
    x[INTERNAL_INPUTS..INTERNAL_INPUTS + internal.len()].copy_from_slice(internal);
    x
}

/// The flight state, controls and internal states of an input array.
fn unpack<T: Scalar>(x: &[T; INPUTS]) -> (FlightState<T>, Controls<T>, [T; MAX_INTERNAL_STATES]) {
    let flight = FlightState {
        airspeed: x[0],
        alpha: x[1],
        beta: x[2],
        omega: [x[3], x[4], x[5]],
        altitude: x[6],
        density: x[7],
        speed_of_sound: x[8],
        dynamic_pressure: x[9],
        attitude: [x[10], x[11], x[12]],
        place: super::Place::zero(),
    };
    let controls = Controls::from_slots(&std::array::from_fn(|i| x[CONTROL_INPUTS + i]));
    (
        flight,
        controls,
        std::array::from_fn(|i| x[INTERNAL_INPUTS + i]),
    )
}

/// All outputs of a generic model at inputs `x`, any scalar.
fn outputs<M: ForceModel, T: Scalar>(
    model: &M,
    geometry: &Geometry,
    x: &[T; INPUTS],
) -> ([T; OUTPUTS], bool) {
    let n = model.internal_states().len();
    let (flight, controls, internal) = unpack(x);
    let internal = &internal[..n];
    let loads = model.loads(geometry, &flight, &controls, internal);
    let mut y = [T::zero(); OUTPUTS];
    for (k, v) in [
        loads.force,
        loads.moment,
        loads.force_per_alpha_dot,
        loads.moment_per_alpha_dot,
    ]
    .iter()
    .enumerate()
    {
        y[3 * k..3 * k + 3].copy_from_slice(v);
    }
    let mut rates = [T::zero(); MAX_INTERNAL_STATES];
    model.internal_derivatives(geometry, &flight, &controls, internal, &mut rates[..n]);
    y[RATE_OUTPUTS..STEADY_OUTPUTS].copy_from_slice(&rates);
    let mut steady = [T::zero(); MAX_INTERNAL_STATES];
    let known = model.internal_equilibrium(geometry, &flight, &controls, &mut steady[..n]);
    y[STEADY_OUTPUTS..].copy_from_slice(&steady);
    (y, known)
}

/// A generic model behind the object-safe trait, its Jacobian by dual numbers.
#[derive(Debug)]
struct Generic<M>(M);

impl<M: ForceModel + fmt::Debug + Send + Sync> DynForceModel for Generic<M> {
    fn internal_states(&self) -> &[InternalState] {
        self.0.internal_states()
    }

    fn evaluate(
        &self,
        geometry: &Geometry,
        inputs: &[f64; INPUTS],
        jacobian: Option<&mut [[f64; INPUTS]; OUTPUTS]>,
    ) -> Evaluation {
        let Some(jacobian) = jacobian else {
            let (outputs, steady_known) = outputs(&self.0, geometry, inputs);
            return Evaluation {
                outputs,
                steady_known,
            };
        };
        let x: [DualSVec64<INPUTS>; INPUTS] =
            std::array::from_fn(|i| DualSVec64::from_re(inputs[i]).derivative(i));
        let (y, steady_known) = outputs(&self.0, geometry, &x);
        for (row, yi) in jacobian.iter_mut().zip(&y) {
            *row = match yi.eps.0.as_ref() {
                Some(eps) => std::array::from_fn(|j| eps[j]),
                None => [0.0; INPUTS],
            };
        }
        Evaluation {
            outputs: y.map(|yi| yi.re),
            steady_known,
        }
    }
}

/// A user's force model, flown as aerodynamics or propulsion (module docs).
#[derive(Debug, Clone)]
pub struct CustomModel(pub Arc<dyn DynForceModel>);

impl CustomModel {
    /// Holds a model that gives its own Jacobian.
    pub fn new(model: impl DynForceModel + 'static) -> Self {
        Self(Arc::new(model))
    }

    /// Holds a model written generically over [`Scalar`]: its Jacobian comes from
    /// dual numbers.
    pub fn generic(model: impl ForceModel + fmt::Debug + Send + Sync + 'static) -> Self {
        Self(Arc::new(Generic(model)))
    }

    /// The ranges over which the model's data hold.
    pub fn data_range(&self) -> DataRange {
        self.0.data_range()
    }

    /// The outputs in `T`: the model's values, and for a dual number the chain rule
    /// through its Jacobian.
    fn outputs<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) -> ([T; OUTPUTS], bool) {
        let x = pack(flight, controls, internal);
        let x0 = x.map(|v| v.re());
        if TypeId::of::<T>() == TypeId::of::<f64>() {
            let e = self.0.evaluate(geometry, &x0, None);
            return (e.outputs.map(T::cst), e.steady_known);
        }
        let mut jacobian = Box::new([[0.0; INPUTS]; OUTPUTS]);
        let e = self.0.evaluate(geometry, &x0, Some(&mut jacobian));
        let dx: [T; INPUTS] = std::array::from_fn(|j| x[j] - x0[j]);
        let y = std::array::from_fn(|i| {
            jacobian[i]
                .iter()
                .zip(&dx)
                .filter(|(d, _)| **d != 0.0)
                .fold(T::cst(e.outputs[i]), |acc, (d, dxj)| acc + *dxj * *d)
        });
        (y, e.steady_known)
    }
}

/// Two handles are equal when they hold the same model.
impl PartialEq for CustomModel {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl ForceModel for CustomModel {
    fn internal_states(&self) -> &[InternalState] {
        DynForceModel::internal_states(&*self.0)
    }

    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T> {
        let (y, _) = self.outputs(geometry, flight, controls, internal);
        let v = |k: usize| [y[3 * k], y[3 * k + 1], y[3 * k + 2]];
        Loads {
            force: v(0),
            moment: v(1),
            force_per_alpha_dot: v(2),
            moment_per_alpha_dot: v(3),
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
        let (y, _) = self.outputs(geometry, flight, controls, internal);
        let n = out.len();
        out.copy_from_slice(&y[RATE_OUTPUTS..RATE_OUTPUTS + n]);
    }

    fn internal_equilibrium<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        out: &mut [T],
    ) -> bool {
        let internal = [T::zero(); MAX_INTERNAL_STATES];
        let n = out.len();
        let (y, known) = self.outputs(geometry, flight, controls, &internal[..n]);
        if known {
            out.copy_from_slice(&y[STEADY_OUTPUTS..STEADY_OUTPUTS + n]);
        }
        known
    }
}
