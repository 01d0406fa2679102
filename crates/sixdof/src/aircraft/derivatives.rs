//! Aerodynamics from constant nondimensional stability and control derivatives, the
//! textbook model of theory.md ("Aerodynamics from nondimensional derivatives"):
//!
//! ```text
//! C_L = C_L0 + C_La a + C_Lad (a' c/2V) + C_Lq (q c/2V) + C_Lde de + C_Lu (V - V_ref)/V_ref
//! C_D = C_D0 + C_Da a + k C_L*^2 + C_Du (V - V_ref)/V_ref
//! C_m = C_m0 + C_ma a + C_mad (a' c/2V) + C_mq (q c/2V) + C_mde de + C_mu (V - V_ref)/V_ref
//! C_Y, C_l, C_n = C_b beta + C_p (p b/2V) + C_r (r b/2V) + C_da da + C_dr dr
//! ```
//!
//! and each coefficient adds `C_x,c c` for every further control `c` it names (flaps,
//! speed brake: per rad, or per unit of a fraction).
//!
//! Lift and drag act in the stability axes of the current alpha (`X_s = -D`, `Z_s = -L`),
//! the side force along body y. The roll and yaw moment derivatives, and the rates `p`,
//! `r` they multiply, are in the stability axes of the current alpha unless the data say
//! `lateral_axes = "body"`. `C_L*` in the drag polar is the lift coefficient without its
//! `alpha'` term: that term is the unsteady lift of the tail's downwash lag, not wing
//! lift, and leaving it out keeps the loads affine in `alpha'` so that the equations of
//! motion solve for `alpha'` exactly.

use super::{ControlSet, FlightState, ForceModel, Geometry, Loads};
use crate::frames::stability_to_body_sin_cos;
use crate::scalar::Scalar;
use crate::state::Controls;

/// Lift or pitching-moment coefficient derivatives (per rad; rates with c/2V).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LongitudinalCoefficients {
    /// Value at zero alpha, zero controls, reference speed.
    pub zero: f64,
    /// Per rad of alpha.
    pub alpha: f64,
    /// Per unit `alpha' c / 2V`.
    pub alpha_dot: f64,
    /// Per unit `q c / 2V`.
    pub q: f64,
    /// Per rad of elevator.
    pub elevator: f64,
    /// Per unit `(V - V_ref) / V_ref`.
    pub u: f64,
    /// Per unit of each further control: `(slot in Controls, derivative)`.
    pub controls: Vec<(usize, f64)>,
}

/// `base + sum c_i C_i` over the further controls of a coefficient.
fn further<T: Scalar>(base: T, terms: &[(usize, f64)], controls: &Controls<T>) -> T {
    terms
        .iter()
        .fold(base, |sum, &(slot, d)| sum + controls.slot(slot) * d)
}

/// Drag coefficient: `C_D = zero + alpha a + k C_L*^2 + u (V - V_ref)/V_ref`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DragCoefficients {
    /// Value at zero alpha and zero lift.
    pub zero: f64,
    /// Per rad of alpha.
    pub alpha: f64,
    /// Induced-drag factor of the polar, per unit `C_L^2`.
    pub k: f64,
    /// Per unit `(V - V_ref) / V_ref`.
    pub u: f64,
    /// Per unit of each further control: `(slot in Controls, derivative)`.
    pub controls: Vec<(usize, f64)>,
}

/// Side-force, rolling- or yawing-moment coefficient derivatives (per rad; rates with b/2V).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LateralCoefficients {
    /// Per rad of sideslip.
    pub beta: f64,
    /// Per unit `p b / 2V`.
    pub p: f64,
    /// Per unit `r b / 2V`.
    pub r: f64,
    /// Per rad of aileron.
    pub aileron: f64,
    /// Per rad of rudder.
    pub rudder: f64,
    /// Per unit of each further control: `(slot in Controls, derivative)`.
    pub controls: Vec<(usize, f64)>,
}

/// The axes the rolling and yawing moment derivatives are given in.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum LateralAxes {
    /// Stability axes of the current alpha (most data sets).
    #[default]
    Stability,
    /// Body axes.
    Body,
}

/// The derivative model's data.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DerivativeAerodynamics {
    /// The speed the `u` derivatives refer to, m/s.
    pub reference_speed: f64,
    /// Axes of the lateral-directional moment data.
    pub lateral_axes: LateralAxes,
    /// Alpha range over which the data hold, rad.
    pub alpha_range: [f64; 2],
    /// Lift coefficient.
    pub lift: LongitudinalCoefficients,
    /// Drag coefficient.
    pub drag: DragCoefficients,
    /// Side-force coefficient.
    pub side: LateralCoefficients,
    /// Rolling-moment coefficient.
    pub roll: LateralCoefficients,
    /// Pitching-moment coefficient.
    pub pitch: LongitudinalCoefficients,
    /// Yawing-moment coefficient.
    pub yaw: LateralCoefficients,
}

impl DerivativeAerodynamics {
    /// Sideslip up to which constant derivatives are taken to hold, rad (20 deg: the
    /// files give no limit, and beyond it fin stall makes any linear model fiction).
    pub fn beta_limit(&self) -> f64 {
        20f64.to_radians()
    }

    /// Mach number up to which the data are used: the model has no compressibility
    /// terms, so past Mach 0.95 it is fiction for any airframe.
    pub fn mach_limit(&self) -> f64 {
        0.95
    }
}

impl DerivativeAerodynamics {
    /// The model in a few lines for people (angles in degrees, derivatives per rad).
    pub fn describe(&self, controls: &ControlSet) -> Vec<String> {
        let mut lines = vec![
            format!(
                "aerodynamics: nondimensional derivatives per rad, lateral moments in {} axes",
                self.lateral_axes
            ),
            format!("  reference speed {:.3} m/s", self.reference_speed),
            format!(
                "  alpha range     {:.1} to {:.1} deg",
                self.alpha_range[0].to_degrees(),
                self.alpha_range[1].to_degrees()
            ),
        ];
        let l = &self.lift;
        lines.push(format!(
            "  C_L  zero {:+.4}  alpha {:+.4}  alpha_dot {:+.4}  q {:+.4}  elevator {:+.4}  u {:+.4}",
            l.zero, l.alpha, l.alpha_dot, l.q, l.elevator, l.u
        ));
        let c = &self.drag;
        lines.push(format!(
            "  C_D  zero {:+.4}  alpha {:+.4}  k {:+.4}  u {:+.4}",
            c.zero, c.alpha, c.k, c.u
        ));
        let p = &self.pitch;
        lines.push(format!(
            "  C_m  zero {:+.4}  alpha {:+.4}  alpha_dot {:+.4}  q {:+.4}  elevator {:+.4}  u {:+.4}",
            p.zero, p.alpha, p.alpha_dot, p.q, p.elevator, p.u
        ));
        for (label, c) in [("C_Y", &self.side), ("C_l", &self.roll), ("C_n", &self.yaw)] {
            lines.push(format!(
                "  {label}  beta {:+.4}  p {:+.4}  r {:+.4}  aileron {:+.4}  rudder {:+.4}",
                c.beta, c.p, c.r, c.aileron, c.rudder
            ));
        }
        let further: Vec<String> = [
            ("C_L", &self.lift.controls),
            ("C_D", &self.drag.controls),
            ("C_m", &self.pitch.controls),
            ("C_Y", &self.side.controls),
            ("C_l", &self.roll.controls),
            ("C_n", &self.yaw.controls),
        ]
        .iter()
        .flat_map(|(label, terms)| {
            terms.iter().map(move |(slot, value)| {
                let name = controls
                    .defs()
                    .iter()
                    .find(|d| d.slot() == *slot)
                    .map_or("?", |d| d.name.as_str());
                format!("{label} {name} {value:+.4}")
            })
        })
        .collect();
        if !further.is_empty() {
            lines.push(format!("  further controls: {}", further.join(", ")));
        }
        lines
    }
}

impl LateralCoefficients {
    fn eval<T: Scalar>(&self, beta: T, p_hat: T, r_hat: T, controls: &Controls<T>) -> T {
        let base = beta * self.beta
            + p_hat * self.p
            + r_hat * self.r
            + controls.aileron * self.aileron
            + controls.rudder * self.rudder;
        further(base, &self.controls, controls)
    }
}

impl ForceModel for DerivativeAerodynamics {
    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        _internal: &[T],
    ) -> Loads<T> {
        let Geometry {
            wing_area,
            span,
            chord,
        } = *geometry;
        let (v, alpha) = (flight.airspeed, flight.alpha);
        let [p, q, r] = flight.omega;
        let sin_cos_alpha = alpha.sin_cos();
        let (sa, ca) = sin_cos_alpha;
        let (p_lat, r_lat) = match self.lateral_axes {
            LateralAxes::Stability => (p * ca + r * sa, r * ca - p * sa),
            LateralAxes::Body => (p, r),
        };
        let half_over_v = flight.half_over_airspeed();
        let half_span_over_v = half_over_v * span;
        let half_chord_over_v = half_over_v * chord;
        let (p_hat, q_hat, r_hat) = (
            p_lat * half_span_over_v,
            q * half_chord_over_v,
            r_lat * half_span_over_v,
        );
        let speed_ratio = v / self.reference_speed - 1.0;
        let de = controls.elevator;

        let static_lift = |c: &LongitudinalCoefficients| {
            let base = alpha * c.alpha + q_hat * c.q + de * c.elevator + speed_ratio * c.u + c.zero;
            further(base, &c.controls, controls)
        };
        let c_lift = static_lift(&self.lift);
        let c_drag = further(
            alpha * self.drag.alpha
                + c_lift * c_lift * self.drag.k
                + speed_ratio * self.drag.u
                + self.drag.zero,
            &self.drag.controls,
            controls,
        );
        let c_pitch = static_lift(&self.pitch);
        let beta = flight.beta;
        let c_side = self.side.eval(beta, p_hat, r_hat, controls);
        let c_roll = self.roll.eval(beta, p_hat, r_hat, controls);
        let c_yaw = self.yaw.eval(beta, p_hat, r_hat, controls);

        let qs = flight.dynamic_pressure * wing_area;
        let force_stability = [-(qs * c_drag), qs * c_side, -(qs * c_lift)];
        let lateral_moments = [qs * c_roll * span, T::zero(), qs * c_yaw * span];
        let lateral_body = match self.lateral_axes {
            LateralAxes::Stability => stability_to_body_sin_cos(sin_cos_alpha, &lateral_moments),
            LateralAxes::Body => lateral_moments,
        };
        let lift_per_alpha_dot = qs * half_chord_over_v * self.lift.alpha_dot;
        Loads {
            force: stability_to_body_sin_cos(sin_cos_alpha, &force_stability),
            moment: [lateral_body[0], qs * c_pitch * chord, lateral_body[2]],
            force_per_alpha_dot: stability_to_body_sin_cos(
                sin_cos_alpha,
                &[T::zero(), T::zero(), -lift_per_alpha_dot],
            ),
            moment_per_alpha_dot: [
                T::zero(),
                qs * half_chord_over_v * (self.pitch.alpha_dot * chord),
                T::zero(),
            ],
        }
    }
}
