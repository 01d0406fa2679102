//! The state and control vectors, with their names and units.
//!
//! The state is the 12 rigid-body states of theory.md in the order
//! `u v w p q r phi theta psi north east altitude` (body-axis velocity m/s, body rates
//! rad/s, Euler angles 3-2-1 rad, flat-Earth position m, altitude = -z_D), followed by
//! the internal states of the aircraft's force models (an engine's power lag, an actuator,
//! a filter). Controls are the four with a role in the seed's models, `elevator aileron
//! rudder throttle` (rad, rad, rad, 0..1), then the further controls an aircraft declares
//! (flaps, speed brake, gear ...), in its order ([`crate::aircraft::ControlSet`]).
//!
//! Both are fixed-capacity arrays, so that a state is `Copy` and the right-hand side
//! allocates nothing; an aircraft uses the first of them that it declares.

use crate::scalar::Scalar;

/// Number of rigid-body states.
pub const RIGID_BODY_STATES: usize = 12;
/// Room for internal states of force models (engine spools, actuators, filters).
pub const MAX_INTERNAL_STATES: usize = 15;
/// Length of the full state array.
pub const MAX_STATES: usize = RIGID_BODY_STATES + MAX_INTERNAL_STATES;
/// Number of controls with a role: elevator, aileron, rudder, throttle.
pub const CONTROLS: usize = 4;
/// Room for further controls without a role (flaps, speed brake, gear ...).
pub const MAX_OTHER_CONTROLS: usize = 8;
/// Length of the full control array.
pub const MAX_CONTROLS: usize = CONTROLS + MAX_OTHER_CONTROLS;

/// Names of the rigid-body states, in order.
pub const STATE_NAMES: [&str; RIGID_BODY_STATES] = [
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "north", "east", "altitude",
];
/// SI units of the rigid-body states, in order.
pub const STATE_UNITS: [&str; RIGID_BODY_STATES] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad", "rad", "rad", "m", "m", "m",
];
/// Names of the controls with a role, in order.
pub const CONTROL_NAMES: [&str; CONTROLS] = ["elevator", "aileron", "rudder", "throttle"];
/// Units of the controls with a role, in order.
pub const CONTROL_UNITS: [&str; CONTROLS] = ["rad", "rad", "rad", "1"];

/// The state of the aircraft (see the module documentation for frames and units).
/// The same struct holds a state's time derivative.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State<T> {
    /// Body-axis velocity along x, m/s.
    pub u: T,
    /// Body-axis velocity along y, m/s.
    pub v: T,
    /// Body-axis velocity along z, m/s.
    pub w: T,
    /// Roll rate, body axes, rad/s.
    pub p: T,
    /// Pitch rate, body axes, rad/s.
    pub q: T,
    /// Yaw rate, body axes, rad/s.
    pub r: T,
    /// Roll angle (Euler 3-2-1), rad.
    pub phi: T,
    /// Pitch angle, rad.
    pub theta: T,
    /// Heading (yaw) angle, rad.
    pub psi: T,
    /// Position north of the origin, m.
    pub north: T,
    /// Position east of the origin, m.
    pub east: T,
    /// Altitude above the flat Earth, m.
    pub altitude: T,
    /// Internal states of the force models; only the first
    /// [`crate::Aircraft::internal_states`] are used.
    pub internal: [T; MAX_INTERNAL_STATES],
}

impl<T: Scalar> State<T> {
    /// All zero.
    pub fn zero() -> Self {
        Self::from_array(&[T::zero(); MAX_STATES])
    }

    /// From an array in the documented order.
    pub fn from_array(x: &[T; MAX_STATES]) -> Self {
        Self {
            u: x[0],
            v: x[1],
            w: x[2],
            p: x[3],
            q: x[4],
            r: x[5],
            phi: x[6],
            theta: x[7],
            psi: x[8],
            north: x[9],
            east: x[10],
            altitude: x[11],
            internal: std::array::from_fn(|i| x[RIGID_BODY_STATES + i]),
        }
    }

    /// As an array in the documented order.
    pub fn to_array(&self) -> [T; MAX_STATES] {
        let rigid = [
            self.u,
            self.v,
            self.w,
            self.p,
            self.q,
            self.r,
            self.phi,
            self.theta,
            self.psi,
            self.north,
            self.east,
            self.altitude,
        ];
        std::array::from_fn(|i| {
            if i < RIGID_BODY_STATES {
                rigid[i]
            } else {
                self.internal[i - RIGID_BODY_STATES]
            }
        })
    }
}

/// Control positions: surfaces in rad (elevator trailing edge down, right aileron
/// trailing edge down, rudder trailing edge left positive), throttle 0..1, and the
/// further controls in their declared units.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controls<T> {
    /// Elevator, rad, trailing edge down positive.
    pub elevator: T,
    /// Aileron, rad, right aileron trailing edge down positive.
    pub aileron: T,
    /// Rudder, rad, trailing edge left positive.
    pub rudder: T,
    /// Throttle, 0..1.
    pub throttle: T,
    /// The further controls, in the order the aircraft declares them (unused ones zero).
    pub other: [T; MAX_OTHER_CONTROLS],
}

impl<T: Scalar> Controls<T> {
    /// The four controls with a role, the others zero.
    pub fn new(elevator: T, aileron: T, rudder: T, throttle: T) -> Self {
        Self {
            elevator,
            aileron,
            rudder,
            throttle,
            other: [T::zero(); MAX_OTHER_CONTROLS],
        }
    }

    /// All zero.
    pub fn zero() -> Self {
        Self::from_slots(&[T::zero(); MAX_CONTROLS])
    }

    /// From an array in the order `elevator aileron rudder throttle` (the others zero).
    pub fn from_array(x: &[T; CONTROLS]) -> Self {
        Self::new(x[0], x[1], x[2], x[3])
    }

    /// As an array in the order `elevator aileron rudder throttle`.
    pub fn to_array(&self) -> [T; CONTROLS] {
        [self.elevator, self.aileron, self.rudder, self.throttle]
    }

    /// From the full array: the four with a role, then the others.
    pub fn from_slots(x: &[T; MAX_CONTROLS]) -> Self {
        Self {
            other: std::array::from_fn(|i| x[CONTROLS + i]),
            ..Self::from_array(&[x[0], x[1], x[2], x[3]])
        }
    }

    /// The full array: the four with a role, then the others.
    pub fn to_slots(&self) -> [T; MAX_CONTROLS] {
        std::array::from_fn(|i| self.slot(i))
    }

    /// The control in slot `i` of [`Controls::to_slots`].
    pub fn slot(&self, i: usize) -> T {
        match i {
            0 => self.elevator,
            1 => self.aileron,
            2 => self.rudder,
            3 => self.throttle,
            _ => self.other[i - CONTROLS],
        }
    }

    /// Sets the control in slot `i` of [`Controls::to_slots`].
    pub fn set_slot(&mut self, i: usize, value: T) {
        match i {
            0 => self.elevator = value,
            1 => self.aileron = value,
            2 => self.rudder = value,
            3 => self.throttle = value,
            _ => self.other[i - CONTROLS] = value,
        }
    }
}

/// A plain `f64` state, converted into another scalar type (derivative parts zero).
pub fn lift_state<T: Scalar>(x: &State<f64>) -> State<T> {
    State::from_array(&x.to_array().map(T::cst))
}

/// Plain `f64` controls, converted into another scalar type.
pub fn lift_controls<T: Scalar>(c: &Controls<f64>) -> Controls<T> {
    Controls::from_slots(&c.to_slots().map(T::cst))
}

/// Internal-state values in a full internal-state array (the rest zero).
pub fn padded<T: Scalar>(values: &[T]) -> [T; MAX_INTERNAL_STATES] {
    std::array::from_fn(|i| values.get(i).copied().unwrap_or_else(T::zero))
}
