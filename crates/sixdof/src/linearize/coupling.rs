//! The coupling audit: how far the longitudinal and lateral-directional motions of the
//! full model are from decoupled, and what the decoupling does to the eigenvalues.

use nalgebra::DMatrix;

use super::small_disturbance::SmallDisturbanceModels;
use crate::lti::{eigenvalues, Complex, LinearModel};
use crate::trim::{Condition, TrimPoint};

/// The longitudinal states of the full model, in the seed's order.
const LONGITUDINAL: [&str; 4] = ["u", "w", "q", "theta"];
/// The lateral-directional states.
const LATERAL: [&str; 4] = ["v", "p", "r", "phi"];

/// One decoupled eigenvalue and the full model's nearest.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EigenvalueShift {
    /// Eigenvalue of the decoupled model, 1/s.
    #[cfg_attr(
        feature = "serde",
        serde(serialize_with = "crate::lti::serialize_complex")
    )]
    pub decoupled: Complex,
    /// The full model's nearest eigenvalue, 1/s.
    #[cfg_attr(
        feature = "serde",
        serde(serialize_with = "crate::lti::serialize_complex")
    )]
    pub full: Complex,
    /// `|full - decoupled|`, 1/s.
    pub shift: f64,
}

/// The audit.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct CouplingAudit {
    /// Largest `|A|` entry of the longitudinal rows in the lateral columns.
    pub a_longitudinal_from_lateral: f64,
    /// Largest `|A|` entry of the lateral rows in the longitudinal columns.
    pub a_lateral_from_longitudinal: f64,
    /// Largest `|B|` entry of the longitudinal rows for aileron and rudder.
    pub b_longitudinal_from_lateral: f64,
    /// Largest `|B|` entry of the lateral rows for elevator and throttle.
    pub b_lateral_from_longitudinal: f64,
    /// Longitudinal model eigenvalues against the full model's.
    #[cfg_attr(feature = "serde", serde(rename = "longitudinal_eigenvalue_shifts"))]
    pub longitudinal_shifts: Vec<EigenvalueShift>,
    /// Lateral model eigenvalues against the full model's.
    #[cfg_attr(feature = "serde", serde(rename = "lateral_eigenvalue_shifts"))]
    pub lateral_shifts: Vec<EigenvalueShift>,
    /// Why decoupling does not hold here, if it does not.
    pub warnings: Vec<CouplingWarning>,
}

/// Why the decoupled longitudinal and lateral models do not hold at a trim; `Display`
/// gives it in words.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum CouplingWarning {
    /// The trim is not wings-level: the steady rates and bank couple the two motions.
    NotWingsLevel {
        /// The condition trimmed.
        condition: Condition,
    },
    /// The trim sideslips, where the decoupled models assume `beta0 = 0`.
    Sideslip {
        /// The trim sideslip angle, rad.
        beta: f64,
    },
    /// A rotor's angular momentum couples pitch and yaw through its gyroscopic moment.
    Gyroscopic {
        /// The magnitude of the rotor's angular momentum, kg m^2/s.
        momentum: f64,
        /// The largest longitudinal-lateral cross term of the full model's `A`.
        cross: f64,
    },
    /// The aircraft is not symmetric about its x-z plane at this trim.
    Asymmetric {
        /// The largest longitudinal-lateral cross term of the full model's `A`.
        cross: f64,
        /// The largest entry of the full model's `A`.
        scale: f64,
    },
}

impl std::fmt::Display for CouplingWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CouplingWarning::NotWingsLevel { condition } => write!(
                f,
                "the trim is a steady {}, not wings-level flight: longitudinal and lateral motion couple \
                 through the steady rates and bank, and the decoupled models leave that out",
                condition.kind().replace('_', "-")
            ),
            CouplingWarning::Sideslip { beta } => write!(
                f,
                "the trim sideslips ({:.2} deg): the decoupled models assume beta0 = 0",
                beta.to_degrees()
            ),
            CouplingWarning::Gyroscopic { momentum, cross } => write!(
                f,
                "the rotor's angular momentum ({momentum:.1} kg m^2/s) couples pitch and yaw through its \
                 gyroscopic moment: cross terms up to {cross:.3e}, which the decoupled models leave out"
            ),
            CouplingWarning::Asymmetric { cross, scale } => write!(
                f,
                "the full model's longitudinal-lateral cross terms reach {cross:.3e} (largest A entry \
                 {scale:.3e}): the aircraft is not symmetric about its x-z plane at this trim"
            ),
        }
    }
}

serialize_as_text!(CouplingWarning);

fn largest(full: &LinearModel, rows: &[&str], columns: &[&str], b: bool) -> f64 {
    let mut m = 0.0f64;
    for r in rows {
        let i = full.state_index(r).expect("rigid-body state");
        for c in columns {
            let value = if b {
                // A control the aircraft lacks has no column: it couples nothing.
                full.inputs
                    .iter()
                    .position(|x| x == c)
                    .map_or(0.0, |j| full.b[(i, j)])
            } else {
                full.a[(i, full.state_index(c).expect("rigid-body state"))]
            };
            m = m.max(value.abs());
        }
    }
    m
}

/// Matches each eigenvalue of `decoupled` to the nearest unused one of `full`.
fn shifts(decoupled: &[Complex], full: &[Complex], used: &mut [bool]) -> Vec<EigenvalueShift> {
    decoupled
        .iter()
        .map(|&e| {
            let (j, distance) = full
                .iter()
                .enumerate()
                .filter(|(j, _)| !used[*j])
                .map(|(j, f)| (j, (f - e).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("the full model has more eigenvalues than a block");
            used[j] = true;
            EigenvalueShift {
                decoupled: e,
                full: full[j],
                shift: distance,
            }
        })
        .collect()
}

/// The eigenvalues of `a`, sorted as [`eigenvalues`] sorts them. A state whose column
/// or row has no entry off the diagonal among the states left isolates its diagonal
/// entry as an eigenvalue exactly (a permutation makes `a` block triangular: the
/// permutation step of LAPACK's balancing, `xGEBAL`), and the QR iteration works on the
/// rest. Flat-Earth navigation feeds back into nothing, so in a full model north, east
/// and then psi are isolated, each with the eigenvalue 0.
fn isolating_eigenvalues(a: &DMatrix<f64>) -> Vec<Complex> {
    let mut remaining: Vec<usize> = (0..a.nrows()).collect();
    let mut values = Vec::with_capacity(a.nrows());
    // State j is isolated when its column, or its row, is zero off the diagonal.
    let isolated = |remaining: &[usize], j: usize| {
        remaining.iter().all(|&i| i == j || a[(i, j)] == 0.0)
            || remaining.iter().all(|&i| i == j || a[(j, i)] == 0.0)
    };
    while let Some(k) = remaining.iter().position(|&j| isolated(&remaining, j)) {
        let j = remaining.remove(k);
        values.push(Complex::new(a[(j, j)], 0.0));
    }
    let n = remaining.len();
    let block = DMatrix::from_fn(n, n, |r, c| a[(remaining[r], remaining[c])]);
    values.extend(eigenvalues(&block));
    values.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    values
}

impl CouplingAudit {
    /// The audit of a full stability-axis model against the decoupled models.
    pub fn of(
        full: &LinearModel,
        models: &SmallDisturbanceModels,
        point: &TrimPoint,
        rotor_momentum: &[f64; 3],
    ) -> Self {
        let a_lon_lat = largest(full, &LONGITUDINAL, &LATERAL, false);
        let a_lat_lon = largest(full, &LATERAL, &LONGITUDINAL, false);
        let b_lon_lat = largest(full, &LONGITUDINAL, &["aileron", "rudder"], true);
        let b_lat_lon = largest(full, &LATERAL, &["elevator", "throttle"], true);
        let full_eigenvalues = isolating_eigenvalues(&full.a);
        let mut used = vec![false; full_eigenvalues.len()];
        let longitudinal_shifts = shifts(
            &eigenvalues(&models.longitudinal.a),
            &full_eigenvalues,
            &mut used,
        );
        let lateral_shifts = shifts(
            &eigenvalues(&models.lateral.a),
            &full_eigenvalues,
            &mut used,
        );

        let mut warnings = Vec::new();
        let condition = point.spec.condition;
        if !matches!(condition, Condition::WingsLevel { .. }) {
            warnings.push(CouplingWarning::NotWingsLevel { condition });
        }
        if point.outputs.beta.abs() > 1e-6 {
            warnings.push(CouplingWarning::Sideslip {
                beta: point.outputs.beta,
            });
        }
        let scale = full.a.abs().max().max(f64::MIN_POSITIVE);
        let cross = a_lon_lat.max(a_lat_lon);
        let h = rotor_momentum.iter().map(|x| x * x).sum::<f64>().sqrt();
        if warnings.is_empty() && cross > 1e-9 * scale && h > 0.0 {
            warnings.push(CouplingWarning::Gyroscopic { momentum: h, cross });
        } else if warnings.is_empty() && cross > 1e-9 * scale {
            warnings.push(CouplingWarning::Asymmetric { cross, scale });
        }
        Self {
            a_longitudinal_from_lateral: a_lon_lat,
            a_lateral_from_longitudinal: a_lat_lon,
            b_longitudinal_from_lateral: b_lon_lat,
            b_lateral_from_longitudinal: b_lat_lon,
            longitudinal_shifts,
            lateral_shifts,
            warnings,
        }
    }

    /// Largest eigenvalue shift, 1/s.
    pub fn largest_shift(&self) -> f64 {
        self.longitudinal_shifts
            .iter()
            .chain(&self.lateral_shifts)
            .map(|s| s.shift)
            .fold(0.0, f64::max)
    }
}
