//! The nonlinear 6-DOF equations of motion of theory.md, generic over [`Scalar`].
//!
//! Force equations in body axes (Newton's law with the Coriolis terms):
//!
//! ```text
//! u' = X/m - g sin(theta)          - q w + r v
//! v' = Y/m + g cos(theta) sin(phi) - r u + p w
//! w' = Z/m + g cos(theta) cos(phi) - p v + q u
//! ```
//!
//! Moment equations with the product of inertia `Ixz` and rotor angular momentum `h`
//! (`M = dH/dt|body + omega x H`, `H = I omega + h`):
//!
//! ```text
//! L = Ixx p' - Ixz r' + (Izz - Iyy) q r - Ixz p q + (q h_z - r h_y)
//! M = Iyy q' + (Ixx - Izz) p r + Ixz (p^2 - r^2) + (r h_x - p h_z)
//! N = -Ixz p' + Izz r' + (Iyy - Ixx) p q + Ixz q r + (p h_y - q h_x)
//! ```
//!
//! solved together for `p'` and `r'`. The loads may depend on `alpha'` (affine, see
//! [`Loads`]); with `alpha' = (u w' - w u') / (u^2 + w^2)` that makes the force
//! equations implicit, and they are solved for `alpha'` exactly.
//!
//! Kinematics close the system: Euler-angle rates and flat-Earth navigation
//! ([`rhs`]), or quaternion rates in the simulator. The vehicle moves relative to the
//! Earth; its air data come from its motion relative to the air mass of the
//! [`World`] (`crate::world`).

use crate::aircraft::{Aircraft, FlightState, Loads, Place, RATE_TERMS_MIN_AIRSPEED};
use crate::atmosphere::Atmosphere;
use crate::frames::{
    air_angles, body_to_wind_dcm, dcm_to_euler, euler_to_dcm, mul_transpose, Mat3, Vec3,
};
use crate::scalar::Scalar;
use crate::state::{Controls, State, MAX_INTERNAL_STATES};
use crate::world::{AirRelative, Position, World};

/// What the dynamic equations give at one instant.
#[derive(Debug, Clone, Copy)]
pub struct Dynamics<T> {
    /// `[u', v', w']`, m/s^2.
    pub velocity_dot: Vec3<T>,
    /// `[p', q', r']`, rad/s^2.
    pub omega_dot: Vec3<T>,
    /// `alpha'`, rad/s.
    pub alpha_dot: T,
    /// Internal-state derivatives.
    pub internal_dot: [T; MAX_INTERNAL_STATES],
    /// Air data at this instant.
    pub flight: FlightState<T>,
    /// Total aerodynamic and propulsive force `[X, Y, Z]`, `alpha'` part included, N.
    pub force: Vec3<T>,
    /// Total moment `[L, M, N]` about the CG, `alpha'` part included, N m.
    pub moment: Vec3<T>,
}

/// The air data of a body-axis velocity at an altitude and attitude (Euler angles, rad),
/// in the aircraft's own atmosphere.
pub fn flight_state<T: Scalar>(
    aircraft: &Aircraft,
    velocity: &Vec3<T>,
    omega: &Vec3<T>,
    altitude: T,
    attitude: &Vec3<T>,
) -> FlightState<T> {
    air_data(
        &aircraft.environment.atmosphere,
        velocity,
        omega,
        altitude,
        attitude,
    )
}

/// The air data of an air-relative body-axis velocity (m/s) and rates (rad/s) at an
/// altitude (m), with the attitude (Euler angles, rad) the force models may read.
pub fn air_data<T: Scalar>(
    atmosphere: &Atmosphere,
    velocity: &Vec3<T>,
    omega: &Vec3<T>,
    altitude: T,
    attitude: &Vec3<T>,
) -> FlightState<T> {
    let (airspeed, alpha, beta) = air_angles(velocity[0], velocity[1], velocity[2]);
    let air = atmosphere.at(altitude);
    FlightState {
        airspeed,
        alpha,
        beta,
        omega: *omega,
        altitude,
        density: air.density,
        speed_of_sound: air.speed_of_sound,
        dynamic_pressure: air.density * airspeed * airspeed * 0.5,
        attitude: *attitude,
        place: Place::zero(),
    }
}

/// The motion at one instant as the dynamic equations take it, body axes.
#[derive(Debug, Clone, Copy)]
pub struct Motion<T> {
    /// Velocity relative to the (inertial) flat Earth, m/s.
    pub velocity: Vec3<T>,
    /// Body rates relative to inertial space, rad/s.
    pub omega: Vec3<T>,
    /// The motion relative to the air mass, which the force models see.
    pub air: AirRelative<T>,
    /// The gravity vector `C_bn [0, 0, g]`, m/s^2.
    pub gravity: Vec3<T>,
    /// Altitude, m.
    pub altitude: T,
    /// Euler angles `[phi, theta, psi]`, rad.
    pub attitude: Vec3<T>,
    /// Where the vehicle is, for a force model that reads it ([`Aircraft::reads_place`]);
    /// zero elsewhere.
    pub place: Place<T>,
}

impl<T: Scalar> Motion<T> {
    /// The motion in still air: relative to the air as to the Earth.
    pub fn still_air(
        velocity: Vec3<T>,
        omega: Vec3<T>,
        gravity: Vec3<T>,
        altitude: T,
        attitude: Vec3<T>,
    ) -> Self {
        Self {
            velocity,
            omega,
            attitude,
            air: AirRelative {
                velocity,
                omega,
                velocity_rate_offset: [T::zero(); 3],
            },
            gravity,
            altitude,
            place: Place::zero(),
        }
    }
}

/// The gravity vector in body axes, `C_bn [0, 0, g]`, m/s^2.
pub fn gravity_body<T: Scalar>(c_bn: &Mat3<T>, g: f64) -> Vec3<T> {
    [c_bn[0][2] * g, c_bn[1][2] * g, c_bn[2][2] * g]
}

/// Flat-Earth navigation: `[north', east', altitude']` (m/s) of a body-axis velocity,
/// `[north', east', down'] = C_bn^T [u, v, w]`, `altitude' = -down'`.
pub fn navigation<T: Scalar>(c_bn: &Mat3<T>, velocity: &Vec3<T>) -> Vec3<T> {
    let [north, east, down] = mul_transpose(c_bn, velocity);
    [north, east, -down]
}

/// Translational and rotational accelerations from the force and moment equations, with
/// the air data from the air-relative motion in `atmosphere`. The inertial velocity and
/// rates carry the Coriolis terms; `alpha'` is the rate of the air-relative angle of
/// attack.
pub fn dynamics<T: Scalar>(
    aircraft: &Aircraft,
    atmosphere: &Atmosphere,
    motion: &Motion<T>,
    internal: &[T; MAX_INTERNAL_STATES],
    controls: &Controls<T>,
) -> Dynamics<T> {
    dynamics_with(aircraft, atmosphere, motion, internal, controls, false).0
}

/// [`dynamics`], and where `residuals`, what trim asks to vanish for each internal state
/// ([`Aircraft::internal_residuals`]) from the same evaluation of the force models
/// (else zeros).
fn dynamics_with<T: Scalar>(
    aircraft: &Aircraft,
    atmosphere: &Atmosphere,
    motion: &Motion<T>,
    internal: &[T; MAX_INTERNAL_STATES],
    controls: &Controls<T>,
    residuals: bool,
) -> (Dynamics<T>, [T; MAX_INTERNAL_STATES]) {
    let air = &motion.air;
    let flight = FlightState {
        place: motion.place,
        ..air_data(
            atmosphere,
            &air.velocity,
            &air.omega,
            motion.altitude,
            &motion.attitude,
        )
    };
    let (loads, internal_dot, internal_residuals) = if residuals {
        aircraft.loads_internal_derivatives_and_residuals(&flight, controls, internal)
    } else {
        let (loads, rates) = aircraft.loads_and_internal_derivatives(&flight, controls, internal);
        (loads, rates, [T::zero(); MAX_INTERNAL_STATES])
    };
    let inv_mass = 1.0 / aircraft.mass.mass;
    let [u, v, w] = motion.velocity;
    let [p, q, r] = motion.omega;
    let gravity = &motion.gravity;

    // Force equations without the alpha' part: a = a0 + (F_ad / m) alpha'.
    let a0 = [
        loads.force[0] * inv_mass + gravity[0] - q * w + r * v,
        loads.force[1] * inv_mass + gravity[1] - r * u + p * w,
        loads.force[2] * inv_mass + gravity[2] - p * v + q * u,
    ];
    let alpha_dot = solve_alpha_dot(&loads, &a0, air, inv_mass);
    let force = combine(&loads.force, &loads.force_per_alpha_dot, alpha_dot);
    let moment = combine(&loads.moment, &loads.moment_per_alpha_dot, alpha_dot);
    let velocity_dot = [
        a0[0] + loads.force_per_alpha_dot[0] * inv_mass * alpha_dot,
        a0[1] + loads.force_per_alpha_dot[1] * inv_mass * alpha_dot,
        a0[2] + loads.force_per_alpha_dot[2] * inv_mass * alpha_dot,
    ];
    let d = Dynamics {
        velocity_dot,
        omega_dot: angular_acceleration(aircraft, &motion.omega, &moment),
        alpha_dot,
        internal_dot,
        flight,
        force,
        moment,
    };
    (d, internal_residuals)
}

/// `alpha'` of the air-relative velocity `[u, v, w]`, `alpha' = (u w' - w u') / (u^2 + w^2)`,
/// with its rates `v_air' = a0 + offset + (F_ad / m) alpha'` affine in it:
/// `alpha' = (u b_w - w b_u) / (u^2 + w^2 - (u Z_ad - w X_ad) / m)`, `b = a0 + offset`.
///
/// Below [`RATE_TERMS_MIN_AIRSPEED`] of air-relative velocity in the plane of symmetry (so
/// at rest, where alpha is defined as 0 by [`air_angles`]) `alpha' = 0`: there it would be
/// of order `g / V`, beyond 1e6 rad/s, and its derivatives beyond any `f64`; it enters the
/// loads through `alpha' c / 2V`, taken as 0 there too
/// ([`crate::aircraft::FlightState::half_over_airspeed`]).
fn solve_alpha_dot<T: Scalar>(
    loads: &Loads<T>,
    a0: &Vec3<T>,
    air: &AirRelative<T>,
    inv_mass: f64,
) -> T {
    let [u, _, w] = air.velocity;
    if u.re().hypot(w.re()) < RATE_TERMS_MIN_AIRSPEED {
        return T::zero();
    }
    let offset = &air.velocity_rate_offset;
    let (b_u, b_w) = (a0[0] + offset[0], a0[2] + offset[2]);
    let vxz2 = u * u + w * w;
    let coupling = (u * loads.force_per_alpha_dot[2] - w * loads.force_per_alpha_dot[0]) * inv_mass;
    (u * b_w - w * b_u) / (vxz2 - coupling)
}

fn combine<T: Scalar>(base: &Vec3<T>, per: &Vec3<T>, x: T) -> Vec3<T> {
    [
        base[0] + per[0] * x,
        base[1] + per[1] * x,
        base[2] + per[2] * x,
    ]
}

/// `[p', q', r']` from the moment equations (module docs), with `L` and `N` solved
/// together through `Ixz`.
pub fn angular_acceleration<T: Scalar>(
    aircraft: &Aircraft,
    omega: &Vec3<T>,
    moment: &Vec3<T>,
) -> Vec3<T> {
    let m = &aircraft.mass;
    let [p, q, r] = *omega;
    let [hx, hy, hz] = m.rotor_momentum;
    // Right-hand sides: Ixx p' - Ixz r' = a, Iyy q' = b, -Ixz p' + Izz r' = c.
    let a = moment[0] - q * r * (m.izz - m.iyy) + p * q * m.ixz - (q * hz - r * hy);
    let b = moment[1] - p * r * (m.ixx - m.izz) - (p * p - r * r) * m.ixz - (r * hx - p * hz);
    let c = moment[2] - p * q * (m.iyy - m.ixx) - q * r * m.ixz - (p * hy - q * hx);
    // The reciprocals depend on the inertias alone, so they are computed while the
    // moments are, not after them.
    let inv_det = 1.0 / (m.ixx * m.izz - m.ixz * m.ixz);
    let inv_iyy = 1.0 / m.iyy;
    [
        (a * m.izz + c * m.ixz) * inv_det,
        b * inv_iyy,
        (a * m.ixz + c * m.ixx) * inv_det,
    ]
}

/// `x' = f(x, u)` in still air, in the aircraft's own gravity and atmosphere: [`rhs`] at
/// `t = 0` in a calm [`World`] made of them.
pub fn state_derivative<T: Scalar>(
    aircraft: &Aircraft,
    x: &State<T>,
    controls: &Controls<T>,
) -> State<T> {
    state_derivative_and_dynamics(aircraft, x, controls).0
}

/// [`state_derivative`], and the [`Dynamics`] it was computed from (forces, air data).
pub fn state_derivative_and_dynamics<T: Scalar>(
    aircraft: &Aircraft,
    x: &State<T>,
    controls: &Controls<T>,
) -> (State<T>, Dynamics<T>) {
    rhs_and_dynamics(aircraft, &aircraft.world(), 0.0, x, controls)
}

/// [`state_derivative_and_dynamics`], and what trim asks to vanish for each internal
/// state ([`Aircraft::internal_residuals`]), all from one evaluation of the force models.
pub fn state_derivative_dynamics_and_residuals<T: Scalar>(
    aircraft: &Aircraft,
    x: &State<T>,
    controls: &Controls<T>,
) -> (State<T>, Dynamics<T>, [T; MAX_INTERNAL_STATES]) {
    rhs_with(aircraft, &aircraft.world(), 0.0, x, controls, true)
}

/// `x' = f(t, x, u, world)` with Euler-angle kinematics and flat-Earth navigation:
///
/// ```text
/// phi'   = p + (q sin(phi) + r cos(phi)) tan(theta)
/// theta' = q cos(phi) - r sin(phi)
/// psi'   = (q sin(phi) + r cos(phi)) / cos(theta)
/// [north', east', down'] = C_bn^T [u, v, w],  altitude' = -down'
/// ```
///
/// `u v w` and `p q r` are relative to the Earth; the force models see them relative to
/// the air mass of `world` ([`World::air_relative`]).
pub fn rhs<T: Scalar>(
    aircraft: &Aircraft,
    world: &World,
    t: f64,
    x: &State<T>,
    controls: &Controls<T>,
) -> State<T> {
    rhs_and_dynamics(aircraft, world, t, x, controls).0
}

/// [`rhs`], and the [`Dynamics`] it was computed from (forces, air data).
pub fn rhs_and_dynamics<T: Scalar>(
    aircraft: &Aircraft,
    world: &World,
    t: f64,
    x: &State<T>,
    controls: &Controls<T>,
) -> (State<T>, Dynamics<T>) {
    let (derivative, d, _) = rhs_with(aircraft, world, t, x, controls, false);
    (derivative, d)
}

/// [`rhs_and_dynamics`], and where `residuals`, trim's residuals of the internal states
/// ([`dynamics_with`]).
fn rhs_with<T: Scalar>(
    aircraft: &Aircraft,
    world: &World,
    t: f64,
    x: &State<T>,
    controls: &Controls<T>,
    residuals: bool,
) -> (State<T>, Dynamics<T>, [T; MAX_INTERNAL_STATES]) {
    let dcm = euler_to_dcm(x.phi, x.theta, x.psi);
    let velocity = [x.u, x.v, x.w];
    let omega = [x.p, x.q, x.r];
    let position_rate = navigation(&dcm, &velocity);
    let position = Position::new(x.north, x.east, x.altitude);
    let motion = Motion {
        velocity,
        omega,
        air: world.air_relative(t, &position, &position_rate, &dcm, &velocity, &omega),
        gravity: gravity_body(&dcm, world.gravity),
        altitude: x.altitude,
        attitude: [x.phi, x.theta, x.psi],
        place: Place {
            north: x.north,
            east: x.east,
            latitude: T::cst(world.latitude),
            longitude: T::cst(world.longitude),
        },
    };
    let (d, internal_residuals) = dynamics_with(
        aircraft,
        &world.atmosphere,
        &motion,
        &x.internal,
        controls,
        residuals,
    );
    let [phi_dot, theta_dot, psi_dot] = euler_rates(x.phi, x.theta, &omega);
    let derivative = State {
        u: d.velocity_dot[0],
        v: d.velocity_dot[1],
        w: d.velocity_dot[2],
        p: d.omega_dot[0],
        q: d.omega_dot[1],
        r: d.omega_dot[2],
        phi: phi_dot,
        theta: theta_dot,
        psi: psi_dot,
        north: position_rate[0],
        east: position_rate[1],
        altitude: position_rate[2],
        internal: d.internal_dot,
    };
    (derivative, d, internal_residuals)
}

/// Euler-angle rates `[phi', theta', psi']` of a frame with Euler angles `phi`, `theta`
/// turning at `[p, q, r]` (its own components), rad/s:
///
/// ```text
/// phi'   = p + (q sin(phi) + r cos(phi)) tan(theta)
/// theta' = q cos(phi) - r sin(phi)
/// psi'   = (q sin(phi) + r cos(phi)) / cos(theta)
/// ```
pub fn euler_rates<T: Scalar>(phi: T, theta: T, omega: &Vec3<T>) -> Vec3<T> {
    let [p, q, r] = *omega;
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let q_sf_r_cf = q * sf + r * cf;
    [p + q_sf_r_cf * st / ct, q * cf - r * sf, q_sf_r_cf / ct]
}

/// Normal load factor of a [`Dynamics`]: the aerodynamic and propulsive force along
/// the wind axes' -z, per unit weight (see [`Outputs::load_factor`]).
pub fn load_factor<T: Scalar>(aircraft: &Aircraft, d: &Dynamics<T>) -> T {
    let wind = body_to_wind_dcm(d.flight.alpha, d.flight.beta);
    let force_z_wind = wind[2][0] * d.force[0] + wind[2][1] * d.force[1] + wind[2][2] * d.force[2];
    -force_z_wind / aircraft.weight()
}

/// Derived quantities an engineer reads beside the state.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// Angle of attack, rad.
    pub alpha: f64,
    /// Sideslip, rad.
    pub beta: f64,
    /// True airspeed, m/s.
    pub airspeed: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure, Pa.
    pub dynamic_pressure: f64,
    /// Normal load factor: aerodynamic plus propulsive force along the wind axes' -z
    /// (perpendicular to the velocity, in the plane of symmetry), per unit weight.
    /// 1 in level flight, `1/cos(phi)` in a level coordinated turn.
    pub load_factor: f64,
    /// Lateral load factor: force along body y per unit weight.
    pub lateral_load_factor: f64,
    /// Rate of change of alpha, rad/s.
    pub alpha_dot: f64,
}

/// The [`Outputs`] of a dynamics evaluation.
pub fn outputs(aircraft: &Aircraft, d: &Dynamics<f64>) -> Outputs {
    let f = &d.flight;
    let weight = aircraft.weight();
    Outputs {
        alpha: f.alpha,
        beta: f.beta,
        airspeed: f.airspeed,
        mach: f.mach(),
        dynamic_pressure: f.dynamic_pressure,
        load_factor: load_factor(aircraft, d),
        lateral_load_factor: d.force[1] / weight,
        alpha_dot: d.alpha_dot,
    }
}

/// The [`Outputs`] at a state (Euler-angle form).
pub fn state_outputs(aircraft: &Aircraft, x: &State<f64>, controls: &Controls<f64>) -> Outputs {
    outputs(
        aircraft,
        &state_derivative_and_dynamics(aircraft, x, controls).1,
    )
}

/// Flight-path angles of a state: `(gamma, chi, mu)`, the Euler angles 3-2-1 of the
/// wind axes from NED (flight-path angle, track angle, bank angle of the lift), rad.
pub fn flight_path_angles<T: Scalar>(x: &State<T>) -> (T, T, T) {
    let (_, alpha, beta) = air_angles(x.u, x.v, x.w);
    let c_bn = euler_to_dcm(x.phi, x.theta, x.psi);
    let c_wb = body_to_wind_dcm(alpha, beta);
    let c_wn: [[T; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).fold(T::zero(), |s, k| s + c_wb[i][k] * c_bn[k][j]))
    });
    let (mu, gamma, chi) = dcm_to_euler(&c_wn);
    (gamma, chi, mu)
}
