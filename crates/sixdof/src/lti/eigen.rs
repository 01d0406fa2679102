//! The eigen-decomposition of a real square matrix: [`eigenvalues`] alone, sorted, and
//! [`eigen`], each eigenvalue with its unit eigenvector.
//!
//! The solver is faer's general (nonsymmetric) one. faer does not normalize
//! eigenvectors, and for a defective eigenvalue (a Jordan block) it returns several nearly
//! parallel vectors with huge entries and eigenvalues split by rounding (by about
//! `sqrt(eps |A|)` for a block of two). [`eigen`] normalizes every vector, flags pairs
//! whose vectors are within [`NEAR_DEFECTIVE_ANGLE`] of each other
//! ([`EigenPair::near_defective`]), and where they are within [`DEFECTIVE_ANGLE`] — the
//! solver did not resolve two directions — replaces the split eigenvalues by their mean
//! (the well-conditioned quantity of a cluster) and the repeated vectors by the Jordan
//! chain `(A - mu I) w_(k+1) = w_k` (minimum-norm solutions), so that a defective mode gets
//! the direction it actually excites instead of a copy of its neighbour's.
//!
//! Every SVD here has an iteration cap and refuses a matrix that is not finite.

use nalgebra::DMatrix;

/// A complex number (eigenvalue), `re + i im`, 1/s.
pub type Complex = num_complex::Complex64;

/// Eigenvalues of a real square matrix (faer's general eigensolver), sorted by real part
/// then imaginary part; all NaN if an entry is not finite or the solver fails (the
/// solver is not given a non-finite matrix).
pub fn eigenvalues(a: &DMatrix<f64>) -> Vec<Complex> {
    let n = a.nrows();
    if n == 0 {
        return Vec::new();
    }
    if a.iter().any(|x| !x.is_finite()) {
        return vec![Complex::new(f64::NAN, f64::NAN); n];
    }
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let mut values: Vec<Complex> = match m.eigenvalues() {
        Ok(v) => v.into_iter().map(|c| Complex::new(c.re, c.im)).collect(),
        Err(_) => vec![Complex::new(f64::NAN, f64::NAN); n],
    };
    values.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    values
}

/// Eigenvectors closer than this (rad, in the coordinates they were computed in) flag
/// their pairs [`EigenPair::near_defective`]: the eigenvalues are then sensitive to the
/// data by about `1 / angle` times its relative error, and the vectors by more.
pub const NEAR_DEFECTIVE_ANGLE: f64 = 1e-2;

/// Eigenvectors closer than this (rad) are taken as one direction the solver did not
/// resolve: the eigenvalue is defective to working precision, and the group is replaced
/// by its mean eigenvalue and Jordan chain (module docs).
pub const DEFECTIVE_ANGLE: f64 = 1e-4;

/// Singular values below this fraction of the largest are zero in the pseudo-inverses of
/// the Jordan chain and in the null-space fallback.
const PSEUDO_INVERSE_CUTOFF: f64 = 1e-8;

/// Why an eigen-decomposition could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EigenError {
    /// An entry of the matrix is NaN or infinite.
    #[error("entry ({row}, {column}) = {value} is not a finite number")]
    NotFinite {
        /// Row index.
        row: usize,
        /// Column index.
        column: usize,
        /// The entry.
        value: f64,
    },
    /// faer's solver did not converge.
    #[error("the eigensolver did not converge on this matrix")]
    NoConvergence,
}

/// One eigenvalue and its unit eigenvector.
#[derive(Debug, Clone, PartialEq)]
pub struct EigenPair {
    /// The eigenvalue, 1/s. Both members of a conjugate pair are listed.
    pub value: Complex,
    /// The eigenvector, unit 2-norm, its largest component real and positive. For a
    /// defective eigenvalue, a vector of its Jordan chain (see [`EigenPair::generalized`]).
    pub vector: Vec<Complex>,
    /// Its vector is within [`NEAR_DEFECTIVE_ANGLE`] of another's.
    pub near_defective: bool,
    /// The vector is a generalized eigenvector (a Jordan chain vector), not an
    /// eigenvector: the eigenvalue is defective and has fewer eigenvectors than its
    /// multiplicity.
    pub generalized: bool,
}

/// The eigenvalues and unit eigenvectors of a real square matrix (faer), with defective
/// eigenvalues resolved and flagged (module docs). The order is faer's.
pub fn eigen(a: &DMatrix<f64>) -> Result<Vec<EigenPair>, EigenError> {
    let n = a.nrows();
    for r in 0..n {
        for c in 0..a.ncols() {
            if !a[(r, c)].is_finite() {
                return Err(EigenError::NotFinite {
                    row: r,
                    column: c,
                    value: a[(r, c)],
                });
            }
        }
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let e = m.eigen().map_err(|_| EigenError::NoConvergence)?;
    let mut pairs: Vec<EigenPair> = (0..n)
        .map(|k| {
            let s = e.S()[k];
            let value = Complex::new(s.re, s.im);
            let raw: Vec<Complex> = (0..n)
                .map(|i| {
                    let c = e.U()[(i, k)];
                    Complex::new(c.re, c.im)
                })
                .collect();
            let vector = normalized(&raw).unwrap_or_else(|| null_vector(a, value));
            EigenPair {
                value,
                vector,
                near_defective: false,
                generalized: false,
            }
        })
        .collect();
    resolve_defects(a, &mut pairs);
    Ok(pairs)
}

/// `v / |v|` with its largest component rotated to the positive real axis, or `None` if
/// `v` is zero or not finite.
fn normalized(v: &[Complex]) -> Option<Vec<Complex>> {
    let norm = v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    if !norm.is_finite() || norm == 0.0 {
        return None;
    }
    let largest = v
        .iter()
        .copied()
        .max_by(|x, y| x.norm().total_cmp(&y.norm()))?;
    let phase = largest.conj() / largest.norm();
    Some(v.iter().map(|c| c * phase / norm).collect())
}

/// `sum conj(x_i) y_i`.
fn inner(x: &[Complex], y: &[Complex]) -> Complex {
    x.iter().zip(y).map(|(a, b)| a.conj() * b).sum()
}

/// Sine of the angle between two unit vectors: `|y - (x^H y) x|`.
fn sine_between(x: &[Complex], y: &[Complex]) -> f64 {
    let p = inner(x, y);
    x.iter()
        .zip(y)
        .map(|(a, b)| (b - p * a).norm_sqr())
        .sum::<f64>()
        .sqrt()
}

/// `A - mu I` as a complex matrix.
fn shifted(a: &DMatrix<f64>, mu: Complex) -> DMatrix<Complex> {
    DMatrix::from_fn(a.nrows(), a.ncols(), |r, c| {
        let d = if r == c { mu } else { Complex::new(0.0, 0.0) };
        Complex::new(a[(r, c)], 0.0) - d
    })
}

/// Iterations nalgebra's SVD may take: without a cap it never stops on a matrix holding
/// NaN (a subnormal reference speed once hung `modes` this way); a finite 20 x 20 matrix
/// converges in a few dozen.
const SVD_ITERATION_CAP: usize = 10_000;

/// The SVD of `m` (with `U` if `with_u`, always `V^T`), or `None` if `m` is not finite or
/// the iteration reaches [`SVD_ITERATION_CAP`].
fn capped_svd(
    m: DMatrix<Complex>,
    with_u: bool,
) -> Option<nalgebra::linalg::SVD<Complex, nalgebra::Dyn, nalgebra::Dyn>> {
    if m.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())) {
        return None;
    }
    m.try_svd(with_u, true, f64::EPSILON, SVD_ITERATION_CAP)
}

/// The right singular vector of `A - mu I` with the smallest singular value: the
/// eigenvector when faer's is unusable.
fn null_vector(a: &DMatrix<f64>, mu: Complex) -> Vec<Complex> {
    let n = a.nrows();
    let fallback = || {
        let mut e = vec![Complex::new(0.0, 0.0); n];
        e[0] = Complex::new(1.0, 0.0);
        e
    };
    let Some(svd) = capped_svd(shifted(a, mu), false) else {
        return fallback();
    };
    let Some(v_t) = svd.v_t else {
        return fallback();
    };
    let k = (0..svd.singular_values.len())
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .unwrap_or(0);
    let v: Vec<Complex> = (0..n).map(|i| v_t[(k, i)].conj()).collect();
    normalized(&v).unwrap_or_else(fallback)
}

/// The minimum-norm solution of `(A - mu I) x = b`, normalized.
fn chain_step(a: &DMatrix<f64>, mu: Complex, b: &[Complex]) -> Option<Vec<Complex>> {
    let svd = capped_svd(shifted(a, mu), true)?;
    let largest = svd.singular_values.iter().fold(0.0f64, |m, s| m.max(*s));
    let pinv = svd.pseudo_inverse(PSEUDO_INVERSE_CUTOFF * largest).ok()?;
    let x = pinv * nalgebra::DVector::from_column_slice(b);
    normalized(x.as_slice())
}

/// Flags nearly parallel eigenvectors and replaces the groups the solver did not
/// resolve by their mean eigenvalue and Jordan chain.
fn resolve_defects(a: &DMatrix<f64>, pairs: &mut [EigenPair]) {
    let n = pairs.len();
    let mut group: Vec<usize> = (0..n).collect();
    fn root(group: &mut [usize], mut i: usize) -> usize {
        while group[i] != i {
            group[i] = group[group[i]];
            i = group[i];
        }
        i
    }
    for i in 0..n {
        for j in i + 1..n {
            let sine = sine_between(&pairs[i].vector, &pairs[j].vector);
            if sine < NEAR_DEFECTIVE_ANGLE {
                pairs[i].near_defective = true;
                pairs[j].near_defective = true;
            }
            if sine < DEFECTIVE_ANGLE {
                let (ri, rj) = (root(&mut group, i), root(&mut group, j));
                group[rj] = ri;
            }
        }
    }
    let scale = a.abs().max().max(f64::MIN_POSITIVE);
    for r in 0..n {
        let members: Vec<usize> = (0..n).filter(|&i| root(&mut group, i) == r).collect();
        if members.len() < 2 {
            continue;
        }
        let k = members.len() as f64;
        let mut mu: Complex = members.iter().map(|&i| pairs[i].value).sum::<Complex>() / k;
        // A group holding a conjugate pair (or several) is a real eigenvalue.
        let real = mu.im.abs() <= 1e-12 * scale;
        if real {
            mu.im = 0.0;
        }
        // The representative eigenvector: the group's vectors, phase-aligned, averaged.
        let first = pairs[members[0]].vector.clone();
        let mut sum = vec![Complex::new(0.0, 0.0); first.len()];
        for &i in &members {
            let p = inner(&pairs[i].vector, &first);
            let align = if p.norm() > 0.0 {
                p / p.norm()
            } else {
                Complex::new(1.0, 0.0)
            };
            for (s, v) in sum.iter_mut().zip(&pairs[i].vector) {
                *s += v * align;
            }
        }
        if real {
            sum.iter_mut().for_each(|c| c.im = 0.0);
        }
        let mut vector = normalized(&sum).unwrap_or(first);
        for (step, &i) in members.iter().enumerate() {
            if step > 0 {
                vector = chain_step(a, mu, &vector).unwrap_or_else(|| null_vector(a, mu));
                if real {
                    vector.iter_mut().for_each(|c| c.im = 0.0);
                    vector = normalized(&vector).unwrap_or_else(|| null_vector(a, mu));
                }
            }
            pairs[i].value = mu;
            pairs[i].vector = vector.clone();
            pairs[i].near_defective = true;
            pairs[i].generalized = step > 0;
        }
    }
}

/// `(mu I - A) x = b`, by LU, or by the pseudo-inverse where `mu` is an eigenvalue of `A`.
pub(crate) fn solve_shifted(a: &DMatrix<f64>, mu: Complex, b: &[Complex]) -> Vec<Complex> {
    let n = a.nrows();
    if n == 0 {
        return Vec::new();
    }
    let m = -shifted(a, mu);
    let rhs = nalgebra::DVector::from_column_slice(b);
    if let Some(x) = m.clone().lu().solve(&rhs) {
        if x.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
            return x.as_slice().to_vec();
        }
    }
    let Some(svd) = capped_svd(m, true) else {
        return vec![Complex::new(0.0, 0.0); n];
    };
    let largest = svd.singular_values.iter().fold(0.0f64, |s, v| s.max(*v));
    match svd.pseudo_inverse(PSEUDO_INVERSE_CUTOFF * largest.max(f64::MIN_POSITIVE)) {
        Ok(p) => (p * rhs).as_slice().to_vec(),
        Err(_) => vec![Complex::new(0.0, 0.0); n],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rotation_generator_has_imaginary_eigenvalues() {
        // [[0, -w], [w, 0]] has eigenvalues +-i w.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 2.0, 0.0]);
        let e = eigenvalues(&a);
        assert!((e[0] - Complex::new(0.0, -2.0)).norm() < 1e-12);
        assert!((e[1] - Complex::new(0.0, 2.0)).norm() < 1e-12);
    }

    #[test]
    fn a_triangular_matrix_has_its_diagonal() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 5.0, 7.0, 0.0, -3.0, 2.0, 0.0, 0.0, 0.5]);
        let e = eigenvalues(&a);
        for (got, want) in e.iter().zip([-3.0, -1.0, 0.5]) {
            assert!((got.re - want).abs() < 1e-12 && got.im.abs() < 1e-12);
        }
    }

    #[test]
    fn eigenvectors_are_unit_and_satisfy_the_eigen_equation() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.5, -3.0, -1.0, 0.0, 0.2, 0.1, -4.0]);
        for p in eigen(&a).unwrap() {
            let norm: f64 = p.vector.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-12);
            for r in 0..3 {
                let av: Complex = (0..3).map(|c| a[(r, c)] * p.vector[c]).sum();
                assert!((av - p.value * p.vector[r]).norm() < 1e-12);
            }
            assert!(!p.near_defective);
        }
    }

    #[test]
    fn a_jordan_block_gives_its_eigenvector_and_a_generalized_one() {
        // [[-1, 1], [0, -1]]: eigenvalue -1 twice, eigenvector (1, 0), chain (0, 1).
        let a = DMatrix::from_row_slice(2, 2, &[-1.0, 1.0, 0.0, -1.0]);
        let pairs = eigen(&a).unwrap();
        assert!(pairs.iter().all(|p| p.near_defective));
        assert!(pairs
            .iter()
            .all(|p| (p.value - Complex::new(-1.0, 0.0)).norm() < 1e-12));
        let eigenvector = pairs.iter().find(|p| !p.generalized).unwrap();
        let chain = pairs.iter().find(|p| p.generalized).unwrap();
        assert!((eigenvector.vector[0].norm() - 1.0).abs() < 1e-9);
        assert!((chain.vector[1].norm() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_repeated_eigenvalue_with_two_eigenvectors_is_not_defective() {
        let a = DMatrix::from_row_slice(2, 2, &[-2.0, 0.0, 0.0, -2.0]);
        let pairs = eigen(&a).unwrap();
        assert!(pairs.iter().all(|p| !p.near_defective && !p.generalized));
    }

    #[test]
    fn non_finite_entries_are_refused() {
        let a = DMatrix::from_row_slice(2, 2, &[-2.0, f64::NAN, 0.0, -2.0]);
        assert!(matches!(
            eigen(&a),
            Err(EigenError::NotFinite {
                row: 0,
                column: 1,
                ..
            })
        ));
    }

    #[test]
    fn a_matrix_holding_nan_has_no_svd() {
        // NaN once sent nalgebra's uncapped SVD into an endless loop.
        let nan = DMatrix::from_element(2, 2, Complex::new(f64::NAN, 0.0));
        assert!(capped_svd(nan, true).is_none());
    }
}
