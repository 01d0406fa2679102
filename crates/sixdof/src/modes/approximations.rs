//! The classical literal approximations of the modes, from the dimensional derivatives
//! of the ledger ([`crate::linearize::ledger`]), beside the exact roots.
//!
//! Notation as in theory.md, SI, stability axes: `Z_alpha = u0 Z_w`, `M_alpha = u0 M_w`,
//! `M_alpha' = u0 M_w'`, `Y_beta = u0 Y_v`, `L'_beta = u0 L'_v`, `N'_beta = u0 N'_v`;
//! the lateral derivatives are the primed ones (the products of inertia folded in), as
//! in the lateral state matrix.
//!
//! | name | mode | formula |
//! |---|---|---|
//! | `short_period` | short period | `s^2 - (Z_alpha/u0 + M_q + M_alpha') s + (Z_alpha M_q/u0 - M_alpha) = 0` |
//! | `phugoid_lanchester` | phugoid | `s^2 - X_u s - g Z_u/u0 = 0`: `omega^2 = -g Z_u/u0`, `zeta = -X_u/(2 omega)` |
//! | `phugoid_m_u` | phugoid | quasi-static alpha and q (below) |
//! | `roll` | roll | `lambda = L'_p` |
//! | `spiral` | spiral | `lambda = -(g/u0) (L'_beta N'_r - L'_r N'_beta) / (L'_beta N'_p - L'_p N'_beta)` |
//! | `dutch_roll_2dof` | Dutch roll | `s^2 - (Y_beta/u0 + N'_r) s + (Y_beta N'_r - N'_beta Y_r + u0 N'_beta)/u0 = 0` |
//! | `dutch_roll_3dof` | Dutch roll | the oscillatory roots of the `[beta, p, r]` block (no gravity term) |
//!
//! Sources: R. C. Nelson, *Flight Stability and Automatic Control*, 2nd ed. (1998),
//! sections 4.4 and 5.3 (short period, Lanchester phugoid in derivative form, roll,
//! spiral and Dutch roll approximations); B. Etkin and L. D. Reid, *Dynamics of Flight*,
//! 3rd ed. (1996), 6.3 and 6.8 (the same, and Lanchester's `omega = sqrt 2 g/u0`, `zeta =
//! C_D/(sqrt 2 C_L)`, to which `omega^2 = -g Z_u/u0`, `zeta = -X_u/(2 omega)` reduce with
//! `Z_u = -2g/u0` and `X_u = -2 g C_D/(C_L u0)`); D. McRuer, I. Ashkenas and D. Graham,
//! *Aircraft Dynamics and Automatic Control* (1973), ch. 7 (the phugoid with `M_u` and the
//! three-degree-of-freedom Dutch roll).
//!
//! The phugoid with `M_u` takes the pitching moment and the normal force in equilibrium
//! through the slow motion (`q' = 0`, `alpha' = 0` with `q = theta'`):
//! `0 = Z_u u + Z_alpha alpha + u0 theta'` and `0 = M_u u + M_alpha alpha + M_q theta'`
//! give `alpha = c_alpha u`, `theta' = c_theta u` with `D = Z_alpha M_q - u0 M_alpha`,
//! `c_alpha = (u0 M_u - Z_u M_q)/D`, `c_theta = (M_alpha Z_u - Z_alpha M_u)/D`; the speed
//! equation `u' = X_u u + X_alpha alpha - g theta` then gives
//! `s^2 - (X_u + X_alpha c_alpha) s + g c_theta = 0`, whose frequency is Lanchester's
//! with `M_u = 0` and `u0 |M_alpha| >> |Z_alpha M_q|` (the damping keeps the `X_alpha`
//! term).

use super::{Mode, ModeKind};
use crate::linearize::{DimensionalDerivatives, SmallDisturbanceModels};
use crate::lti::{eigenvalues, Complex};

/// One root of an approximation beside the exact root it approximates.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct ApproximateRoot {
    /// The approximation's root, 1/s (`im >= 0`).
    #[cfg_attr(
        feature = "serde",
        serde(serialize_with = "crate::lti::serialize_complex")
    )]
    pub eigenvalue: Complex,
    /// The nearest exact root of the same mode, 1/s, where the exact modes were given.
    #[cfg_attr(feature = "serde", serde(serialize_with = "serialize_exact"))]
    pub exact: Option<Complex>,
    /// The name of that exact mode.
    pub exact_mode: Option<String>,
    /// `|approximate - exact| / |exact|`.
    pub relative_error: Option<f64>,
}

/// An exact root as `[re, im]`, or null (with the `serde` feature).
#[cfg(feature = "serde")]
fn serialize_exact<S: serde::Serializer>(z: &Option<Complex>, s: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&z.map(|z| [z.re, z.im]), s)
}

/// One literal approximation.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Approximation {
    /// `short_period`, `phugoid_lanchester`, `phugoid_m_u`, `roll`, `spiral`,
    /// `dutch_roll_2dof`, `dutch_roll_3dof`.
    pub name: &'static str,
    /// The mode it approximates.
    pub kind: ModeKind,
    /// The model whose exact roots it is compared with: `longitudinal` or `lateral`.
    pub model: &'static str,
    /// The formula.
    pub formula: &'static str,
    /// Where it is from.
    pub source: &'static str,
    /// `sqrt` of the quadratic's constant term, rad/s, where its roots are a pair.
    pub natural_frequency: Option<f64>,
    /// The quadratic's damping ratio, where its roots are a pair.
    pub damping_ratio: Option<f64>,
    /// Why the approximation has no roots, where it has none: the derivatives it needs
    /// are zero (a missing `pitch` or `yaw` table), or its formula divides by zero.
    pub unavailable: Option<String>,
    /// Its roots: one for an oscillatory pair or a first-order mode, two for a quadratic
    /// with real roots.
    pub roots: Vec<ApproximateRoot>,
}

/// Roots of `s^2 + b s + c = 0`: one (im > 0) for a pair, two real ones ascending
/// otherwise; with the natural frequency and damping ratio of a pair.
fn quadratic(b: f64, c: f64) -> (Vec<Complex>, Option<f64>, Option<f64>) {
    let disc = b * b - 4.0 * c;
    if disc < 0.0 {
        let wn = c.sqrt();
        (
            vec![Complex::new(-b / 2.0, (-disc).sqrt() / 2.0)],
            Some(wn),
            Some(b / (2.0 * wn)),
        )
    } else {
        let r = disc.sqrt();
        (
            vec![
                Complex::new((-b - r) / 2.0, 0.0),
                Complex::new((-b + r) / 2.0, 0.0),
            ],
            None,
            None,
        )
    }
}

const NELSON: &str = "R. C. Nelson, Flight Stability and Automatic Control, 2nd ed. (1998)";
const ETKIN_NELSON: &str = "Lanchester (1908); B. Etkin and L. D. Reid, Dynamics of Flight, \
                            3rd ed. (1996), 6.3; R. C. Nelson (1998), 4.4";
const MCRUER: &str =
    "D. McRuer, I. Ashkenas and D. Graham, Aircraft Dynamics and Automatic Control (1973), ch. 7";

/// The approximations of a set of derivatives, each root beside the nearest exact root of
/// its mode among `exact` (pass the modes of the `longitudinal` and `lateral` models:
/// modes of those models are preferred, any model's otherwise; an empty slice leaves the
/// comparison out).
pub fn approximations(d: &DimensionalDerivatives, exact: &[Mode]) -> Vec<Approximation> {
    let r = &d.reference;
    let (u0, g) = (r.u0, r.g);
    let (z_a, m_a, m_ad, x_a) = (u0 * d.z_w, u0 * d.m_w, u0 * d.m_wdot, u0 * d.x_w);
    let lp = |l, n| d.primed_l(l, n);
    let np = |l, n| d.primed_n(l, n);
    let (l_b, l_p, l_r) = (u0 * lp(d.l_v, d.n_v), lp(d.l_p, d.n_p), lp(d.l_r, d.n_r));
    let (n_b, n_p, n_r) = (u0 * np(d.l_v, d.n_v), np(d.l_p, d.n_p), np(d.l_r, d.n_r));
    let y_b = u0 * d.y_v;

    // What each approximation needs, where it is missing.
    let no_pitch = (d.m_w == 0.0 && d.m_q == 0.0 && d.m_wdot == 0.0).then(|| {
        "needs the pitching-moment derivatives M_w, M_q, M_w' (the pitch table), which are \
         all zero"
            .to_string()
    });
    let no_yaw = (d.n_v == 0.0 && d.n_p == 0.0 && d.n_r == 0.0).then(|| {
        "needs the yawing-moment derivatives N_v, N_p, N_r (the yaw table), which are all zero"
            .to_string()
    });
    let zero = |what: &str| format!("{what} is zero: the formula has no root");

    let mut out = Vec::new();
    let mut push =
        |name,
         kind,
         model,
         formula,
         source,
         missing: Option<String>,
         (roots, wn, zeta): (Vec<Complex>, Option<f64>, Option<f64>)| {
            let finite = roots.iter().all(|r| r.re.is_finite() && r.im.is_finite())
                && wn.is_none_or(f64::is_finite)
                && zeta.is_none_or(f64::is_finite);
            let unavailable = missing.or_else(|| {
                (!finite).then(|| {
                    "the formula gives a root that is not a finite number (a derivative too \
                 large for it)"
                        .to_string()
                })
            });
            let available = unavailable.is_none();
            out.push(Approximation {
                name,
                kind,
                model,
                formula,
                source,
                roots: if available {
                    compare(&roots, kind, model, exact)
                } else {
                    Vec::new()
                },
                natural_frequency: wn.filter(|_| available),
                damping_ratio: zeta.filter(|_| available),
                unavailable,
            })
        };

    push(
        "short_period",
        ModeKind::ShortPeriod,
        "longitudinal",
        "s^2 - (Z_alpha/u0 + M_q + M_alpha') s + (Z_alpha M_q/u0 - M_alpha) = 0",
        NELSON,
        no_pitch.clone(),
        quadratic(-(z_a / u0 + d.m_q + m_ad), z_a * d.m_q / u0 - m_a),
    );
    push(
        "phugoid_lanchester",
        ModeKind::Phugoid,
        "longitudinal",
        "omega^2 = -g Z_u/u0, zeta = -X_u/(2 omega)",
        ETKIN_NELSON,
        (d.z_u == 0.0).then(|| zero("Z_u (the normal force's speed derivative)")),
        quadratic(-d.x_u, -g * d.z_u / u0),
    );
    let den = z_a * d.m_q - u0 * m_a;
    let c_alpha = (u0 * d.m_u - d.z_u * d.m_q) / den;
    let c_theta = (m_a * d.z_u - z_a * d.m_u) / den;
    push(
        "phugoid_m_u",
        ModeKind::Phugoid,
        "longitudinal",
        "s^2 - (X_u + X_alpha c_alpha) s + g c_theta = 0, c_alpha = (u0 M_u - Z_u M_q)/D, \
         c_theta = (M_alpha Z_u - Z_alpha M_u)/D, D = Z_alpha M_q - u0 M_alpha",
        MCRUER,
        no_pitch.or_else(|| (den == 0.0).then(|| zero("D = Z_alpha M_q - u0 M_alpha"))),
        quadratic(-(d.x_u + x_a * c_alpha), g * c_theta),
    );
    push(
        "roll",
        ModeKind::Roll,
        "lateral",
        "lambda = L'_p",
        NELSON,
        (l_p == 0.0).then(|| zero("L'_p (the roll damping of the roll table)")),
        (vec![Complex::new(l_p, 0.0)], None, None),
    );
    push(
        "spiral",
        ModeKind::Spiral,
        "lateral",
        "lambda = -(g/u0) (L'_beta N'_r - L'_r N'_beta) / (L'_beta N'_p - L'_p N'_beta)",
        MCRUER,
        no_yaw.clone().or_else(|| {
            (l_b * n_p - l_p * n_b == 0.0).then(|| zero("L'_beta N'_p - L'_p N'_beta"))
        }),
        (
            vec![Complex::new(
                -(g / u0) * (l_b * n_r - l_r * n_b) / (l_b * n_p - l_p * n_b),
                0.0,
            )],
            None,
            None,
        ),
    );
    push(
        "dutch_roll_2dof",
        ModeKind::DutchRoll,
        "lateral",
        "s^2 - (Y_beta/u0 + N'_r) s + (Y_beta N'_r - N'_beta Y_r + u0 N'_beta)/u0 = 0",
        NELSON,
        no_yaw.clone(),
        quadratic(-(y_b / u0 + n_r), (y_b * n_r - n_b * d.y_r + u0 * n_b) / u0),
    );
    // The [beta, p, r] block of the lateral_beta model: phi (and gravity) removed.
    let lateral = SmallDisturbanceModels::assemble(d).lateral_beta;
    let block = lateral.a.view((0, 0), (3, 3)).into_owned();
    let roots = eigenvalues(&block);
    let dutch: Vec<Complex> = match roots.iter().find(|e| e.im > 0.0) {
        Some(&pair) => vec![pair],
        None => {
            // Three real roots: the one nearest L'_p is the roll's.
            let roll = (0..roots.len()).min_by(|&i, &j| {
                (roots[i].re - l_p)
                    .abs()
                    .total_cmp(&(roots[j].re - l_p).abs())
            });
            (0..roots.len())
                .filter(|&i| Some(i) != roll)
                .map(|i| roots[i])
                .collect()
        }
    };
    let (wn, zeta) = match dutch.as_slice() {
        [pair] if pair.im > 0.0 => (Some(pair.norm()), Some(-pair.re / pair.norm())),
        _ => (None, None),
    };
    push(
        "dutch_roll_3dof",
        ModeKind::DutchRoll,
        "lateral",
        "the oscillatory roots of the [beta, p, r] block of the lateral_beta model",
        MCRUER,
        no_yaw,
        (dutch, wn, zeta),
    );
    out
}

/// Each root beside the nearest unused exact root of its mode.
fn compare(roots: &[Complex], kind: ModeKind, model: &str, exact: &[Mode]) -> Vec<ApproximateRoot> {
    let of_model: Vec<&Mode> = exact
        .iter()
        .filter(|m| m.kind == kind && m.model == model)
        .collect();
    let candidates: Vec<&Mode> = if of_model.is_empty() {
        exact.iter().filter(|m| m.kind == kind).collect()
    } else {
        of_model
    };
    let mut used = vec![false; candidates.len()];
    roots
        .iter()
        .map(|&eigenvalue| {
            let nearest = (0..candidates.len())
                .filter(|&j| !used[j])
                .min_by(|&i, &j| {
                    (candidates[i].eigenvalue - eigenvalue)
                        .norm()
                        .total_cmp(&(candidates[j].eigenvalue - eigenvalue).norm())
                });
            match nearest {
                Some(j) => {
                    used[j] = true;
                    let e = candidates[j].eigenvalue;
                    ApproximateRoot {
                        eigenvalue,
                        exact: Some(e),
                        exact_mode: Some(candidates[j].name.clone()),
                        relative_error: (e.norm() > 0.0)
                            .then(|| (eigenvalue - e).norm() / e.norm()),
                    }
                }
                None => ApproximateRoot {
                    eigenvalue,
                    exact: None,
                    exact_mode: None,
                    relative_error: None,
                },
            }
        })
        .collect()
}
