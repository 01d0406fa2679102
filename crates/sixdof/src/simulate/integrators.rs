//! Integrators for `y' = f(t, y)` on fixed-size arrays: classical Runge-Kutta 4 and
//! Dormand-Prince 5(4) with step-size control.

/// One classical fourth-order Runge-Kutta step (Kutta 1901; Hairer, Norsett & Wanner,
/// *Solving ODEs I*, Table 1.2).
pub fn rk4_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k1 = f(t, y);
    rk4_step_from(f, t, y, &k1, h, N)
}

/// [`rk4_step`] from the first stage `k1 = f(t, y)` already evaluated (a simulation
/// that recorded the dynamics at `y` has it), over the first `active` components only:
/// those after keep their value, which is the step's result where `f` gives them a
/// zero rate (unused slots of a fixed-size state).
pub fn rk4_step_from<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
    active: usize,
) -> [f64; N] {
    let n = active.min(N);
    let k2 = f(t + 0.5 * h, &axpy(y, 0.5 * h, k1, n));
    let k3 = f(t + 0.5 * h, &axpy(y, 0.5 * h, &k2, n));
    let k4 = f(t + h, &axpy(y, h, &k3, n));
    let mut out = *y;
    for i in 0..n {
        out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

/// `y + a k` in the first `n` components, `y` in the others.
fn axpy<const N: usize>(y: &[f64; N], a: f64, k: &[f64; N], n: usize) -> [f64; N] {
    let mut out = *y;
    for i in 0..n {
        out[i] = y[i] + a * k[i];
    }
    out
}

/// Tolerances of the adaptive integrator: a step is accepted when the scaled error
/// `|e_i| / (atol + rtol |y_i|)` has RMS norm at most 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, in the units of each state.
    pub atol: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            rtol: 1e-9,
            atol: 1e-9,
        }
    }
}

// Dormand & Prince (1980), "A family of embedded Runge-Kutta formulae", J. Comp. Appl.
// Math. 6(1); Hairer, Norsett & Wanner, Table 5.2.
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights (the last row of A; the method is FSAL).
const B5: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
/// Fourth-order embedded weights.
const B4: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

/// Integrates from `t0` to `t1` by Dormand-Prince 5(4) with error control (local
/// extrapolation: the fifth-order solution is propagated). `h` is the first trial step
/// and comes back as the step to try next. Returns `None` if the step size collapses
/// (below `1e-12 (t1 - t0)`), which means the solution is not smooth there.
pub fn dopri5<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: &[f64; N],
    t1: f64,
    h: &mut f64,
    tol: Tolerances,
) -> Option<[f64; N]> {
    let mut t = t0;
    let mut y = *y0;
    let span = t1 - t0;
    let min_step = 1e-12 * span.abs().max(1e-300);
    while t < t1 {
        let step = h.min(t1 - t);
        let mut k = [[0.0; N]; 7];
        k[0] = f(t, &y);
        for s in 1..7 {
            let ys: [f64; N] = std::array::from_fn(|i| {
                y[i] + step * (0..s).map(|j| A[s][j] * k[j][i]).sum::<f64>()
            });
            k[s] = f(t + C[s] * step, &ys);
        }
        let y5: [f64; N] =
            std::array::from_fn(|i| y[i] + step * (0..7).map(|j| B5[j] * k[j][i]).sum::<f64>());
        let err = (0..N)
            .map(|i| {
                let e = step * (0..7).map(|j| (B5[j] - B4[j]) * k[j][i]).sum::<f64>();
                let scale = tol.atol + tol.rtol * y[i].abs().max(y5[i].abs());
                (e / scale).powi(2)
            })
            .sum::<f64>()
            / N as f64;
        let err = err.sqrt();
        if !err.is_finite() {
            *h = step * 0.2;
        } else {
            // Hairer et al., II.4: h_new = h min(5, max(0.2, 0.9 err^(-1/5))).
            let factor = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            if err <= 1.0 {
                t += step;
                y = y5;
                // Keep the previous trial step when only the end point shortened it.
                *h = (step * factor).max(if step < *h { *h } else { 0.0 });
            } else {
                *h = step * factor.min(1.0);
            }
        }
        if *h < min_step {
            return None;
        }
    }
    Some(y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// y'' = -y: a harmonic oscillator, y = cos t.
    fn oscillator(_t: f64, y: &[f64; 2]) -> [f64; 2] {
        [y[1], -y[0]]
    }

    #[test]
    fn rk4_is_fourth_order() {
        let error = |h: f64| {
            let mut y = [1.0, 0.0];
            let n = (1.0 / h).round() as usize;
            for i in 0..n {
                y = rk4_step(&mut oscillator, i as f64 * h, &y, h);
            }
            (y[0] - 1f64.cos()).abs()
        };
        let ratio = error(0.02) / error(0.01);
        assert!(
            (ratio - 16.0).abs() < 0.5,
            "error ratio {ratio}, 16 for order 4"
        );
    }

    #[test]
    fn rk4_from_its_first_stage_over_the_active_components_is_the_full_step() {
        // A third component of zero rate is carried; the active two step exactly as the
        // full method steps them.
        let mut f = |_t: f64, y: &[f64; 3]| [y[1], -y[0], 0.0];
        let y = [1.0, 0.5, 7.0];
        let full = rk4_step(&mut f, 0.0, &y, 0.1);
        let k1 = f(0.0, &y);
        let part = rk4_step_from(&mut f, 0.0, &y, &k1, 0.1, 2);
        assert_eq!(full, part);
        assert_eq!(part[2], 7.0);
        // One stage by hand on y' = 1: y + h.
        let step = rk4_step_from(&mut |_, _: &[f64; 1]| [1.0], 0.0, &[2.0], &[1.0], 0.25, 1);
        assert_eq!(step, [2.25]);
    }

    #[test]
    fn dopri5_meets_its_tolerance_on_the_oscillator() {
        let mut h = 0.1;
        let tol = Tolerances {
            rtol: 1e-10,
            atol: 1e-10,
        };
        let y = dopri5(&mut oscillator, 0.0, &[1.0, 0.0], 10.0, &mut h, tol).unwrap();
        assert_relative_eq!(y[0], 10f64.cos(), epsilon = 1e-8);
        assert_relative_eq!(y[1], -(10f64.sin()), epsilon = 1e-8);
    }

    #[test]
    fn dopri5_integrates_an_exponential_exactly_enough() {
        let mut h = 0.01;
        let y = dopri5(
            &mut |_, y: &[f64; 1]| [-2.0 * y[0]],
            0.0,
            &[1.0],
            3.0,
            &mut h,
            Tolerances::default(),
        )
        .unwrap();
        assert_relative_eq!(y[0], (-6.0f64).exp(), max_relative = 1e-7);
    }
}
