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
/// A start not yet converged ([`CONVERGED`]) is abandoned when its last this many steps
/// decreased the sum of squares by less than [`STALL_DECREASE`] in all (MINPACK's "not making good progress", Moré,
/// Garbow & Hillstrom 1980): a local minimum of the residuals that is not a trim, or a
/// kink in the data the steps cross back and forth (the B747's drag in sideslip,
/// `|beta|`, at beta = 0), where the next start may converge.
const STALL_STEPS: usize = 10;
/// The relative decrease of the sum of squares over [`STALL_STEPS`] steps below which
/// a start is abandoned.
const STALL_DECREASE: f64 = 1e-3;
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
/// The exact (dual-number) Jacobian is taken at the start and after any step that
/// fails; after an accepted step it is carried forward by Broyden's rank-one update
/// ([`broyden_update`]), which costs the one evaluation of the residuals the step
/// needed anyway, where the exact Jacobian costs one on `N`-wide duals. Near the trim
/// the updated Jacobian converges superlinearly (Dennis & Schnabel, *Numerical Methods
/// for Unconstrained Optimization and Nonlinear Equations*, 8.2). A step proposed by an
/// updated Jacobian that does not decrease the sum of squares is discarded and the
/// exact Jacobian taken afresh at the same point, so the damping grows only on an
/// exact Jacobian: where Broyden's steps fail, the iteration is Levenberg-Marquardt's.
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
    // Whether `jac` is the exact Jacobian at `z`, or Broyden's update of one.
    let mut exact = true;
    // The sum of squares after each step.
    let mut progress = vec![sum_sq(&r)];
    while iterations < MAX_ITERATIONS && max_abs(&r).is_finite() && max_abs(&r) > TOLERANCE {
        let mut a = SMatrix::<f64, N, N>::from_fn(|i, j| weight[i] * jac[(i, j)]);
        let scale: [f64; N] = std::array::from_fn(|j| a.column(j).norm_squared().max(1e-12).sqrt());
        for (j, s) in scale.iter().enumerate() {
            a.column_mut(j).unscale_mut(*s);
        }
        let rv = SVector::<f64, N>::from_fn(|i, _| weight[i] * r[i]);
        let ata = a.tr_mul(&a);
        let gradient = a.tr_mul(&rv);
        let mut accepted = false;
        for _ in 0..30 {
            let mut damped = ata;
            for i in 0..N {
                damped[(i, i)] += lambda;
            }
            // `J^T J + lambda I` is symmetric positive definite: Cholesky's factors, or a
            // larger damping where rounding leaves it not so.
            let Some(scaled_step) = damped.cholesky().map(|c| c.solve(&(-gradient))) else {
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
                broyden_update(&mut jac, &scale, &trial, &z, &r_trial, &r);
                z = trial;
                r = r_trial;
                lambda = (lambda * 0.1).max(1e-15);
                accepted = true;
                break;
            }
            if !exact {
                break;
            }
            lambda *= 10.0;
        }
        if accepted {
            iterations += 1;
            exact = false;
            progress.push(sum_sq(&r));
            if let [before, .., now] = progress[progress.len().saturating_sub(STALL_STEPS + 1)..] {
                if progress.len() > STALL_STEPS
                    && max_abs(&r) > CONVERGED
                    && now > (1.0 - STALL_DECREASE) * before
                {
                    break;
                }
            }
        } else if exact {
            iterations += 1;
            break;
        } else {
            (r, jac) = problem.linearized(&z);
            exact = true;
        }
    }
    (z, r, iterations)
}

/// Broyden's update of the Jacobian `jac` after the step `s = z_new - z` changed the
/// residuals from `r` to `r_new`: `J += (dr - J s) (D^2 s)^T / (s^T D^2 s)`, the least
/// change in `J D^-1` (the unknowns scaled by `scale`, `D`, to unit columns as the
/// step is solved) that makes `J s = dr` (Dennis & Schnabel 8.2). Columns the step does
/// not move (held unknowns) are unchanged.
fn broyden_update<const N: usize>(
    jac: &mut SMatrix<f64, N, N>,
    scale: &[f64; N],
    z_new: &[f64; N],
    z: &[f64; N],
    r_new: &[f64; N],
    r: &[f64; N],
) {
    let s: [f64; N] = std::array::from_fn(|j| z_new[j] - z[j]);
    let ds: [f64; N] = std::array::from_fn(|j| scale[j] * scale[j] * s[j]);
    let norm: f64 = s.iter().zip(&ds).map(|(a, b)| a * b).sum();
    if !(norm > 0.0 && norm.is_finite()) {
        return;
    }
    for i in 0..N {
        let predicted: f64 = (0..N).map(|j| jac[(i, j)] * s[j]).sum();
        let miss = (r_new[i] - r[i] - predicted) / norm;
        for j in 0..N {
            jac[(i, j)] += miss * ds[j];
        }
    }
}

/// Levenberg-Marquardt from `z` ([`solve_n`]) on matrices no larger than they must be:
/// [`BASE`] unknowns without internal states, one more with one (an engine's power), 20
/// for up to 8 (an airliner's spools and flight control states), else all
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Broyden's update meets the secant condition `J s = dr` and changes `J` only
    /// along `D^2 s`: a direction `t` with `t^T D^2 s = 0` keeps its image `J t`.
    #[test]
    fn broydens_update_meets_the_secant_condition_and_changes_nothing_else() {
        let mut jac = SMatrix::<f64, 3, 3>::new(2.0, -1.0, 0.5, 0.0, 3.0, 1.0, 4.0, 0.0, -2.0);
        let before = jac;
        let scale = [1.0, 10.0, 0.1];
        let (z, z_new) = ([0.1, -0.2, 0.3], [0.4, 0.1, 0.2]);
        let (r, r_new) = ([1.0, 2.0, 3.0], [0.5, 2.5, 1.0]);
        broyden_update(&mut jac, &scale, &z_new, &z, &r_new, &r);
        let s = SVector::<f64, 3>::from_fn(|j, _| z_new[j] - z[j]);
        let dr = SVector::<f64, 3>::from_fn(|i, _| r_new[i] - r[i]);
        assert!((jac * s - dr).norm() < 1e-12, "{}", jac * s - dr);
        // t = (D^2 s) x e: orthogonal to D^2 s.
        let ds = SVector::<f64, 3>::from_fn(|j, _| scale[j] * scale[j] * s[j]);
        let t = ds.cross(&SVector::<f64, 3>::new(0.0, 0.0, 1.0));
        assert!(t.dot(&ds).abs() < 1e-12);
        assert!((jac * t - before * t).norm() < 1e-12);
        // A step that moves nothing leaves the Jacobian as it was.
        let mut same = before;
        broyden_update(&mut same, &scale, &z, &z, &r_new, &r);
        assert_eq!(same, before);
    }
}
