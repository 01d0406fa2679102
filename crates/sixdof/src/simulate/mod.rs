//! Time simulation of the nonlinear equations of motion.
//!
//! Attitude is propagated as a unit quaternion inside the integrator, so looping and
//! vertical flight pass through `theta = +-90 deg`; Euler angles are reported from it.
//! The simulation stops, and says when and why, when the aircraft reaches the ground,
//! leaves the atmosphere model, or a state stops being finite. Any airspeed, zero
//! included, is flown: at rest the air angles are defined as 0
//! ([`crate::frames::air_angles`]) and the rate terms `p b / 2V` as 0
//! ([`crate::aircraft::FlightState::half_over_airspeed`]).
//!
//! The ground: [`simulate`] puts it at sea level under a start above sea level, and
//! assumes none under a start at or below it (a sea-level reference condition is flight
//! in sea-level air, and the atmosphere model goes on to -5000 m);
//! [`simulate_with_ground`] takes it, or none, explicitly.
//!
//! In a world with continuous turbulence ([`crate::world::turbulence`]) the shaping
//! filters' states are integrated with the aircraft's ([`TurbulentState`]), driven by the
//! noise of the turbulence's seed on its own time grid, so the same seed gives the same
//! turbulence at any step.

pub mod earth;
pub mod inputs;
pub mod integrators;
pub mod stiffness;

use std::fmt;

use crate::aircraft::{Aircraft, Place};
use crate::atmosphere::{MAX_ALTITUDE, MIN_ALTITUDE};
use crate::eom::{dynamics, outputs, Dynamics, Motion, Outputs};
use crate::frames::Quaternion;
use crate::state::{Controls, State, MAX_INTERNAL_STATES, STATE_NAMES};
use crate::world::turbulence::{Noise, StepTurbulence, TurbulenceRates, TURBULENCE_STATES};
use crate::world::{Planet, World};

use earth::{attitude, earth_sample, kinematics, Kinematics};
pub use earth::{pack_in, unpack_in, EarthSample};
pub use inputs::{Control, Input, Shape};
pub use integrators::Tolerances;

/// Length of the integrator's state ([`IntegratorState`]).
pub const INTEGRATOR_STATES: usize = 13 + MAX_INTERNAL_STATES;

/// The state the simulator integrates: `u v w p q r` (m/s, rad/s), the attitude
/// quaternion `q0 q1 q2 q3` (NED to body, scalar first), `north east altitude` (m) and
/// the internal states, in that order (on the flat Earth; a round one gives slots 6-12
/// other meanings, [`earth`]). [`pack`] and [`unpack`] convert from and to a
/// [`State`]; [`quaternion_derivative`] is its time derivative.
pub type IntegratorState = [f64; INTEGRATOR_STATES];

/// The state a simulation integrates: the [`IntegratorState`], then the turbulence
/// filters' states (zero in a world without turbulence).
pub type TurbulentState = [f64; INTEGRATOR_STATES + TURBULENCE_STATES];

/// How far below the ground elevation (m) the aircraft must be to have reached it:
/// level flight at the ground's height must not be cut off by rounding errors of a few
/// nanometres.
pub const GROUND_TOLERANCE: f64 = 1e-3;

/// The ground [`simulate`] assumes under a start at `altitude` (m): sea level under a
/// start above it, none under a start at or below it (module docs).
pub fn default_ground(altitude: f64) -> Option<f64> {
    (altitude > 0.0).then_some(0.0)
}

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Classical Runge-Kutta 4 with the output step as its fixed step.
    Rk4,
    /// Dormand-Prince 5(4), adaptive steps between output times.
    DormandPrince(Tolerances),
}

/// What to simulate.
#[derive(Debug, Clone)]
pub struct Options {
    /// Length of the simulation, s.
    pub duration: f64,
    /// Output step (and RK4 step), s.
    pub dt: f64,
    /// Integration method.
    pub method: Method,
    /// Inputs added to the initial controls.
    pub inputs: Vec<Input>,
}

/// One output sample.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub time: f64,
    /// State, Euler angles from the integrated quaternion.
    pub state: State<f64>,
    /// Controls applied.
    pub controls: Controls<f64>,
    /// Derived quantities (alpha, beta, airspeed, Mach, dynamic pressure, load factor).
    pub outputs: Outputs,
}

/// Why a simulation ended before its duration.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[derive(Debug, Clone, PartialEq)]
pub enum StopReason {
    /// Altitude reached the ground elevation (less [`GROUND_TOLERANCE`]).
    Ground,
    /// Altitude left the atmosphere model's range.
    LeftAtmosphere {
        /// Altitude reached, m.
        altitude: f64,
    },
    /// A state became infinite or NaN: the solution diverged.
    NonFinite {
        /// Name of the first state that did.
        state: String,
    },
    /// The adaptive step size collapsed.
    StepCollapsed,
}

/// The end of a simulation that stopped early.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct Stop {
    /// Time of the last good sample, s.
    pub time: f64,
    /// What happened.
    pub reason: StopReason,
}

impl Stop {
    /// True where the stop means the solution failed (rather than the flight ended).
    pub fn is_failure(&self) -> bool {
        matches!(
            self.reason,
            StopReason::NonFinite { .. } | StopReason::StepCollapsed
        )
    }
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let t = self.time;
        match &self.reason {
            StopReason::Ground => write!(f, "the aircraft reached the ground at t = {t:.3} s"),
            StopReason::LeftAtmosphere { altitude } => write!(
                f,
                "stopped at t = {t:.3} s: altitude {altitude:.0} m is outside the atmosphere model \
                 ({MIN_ALTITUDE} to {MAX_ALTITUDE} m)"
            ),
            StopReason::NonFinite { state } => write!(
                f,
                "the simulation diverged after t = {t:.3} s: state '{state}' is no longer finite \
                 (try a smaller --dt, or look for an unstable input)"
            ),
            StopReason::StepCollapsed => write!(
                f,
                "the adaptive step size collapsed after t = {t:.3} s: the solution is not smooth there"
            ),
        }
    }
}

/// A simulated time history.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
pub struct TimeHistory {
    /// Samples at the output step, the initial state first.
    pub samples: Vec<Sample>,
    /// Why it ended early, if it did.
    pub stop: Option<Stop>,
    /// Where the flight left the aerodynamic model's data (the first time for each of
    /// alpha, beta and Mach): from there on the results are extrapolation. Then each
    /// control an input drove past a limit ([`Clip`]).
    pub warnings: Vec<SimulationWarning>,
    /// The continuous turbulence `[u_g, v_g, w_g]` (body axes, m/s) at each sample; empty
    /// in a world without it.
    pub turbulence: Vec<[f64; 3]>,
    /// Over a round Earth, where the vehicle is and how it moves relative to the Earth at
    /// each sample; empty over the flat one.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Vec::is_empty"))]
    pub earth: Vec<EarthSample>,
}

/// What a simulation's results rest on, beyond its model; `Display` gives it in words.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SimulationWarning {
    /// The flight left the aerodynamic data at `time` (s): from there on the results are
    /// extrapolation.
    OutsideData {
        /// The first output time outside the data, s.
        time: f64,
        /// Which quantity left which range, in words.
        what: String,
    },
    /// A control an input drove past one of its limits.
    Clipped(Clip),
}

impl fmt::Display for SimulationWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulationWarning::OutsideData { time, what } => write!(f, "at t = {time:.3} s {what}"),
            SimulationWarning::Clipped(clip) => clip.fmt(f),
        }
    }
}

serialize_as_text!(SimulationWarning);

/// A control an input drove past one of its limits, where the simulation held it.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct Clip {
    /// The control's name.
    pub control: String,
    /// The limit it was held at (rad, or throttle units).
    pub limit: f64,
    /// Which limit: `minimum` or `maximum`.
    pub bound: &'static str,
    /// First and last output time it was past the limit, s.
    pub first: f64,
    /// See `first`.
    pub last: f64,
    /// Largest amount past the limit (rad, or throttle units).
    pub excess: f64,
    /// The unit of the control's position.
    pub unit: crate::aircraft::ControlUnit,
}

impl fmt::Display for Clip {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let show = |x: f64| self.unit.show(x);
        write!(
            f,
            "the {} input was clipped at its {} {} from t = {:.3} s to t = {:.3} s, by up to {}",
            self.control,
            self.bound,
            show(self.limit),
            self.first,
            self.last,
            show(self.excess)
        )
    }
}

/// The controls `inputs` drive past their limits from `initial` at the times `times`
/// (s): which, first and last time, and by how much, one entry per control and limit.
pub fn clipped_controls(
    aircraft: &Aircraft,
    initial: &Controls<f64>,
    inputs: &[Input],
    times: &[f64],
) -> Vec<Clip> {
    let mut clips: Vec<Clip> = Vec::new();
    for &t in times {
        let wanted = controls_at(initial, inputs, t);
        for def in aircraft.controls.defs() {
            let value = wanted.slot(def.slot());
            let [lo, hi] = def.limits;
            let (limit, bound, excess) = if value > hi {
                (hi, "maximum", value - hi)
            } else if value < lo {
                (lo, "minimum", lo - value)
            } else {
                continue;
            };
            let control = &def.name;
            match clips
                .iter_mut()
                .find(|k| k.control == *control && k.bound == bound)
            {
                Some(k) => {
                    k.last = t;
                    k.excess = k.excess.max(excess);
                }
                None => clips.push(Clip {
                    control: control.clone(),
                    limit,
                    bound,
                    first: t,
                    last: t,
                    excess,
                    unit: def.unit,
                }),
            }
        }
    }
    clips
}

/// Why a simulation could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimulationError {
    /// An option is out of range.
    #[error("{0}")]
    Options(String),
    /// The initial state cannot be flown.
    #[error("the initial state cannot be simulated: {0}")]
    InitialState(String),
}

/// The integrator's state of a [`State`]: the Euler angles become the quaternion.
pub fn pack(x: &State<f64>) -> IntegratorState {
    let quat = Quaternion::from_euler(x.phi, x.theta, x.psi);
    let mut y = [0.0; INTEGRATOR_STATES];
    y[..6].copy_from_slice(&[x.u, x.v, x.w, x.p, x.q, x.r]);
    y[6..10].copy_from_slice(&quat.q);
    y[10..13].copy_from_slice(&[x.north, x.east, x.altitude]);
    y[13..].copy_from_slice(&x.internal);
    y
}

/// The [`State`] of an integrator state: Euler angles from the quaternion (which need
/// not be of unit length: its direction cosines are exact for a unit one).
pub fn unpack(y: &IntegratorState) -> State<f64> {
    let (phi, theta, psi) = attitude(y).to_euler();
    let mut internal = [0.0; MAX_INTERNAL_STATES];
    internal.copy_from_slice(&y[13..]);
    State {
        u: y[0],
        v: y[1],
        w: y[2],
        p: y[3],
        q: y[4],
        r: y[5],
        phi,
        theta,
        psi,
        north: y[10],
        east: y[11],
        altitude: y[12],
        internal,
    }
}

/// Continuous turbulence at one instant: over the step, and its filters' states.
type TurbulenceInput<'a> = (&'a StepTurbulence<'a>, &'a [f64; TURBULENCE_STATES]);

/// The dynamics at time `t` (s) at an integrator state of kinematics `k`; with
/// turbulence, its velocity taken from the air-relative motion and the filters' rates.
fn evaluate(
    aircraft: &Aircraft,
    world: &World,
    t: f64,
    y: &IntegratorState,
    k: &Kinematics,
    controls: &Controls<f64>,
    turbulence: Option<TurbulenceInput>,
) -> (Dynamics<f64>, Option<TurbulenceRates>) {
    let velocity = [y[0], y[1], y[2]];
    let omega = [y[3], y[4], y[5]];
    let dcm = &k.c_bn;
    let mut air = world.air_relative(
        t,
        &k.position,
        &k.position_rate,
        dcm,
        &velocity,
        &k.omega_earth,
    );
    // Turbulence is a velocity of the air along the body axes: v_air -= g, v_air' -= g'.
    let rates = turbulence.map(|(step, x)| {
        let airspeed = air.velocity.iter().map(|c| c * c).sum::<f64>().sqrt();
        let rates = step.rates(t, x, airspeed, k.altitude);
        for i in 0..3 {
            air.velocity[i] -= rates.velocity[i];
            air.velocity_rate_offset[i] -= rates.rate[i];
        }
        rates
    });
    let motion = Motion {
        velocity,
        omega,
        air,
        gravity: k.gravity,
        altitude: k.altitude,
        // Euler angles from the direction cosines cost three inverse trigonometric
        // functions: only for a model that reads them.
        attitude: if aircraft.reads_attitude() {
            crate::frames::dcm_to_euler(dcm).into()
        } else {
            [0.0; 3]
        },
        place: if aircraft.reads_place() {
            earth::place(world, y, k)
        } else {
            Place::zero()
        },
    };
    let mut internal = [0.0; MAX_INTERNAL_STATES];
    internal.copy_from_slice(&y[13..]);
    let d = dynamics(aircraft, &world.atmosphere, &motion, &internal, controls);
    (d, rates)
}

/// `y' = f(t, y, u, world)` in the quaternion form: dynamics, `q' = (1/2) Omega q`,
/// navigation.
pub fn quaternion_derivative(
    aircraft: &Aircraft,
    world: &World,
    t: f64,
    y: &IntegratorState,
    controls: &Controls<f64>,
) -> IntegratorState {
    derivative_and_dynamics(aircraft, world, t, y, controls).0
}

/// [`quaternion_derivative`] and the dynamics it comes from.
fn derivative_and_dynamics(
    aircraft: &Aircraft,
    world: &World,
    t: f64,
    y: &IntegratorState,
    controls: &Controls<f64>,
) -> (IntegratorState, Dynamics<f64>) {
    let k = kinematics(world, y);
    let (d, _) = evaluate(aircraft, world, t, y, &k, controls, None);
    let q_dot = attitude(y).derivative(&k.omega_earth);
    let mut dy = [0.0; INTEGRATOR_STATES];
    dy[..3].copy_from_slice(&d.velocity_dot);
    dy[3..6].copy_from_slice(&d.omega_dot);
    dy[6..10].copy_from_slice(&q_dot);
    dy[10..13].copy_from_slice(&k.navigation_rate);
    dy[13..].copy_from_slice(&d.internal_dot);
    (dy, d)
}

/// `y' = f(t, y, u, world)` of [`quaternion_derivative`] in the step's turbulence
/// `turbulence` (of the world's model; none in still air), its filters' states the last
/// of `y`.
pub fn turbulent_derivative(
    aircraft: &Aircraft,
    world: &World,
    turbulence: Option<&StepTurbulence>,
    t: f64,
    y: &TurbulentState,
    controls: &Controls<f64>,
) -> TurbulentState {
    let (body, filters) = y.split_at(INTEGRATOR_STATES);
    let body: &IntegratorState = body.try_into().expect("the aircraft's states");
    let mut dy = [0.0; INTEGRATOR_STATES + TURBULENCE_STATES];
    let Some(step) = turbulence else {
        dy[..INTEGRATOR_STATES]
            .copy_from_slice(&quaternion_derivative(aircraft, world, t, body, controls));
        return dy;
    };
    let filters = filters.try_into().expect("the filters' states");
    let k = kinematics(world, body);
    let (d, rates) = evaluate(
        aircraft,
        world,
        t,
        body,
        &k,
        controls,
        Some((step, filters)),
    );
    let q_dot = attitude(body).derivative(&k.omega_earth);
    dy[..3].copy_from_slice(&d.velocity_dot);
    dy[3..6].copy_from_slice(&d.omega_dot);
    dy[6..10].copy_from_slice(&q_dot);
    dy[10..13].copy_from_slice(&k.navigation_rate);
    dy[13..INTEGRATOR_STATES].copy_from_slice(&d.internal_dot);
    if let Some(rates) = rates {
        dy[INTEGRATOR_STATES..].copy_from_slice(&rates.state_rate);
    }
    dy
}

/// The controls at time `t`: the initial controls plus every input.
pub fn controls_at(initial: &Controls<f64>, inputs: &[Input], t: f64) -> Controls<f64> {
    let mut c = *initial;
    for input in inputs {
        let i = input.control.index();
        c.set_slot(i, c.slot(i) + input.shape.value(t));
    }
    c
}

/// Simulates from a state with initial controls (clamped to their limits as they move),
/// in still air in the aircraft's own gravity and atmosphere, over the ground of
/// [`default_ground`].
pub fn simulate(
    aircraft: &Aircraft,
    initial: &State<f64>,
    controls: &Controls<f64>,
    options: &Options,
) -> Result<TimeHistory, SimulationError> {
    simulate_with_ground(
        aircraft,
        initial,
        controls,
        options,
        default_ground(initial.altitude),
    )
}

/// [`simulate`] over the ground at elevation `ground` (m), or over none: then it stops
/// only at the bottom of the atmosphere model. A start below the ground is refused.
pub fn simulate_with_ground(
    aircraft: &Aircraft,
    initial: &State<f64>,
    controls: &Controls<f64>,
    options: &Options,
    ground: Option<f64>,
) -> Result<TimeHistory, SimulationError> {
    simulate_in(
        aircraft,
        &aircraft.world(),
        initial,
        controls,
        options,
        ground,
    )
}

/// Simulates from a state with initial controls (clamped to their limits as they move) in
/// a world (its gravity, atmosphere, wind and planet) over the ground at elevation
/// `ground` (m), or over none. The state's velocity and rates are relative to the Earth;
/// over a round Earth its rates are relative to inertial space
/// ([`World::inertial_rates`] converts), its Euler angles relative to the local NED frame,
/// its altitude the geodetic height at the world's latitude and longitude, and its
/// `north` and `east` must be 0 ([`earth`]).
pub fn simulate_in(
    aircraft: &Aircraft,
    world: &World,
    initial: &State<f64>,
    controls: &Controls<f64>,
    options: &Options,
    ground: Option<f64>,
) -> Result<TimeHistory, SimulationError> {
    aircraft.check_shape().map_err(SimulationError::Options)?;
    aircraft
        .check_round_earth_needs(world.planet)
        .map_err(SimulationError::Options)?;
    if !(options.dt > 0.0 && options.dt.is_finite()) {
        return Err(SimulationError::Options(format!(
            "the time step must be positive, got {} s",
            options.dt
        )));
    }
    if !(options.duration >= 0.0 && options.duration.is_finite()) {
        return Err(SimulationError::Options(format!(
            "the duration must be positive, got {} s",
            options.duration
        )));
    }
    if options.dt > options.duration && options.duration > 0.0 {
        return Err(SimulationError::Options(format!(
            "the time step {} s is longer than the duration {} s",
            options.dt, options.duration
        )));
    }
    let steps = (options.duration / options.dt).round();
    if steps > 10_000_000.0 {
        return Err(SimulationError::Options(format!(
            "{steps} steps is too many: use a larger --dt or a shorter --duration"
        )));
    }
    if (steps * options.dt - options.duration).abs() > 1e-6 * options.dt {
        return Err(SimulationError::Options(format!(
            "the duration {} s is not a whole number of time steps of {} s",
            options.duration, options.dt
        )));
    }
    let steps = steps as usize;
    if let Some(ground) = ground {
        if !ground.is_finite() {
            return Err(SimulationError::Options(format!(
                "the ground elevation must be finite, got {ground} m"
            )));
        }
        if initial.altitude < ground - GROUND_TOLERANCE {
            return Err(SimulationError::InitialState(format!(
                "the start at {} m is below the ground at {ground} m",
                initial.altitude
            )));
        }
    }
    if world.planet != Planet::Flat && (initial.north != 0.0 || initial.east != 0.0) {
        return Err(SimulationError::InitialState(
            "over a round Earth the start is at the world's latitude and longitude: its \
             north and east must be 0"
                .to_string(),
        ));
    }
    let unflyable = |y: &IntegratorState| unflyable(world, y, ground);
    if let Some(reason) = unflyable(&pack_in(world, initial)) {
        return Err(SimulationError::InitialState(
            Stop { time: 0.0, reason }.to_string(),
        ));
    }
    let control_at = |t: f64| {
        aircraft
            .controls
            .clamp(&controls_at(controls, &options.inputs, t))
    };
    let mut noise = world.turbulence.as_ref().map(|t| Noise::new(t.seed));
    // The turbulence over a step.
    fn step_of<'a>(world: &'a World, noise: &'a Option<Noise>) -> Option<StepTurbulence<'a>> {
        let model = world.turbulence.as_ref()?;
        Some(StepTurbulence::new(model, noise.as_ref()?))
    }
    let body = |y: &TurbulentState| -> IntegratorState { std::array::from_fn(|i| y[i]) };
    let filters = |y: &TurbulentState| -> [f64; TURBULENCE_STATES] {
        std::array::from_fn(|i| y[INTEGRATOR_STATES + i])
    };
    // A sample, the turbulence there, and in still air the state's rate there: the
    // first stage of the RK4 step from it (the same function at the same time, state
    // and controls), not evaluated twice.
    let sample = |t: f64, y: &TurbulentState, noise: &Option<Noise>| {
        let c = control_at(t);
        let x = body(y);
        let (x_f, step) = (filters(y), step_of(world, noise));
        let (d, gust, rate) = match &step {
            Some(s) => {
                let k = kinematics(world, &x);
                let (d, rates) = evaluate(aircraft, world, t, &x, &k, &c, Some((s, &x_f)));
                (d, rates.map(|r| r.velocity), None)
            }
            None => {
                let (dy, d) = derivative_and_dynamics(aircraft, world, t, &x, &c);
                let mut rate = [0.0; INTEGRATOR_STATES + TURBULENCE_STATES];
                rate[..INTEGRATOR_STATES].copy_from_slice(&dy);
                (d, None, Some(rate))
            }
        };
        let sample = Sample {
            time: t,
            state: unpack_in(world, &x),
            controls: c,
            outputs: outputs(aircraft, &d),
        };
        (sample, gust, earth_sample(world, &x), rate)
    };
    // The components RK4 steps: in still air the rigid body's and the aircraft's
    // internal states (the unused slots and the filters' have zero rates).
    let active = if world.turbulence.is_some() {
        INTEGRATOR_STATES + TURBULENCE_STATES
    } else {
        13 + aircraft.internal_count()
    };

    let mut y: TurbulentState = [0.0; INTEGRATOR_STATES + TURBULENCE_STATES];
    y[..INTEGRATOR_STATES].copy_from_slice(&pack_in(world, initial));
    let mut samples = Vec::with_capacity(steps + 1);
    let mut turbulence = Vec::new();
    let mut earth = Vec::new();
    if let Some(n) = &mut noise {
        n.prepare(0.0, 0.0);
    }
    let (first, gust, over, mut rate) = sample(0.0, &y, &noise);
    samples.push(first);
    turbulence.extend(gust);
    earth.extend(over);
    let mut trial_step = options.dt;
    let mut stop = None;
    let mut warnings = Vec::new();
    let mut reported = [false; 3];
    for i in 0..steps {
        let t = i as f64 * options.dt;
        let t_next = (i + 1) as f64 * options.dt;
        // Over the step the integrator sees the inputs on [t, t_next): at t_next itself
        // their limit from the left. An input that switches at a step boundary (a doublet
        // on the output grid) then switches exactly there; evaluated at t_next itself, the
        // new value would enter the step's last stage, a first-order error (for RK4, the
        // switch moved h/6 early).
        if let Some(n) = &mut noise {
            n.prepare(t, t_next);
        }
        let step = step_of(world, &noise);
        let mut rhs = |s: f64, y: &TurbulentState| {
            let s = if s >= t_next { t_next.next_down() } else { s };
            turbulent_derivative(aircraft, world, step.as_ref(), s, y, &control_at(s))
        };
        let next = match options.method {
            Method::Rk4 => {
                let k1 = rate.unwrap_or_else(|| rhs(t, &y));
                Some(integrators::rk4_step_from(
                    &mut rhs,
                    t,
                    &y,
                    &k1,
                    t_next - t,
                    active,
                ))
            }
            Method::DormandPrince(tol) => {
                integrators::dopri5(&mut rhs, t, &y, t_next, &mut trial_step, tol)
            }
        };
        let Some(mut next) = next else {
            stop = Some(Stop {
                time: t,
                reason: StopReason::StepCollapsed,
            });
            break;
        };
        normalize_quaternion(&mut next);
        if let Some(reason) = unflyable(&body(&next)).or_else(|| non_finite_filter(&next)) {
            stop = Some(Stop { time: t, reason });
            break;
        }
        y = next;
        let (s, gust, over, at_next) = sample(t_next, &y, &noise);
        rate = at_next;
        turbulence.extend(gust);
        earth.extend(over);
        for (i, violation) in range_violations(aircraft, &s).into_iter().enumerate() {
            if let Some(text) = violation {
                if !reported[i] {
                    reported[i] = true;
                    warnings.push(SimulationWarning::OutsideData {
                        time: t_next,
                        what: text,
                    });
                }
            }
        }
        samples.push(s);
    }
    let times: Vec<f64> = samples.iter().map(|s| s.time).collect();
    warnings.extend(
        clipped_controls(aircraft, controls, &options.inputs, &times)
            .into_iter()
            .map(SimulationWarning::Clipped),
    );
    Ok(TimeHistory {
        samples,
        stop,
        warnings,
        turbulence,
        earth,
    })
}

/// Which of alpha, beta and Mach lie outside the aerodynamic data at a sample.
fn range_violations(aircraft: &Aircraft, s: &Sample) -> [Option<String>; 3] {
    let range = aircraft.aerodynamics.data_range();
    let o = &s.outputs;
    [
        range.alpha_violation(o.alpha),
        range.beta_violation(o.beta),
        range.mach_violation(o.mach),
    ]
}

/// A turbulence filter state that stopped being finite.
fn non_finite_filter(y: &TurbulentState) -> Option<StopReason> {
    y[INTEGRATOR_STATES..]
        .iter()
        .position(|x| !x.is_finite())
        .map(|i| StopReason::NonFinite {
            state: format!("turbulence filter state {i}"),
        })
}

fn normalize_quaternion(y: &mut TurbulentState) {
    let n = (y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]).sqrt();
    for c in &mut y[6..10] {
        *c /= n;
    }
}

/// Why an integrator state cannot be flown on in `world`, if it cannot.
fn unflyable(world: &World, y: &IntegratorState, ground: Option<f64>) -> Option<StopReason> {
    if let Some(i) = y.iter().position(|x| !x.is_finite()) {
        let state = match i {
            0..=5 => STATE_NAMES[i].to_string(),
            6..=9 => "attitude quaternion".to_string(),
            10..=12 if world.planet != Planet::Flat => "position".to_string(),
            10..=12 => STATE_NAMES[i - 1].to_string(),
            _ => format!("internal state {}", i - 13),
        };
        return Some(StopReason::NonFinite { state });
    }
    let altitude = match world.planet {
        Planet::Flat => y[12],
        _ => kinematics(world, y).altitude,
    };
    if ground.is_some_and(|g| altitude < g - GROUND_TOLERANCE) {
        return Some(StopReason::Ground);
    }
    if !(MIN_ALTITUDE..=MAX_ALTITUDE).contains(&altitude) {
        return Some(StopReason::LeftAtmosphere { altitude });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::builtin;
    use crate::trim::{trim, Condition, TrimSpec};

    #[test]
    fn a_step_from_the_recorded_samples_dynamics_is_the_plain_rk4_step() {
        // The F-16 carries an internal state (its engine's power); pitched up by q from
        // its trim, with an elevator step, each sample must equal RK4 stepped from the
        // previous one with all five of its evaluations, to the bit.
        let a = builtin::get("f16").unwrap();
        let spec = TrimSpec {
            altitude: 3000.0,
            airspeed: 150.0,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let point = trim(&a, &spec).unwrap();
        assert_eq!(a.internal_count(), 1);
        let mut start = point.state;
        start.q += 0.05;
        let options = Options {
            duration: 0.5,
            dt: 0.01,
            method: Method::Rk4,
            inputs: vec![Input {
                control: Control::Elevator,
                shape: Shape::Step {
                    amplitude: 0.02,
                    start: 0.1,
                },
            }],
        };
        let history = simulate(&a, &start, &point.controls, &options).unwrap();
        assert_eq!(history.samples.len(), 51);
        let world = a.world();
        let mut y = pack(&start);
        for (i, sample) in history.samples.iter().enumerate().skip(1) {
            let (t, t_next) = ((i - 1) as f64 * 0.01, i as f64 * 0.01);
            let mut f = |s: f64, y: &IntegratorState| {
                let s = if s >= t_next { t_next.next_down() } else { s };
                let c = a
                    .controls
                    .clamp(&controls_at(&point.controls, &options.inputs, s));
                quaternion_derivative(&a, &world, s, y, &c)
            };
            y = integrators::rk4_step(&mut f, t, &y, t_next - t);
            let n = (y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]).sqrt();
            y[6..10].iter_mut().for_each(|c| *c /= n);
            assert_eq!(sample.state, unpack(&y), "sample {i}");
        }
    }
}
