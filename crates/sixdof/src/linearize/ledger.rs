//! The derivative ledger: dimensional stability and control derivatives per unit mass or
//! inertia (theory.md, "Notation"), in the stability axes of a trim point:
//!
//! ```text
//! X_() = (1/m) dX/d()    Y_() = (1/m) dY/d()    Z_() = (1/m) dZ/d()
//! L_() = (1/Ixx) dL/d()  M_() = (1/Iyy) dM/d()  N_() = (1/Izz) dN/d()
//! ```
//!
//! each obtained by differentiating the aircraft's aerodynamic and propulsive loads
//! (dual numbers) with respect to the stability-axis motion variables and the controls.
//! Gravity and the inertial terms are not in `X..N`: the state-space formulas add them.
//! Internal states (an engine's power lag) are taken in equilibrium with the controls,
//! so a throttle derivative is the quasi-steady thrust response.
//! `Ixx`, `Izz`, `Ixz` are the stability-axis inertias.

use num_dual::DualSVec64;

use crate::aircraft::Aircraft;
use crate::eom::flight_state;
use crate::frames::{
    body_to_stability, matmul, stability_to_body, stability_to_body_dcm, transpose,
};
use crate::state::Controls;
use crate::trim::TrimPoint;

/// The reference condition of the derivatives.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Trim airspeed along stability x, m/s.
    pub u0: f64,
    /// Trim pitch angle of the stability axes (the flight-path angle in wings-level
    /// flight), rad.
    pub theta0: f64,
    /// Gravity, m/s^2.
    pub g: f64,
    /// Stability-axis roll inertia, kg m^2.
    pub ixx: f64,
    /// Pitch inertia, kg m^2.
    pub iyy: f64,
    /// Stability-axis yaw inertia, kg m^2.
    pub izz: f64,
    /// Stability-axis product of inertia `integral of x z dm`, kg m^2.
    pub ixz: f64,
}

/// Dimensional derivatives (module docs). Names follow theory.md: `z_wdot` is
/// `Z_w'`, `de da dr dt` are elevator, aileron, rudder and throttle.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub struct DimensionalDerivatives {
    pub x_u: f64,
    pub x_w: f64,
    pub x_de: f64,
    pub x_dt: f64,
    pub z_u: f64,
    pub z_w: f64,
    pub z_wdot: f64,
    pub z_q: f64,
    pub z_de: f64,
    pub z_dt: f64,
    pub m_u: f64,
    pub m_w: f64,
    pub m_wdot: f64,
    pub m_q: f64,
    pub m_de: f64,
    pub m_dt: f64,
    pub y_v: f64,
    pub y_p: f64,
    pub y_r: f64,
    pub y_da: f64,
    pub y_dr: f64,
    pub l_v: f64,
    pub l_p: f64,
    pub l_r: f64,
    pub l_da: f64,
    pub l_dr: f64,
    pub n_v: f64,
    pub n_p: f64,
    pub n_r: f64,
    pub n_da: f64,
    pub n_dr: f64,
    /// `X_q`, which the seed's model neglects.
    pub x_q: f64,
    /// `X_w'`, which the seed's model neglects.
    pub x_wdot: f64,
    /// The reference condition (u0, theta0, g, inertias).
    pub reference: Reference,
}

/// One ledger entry: name, value, SI unit.
pub type Entry = (&'static str, f64, &'static str);

/// Number of differentiation directions: u v w p q r (stability axes) and 4 controls.
const ND: usize = 10;

impl DimensionalDerivatives {
    /// The derivatives of an aircraft at a trim point.
    pub fn of_aircraft(aircraft: &Aircraft, point: &TrimPoint) -> Self {
        let alpha0 = point.outputs.alpha;
        let x = &point.state;
        let vs = body_to_stability(alpha0, &[x.u, x.v, x.w]);
        let ws = body_to_stability(alpha0, &[x.p, x.q, x.r]);
        let c = point.controls.to_array();
        let z0 = [
            vs[0], vs[1], vs[2], ws[0], ws[1], ws[2], c[0], c[1], c[2], c[3],
        ];
        let z: [DualSVec64<ND>; ND] =
            std::array::from_fn(|i| DualSVec64::<ND>::from_re(z0[i]).derivative(i));
        let a0 = DualSVec64::<ND>::from(alpha0);
        let velocity = stability_to_body(a0, &[z[0], z[1], z[2]]);
        let omega = stability_to_body(a0, &[z[3], z[4], z[5]]);
        let altitude = DualSVec64::<ND>::from(x.altitude);
        let attitude = [x.phi, x.theta, x.psi].map(DualSVec64::<ND>::from);
        let flight = flight_state(aircraft, &velocity, &omega, altitude, &attitude);
        let controls = Controls {
            other: point.controls.other.map(DualSVec64::<ND>::from),
            ..Controls::new(z[6], z[7], z[8], z[9])
        };
        // Internal states (an engine's power) follow the controls quasi-steadily: at the
        // trim they are in equilibrium, and the seed's model has no state for them.
        let (internal, _) = aircraft.internal_equilibrium(
            &flight,
            &controls,
            &x.internal.map(DualSVec64::<ND>::from),
        );
        let loads = aircraft.loads(&flight, &controls, &internal);
        let force = body_to_stability(a0, &loads.force);
        let moment = body_to_stability(a0, &loads.moment);
        let force_ad = body_to_stability(alpha0, &loads.force_per_alpha_dot.map(|f| f.re));
        let moment_ad = body_to_stability(alpha0, &loads.moment_per_alpha_dot.map(|f| f.re));
        // dF/dz and dM/dz, with the rounding of the axis rotations removed: within one
        // column, an entry below 1e-13 of the column's largest (a drag derivative that is
        // exactly zero but for sin(alpha) cos(alpha) rounding) is zero.
        let clean = |v: &[DualSVec64<ND>; 3]| -> [[f64; ND]; 3] {
            let g = v.map(|f| f.eps.unwrap_generic(nalgebra::Const::<ND>, nalgebra::U1));
            let mut out = [[0.0; ND]; 3];
            for i in 0..ND {
                let scale = (0..3).fold(0.0f64, |m, k| m.max(g[k][i].abs()));
                for k in 0..3 {
                    out[k][i] = if g[k][i].abs() < 1e-13 * scale {
                        0.0
                    } else {
                        g[k][i]
                    };
                }
            }
            out
        };
        let (forces, moments) = (clean(&force), clean(&moment));
        let d = |f: &[f64; ND], i: usize| f[i];
        let [fx, fy, fz] = &forces;
        let [ml, mm, mn] = &moments;

        let reference = reference(aircraft, point);
        let m = aircraft.mass.mass;
        let u0 = reference.u0;
        let (ixx, iyy, izz) = (reference.ixx, reference.iyy, reference.izz);
        // Indices of the directions.
        let (u, v, w, p, q, r, de, da, dr, dt) = (0, 1, 2, 3, 4, 5, 6, 7, 8, 9);
        Self {
            x_u: d(fx, u) / m,
            x_w: d(fx, w) / m,
            x_de: d(fx, de) / m,
            x_dt: d(fx, dt) / m,
            z_u: d(fz, u) / m,
            z_w: d(fz, w) / m,
            // alpha' = w' / u0 at the trim (w0 = 0 in stability axes).
            z_wdot: force_ad[2] / (u0 * m),
            z_q: d(fz, q) / m,
            z_de: d(fz, de) / m,
            z_dt: d(fz, dt) / m,
            m_u: d(mm, u) / iyy,
            m_w: d(mm, w) / iyy,
            m_wdot: moment_ad[1] / (u0 * iyy),
            m_q: d(mm, q) / iyy,
            m_de: d(mm, de) / iyy,
            m_dt: d(mm, dt) / iyy,
            y_v: d(fy, v) / m,
            y_p: d(fy, p) / m,
            y_r: d(fy, r) / m,
            y_da: d(fy, da) / m,
            y_dr: d(fy, dr) / m,
            l_v: d(ml, v) / ixx,
            l_p: d(ml, p) / ixx,
            l_r: d(ml, r) / ixx,
            l_da: d(ml, da) / ixx,
            l_dr: d(ml, dr) / ixx,
            n_v: d(mn, v) / izz,
            n_p: d(mn, p) / izz,
            n_r: d(mn, r) / izz,
            n_da: d(mn, da) / izz,
            n_dr: d(mn, dr) / izz,
            x_q: d(fx, q) / m,
            x_wdot: force_ad[0] / (u0 * m),
            reference,
        }
    }

    /// `1 - Ixz^2 / (Ixx Izz)`, the denominator of the primed derivatives.
    fn inertia_coupling(&self) -> f64 {
        let r = &self.reference;
        1.0 - r.ixz * r.ixz / (r.ixx * r.izz)
    }

    /// `L'_() = (L_() + (Ixz/Ixx) N_()) / (1 - Ixz^2/(Ixx Izz))`.
    pub fn primed_l(&self, l: f64, n: f64) -> f64 {
        let r = &self.reference;
        (l + r.ixz / r.ixx * n) / self.inertia_coupling()
    }

    /// `N'_() = (N_() + (Ixz/Izz) L_()) / (1 - Ixz^2/(Ixx Izz))`.
    pub fn primed_n(&self, l: f64, n: f64) -> f64 {
        let r = &self.reference;
        (n + r.ixz / r.izz * l) / self.inertia_coupling()
    }

    /// Every entry with its unit: the derivatives of theory.md, the primed lateral ones,
    /// the alpha and beta forms (`()_alpha = u0 ()_w`, `()_beta = u0 ()_v`) and the two
    /// the seed neglects.
    pub fn entries(&self) -> Vec<Entry> {
        let u0 = self.reference.u0;
        let lp = |l, n| self.primed_l(l, n);
        let np = |l, n| self.primed_n(l, n);
        vec![
            ("x_u", self.x_u, "1/s"),
            ("x_w", self.x_w, "1/s"),
            ("x_de", self.x_de, "m/s^2/rad"),
            ("x_dt", self.x_dt, "m/s^2"),
            ("z_u", self.z_u, "1/s"),
            ("z_w", self.z_w, "1/s"),
            ("z_wdot", self.z_wdot, "1"),
            ("z_q", self.z_q, "m/s/rad"),
            ("z_de", self.z_de, "m/s^2/rad"),
            ("z_dt", self.z_dt, "m/s^2"),
            ("m_u", self.m_u, "rad/(m s)"),
            ("m_w", self.m_w, "rad/(m s)"),
            ("m_wdot", self.m_wdot, "rad/m"),
            ("m_q", self.m_q, "1/s"),
            ("m_de", self.m_de, "1/s^2"),
            ("m_dt", self.m_dt, "rad/s^2"),
            ("y_v", self.y_v, "1/s"),
            ("y_p", self.y_p, "m/s/rad"),
            ("y_r", self.y_r, "m/s/rad"),
            ("y_da", self.y_da, "m/s^2/rad"),
            ("y_dr", self.y_dr, "m/s^2/rad"),
            ("l_v", self.l_v, "rad/(m s)"),
            ("l_p", self.l_p, "1/s"),
            ("l_r", self.l_r, "1/s"),
            ("l_da", self.l_da, "1/s^2"),
            ("l_dr", self.l_dr, "1/s^2"),
            ("n_v", self.n_v, "rad/(m s)"),
            ("n_p", self.n_p, "1/s"),
            ("n_r", self.n_r, "1/s"),
            ("n_da", self.n_da, "1/s^2"),
            ("n_dr", self.n_dr, "1/s^2"),
            ("l'_v", lp(self.l_v, self.n_v), "rad/(m s)"),
            ("l'_p", lp(self.l_p, self.n_p), "1/s"),
            ("l'_r", lp(self.l_r, self.n_r), "1/s"),
            ("l'_da", lp(self.l_da, self.n_da), "1/s^2"),
            ("l'_dr", lp(self.l_dr, self.n_dr), "1/s^2"),
            ("n'_v", np(self.l_v, self.n_v), "rad/(m s)"),
            ("n'_p", np(self.l_p, self.n_p), "1/s"),
            ("n'_r", np(self.l_r, self.n_r), "1/s"),
            ("n'_da", np(self.l_da, self.n_da), "1/s^2"),
            ("n'_dr", np(self.l_dr, self.n_dr), "1/s^2"),
            ("x_alpha", u0 * self.x_w, "m/s^2/rad"),
            ("z_alpha", u0 * self.z_w, "m/s^2/rad"),
            ("z_alpha_dot", u0 * self.z_wdot, "m/s/rad"),
            ("m_alpha", u0 * self.m_w, "1/s^2"),
            ("m_alpha_dot", u0 * self.m_wdot, "1/s"),
            ("y_beta", u0 * self.y_v, "m/s^2/rad"),
            ("l_beta", u0 * self.l_v, "1/s^2"),
            ("n_beta", u0 * self.n_v, "1/s^2"),
            ("l'_beta", u0 * lp(self.l_v, self.n_v), "1/s^2"),
            ("n'_beta", u0 * np(self.l_v, self.n_v), "1/s^2"),
            ("x_q", self.x_q, "m/s/rad"),
            ("x_wdot", self.x_wdot, "1"),
        ]
    }
}

/// The reference condition of a trim point: stability-axis speed, pitch and inertias.
fn reference(aircraft: &Aircraft, point: &TrimPoint) -> Reference {
    let mp = &aircraft.mass;
    let inertia_body = [
        [mp.ixx, 0.0, -mp.ixz],
        [0.0, mp.iyy, 0.0],
        [-mp.ixz, 0.0, mp.izz],
    ];
    // I_s = C_sb I_b C_sb^T.
    let c_bs = stability_to_body_dcm(point.outputs.alpha);
    let inertia = matmul(&matmul(&transpose(&c_bs), &inertia_body), &c_bs);
    let stability = super::to_stability_axes(point);
    Reference {
        u0: stability.u,
        theta0: stability.theta,
        g: aircraft.environment.gravity,
        ixx: inertia[0][0],
        iyy: inertia[1][1],
        izz: inertia[2][2],
        ixz: -inertia[0][2],
    }
}
