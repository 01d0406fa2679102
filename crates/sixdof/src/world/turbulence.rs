//! Continuous turbulence: the Dryden and von Karman forms of MIL-F-8785C (3.7.2,
//! "Continuous random model"; the same in MIL-HDBK-1797, 4.9.2) made from seeded white
//! noise through shaping filters whose states the simulation integrates.
//!
//! The spectra, one-sided in the temporal frequency `omega = Omega V` (rad/s), each
//! integrating to `sigma^2` over `0 <= omega < inf`:
//!
//! ```text
//! Dryden      Phi_u = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u omega / V)^2)
//!             Phi_v = sigma_v^2 (L_v / (pi V)) (1 + 3 (L_v omega / V)^2) / (1 + (L_v omega / V)^2)^2
//! von Karman  Phi_u = sigma_u^2 (2 L_u / (pi V)) / (1 + (1.339 L_u omega / V)^2)^(5/6)
//!             Phi_v = sigma_v^2 (L_v / (pi V)) (1 + 8/3 (1.339 L_v omega / V)^2)
//!                                         / (1 + (1.339 L_v omega / V)^2)^(11/6)
//! ```
//!
//! and `w` as `v`. With white noise `n` of two-sided density `pi`
//! (`E[n(t) n(t + s)] = pi delta(s)`), a filter `H(s)` with `|H(j omega)|^2 = Phi(omega)` has
//! the output of that spectrum. With `T = L / V` the filters are, for Dryden (exact)
//!
//! ```text
//! H_u = sigma_u sqrt(2 L_u / (pi V)) / (1 + T_u s)
//! H_v = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) T_v s) / (1 + T_v s)^2
//! ```
//!
//! and for von Karman, whose spectra are irrational, the rational fits of the MATLAB
//! Aerospace Blockset ("Von Karman Wind Turbulence Model (Continuous)", after MIL-HDBK-1797),
//! written here with MIL-F-8785C's `L_v` (1797's `2 L_v`):
//!
//! ```text
//! H_u = sigma_u sqrt(2 L_u / (pi V)) (1 + 0.25 T_u s) / (1 + 1.357 T_u s + 0.1987 T_u^2 s^2)
//! H_v = sigma_v sqrt(L_v / (pi V)) (1 + 2.7478 T_v s + 0.3398 T_v^2 s^2)
//!                             / (1 + 2.9958 T_v s + 1.9754 T_v^2 s^2 + 0.1539 T_v^3 s^3)
//! ```
//!
//! within 5 % of the exact spectra for `0 <= omega T <= 10` (the tests check it), falling as
//! `omega^-2` rather than `omega^-5/3` above.
//!
//! Scale lengths and intensities against the height `h` above the ground (MIL-F-8785C
//! 3.7.2.1 to 3.7.2.3): below 1000 ft `L_w = h`, `L_u = L_v = h / (0.177 + 0.000823 h)^1.2`
//! (ft), `sigma_w = 0.1 W_20` (`W_20` the wind at 20 ft: light 15 kt, moderate 30 kt, severe
//! 45 kt), `sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4`; above 2000 ft
//! `L = 1750 ft` (Dryden) or `2500 ft` (von Karman) and `sigma_u = sigma_v = sigma_w` from the
//! probability-of-exceedance curves of MIL-F-8785C Figure 7 (light 1e-2, moderate 1e-3,
//! severe 1e-5); linear in `h` between 1000 and 2000 ft. The height is held at 10 ft or more.
//!
//! The turbulence is along the body axes, `[u_g, v_g, w_g]`, a velocity of the air as a
//! wind is; only its linear components are modelled (no rotary `p_g q_g r_g`). The filters
//! are evaluated at the airspeed relative to the mean wind, held at 1 m/s or more, and
//! start at rest: the turbulence builds up over a few `L / V`.
//!
//! Each filter `H = K N(T s) / D(T s)` has its gain at the input: `D(T d/dt) z = K n`,
//! `y = N(T d/dt) z`. With `T d/dt = L d/dx` along the distance `x` flown, and the noise
//! `n = sqrt(V) n_x` of a spatial white noise `n_x`, that is the filter of the spatial
//! spectrum along the flight path (Taylor's frozen turbulence): when the airspeed changes
//! the gust evolves with the distance flown rather than jumping with `K`, and at a
//! constant airspeed it is `H`. The gust `y` is a sum of the filter's states.
//!
//! Over each interval of the noise's grid ([`NOISE_INTERVAL`]) the scale lengths and
//! intensities are those at the altitude of its first evaluation ([`Noise`] holds them; the
//! airspeed is each evaluation's own): the filters' coefficients follow the altitude at
//! most an interval late, a relative error in `L` of `|h'| 0.01 s / h` (3e-3 at 50 ft,
//! sinking at 5 m/s), far below the model's own. Above 2000 ft `L` is constant and `sigma`
//! linear in `h` within a segment of Figure 7, so there the error is
//! `|d sigma / dh| |h'| 0.01 s`, and none with an intensity given as a speed. The grid is
//! the same at any step that divides the interval, so such runs still agree to RK4's
//! accuracy.
//!
//! The noise: three independent sequences of normal numbers from a PCG generator seeded
//! with the seed, one on a fixed grid of [`NOISE_INTERVAL`] whatever the time step,
//! linearly interpolated between its points, of variance `pi / NOISE_INTERVAL` (density `pi`
//! below about `1 / NOISE_INTERVAL` rad/s). A run at any step that divides the interval
//! sees the same noise at every instant.

use std::cell::Cell;
use std::f64::consts::{FRAC_1_PI, PI};

use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64;

use crate::units::{FOOT, KNOT};

/// Number of filter states: `u` 2, `v` 3, `w` 3 (Dryden uses 1, 2 and 2 of them).
pub const TURBULENCE_STATES: usize = 8;

/// The spacing of the noise's grid, s.
pub const NOISE_INTERVAL: f64 = 0.01;

/// The first filter state of each axis `u v w`.
const OFFSETS: [usize; 3] = [0, 2, 5];

/// A filter's form (module docs): the numerator's `[n1, n2]` and the denominator's
/// `[d1, d2, d3]` in `p = T s`.
type Form = ([f64; 2], [f64; 3]);
/// Dryden: `u`, then `v` and `w`.
const DRYDEN: [Form; 2] = [
    ([0.0, 0.0], [1.0, 0.0, 0.0]),
    ([1.732_050_807_568_877_2, 0.0], [2.0, 1.0, 0.0]),
];
/// Von Karman: `u`, then `v` and `w`.
const VON_KARMAN: [Form; 2] = [
    ([0.25, 0.0], [1.357, 0.1987, 0.0]),
    ([2.7478, 0.3398], [2.9958, 1.9754, 0.1539]),
];

/// Which form of the spectra.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TurbulenceModel {
    /// Dryden: rational spectra, exact filters.
    Dryden,
    /// Von Karman: the measured spectra, through rational fits.
    VonKarman,
}

/// How strong: a MIL-F-8785C severity, or one intensity for every axis and height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Intensity {
    /// `W_20` 15 kt; probability of exceedance 1e-2 above 2000 ft.
    Light,
    /// `W_20` 30 kt; 1e-3.
    Moderate,
    /// `W_20` 45 kt; 1e-5.
    Severe,
    /// `sigma_u = sigma_v = sigma_w`, m/s, at every height.
    Sigma(f64),
}

/// Altitudes of MIL-F-8785C Figure 7, ft.
const POE_ALTITUDES: [f64; 12] = [
    500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0,
    80000.0,
];
/// MIL-F-8785C Figure 7, the curves for a probability of exceedance of 1e-2, 1e-3 and
/// 1e-5: the RMS intensity (ft/s) at [`POE_ALTITUDES`] (as digitised in JSBSim's
/// `FGWinds`).
const POE_SIGMA: [[f64; 12]; 3] = [
    [6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0],
    [8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0],
    [
        15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1,
    ],
];

/// Continuous turbulence (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    /// The form of the spectra.
    pub model: TurbulenceModel,
    /// Its strength.
    pub intensity: Intensity,
    /// The noise's seed.
    pub seed: u64,
    /// The ground elevation the height is measured from, m.
    pub ground: f64,
}

/// Why turbulence cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TurbulenceError {
    /// An intensity that is negative or not finite.
    #[error("the turbulence intensity must be a finite speed of 0 or more, got {0} m/s")]
    Sigma(f64),
    /// A ground elevation that is not finite.
    #[error("the ground elevation must be finite, got {0} m")]
    Ground(f64),
}

/// Intensities and scale lengths at one height, axes `u v w`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// RMS intensities `sigma`, m/s.
    pub sigma: [f64; 3],
    /// Scale lengths `L`, m.
    pub length: [f64; 3],
}

/// A shaping filter `K N(T s) / D(T s)`, `N = 1 + n1 p + n2 p^2`,
/// `D = 1 + d1 p + d2 p^2 + d3 p^3` of order 1 to 3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Filter {
    /// Gain `K`, m/s per unit noise.
    pub gain: f64,
    /// Time constant `T = L / V`, s.
    pub time_constant: f64,
    /// `[n1, n2]`.
    pub numerator: [f64; 2],
    /// `[d1, d2, d3]`; the order is the index of the last non-zero one, plus one.
    pub denominator: [f64; 3],
}

/// The turbulence and its filters' rates at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbulenceRates {
    /// The filter states' derivatives.
    pub state_rate: [f64; TURBULENCE_STATES],
    /// The turbulence velocity `[u_g, v_g, w_g]`, body axes, m/s.
    pub velocity: [f64; 3],
    /// Its rate of change, m/s^2.
    pub rate: [f64; 3],
}

impl Filter {
    /// `|H(j omega)|^2`, (m/s)^2 per (rad/s) of noise density 1, at `omega` (rad/s).
    pub fn gain_squared(&self, omega: f64) -> f64 {
        let p = num_complex::Complex64::new(0.0, omega * self.time_constant);
        let [n1, n2] = self.numerator;
        let [d1, d2, d3] = self.denominator;
        let n = 1.0 + p * (n1 + p * n2);
        let d = 1.0 + p * (d1 + p * (d2 + p * d3));
        self.gain * self.gain * (n / d).norm_sqr()
    }
}

/// Linear interpolation in a table, held beyond its ends.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let last = xs.len() - 1;
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[last] {
        return ys[last];
    }
    let k = xs.partition_point(|&a| a <= x) - 1;
    ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k])
}

impl Turbulence {
    /// Turbulence of this form and strength from the noise of `seed`, over the ground at
    /// sea level.
    pub fn new(
        model: TurbulenceModel,
        intensity: Intensity,
        seed: u64,
    ) -> Result<Self, TurbulenceError> {
        if let Intensity::Sigma(sigma) = intensity {
            if !(sigma >= 0.0 && sigma.is_finite()) {
                return Err(TurbulenceError::Sigma(sigma));
            }
        }
        Ok(Self {
            model,
            intensity,
            seed,
            ground: 0.0,
        })
    }

    /// The same over the ground at `elevation` (m).
    pub fn over_ground(self, elevation: f64) -> Result<Self, TurbulenceError> {
        if !elevation.is_finite() {
            return Err(TurbulenceError::Ground(elevation));
        }
        Ok(Self {
            ground: elevation,
            ..self
        })
    }

    /// The intensities and scale lengths at `altitude` (m) (module docs).
    pub fn scales(&self, altitude: f64) -> Scales {
        let h = ((altitude - self.ground) * (1.0 / FOOT)).max(10.0);
        let high_length = match self.model {
            TurbulenceModel::Dryden => 1750.0,
            TurbulenceModel::VonKarman => 2500.0,
        };
        let low = |h: f64| {
            let factor = 0.177 + 0.000823 * h;
            // factor^0.2, once: factor^1.2 = factor factor^0.2, factor^0.4 = (factor^0.2)^2.
            let fifth = factor.powf(0.2);
            let length_uv = h / (factor * fifth);
            let lengths = [length_uv, length_uv, h];
            let sigma_w = match self.intensity {
                Intensity::Light => 0.1 * 15.0 * KNOT,
                Intensity::Moderate => 0.1 * 30.0 * KNOT,
                Intensity::Severe => 0.1 * 45.0 * KNOT,
                Intensity::Sigma(s) => s,
            };
            let sigma_uv = match self.intensity {
                Intensity::Sigma(s) => s,
                _ => sigma_w / (fifth * fifth),
            };
            ([sigma_uv, sigma_uv, sigma_w], lengths)
        };
        let high = |h: f64| {
            let sigma = match self.intensity {
                Intensity::Light => interpolate(&POE_ALTITUDES, &POE_SIGMA[0], h) * FOOT,
                Intensity::Moderate => interpolate(&POE_ALTITUDES, &POE_SIGMA[1], h) * FOOT,
                Intensity::Severe => interpolate(&POE_ALTITUDES, &POE_SIGMA[2], h) * FOOT,
                Intensity::Sigma(s) => s,
            };
            ([sigma; 3], [high_length; 3])
        };
        let (sigma, length_ft) = if h <= 1000.0 {
            low(h)
        } else if h >= 2000.0 {
            high(h)
        } else {
            let (s0, l0) = low(1000.0);
            let (s1, l1) = high(2000.0);
            let f = (h - 1000.0) / 1000.0;
            (
                std::array::from_fn(|i| s0[i] + f * (s1[i] - s0[i])),
                std::array::from_fn(|i| l0[i] + f * (l1[i] - l0[i])),
            )
        };
        Scales {
            sigma,
            length: length_ft.map(|l| l * FOOT),
        }
    }

    /// The shaping filters of the axes `u v w` at `airspeed` (m/s, held at 1 m/s or
    /// more) and `altitude` (m).
    pub fn filters(&self, airspeed: f64, altitude: f64) -> [Filter; 3] {
        let v = airspeed.max(1.0);
        let scales = self.scales(altitude);
        // sqrt(factor L / (pi V)) with one square root per distinct scale length.
        let root = (1.0 / (PI * v)).sqrt();
        let [l_u, l_v, l_w] = scales.length;
        let sqrt_u = l_u.sqrt();
        let sqrt_v = if l_v == l_u { sqrt_u } else { l_v.sqrt() };
        let sqrt_w = if l_w == l_v { sqrt_v } else { l_w.sqrt() };
        let sqrt_length = [std::f64::consts::SQRT_2 * sqrt_u, sqrt_v, sqrt_w];
        std::array::from_fn(|axis| {
            let length = scales.length[axis];
            let gain = scales.sigma[axis] * sqrt_length[axis] * root;
            let forms = match self.model {
                TurbulenceModel::Dryden => DRYDEN,
                TurbulenceModel::VonKarman => VON_KARMAN,
            };
            let (numerator, denominator) = forms[axis.min(1)];
            Filter {
                gain,
                time_constant: length / v,
                numerator,
                denominator,
            }
        })
    }

    /// The fastest pole of the filters, 1/s, at `airspeed` (m/s) and `altitude` (m):
    /// the largest root of each `D(p)` over its `T`, `p` = 1 for Dryden, 5.989 (`u`) and
    /// 11.141 (`v`, `w`) for von Karman. A fixed step must keep it inside its method's
    /// stability region.
    pub fn fastest_rate(&self, airspeed: f64, altitude: f64) -> f64 {
        let roots = match self.model {
            TurbulenceModel::Dryden => [1.0; 3],
            TurbulenceModel::VonKarman => [5.989_076, 11.140_680, 11.140_680],
        };
        self.filters(airspeed, altitude)
            .iter()
            .zip(roots)
            .fold(0.0, |m, (f, root)| f64::max(m, root / f.time_constant))
    }

    /// The model's own spectrum (module docs) of axis `axis` (0 `u`, 1 `v`, 2 `w`) at
    /// `omega` (rad/s), `airspeed` (m/s) and `altitude` (m), (m/s)^2 / (rad/s).
    pub fn spectrum(&self, axis: usize, omega: f64, airspeed: f64, altitude: f64) -> f64 {
        let v = airspeed.max(1.0);
        let scales = self.scales(altitude);
        let (sigma, length) = (scales.sigma[axis], scales.length[axis]);
        let x = length * omega / v;
        let scale = sigma * sigma * length / (PI * v);
        match (self.model, axis) {
            (TurbulenceModel::Dryden, 0) => 2.0 * scale / (1.0 + x * x),
            (TurbulenceModel::Dryden, _) => scale * (1.0 + 3.0 * x * x) / (1.0 + x * x).powi(2),
            (TurbulenceModel::VonKarman, 0) => {
                2.0 * scale / (1.0 + (1.339 * x).powi(2)).powf(5.0 / 6.0)
            }
            (TurbulenceModel::VonKarman, _) => {
                let a = (1.339 * x).powi(2);
                scale * (1.0 + 8.0 / 3.0 * a) / (1.0 + a).powf(11.0 / 6.0)
            }
        }
    }

    /// The filters' parts that depend on the altitude (m) alone: with them
    /// [`Shaping::rates`] is a few multiplications at each airspeed.
    pub fn shaping(&self, altitude: f64) -> Shaping {
        let Scales { sigma, length } = self.scales(altitude);
        // 1 / L and sqrt(L / pi) once per distinct scale length (L_u = L_v; above
        // 2000 ft all three are one).
        let of = |l: f64| (1.0 / l, (l * FRAC_1_PI).sqrt());
        let u = of(length[0]);
        let v = if length[1] == length[0] {
            u
        } else {
            of(length[1])
        };
        let w = if length[2] == length[1] {
            v
        } else {
            of(length[2])
        };
        Shaping {
            model: self.model,
            inverse_length: [u.0, v.0, w.0],
            gain_length: [
                sigma[0] * std::f64::consts::SQRT_2 * u.1,
                sigma[1] * v.1,
                sigma[2] * w.1,
            ],
        }
    }

    /// The filters' state derivatives, the turbulence velocity and its rate, from the
    /// filter states `x`, the noise `noise` of the axes `u v w`, the airspeed relative to
    /// the mean wind (m/s) and the altitude (m).
    pub fn rates(
        &self,
        x: &[f64; TURBULENCE_STATES],
        noise: &[f64; 3],
        airspeed: f64,
        altitude: f64,
    ) -> TurbulenceRates {
        self.shaping(altitude).rates(x, noise, airspeed)
    }
}

/// The shaping filters at one altitude, for any airspeed `V`: per axis `1 / L` (1/m) and
/// `sigma sqrt(factor L / pi)` (m/s m^(1/2), `factor` 2 for `u`, 1 for `v` and `w`), so
/// that `1 / T = V / L` and the gain `K = sigma sqrt(factor L / (pi V))`
/// ([`Turbulence::filters`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shaping {
    model: TurbulenceModel,
    inverse_length: [f64; 3],
    gain_length: [f64; 3],
}

impl Shaping {
    /// [`Turbulence::rates`] at this altitude: the filter states `x`, the noise `noise`
    /// of the axes `u v w` and the airspeed relative to the mean wind (m/s, held at 1 m/s
    /// or more).
    pub fn rates(
        &self,
        x: &[f64; TURBULENCE_STATES],
        noise: &[f64; 3],
        airspeed: f64,
    ) -> TurbulenceRates {
        let (rate, gain) = self.coefficients(airspeed);
        filter_rates(self.model, &rate, &gain, x, noise)
    }

    /// Each axis's `1 / T` (1/s) and gain `K` (module docs) at `airspeed` (m/s, held at
    /// 1 m/s or more).
    fn coefficients(&self, airspeed: f64) -> ([f64; 3], [f64; 3]) {
        let v = airspeed.max(1.0);
        let inverse_root = 1.0 / v.sqrt();
        (
            self.inverse_length.map(|a| v * a),
            self.gain_length.map(|b| b * inverse_root),
        )
    }
}

/// The filters' state derivatives, the turbulence velocity and its rate, from each
/// axis's `1 / T` (1/s) and gain `K`, the filter states `x` and the noise `noise`.
fn filter_rates(
    model: TurbulenceModel,
    rate: &[f64; 3],
    gain: &[f64; 3],
    x: &[f64; TURBULENCE_STATES],
    noise: &[f64; 3],
) -> TurbulenceRates {
    let mut out = TurbulenceRates {
        state_rate: [0.0; TURBULENCE_STATES],
        velocity: [0.0; 3],
        rate: [0.0; 3],
    };
    // Each filter of its own order, so that its loops unroll.
    let mut axis = |axis: usize, form: Form, order: usize| {
        let (k, e, rate, gain) = (OFFSETS[axis], noise[axis], rate[axis], gain[axis]);
        let (y, y_dot) = match order {
            1 => companion::<1>(form, x, k, e, rate, gain, &mut out.state_rate),
            2 => companion::<2>(form, x, k, e, rate, gain, &mut out.state_rate),
            _ => companion::<3>(form, x, k, e, rate, gain, &mut out.state_rate),
        };
        out.velocity[axis] = y;
        out.rate[axis] = y_dot;
    };
    match model {
        TurbulenceModel::Dryden => {
            axis(0, DRYDEN[0], 1);
            axis(1, DRYDEN[1], 2);
            axis(2, DRYDEN[1], 2);
        }
        TurbulenceModel::VonKarman => {
            axis(0, VON_KARMAN[0], 2);
            axis(1, VON_KARMAN[1], 3);
            axis(2, VON_KARMAN[1], 3);
        }
    }
    out
}

/// One filter of order `N` and form `(n, d)` in the controllable canonical form, its gain
/// at the input (module docs): its states `x[k..k + N]`, with `x_j = (T d/dt)^j z` and
/// `D(T d/dt) z = K e`, have the rates `x_j' = x_{j+1} / T` and
/// `x_last' = (K e - x_0 - d1 x_1 - ... - d_{N-1} x_last) / (d_N T)` (written to
/// `x_dot[k..k + N]`); the output is `y = x_0 + n1 x_1 + n2 x_2` and its rate the same of
/// the `x_j'`. `rate` is `1 / T` (1/s), `gain` `K`.
#[inline(always)]
fn companion<const N: usize>(
    (numerator, denominator): Form,
    x: &[f64; TURBULENCE_STATES],
    k: usize,
    e: f64,
    rate: f64,
    gain: f64,
    x_dot: &mut [f64; TURBULENCE_STATES],
) -> (f64, f64) {
    let d = [1.0, denominator[0], denominator[1], denominator[2]];
    let c = [1.0, numerator[0], numerator[1]];
    let x: [f64; N] = std::array::from_fn(|j| x[k + j]);
    let mut rest = gain * e;
    for j in 0..N {
        rest -= d[j] * x[j];
    }
    let dx: [f64; N] = std::array::from_fn(|j| {
        if j + 1 < N {
            x[j + 1] * rate
        } else {
            rest * (rate * (1.0 / d[N]))
        }
    });
    let (mut y, mut y_dot) = (0.0, 0.0);
    for j in 0..N {
        y += c[j] * x[j];
        y_dot += c[j] * dx[j];
        x_dot[k + j] = dx[j];
    }
    (y, y_dot)
}

/// The turbulence over one step of a simulation (module docs): the noise, prepared over
/// the step, and the filters' [`Shaping`] it holds over each interval of its grid.
#[derive(Debug)]
pub struct StepTurbulence<'a> {
    turbulence: &'a Turbulence,
    noise: &'a Noise,
    /// The last time asked for and the noise then (RK4 asks twice at `t + h/2`).
    last: Cell<(f64, [f64; 3])>,
}

impl<'a> StepTurbulence<'a> {
    /// The step of `turbulence` driven by `noise`, prepared over the step.
    pub fn new(turbulence: &'a Turbulence, noise: &'a Noise) -> Self {
        Self {
            turbulence,
            noise,
            last: Cell::new((f64::NAN, [0.0; 3])),
        }
    }

    /// [`Turbulence::rates`] at time `t` (s), the filter states `x`, the airspeed relative
    /// to the mean wind (m/s) and the altitude (m), with the scales of the altitude of the
    /// first call in the interval of the noise's grid holding `t`.
    pub fn rates(
        &self,
        t: f64,
        x: &[f64; TURBULENCE_STATES],
        airspeed: f64,
        altitude: f64,
    ) -> TurbulenceRates {
        let shaping = self
            .noise
            .held_shaping(t, || self.turbulence.shaping(altitude));
        let (last, mut noise) = self.last.get();
        if t != last {
            noise = self.noise.at(t);
            self.last.set((t, noise));
        }
        shaping.rates(x, &noise, airspeed)
    }
}

/// The noise driving the filters (module docs): generated forward in time, kept over
/// the span of the step being taken; and the filters' [`Shaping`] held over an interval
/// of its grid.
#[derive(Debug, Clone)]
pub struct Noise {
    generators: [Pcg64; 3],
    /// Grid points from `first` on, each `[u, v, w]`.
    points: Vec<[f64; 3]>,
    first: usize,
    /// The interval of the grid the shaping was taken in, and the shaping.
    held: Cell<Option<(i64, Shaping)>>,
}

impl Noise {
    /// The noise of `seed`, from t = 0.
    pub fn new(seed: u64) -> Self {
        Self {
            generators: std::array::from_fn(|axis| {
                Pcg64::new(u128::from(seed), 2 * axis as u128 + 1)
            }),
            points: Vec::new(),
            first: 0,
            held: Cell::new(None),
        }
    }

    /// Makes the noise on `[start, end]` (s, `0 <= start <= end`) available to
    /// [`Noise::at`], forgetting what lies before `start`.
    pub fn prepare(&mut self, start: f64, end: f64) {
        // Of a number of 0 or more, `as usize` is its floor.
        let keep_from = (start.max(0.0) / NOISE_INTERVAL) as usize;
        let forget = keep_from.saturating_sub(self.first).min(self.points.len());
        self.points.drain(..forget);
        self.first += forget;
        let last = (end.max(0.0) / NOISE_INTERVAL) as usize + 1;
        let scale = (PI / NOISE_INTERVAL).sqrt();
        while self.first + self.points.len() <= last {
            let point = std::array::from_fn(|axis| {
                let n: f64 = StandardNormal.sample(&mut self.generators[axis]);
                scale * n
            });
            self.points.push(point);
        }
    }

    /// The shaping held over the interval of the grid holding `t` (s): `shaping()` at its
    /// first call there.
    fn held_shaping(&self, t: f64, shaping: impl FnOnce() -> Shaping) -> Shaping {
        let interval = (t.max(0.0) * (1.0 / NOISE_INTERVAL)) as i64;
        match self.held.get() {
            Some((held, s)) if held == interval => s,
            _ => {
                let s = shaping();
                self.held.set(Some((interval, s)));
                s
            }
        }
    }

    /// The noise at time `t` (s), within the span last prepared.
    ///
    /// # Panics
    ///
    /// Before the first [`Noise::prepare`].
    pub fn at(&self, t: f64) -> [f64; 3] {
        let position = t.max(0.0) * (1.0 / NOISE_INTERVAL);
        // The segment from point `first + i` holding `t`, within the points kept (in
        // `i64`, whose conversions from and to `f64` are single instructions).
        let first = self.first as i64;
        let last = self.points.len().saturating_sub(2) as i64;
        let i = (position as i64 - first).clamp(0, last);
        let fraction = (position - (first + i) as f64).clamp(0.0, 1.0);
        let i = i as usize;
        let (a, b) = (self.points[i], self.points[i + 1]);
        std::array::from_fn(|axis| a[axis] + fraction * (b[axis] - a[axis]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The filter's states' derivatives, output and output rate written out from its
    /// transfer function, of any order, as the reference for [`Shaping::rates`]: with
    /// `x_k = (T d/dt)^k z` and `D z = K e`, `x_k' = x_{k+1} / T`,
    /// `x_last' = (K e - x_0 - d1 x_1 - ... - d_{n-1} x_last) / (d_n T)`,
    /// `y = x_0 + n1 x_1 + n2 x_2`.
    fn reference_step(filter: &Filter, x: &[f64], e: f64) -> (Vec<f64>, f64, f64) {
        let n = x.len();
        let t = filter.time_constant;
        let d = [
            1.0,
            filter.denominator[0],
            filter.denominator[1],
            filter.denominator[2],
        ];
        let mut x_dot: Vec<f64> = (0..n - 1).map(|k| x[k + 1] / t).collect();
        let rest: f64 = (0..n).map(|k| d[k] * x[k]).sum();
        x_dot.push((filter.gain * e - rest) / (d[n] * t));
        let c = [1.0, filter.numerator[0], filter.numerator[1]];
        let y = (0..n).map(|k| c[k] * x[k]).sum::<f64>();
        let y_dot = (0..n).map(|k| c[k] * x_dot[k]).sum::<f64>();
        (x_dot, y, y_dot)
    }

    #[test]
    fn the_rates_are_the_filters_transfer_functions() {
        // Below 1000 ft, in the blend and above 2000 ft, at 30 and 240 m/s, against the
        // filters of `filters` stepped from their transfer functions.
        let x: [f64; TURBULENCE_STATES] = [0.3, -1.2, 0.7, 2.1, -0.4, -0.9, 1.6, 0.2];
        let noise = [1.5, -0.8, 2.4];
        // Each axis's order, and the states no axis uses.
        let forms: [(TurbulenceModel, [usize; 3], &[usize]); 2] = [
            (TurbulenceModel::Dryden, [1, 2, 2], &[1, 4, 7]),
            (TurbulenceModel::VonKarman, [2, 3, 3], &[]),
        ];
        for (model, order, spare) in forms {
            let t = Turbulence::new(model, Intensity::Severe, 1).unwrap();
            for (v, h) in [(30.0, 50.0), (240.0, 450.0), (80.0, 3000.0)] {
                let rates = t.rates(&x, &noise, v, h);
                for (axis, filter) in t.filters(v, h).iter().enumerate() {
                    let k = OFFSETS[axis];
                    let n = order[axis];
                    let (x_dot, y, y_dot) = reference_step(filter, &x[k..k + n], noise[axis]);
                    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
                    for (j, &expected) in x_dot.iter().enumerate() {
                        assert!(close(rates.state_rate[k + j], expected), "{model:?} {axis}");
                    }
                    assert!(close(rates.velocity[axis], y), "{model:?} {axis} {v} {h}");
                    assert!(close(rates.rate[axis], y_dot), "{model:?} {axis} {v} {h}");
                }
                assert!(spare.iter().all(|&i| rates.state_rate[i] == 0.0));
            }
        }
    }

    #[test]
    fn the_gust_evolves_with_the_distance_flown() {
        // At 40 and 80 m/s, the same states: the same gust (a sum of the states), and
        // without noise state rates in the ratio of the airspeeds (d/dt = V d/dx).
        let t = Turbulence::new(TurbulenceModel::Dryden, Intensity::Moderate, 1).unwrap();
        let x = [0.3, 0.0, -1.2, 0.7, 0.0, 2.1, -0.4, 0.0];
        let (slow, fast) = (
            t.rates(&x, &[0.0; 3], 40.0, 300.0),
            t.rates(&x, &[0.0; 3], 80.0, 300.0),
        );
        assert_eq!(slow.velocity, fast.velocity);
        assert!((slow.velocity[1] - (-1.2 + 3f64.sqrt() * 0.7)).abs() < 1e-15);
        for i in [0, 2, 3, 5, 6] {
            assert!((fast.state_rate[i] - 2.0 * slow.state_rate[i]).abs() < 1e-12);
        }
        // u: x' = (K n - x) V / L, so a unit noise adds K V / L, K = sigma sqrt(2 L / (pi V)).
        let noisy = t.rates(&x, &[1.0, 0.0, 0.0], 40.0, 300.0);
        let s = t.scales(300.0);
        let k = s.sigma[0] * (2.0 * s.length[0] / (PI * 40.0)).sqrt();
        let added = noisy.state_rate[0] - slow.state_rate[0];
        assert!((added - k * 40.0 / s.length[0]).abs() < 1e-12, "{added}");
    }

    #[test]
    fn an_interval_of_the_noise_keeps_the_scales_of_its_first_altitude() {
        // At 300 ft and then 600 ft in one interval of the grid, in one step or the next:
        // the rates of 300 ft at the second altitude's airspeed and time; the next
        // interval takes the scales at 600 ft.
        let t = Turbulence::new(TurbulenceModel::VonKarman, Intensity::Moderate, 4).unwrap();
        let mut noise = Noise::new(4);
        noise.prepare(0.0, 0.01);
        let x = [0.5; TURBULENCE_STATES];
        let (low, high) = (300.0 * FOOT, 600.0 * FOOT);
        let step = StepTurbulence::new(&t, &noise);
        step.rates(0.0, &x, 50.0, low);
        let held = step.rates(0.005, &x, 60.0, high);
        assert_eq!(held, t.rates(&x, &noise.at(0.005), 60.0, low));
        assert_ne!(held, t.rates(&x, &noise.at(0.005), 60.0, high));
        let next = StepTurbulence::new(&t, &noise);
        assert_eq!(
            next.rates(0.007, &x, 60.0, high),
            t.rates(&x, &noise.at(0.007), 60.0, low)
        );
        noise.prepare(0.01, 0.02);
        let later = StepTurbulence::new(&t, &noise);
        assert_eq!(
            later.rates(0.012, &x, 60.0, high),
            t.rates(&x, &noise.at(0.012), 60.0, high)
        );
    }

    #[test]
    fn the_low_altitude_scales_follow_the_standards_formulas() {
        let t = Turbulence::new(TurbulenceModel::Dryden, Intensity::Moderate, 1).unwrap();
        // At 500 ft: L_w = 500 ft, L_u = 500 / (0.177 + 0.4115)^1.2 ft, sigma_w = 3 kt,
        // sigma_u = sigma_w / 0.5885^0.4.
        let s = t.scales(500.0 * FOOT);
        let factor: f64 = 0.177 + 0.000823 * 500.0;
        assert!((s.length[2] - 500.0 * FOOT).abs() < 1e-9);
        assert!((s.length[0] - 500.0 / factor.powf(1.2) * FOOT).abs() < 1e-9);
        assert!((s.sigma[2] - 3.0 * KNOT).abs() < 1e-12);
        assert!((s.sigma[1] - 3.0 * KNOT / factor.powf(0.4)).abs() < 1e-12);
        // At 1000 ft the factor is 1: L = 1000 ft and sigma_u = sigma_w on every axis.
        let s = t.scales(1000.0 * FOOT);
        assert!(s.length.iter().all(|l| (l - 1000.0 * FOOT).abs() < 1e-9));
        assert!((s.sigma[0] - s.sigma[2]).abs() < 1e-12);
    }

    #[test]
    fn above_2000_ft_the_intensity_is_the_exceedance_curves_and_between_a_line() {
        let t = Turbulence::new(TurbulenceModel::VonKarman, Intensity::Severe, 1).unwrap();
        // 1e-5 at 7500 ft: 23.6 ft/s; L = 2500 ft.
        let s = t.scales(7500.0 * FOOT);
        assert!(s.sigma.iter().all(|x| (x - 23.6 * FOOT).abs() < 1e-12));
        assert!(s.length.iter().all(|l| (l - 2500.0 * FOOT).abs() < 1e-9));
        // 1500 ft: halfway between 1000 ft (sigma_w = 4.5 kt, L = 1000 ft) and 2000 ft
        // (17.6 + (23.0 - 17.6) 250/2000 ft/s, 2500 ft).
        let s = t.scales(1500.0 * FOOT);
        let at_2000 = (17.6 + 5.4 * 250.0 / 2000.0) * FOOT;
        assert!((s.sigma[2] - 0.5 * (4.5 * KNOT + at_2000)).abs() < 1e-12);
        assert!((s.length[0] - 1750.0 * FOOT).abs() < 1e-9);
    }

    #[test]
    fn the_filters_gains_are_the_spectra() {
        // Dryden exactly; von Karman within 5 % for omega L / V up to 10.
        for model in [TurbulenceModel::Dryden, TurbulenceModel::VonKarman] {
            let t = Turbulence::new(model, Intensity::Light, 1).unwrap();
            let (v, h) = (80.0, 300.0);
            let filters = t.filters(v, h);
            for (axis, filter) in filters.iter().enumerate() {
                for i in 0..=30 {
                    let x = 10f64.powf(-2.0 + i as f64 / 10.0);
                    let omega = x / filter.time_constant;
                    let ratio = filter.gain_squared(omega) / t.spectrum(axis, omega, v, h);
                    let tolerance = match model {
                        TurbulenceModel::Dryden => 1e-12,
                        TurbulenceModel::VonKarman => 0.05,
                    };
                    assert!(
                        (ratio - 1.0).abs() < tolerance,
                        "{model:?} {axis} {x}: {ratio}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_fastest_rates_are_roots_of_the_denominators() {
        let t = Turbulence::new(TurbulenceModel::VonKarman, Intensity::Light, 1).unwrap();
        let [u, v, _] = t.filters(50.0, 3000.0);
        for (filter, root) in [(u, 5.989_076), (v, 11.140_680)] {
            let [d1, d2, d3] = filter.denominator;
            let d = |p: f64| 1.0 + p * (d1 + p * (d2 + p * d3));
            assert!(d(-root).abs() < 1e-4, "{filter:?}");
        }
        // Above 2000 ft every axis has the same T = 2500 ft / V: the cubic's root over it.
        let rate = t.fastest_rate(50.0, 3000.0);
        assert!(
            (rate - 11.140_680 * 50.0 / (2500.0 * FOOT)).abs() < 1e-9,
            "{rate}"
        );
    }

    #[test]
    fn the_noise_is_the_same_whatever_the_spans_it_is_prepared_over() {
        let mut a = Noise::new(7);
        let mut b = Noise::new(7);
        a.prepare(0.0, 1.0);
        let early = a.at(0.123);
        for k in 0..100 {
            b.prepare(k as f64 * 0.005, (k + 1) as f64 * 0.005);
            if k == 24 {
                assert_eq!(b.at(0.123), early);
            }
        }
        let mut c = Noise::new(8);
        c.prepare(0.0, 1.0);
        assert_ne!(c.at(0.123), early);
        // Between two grid points it is the line between them.
        let (p0, p1) = (a.at(0.12), a.at(0.13));
        let mid = a.at(0.125);
        for i in 0..3 {
            assert!((mid[i] - 0.5 * (p0[i] + p1[i])).abs() < 1e-12);
        }
    }
}
