//! Transfer functions of a linear model whose outputs are its states (`C = I`):
//! `G_ij(s) = e_i^T (sI - A)^-1 b_j = num_ij(s) / det(sI - A)`.
//!
//! # Method
//!
//! Numerators and denominator come together from the Faddeev-LeVerrier recursion
//! (Faddeev & Faddeeva, *Computational Methods of Linear Algebra*, 1963, sec. 24;
//! Kailath, *Linear Systems*, 1980, sec. 2.2):
//!
//! ```text
//! M_1 = I,  c_1 = -tr(A)
//! M_k = A M_(k-1) + c_(k-1) I,  c_k = -tr(A M_k) / k          (k = 2..n)
//! det(sI - A)  = s^n + c_1 s^(n-1) + ... + c_n
//! adj(sI - A)  = M_1 s^(n-1) + M_2 s^(n-2) + ... + M_n
//! ```
//!
//! so `num_ij(s) = sum_k (M_k B)_ij s^(n-k)`: every numerator of the model exactly, in
//! exact arithmetic, without the cancellation of `det(sI - A + b_j c_i) - det(sI - A)`,
//! and independently of the eigenvalue solver, so that "the poles are the eigenvalues"
//! is a check rather than a definition. The recursion suits small models (the
//! small-disturbance models' four states: coefficients to rounding error) and loses
//! accuracy with many states and widely spread eigenvalues: the full 12-state model, whose
//! heading, position and height modes put eigenvalues near 0 beside the roll mode, loses
//! its small coefficients to cancellation. Each coefficient's rounding error is estimated
//! from the magnitude of its terms, and a model whose coefficients are not accurate to
//! [`ACCURACY`] is refused ([`ResponseError::IllConditioned`]) rather than answered
//! wrongly.
//!
//! A coefficient smaller than [`ZERO_TOLERANCE`] of the sum of the magnitudes of the
//! terms it is computed from (the same recursion run on `|A|` and `|B|`) is rounding
//! error and is set to exactly zero. That bound is unchanged by a diagonal change of
//! state units, so the test does not depend on whether a state is in m/s or rad. It is
//! what makes a free integrator (a column of zeros in `A`, such as heading) an exact pole
//! at 0 and a structural zero of a numerator an exact zero coefficient.
//!
//! Poles and zeros are the roots of the denominator and numerator, the eigenvalues of
//! their companion matrices ([`crate::lti::eigenvalues`]), roots at 0 counted exactly
//! from trailing zero coefficients.

use nalgebra::DMatrix;

use super::ResponseError;
use crate::lti::{eigenvalues, Complex, LinearModel};

/// A polynomial coefficient below this fraction of the magnitude of the terms it is the
/// sum of is rounding error, taken as exactly zero (module docs).
pub const ZERO_TOLERANCE: f64 = 1e-11;

/// The largest estimated relative error of a coefficient accepted: `n eps` times the
/// magnitude of the terms it is summed from, over its value. Beyond it the recursion has
/// lost the small coefficients to cancellation and the model is refused.
pub const ACCURACY: f64 = 1e-8;

/// One output/input transfer function `num(s) / den(s)` of a linear model.
///
/// Polynomials are coefficient vectors with the highest power of `s` first:
/// `[a_0, a_1, ..., a_m]` is `a_0 s^m + a_1 s^(m-1) + ... + a_m`.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    /// `output/input`, e.g. `q/elevator`.
    pub name: String,
    /// The output: a state of the model.
    pub output: String,
    /// SI unit of the output.
    pub output_unit: String,
    /// The input: a control of the model.
    pub input: String,
    /// SI unit of the input.
    pub input_unit: String,
    /// Numerator, highest power first, leading zero coefficients removed; the zero
    /// polynomial (an output the input does not reach) is `[0.0]`. The coefficient of
    /// `s^k` has units of output per input times `s^-(n-k)`, `n` the number of states.
    pub numerator: Vec<f64>,
    /// Denominator `det(sI - A)`, the characteristic polynomial: monic, degree `n`,
    /// highest power first, the same for every transfer function of a model.
    pub denominator: Vec<f64>,
    /// Roots of the denominator, 1/s, sorted by real part then imaginary part. They are
    /// the eigenvalues of `A`, every one, including those a numerator cancels.
    #[cfg_attr(
        feature = "serde",
        serde(serialize_with = "crate::lti::serialize_complex_list")
    )]
    pub poles: Vec<Complex>,
    /// Roots of the numerator, 1/s, sorted like the poles; empty for a constant or zero
    /// numerator.
    #[cfg_attr(
        feature = "serde",
        serde(serialize_with = "crate::lti::serialize_complex_list")
    )]
    pub zeros: Vec<Complex>,
    /// Static (DC) gain `lim s->0 num(s)/den(s)`, output unit per input unit: with `A`
    /// invertible it is `num(0)/den(0)`, the entry of `-A^-1 B`. A pole at 0 (a free
    /// integrator: heading, or a position) cancelled by a zero at 0 leaves a finite
    /// limit, which is given; one that is not cancelled makes the gain infinite: `None`.
    pub static_gain: Option<f64>,
}

impl TransferFunction {
    /// The value `num(s) / den(s)` at a complex frequency `s` (1/s), `None` at a pole
    /// (where the denominator is exactly zero or the quotient overflows).
    pub fn evaluate(&self, s: Complex) -> Option<Complex> {
        let den = evaluate_polynomial(&self.denominator, s);
        if den == Complex::new(0.0, 0.0) {
            return None;
        }
        let value = evaluate_polynomial(&self.numerator, s) / den;
        (value.re.is_finite() && value.im.is_finite()).then_some(value)
    }
}

/// Every output/input transfer function of a model, outputs (states) in the outer
/// order, inputs in the inner: `[x1/u1, x1/u2, ..., x2/u1, ...]`.
pub fn transfer_functions(model: &LinearModel) -> Result<Vec<TransferFunction>, ResponseError> {
    let recursion = Recursion::of(model)?;
    let mut all = Vec::with_capacity(model.states.len() * model.inputs.len());
    for i in 0..model.states.len() {
        for j in 0..model.inputs.len() {
            all.push(recursion.transfer_function(model, i, j)?);
        }
    }
    Ok(all)
}

/// The transfer function of one output (a state name) from one input (a control name).
pub fn transfer_function(
    model: &LinearModel,
    output: &str,
    input: &str,
) -> Result<TransferFunction, ResponseError> {
    let i = model
        .state_index(output)
        .ok_or_else(|| ResponseError::UnknownState {
            model: model.name.clone(),
            state: output.to_string(),
            states: model.states.clone(),
        })?;
    let j = super::input_index(model, input)?;
    Recursion::of(model)?.transfer_function(model, i, j)
}

/// The characteristic polynomial `det(sI - A)` of a square matrix, monic, highest power
/// first, by the Faddeev-LeVerrier recursion (module docs).
pub fn characteristic_polynomial(a: &DMatrix<f64>) -> Result<Vec<f64>, ResponseError> {
    let n = a.nrows();
    let model = LinearModel {
        name: "matrix".into(),
        states: (0..n).map(|i| format!("x{i}")).collect(),
        state_units: vec![String::new(); n],
        inputs: Vec::new(),
        input_units: Vec::new(),
        a: a.clone(),
        b: DMatrix::zeros(n, 0),
    };
    Ok(Recursion::of(&model)?.denominator)
}

/// The value of a polynomial (highest power first) at `s`, by Horner's rule.
pub fn evaluate_polynomial(coefficients: &[f64], s: Complex) -> Complex {
    coefficients
        .iter()
        .fold(Complex::new(0.0, 0.0), |acc, &c| acc * s + c)
}

/// The roots of a polynomial (highest power first), sorted by real part then imaginary
/// part: roots at 0 from trailing zero coefficients exactly, the others as the
/// eigenvalues of the companion matrix. Leading zeros are ignored; a constant or zero
/// polynomial has no roots.
pub fn polynomial_roots(coefficients: &[f64]) -> Result<Vec<Complex>, ResponseError> {
    if let Some(bad) = coefficients.iter().find(|c| !c.is_finite()) {
        return Err(ResponseError::NonFinite {
            what: format!("polynomial coefficient {bad}"),
        });
    }
    let Some(first) = coefficients.iter().position(|&c| c != 0.0) else {
        return Ok(Vec::new());
    };
    let p = &coefficients[first..];
    let zero_roots = p.iter().rev().take_while(|&&c| c == 0.0).count();
    let p = &p[..p.len() - zero_roots];
    let degree = p.len() - 1;
    // Companion matrix of the monic polynomial s^d + a_1 s^(d-1) + ... + a_d: first row
    // -a_1 .. -a_d, ones on the subdiagonal (Horn & Johnson, Matrix Analysis, 3.3.14).
    let companion = DMatrix::from_fn(degree, degree, |r, c| {
        if r == 0 {
            -p[c + 1] / p[0]
        } else if r == c + 1 {
            1.0
        } else {
            0.0
        }
    });
    let mut roots = eigenvalues(&companion);
    if roots
        .iter()
        .any(|z| !(z.re.is_finite() && z.im.is_finite()))
    {
        return Err(ResponseError::NonFinite {
            what: format!("the roots of a polynomial of degree {degree} (the eigensolver failed)"),
        });
    }
    roots.extend(std::iter::repeat_n(Complex::new(0.0, 0.0), zero_roots));
    roots.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    Ok(roots)
}

/// The Faddeev-LeVerrier recursion run once for a model: the denominator, every
/// `M_k B`, and the magnitude bounds of both.
struct Recursion {
    /// `det(sI - A)`, highest power first, rounding-level coefficients zeroed.
    denominator: Vec<f64>,
    /// `M_k B` for `k = 1..n` (numerator coefficients of `s^(n-k)`).
    mb: Vec<DMatrix<f64>>,
    /// The same recursion on `|A|`, `|B|`: the size of the terms of each entry.
    mb_bound: Vec<DMatrix<f64>>,
}

impl Recursion {
    fn of(model: &LinearModel) -> Result<Self, ResponseError> {
        super::check_model(model)?;
        let a = &model.a;
        let n = a.nrows();
        let abs_a = a.abs();
        let identity = DMatrix::<f64>::identity(n, n);
        let mut c = vec![1.0];
        let mut c_bound = vec![1.0];
        let mut m = identity.clone();
        let mut m_bound = identity.clone();
        let mut mb = Vec::with_capacity(n);
        let mut mb_bound = Vec::with_capacity(n);
        for k in 1..=n {
            if k > 1 {
                m = a * &m + &identity * c[k - 1];
                m_bound = &abs_a * &m_bound + &identity * c_bound[k - 1];
            }
            let am = a * &m;
            c.push(-am.trace() / k as f64);
            c_bound.push((&abs_a * &m_bound).trace() / k as f64);
            mb.push(&m * &model.b);
            mb_bound.push(&m_bound * model.b.abs());
        }
        let denominator: Vec<f64> = c
            .iter()
            .zip(&c_bound)
            .map(|(&ck, &bound)| zero_rounding(ck, bound))
            .collect();
        // The rounding error of a coefficient is about n eps times the magnitude of its
        // terms; relative to the coefficient itself, that is its accuracy.
        let mut error = 0.0f64;
        let mut track = |value: f64, bound: f64| {
            if value != 0.0 {
                error = error.max(n as f64 * f64::EPSILON * bound / value.abs());
            }
        };
        for (&ck, &bound) in denominator.iter().zip(&c_bound) {
            track(ck, bound);
        }
        for (m, bound) in mb.iter().zip(&mb_bound) {
            for (&v, &b) in m.iter().zip(bound.iter()) {
                track(zero_rounding(v, b), b);
            }
        }
        if error > ACCURACY {
            return Err(ResponseError::IllConditioned {
                model: model.name.clone(),
                error,
            });
        }
        Ok(Self {
            denominator,
            mb,
            mb_bound,
        })
    }

    fn transfer_function(
        &self,
        model: &LinearModel,
        i: usize,
        j: usize,
    ) -> Result<TransferFunction, ResponseError> {
        let coefficients: Vec<f64> = self
            .mb
            .iter()
            .zip(&self.mb_bound)
            .map(|(mb, bound)| zero_rounding(mb[(i, j)], bound[(i, j)]))
            .collect();
        let numerator = match coefficients.iter().position(|&c| c != 0.0) {
            Some(first) => coefficients[first..].to_vec(),
            None => vec![0.0],
        };
        let poles = polynomial_roots(&self.denominator)?;
        let zeros = polynomial_roots(&numerator)?;
        let static_gain = static_gain(&numerator, &self.denominator);
        Ok(TransferFunction {
            name: format!("{}/{}", model.states[i], model.inputs[j]),
            output: model.states[i].clone(),
            output_unit: model.state_units[i].clone(),
            input: model.inputs[j].clone(),
            input_unit: model.input_units[j].clone(),
            numerator,
            denominator: self.denominator.clone(),
            poles,
            zeros,
            static_gain,
        })
    }
}

/// `value`, or exactly 0 where it is below [`ZERO_TOLERANCE`] of the magnitude `bound`
/// of the terms it was summed from.
fn zero_rounding(value: f64, bound: f64) -> f64 {
    if value.abs() <= ZERO_TOLERANCE * bound {
        0.0
    } else {
        value
    }
}

/// `lim s->0 num(s)/den(s)`: the ratio of the coefficients of the lowest power of `s`
/// the denominator has; `None` where the numerator has a lower one (an integrator the
/// numerator does not cancel).
fn static_gain(numerator: &[f64], denominator: &[f64]) -> Option<f64> {
    // Coefficient of s^k, k from 0 up.
    let power = |p: &[f64], k: usize| p.iter().rev().nth(k).copied().unwrap_or(0.0);
    let lowest = (0..denominator.len()).find(|&k| power(denominator, k) != 0.0)?;
    if (0..lowest).any(|k| power(numerator, k) != 0.0) {
        return None;
    }
    let gain = power(numerator, lowest) / power(denominator, lowest);
    gain.is_finite().then_some(gain)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_a_known_cubic() {
        // (s + 1)(s - 2)(s + 3) = s^3 + 2 s^2 - 5 s - 6.
        let roots = polynomial_roots(&[1.0, 2.0, -5.0, -6.0]).unwrap();
        for (got, want) in roots.iter().zip([-3.0, -1.0, 2.0]) {
            assert!((got - Complex::new(want, 0.0)).norm() < 1e-12, "{roots:?}");
        }
        // Leading and trailing zeros: 0 s^3 + s^2 + s + 0 has roots -1 and exactly 0.
        let roots = polynomial_roots(&[0.0, 1.0, 1.0, 0.0]).unwrap();
        assert_eq!(roots.len(), 2);
        assert!((roots[0] + 1.0).norm() < 1e-14);
        assert_eq!(roots[1], Complex::new(0.0, 0.0));
        assert!(polynomial_roots(&[0.0, 0.0]).unwrap().is_empty());
        assert!(polynomial_roots(&[3.0]).unwrap().is_empty());
    }

    #[test]
    fn characteristic_polynomial_of_a_triangular_matrix() {
        // Eigenvalues -1, -2, 0: s (s + 1)(s + 2) = s^3 + 3 s^2 + 2 s, the last exactly 0.
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 4.0, 5.0, 0.0, -2.0, 6.0, 0.0, 0.0, 0.0]);
        let p = characteristic_polynomial(&a).unwrap();
        assert_eq!(p.len(), 4);
        for (got, want) in p.iter().zip([1.0, 3.0, 2.0, 0.0]) {
            assert!((got - want).abs() < 1e-14, "{p:?}");
        }
        assert_eq!(p[3], 0.0);
    }

    #[test]
    fn static_gain_limits() {
        // 2 / (s + 4) -> 0.5; s / (s (s + 2)) -> 0.5; 1 / (s (s + 2)) -> infinite.
        assert_eq!(static_gain(&[2.0], &[1.0, 4.0]), Some(0.5));
        assert_eq!(static_gain(&[1.0, 0.0], &[1.0, 2.0, 0.0]), Some(0.5));
        assert_eq!(static_gain(&[1.0], &[1.0, 2.0, 0.0]), None);
        assert_eq!(static_gain(&[0.0], &[1.0, 2.0, 0.0]), Some(0.0));
    }
}
