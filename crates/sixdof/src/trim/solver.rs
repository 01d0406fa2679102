//! Levenberg-Marquardt iteration (Marquardt 1963; Nocedal & Wright, *Numerical
//! Optimization*, 10.3) on the exact Jacobian of the trim residuals.

use nalgebra::{Const, DimMin, SMatrix, SVector};

use super::problem::{
    Problem, Vector, ALPHA, BASE, BETA, CONTROLS0, MAX_UNKNOWNS, THETA, THROTTLE,
};
use crate::aircraft::{ControlRole, ControlUnit};

/// The largest surface deflection the solver searches, rad (60 deg).
pub(super) const SURFACE_SEARCH_LIMIT: f64 = 1.0471975511965976;
/// Convergence: every residual below this (SI units). Near it the iteration converges
/// quadratically, so stopping this low leaves the solution at rounding level, the same
/// from any start (a sweep's warm starts and a cold trim agree to 1e-12).
pub(super) const TOLERANCE: f64 = 1e-14;
pub(super) const MAX_ITERATIONS: usize = 100;
/// A trim is converged when every residual is below this (SI units).
pub(super) const CONVERGED: f64 = 1e-9;

/// The largest `|x|`, infinite where any `x` is not finite: a NaN never reads as small.
pub(super) fn max_abs(r: &[f64]) -> f64 {
    r.iter().fold(0.0f64, |m, x| {
        if x.is_finite() {
            m.max(x.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// How the internal states' residuals are weighed in the sum of squares the
/// iteration decreases ([`solve_n`]). An internal state's residual is in the state's
/// own unit (a manifold pressure's in Pa, a propeller's rate in rpm/s), which the
/// accelerations (m/s^2, rad/s^2) do not share: a manifold pressure's residual, 1e5 Pa
/// per unit of throttle, swamps the sum, and the thrust's small effect per Pa makes
/// `J^T J` singular to rounding (condition 1e22 on the c172p), so the steps stall.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Weighting {
    /// A row of the starting Jacobian longer than the longest rigid-body row is
    /// weighed down to that length; rows as sensitive as the accelerations (a spool's,
    /// an actuator's) keep their own units.
    Capped,
    /// Every internal state's row is weighed to unit length: each residual per unit
    /// of its sensitivity. Only where some row is longer than the longest rigid-body
    /// row (the units clash, as [`Weighting::Capped`] finds them); elsewhere the solve
    /// returns its start untouched, with no iteration, and the capped solve stands.
    Equilibrated,
}

/// Levenberg-Marquardt from `z`: returns the best point, its residuals and the
/// iterations used. It stops at once on a non-finite start, and accepts only finite
/// steps.
///
/// The internal states' residuals are weighed ([`Weighting`]) by weights fixed for the
/// solve (so the sum of squares it decreases is one function), and the step is solved
/// in unknowns scaled to unit columns (Marquardt's scaling, its damping
/// `lambda diag(J^T J)` becoming `lambda I`), which leaves the step unchanged in exact
/// arithmetic and its condition that of the weighted problem (7e4 on the c172p, from
/// 9e10).
fn solve_n<const N: usize>(
    problem: &Problem,
    mut z: [f64; N],
    weighting: Weighting,
) -> ([f64; N], [f64; N], usize)
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let (mut r, mut jac) = problem.linearized(&z);
    let internal = BASE..problem.unknowns().min(N);
    let rigid = (0..BASE.min(N))
        .map(|i| jac.row(i).norm())
        .filter(|n| n.is_finite())
        .fold(0.0f64, f64::max);
    let weight: [f64; N] = std::array::from_fn(|i| {
        let norm = jac.row(i).norm();
        if !internal.contains(&i) || !norm.is_finite() {
            return 1.0;
        }
        match weighting {
            // With the rigid body held (`Problem::settled`) its rows are zero.
            Weighting::Capped if norm > rigid && rigid > 0.0 => rigid / norm,
            Weighting::Equilibrated if norm > 0.0 => 1.0 / norm,
            _ => 1.0,
        }
    });
    let clash = internal
        .clone()
        .any(|i| jac.row(i).norm() > rigid && rigid > 0.0);
    if weighting == Weighting::Equilibrated && !clash {
        return (z, r, 0);
    }
    let sum_sq = |r: &[f64; N]| {
        r.iter()
            .zip(&weight)
            .map(|(x, w)| (x * w) * (x * w))
            .sum::<f64>()
    };
    let mut lambda = 1e-8;
    let mut iterations = 0;
    while iterations < MAX_ITERATIONS && max_abs(&r).is_finite() && max_abs(&r) > TOLERANCE {
        iterations += 1;
        let weighted = SMatrix::<f64, N, N>::from_fn(|i, j| weight[i] * jac[(i, j)]);
        let scale: [f64; N] =
            std::array::from_fn(|j| weighted.column(j).norm_squared().max(1e-12).sqrt());
        let a = SMatrix::<f64, N, N>::from_fn(|i, j| weighted[(i, j)] / scale[j]);
        let rv = SVector::<f64, N>::from_fn(|i, _| weight[i] * r[i]);
        let at = a.transpose();
        let ata = at * a;
        let gradient = at * rv;
        let mut accepted = false;
        for _ in 0..30 {
            let mut damped = ata;
            for i in 0..N {
                damped[(i, i)] += lambda;
            }
            let Some(scaled_step) = damped.lu().solve(&(-gradient)) else {
                lambda *= 10.0;
                continue;
            };
            let step = SVector::<f64, N>::from_fn(|i, _| scaled_step[i] / scale[i]);
            // Keep angles where the equations make sense.
            let mut trial = z;
            for i in 0..N {
                trial[i] += step[i];
            }
            trial[ALPHA] = trial[ALPHA].clamp(-1.4, 1.4);
            trial[BETA] = trial[BETA].clamp(-1.4, 1.4);
            trial[THETA] = trial[THETA].clamp(-1.55, 1.55);
            if problem.fixed_throttle.is_some() {
                trial[THROTTLE] = trial[THROTTLE].clamp(-1.4, 1.4);
            }
            // Surfaces stay within twice their travel (and 60 deg for an angle): beyond
            // that the tables' extrapolation has no meaning, and a limit is reported
            // instead.
            for (i, role) in ControlRole::ALL[..3].iter().enumerate() {
                let [lo, hi] = problem.aircraft.controls.limits(*role);
                let twice = 2.0 * lo.abs().max(hi.abs());
                let reach = match problem.aircraft.controls.role(*role).map(|d| d.unit) {
                    Some(ControlUnit::Angle) | None => twice.min(SURFACE_SEARCH_LIMIT),
                    Some(_) => twice,
                };
                trial[CONTROLS0 + i] = trial[CONTROLS0 + i].clamp(-reach, reach);
            }
            let mut r_trial = [0.0; N];
            problem.residuals(&trial, &mut r_trial);
            if max_abs(&trial).is_finite()
                && max_abs(&r_trial).is_finite()
                && sum_sq(&r_trial) < sum_sq(&r)
            {
                z = trial;
                lambda = (lambda * 0.1).max(1e-15);
                accepted = true;
                break;
            }
            lambda *= 10.0;
        }
        if !accepted {
            break;
        }
        (r, jac) = problem.linearized(&z);
    }
    (z, r, iterations)
}

/// Levenberg-Marquardt from `z` ([`solve_n`]) with dual numbers no wider than they
/// must be: [`BASE`] unknowns without internal states, one more with one (an engine's
/// power), 20 for up to 8 (an airliner's spools and flight control states), else all
/// [`MAX_UNKNOWNS`], the unused ones pinned at zero.
pub(super) fn solve(problem: &Problem, z: Vector, weighting: Weighting) -> (Vector, Vector, usize) {
    fn run<const N: usize>(
        problem: &Problem,
        z: &Vector,
        weighting: Weighting,
    ) -> (Vector, Vector, usize)
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        let pad = |x: [f64; N]| std::array::from_fn(|i| if i < N { x[i] } else { 0.0 });
        let (z, r, n) = solve_n::<N>(problem, std::array::from_fn(|i| z[i]), weighting);
        (pad(z), pad(r), n)
    }
    match problem.unknowns() {
        BASE => run::<BASE>(problem, &z, weighting),
        13 => run::<13>(problem, &z, weighting),
        n if n <= 20 => run::<20>(problem, &z, weighting),
        _ => solve_n::<MAX_UNKNOWNS>(problem, z, weighting),
    }
}
