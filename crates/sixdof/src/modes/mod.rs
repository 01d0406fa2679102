//! Eigen-analysis of linear models: the modes of motion, identified and measured.
//!
//! [`analyze_model`] takes any [`LinearModel`] (the four small-disturbance models, the
//! full model, or the models of a derivatives file) and returns its [`Mode`]s: each
//! eigenvalue (one per conjugate pair, `im >= 0`), its natural frequency, damping ratio,
//! damped frequency, period, time constant, time to half or double amplitude and cycles to
//! half or double, and its mode shape, normalized to `theta` (longitudinal modes) or `phi`
//! (lateral modes), as magnitude and phase per state.
//!
//! The eigen-decomposition is faer's general (nonsymmetric) solver ([`eigen`]). faer does
//! not normalize eigenvectors, and for a defective eigenvalue (a Jordan block) it returns
//! several nearly parallel vectors with huge entries and eigenvalues split by rounding
//! (by about `sqrt(eps |A|)` for a block of two). [`eigen`] normalizes every vector, flags
//! modes whose vectors are within [`NEAR_DEFECTIVE_ANGLE`] of each other
//! ([`Mode::near_defective`]), and where they are within [`DEFECTIVE_ANGLE`] — the solver
//! did not resolve two directions — replaces the split eigenvalues by their mean (the
//! well-conditioned quantity of a cluster) and the repeated vectors by the Jordan chain
//! `(A - mu I) w_(k+1) = w_k` (minimum-norm solutions), so that a defective mode gets the
//! direction it actually excites instead of a copy of its neighbour's.
//!
//! States that nothing else depends on (heading and position in the full model: the
//! forces do not depend on where the aircraft is or where it points) make the state
//! matrix block triangular. [`analyze_model`] finds them from the matrix's structure,
//! decomposes the two diagonal blocks separately and recovers the rest of each core
//! mode's vector exactly, so that a slow mode's large position drift does not make its
//! vector look like a position mode's ([`identify`]).
//!
//! Modes are named from where their eigenvector's energy lies, never by frequency
//! ([`identify`]); the literal textbook approximations are in [`approximations`] and the
//! MIL-F-8785C handling-qualities levels in [`handling`].

pub mod approximations;
pub mod handling;
pub mod identify;

use nalgebra::DMatrix;

use crate::linearize::{
    DimensionalDerivatives, LinearModel, Linearization, SmallDisturbanceModels,
};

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
/// their modes [`Mode::near_defective`]: the eigenvalues are then sensitive to the data
/// by about `1 / angle` times its relative error, and the mode shapes by more.
pub const NEAR_DEFECTIVE_ANGLE: f64 = 1e-2;

/// Eigenvectors closer than this (rad) are taken as one direction the solver did not
/// resolve: the eigenvalue is defective to working precision, and the group is replaced
/// by its mean eigenvalue and Jordan chain (module docs).
pub const DEFECTIVE_ANGLE: f64 = 1e-4;

/// Singular values below this fraction of the largest are zero in the pseudo-inverses of
/// the Jordan chain and in the null-space fallback.
const PSEUDO_INVERSE_CUTOFF: f64 = 1e-8;

/// A real part within this fraction of the matrix's largest entry is neutral: the mode
/// neither decays nor grows, and its times to half and double are `None`.
const NEUTRAL: f64 = 1e-12;

/// Why an eigen-decomposition could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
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
    #[error("the eigensolver did not converge ({0})")]
    NoConvergence(String),
}

/// Why a model's modes could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// The eigen-decomposition failed.
    #[error("model {model}: {source}")]
    Eigen {
        /// The model's name.
        model: String,
        /// What failed.
        #[source]
        source: EigenError,
    },
    /// The reference speed or gravity that scales the states is not positive and finite,
    /// or scales the state matrix beyond the floating-point range.
    #[error(
        "model {model}: the reference speed ({speed} m/s) and gravity ({gravity} m/s^2) \
         must be positive, finite and scale the state matrix to finite numbers"
    )]
    Reference {
        /// The model's name.
        model: String,
        /// Reference speed, m/s.
        speed: f64,
        /// Gravity, m/s^2.
        gravity: f64,
    },
    /// The eigen-decomposition gave a figure that is not a finite number (a matrix with
    /// entries near the floating-point range).
    #[error("model {model}: the {figure} ({value}) is not a finite number")]
    NotFinite {
        /// The model's name.
        model: String,
        /// The figure and its mode: `period of phugoid`, ...
        figure: String,
        /// Its value.
        value: f64,
    },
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
    let e = m
        .eigen()
        .map_err(|err| EigenError::NoConvergence(format!("{err:?}")))?;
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

/// What a mode is (the rule is in [`identify`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ModeKind {
    /// Short period: fast pitching at nearly constant speed (energy in `w`/`alpha`, `q`).
    ShortPeriod,
    /// Phugoid: slow exchange of speed and height at nearly constant angle of attack
    /// (energy in `u`, `theta`).
    Phugoid,
    /// Height mode (full model): the slow drift in altitude that the density gradient
    /// makes (energy in `altitude`).
    Height,
    /// Roll subsidence (energy in `p`).
    Roll,
    /// Spiral (energy in `r`: a slow turn).
    Spiral,
    /// Dutch roll (energy in `v`/`beta`).
    DutchRoll,
    /// A coupled roll-spiral oscillation (lateral phugoid): an oscillatory pair where the
    /// roll and spiral roots are expected.
    RollSpiral,
    /// Heading (full model): `psi`, neutral.
    Heading,
    /// North position (full model), neutral.
    PositionNorth,
    /// East position (full model), neutral.
    PositionEast,
    /// An engine's internal state (a power lag).
    Engine,
    /// A mode of a model whose states are not an aircraft's, or that could not be matched
    /// to the modes its states imply.
    Unidentified,
}

impl ModeKind {
    /// The name of the mode as the output names it (before any `_real_N` suffix).
    pub fn name(self) -> &'static str {
        match self {
            ModeKind::ShortPeriod => "short_period",
            ModeKind::Phugoid => "phugoid",
            ModeKind::Height => "height",
            ModeKind::Roll => "roll",
            ModeKind::Spiral => "spiral",
            ModeKind::DutchRoll => "dutch_roll",
            ModeKind::RollSpiral => "roll_spiral",
            ModeKind::Heading => "heading",
            ModeKind::PositionNorth => "position_north",
            ModeKind::PositionEast => "position_east",
            ModeKind::Engine => "engine",
            ModeKind::Unidentified => "mode",
        }
    }

    /// The state the mode shape is normalized to, where the kind has one.
    fn reference_state(self) -> Option<&'static str> {
        match self {
            ModeKind::ShortPeriod | ModeKind::Phugoid => Some("theta"),
            ModeKind::Roll | ModeKind::Spiral | ModeKind::DutchRoll | ModeKind::RollSpiral => {
                Some("phi")
            }
            ModeKind::Height => Some("altitude"),
            ModeKind::Heading => Some("psi"),
            ModeKind::PositionNorth => Some("north"),
            ModeKind::PositionEast => Some("east"),
            ModeKind::Engine | ModeKind::Unidentified => None,
        }
    }
}

/// One state's part in a mode shape.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeComponent {
    /// State name.
    pub state: String,
    /// The state's SI unit (the magnitude is in this unit per unit of the reference
    /// state).
    pub unit: String,
    /// Magnitude relative to the reference state's.
    pub magnitude: f64,
    /// Phase relative to the reference state's, rad, in (-pi, pi].
    pub phase: f64,
    /// Fraction of the mode's energy in this state, in the scaled coordinates the
    /// identification uses ([`identify`]); zero for states it does not weigh.
    pub energy: f64,
}

/// A mode of motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// The name: `short_period`, `phugoid`, `roll`, ..., with `_real_1`, `_real_2` for
    /// the two real roots of a split oscillatory mode ([`identify`]).
    pub name: String,
    /// What the mode is.
    pub kind: ModeKind,
    /// The model it is a mode of (`longitudinal`, `lateral_beta`, `full`, ...).
    pub model: String,
    /// The eigenvalue, 1/s; `im >= 0` (a conjugate pair is one mode).
    pub eigenvalue: Complex,
    /// True for a conjugate pair.
    pub oscillatory: bool,
    /// True for a real root standing where an oscillatory pair is expected (a split
    /// mode).
    pub split: bool,
    /// `|lambda|`, rad/s (oscillatory modes).
    pub natural_frequency: Option<f64>,
    /// `-re / |lambda|` (oscillatory modes).
    pub damping_ratio: Option<f64>,
    /// `im`, rad/s (oscillatory modes).
    pub damped_frequency: Option<f64>,
    /// `2 pi / im`, s (oscillatory modes).
    pub period: Option<f64>,
    /// `1 / |re|`, s (real, non-neutral modes).
    pub time_constant: Option<f64>,
    /// `ln 2 / -re`, s (decaying modes).
    pub time_to_half: Option<f64>,
    /// `ln 2 / re`, s (growing modes).
    pub time_to_double: Option<f64>,
    /// Time to half over the period (decaying oscillatory modes).
    pub cycles_to_half: Option<f64>,
    /// Time to double over the period (growing oscillatory modes).
    pub cycles_to_double: Option<f64>,
    /// The mode shape, every state of the model in order.
    pub shape: Vec<ShapeComponent>,
    /// The state the shape is normalized to: `theta` for longitudinal modes, `phi` for
    /// lateral ones, the mode's own state for height, heading, position and engine modes,
    /// and the largest (scaled) component where that one is zero.
    pub shape_reference: String,
    /// The eigenvector is within [`NEAR_DEFECTIVE_ANGLE`] of another mode's: the
    /// eigenvalue is (nearly) repeated without a full set of eigenvectors, and the shape
    /// is sensitive (module docs).
    pub near_defective: bool,
}

/// The modes of one model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalAnalysis {
    /// The model's name.
    pub model: String,
    /// The modes, in the order of [`identify`]'s expected modes, then the rest.
    pub modes: Vec<Mode>,
    /// False when the states did not match the modes they imply and the modes are named
    /// by their largest state only (`mode_<state>`).
    pub identified: bool,
    /// What the user should know (split modes, defective eigenvalues, fallbacks).
    pub notes: Vec<String>,
}

impl ModalAnalysis {
    /// The mode of a name.
    pub fn mode(&self, name: &str) -> Option<&Mode> {
        self.modes.iter().find(|m| m.name == name)
    }
}

/// The modes of a linear model. `speed` (m/s, the trim speed `u0`) and `gravity`
/// (m/s^2) set the scaling of the states for identification ([`identify`]).
pub fn analyze_model(
    model: &LinearModel,
    speed: f64,
    gravity: f64,
) -> Result<ModalAnalysis, ModesError> {
    let eigen_error = |source| ModesError::Eigen {
        model: model.name.clone(),
        source,
    };
    let n = model.states.len();
    if let Some((r, c)) = (0..n)
        .flat_map(|r| (0..n).map(move |c| (r, c)))
        .find(|&(r, c)| !model.a[(r, c)].is_finite())
    {
        return Err(eigen_error(EigenError::NotFinite {
            row: r,
            column: c,
            value: model.a[(r, c)],
        }));
    }
    let scale: Vec<f64> = model
        .states
        .iter()
        .map(|s| identify::scale(s, speed, gravity))
        .collect();
    // A' = D A D^-1: the model in scaled states.
    let a = DMatrix::from_fn(n, n, |r, c| scale[r] * model.a[(r, c)] / scale[c]);
    let scales_finite = scale.iter().all(|s| s.is_finite() && *s > 0.0);
    if !(speed.is_finite()
        && speed > 0.0
        && gravity.is_finite()
        && gravity > 0.0
        && scales_finite
        && a.iter().all(|x| x.is_finite()))
    {
        return Err(ModesError::Reference {
            model: model.name.clone(),
            speed,
            gravity,
        });
    }
    let ignorable = identify::ignorable_states(&a);
    let core: Vec<usize> = (0..n).filter(|&i| !ignorable[i]).collect();
    let navigation: Vec<usize> = (0..n).filter(|&i| ignorable[i]).collect();
    let block = |rows: &[usize], columns: &[usize]| {
        DMatrix::from_fn(rows.len(), columns.len(), |r, c| a[(rows[r], columns[c])])
    };
    let a_cc = block(&core, &core);
    let a_ic = block(&navigation, &core);
    let a_ii = block(&navigation, &navigation);

    let mut candidates = Vec::new();
    for pair in eigen(&a_cc).map_err(eigen_error)? {
        if pair.value.im < 0.0 {
            continue;
        }
        // The navigation part: (lambda I - A_ii) x_i = A_ic x_c.
        let rhs: Vec<Complex> = (0..navigation.len())
            .map(|r| {
                (0..core.len())
                    .map(|c| Complex::new(a_ic[(r, c)], 0.0) * pair.vector[c])
                    .sum()
            })
            .collect();
        let x_i = solve_shifted(&a_ii, pair.value, &rhs);
        let mut vector = vec![Complex::new(0.0, 0.0); n];
        for (k, &i) in core.iter().enumerate() {
            vector[i] = pair.vector[k];
        }
        for (k, &i) in navigation.iter().enumerate() {
            vector[i] = x_i[k];
        }
        candidates.push(identify::Candidate {
            value: pair.value,
            vector,
            core: true,
            near_defective: pair.near_defective,
        });
    }
    for pair in eigen(&a_ii).map_err(eigen_error)? {
        if pair.value.im < 0.0 {
            continue;
        }
        let mut vector = vec![Complex::new(0.0, 0.0); n];
        for (k, &i) in navigation.iter().enumerate() {
            vector[i] = pair.vector[k];
        }
        candidates.push(identify::Candidate {
            value: pair.value,
            vector,
            core: false,
            near_defective: pair.near_defective,
        });
    }

    let identification = identify::identify(&model.states, &ignorable, &candidates);
    let neutral = NEUTRAL * a.abs().max().max(1.0);
    let mut notes = identification.notes;
    let modes: Vec<Mode> = identification
        .names
        .iter()
        .map(|named| {
            let c = &candidates[named.candidate];
            mode(model, &scale, &ignorable, c, named, neutral)
        })
        .collect();
    for m in &modes {
        finite_figures(m)?;
    }
    for m in modes.iter().filter(|m| m.near_defective) {
        notes.push(format!(
            "{}: its eigenvector is nearly parallel to another mode's (a nearly repeated \
             eigenvalue without a full set of eigenvectors): the eigenvalue and shape are \
             sensitive to the data",
            m.name
        ));
    }
    Ok(ModalAnalysis {
        model: model.name.clone(),
        modes,
        identified: identification.identified,
        notes,
    })
}

/// Refuses a mode with a figure that is not a finite number (a matrix near the
/// floating-point range: an eigenvalue near overflow, a period near division by zero).
fn finite_figures(m: &Mode) -> Result<(), ModesError> {
    let figures = [
        ("eigenvalue", Some(m.eigenvalue.re)),
        ("eigenvalue", Some(m.eigenvalue.im)),
        ("natural frequency", m.natural_frequency),
        ("damping ratio", m.damping_ratio),
        ("damped frequency", m.damped_frequency),
        ("period", m.period),
        ("time constant", m.time_constant),
        ("time to half", m.time_to_half),
        ("time to double", m.time_to_double),
        ("cycles to half", m.cycles_to_half),
        ("cycles to double", m.cycles_to_double),
    ]
    .into_iter()
    .filter_map(|(name, x)| x.map(|x| (name.to_string(), x)));
    let shape = m.shape.iter().flat_map(|c| {
        [
            (format!("shape of {}", c.state), c.magnitude),
            (format!("shape phase of {}", c.state), c.phase),
        ]
    });
    match figures.chain(shape).find(|(_, x)| !x.is_finite()) {
        Some((figure, value)) => Err(ModesError::NotFinite {
            model: m.model.clone(),
            figure: format!("{figure} of {}", m.name),
            value,
        }),
        None => Ok(()),
    }
}

/// `(mu I - A) x = b`, by LU, or by the pseudo-inverse where `mu` is an eigenvalue of `A`.
fn solve_shifted(a: &DMatrix<f64>, mu: Complex, b: &[Complex]) -> Vec<Complex> {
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

/// A mode from an identified candidate.
fn mode(
    model: &LinearModel,
    scale: &[f64],
    ignorable: &[bool],
    c: &identify::Candidate,
    named: &identify::Named,
    neutral: f64,
) -> Mode {
    let lambda = c.value;
    let oscillatory = lambda.im > 0.0;
    let sigma = lambda.re;
    let decaying = sigma < -neutral;
    let growing = sigma > neutral;
    let (natural_frequency, damping_ratio, damped_frequency, period) = if oscillatory {
        let wn = lambda.norm();
        (
            Some(wn),
            Some(-sigma / wn),
            Some(lambda.im),
            Some(2.0 * std::f64::consts::PI / lambda.im),
        )
    } else {
        (None, None, None, None)
    };
    let ln2 = std::f64::consts::LN_2;
    let time_to_half = decaying.then(|| ln2 / -sigma);
    let time_to_double = growing.then(|| ln2 / sigma);
    let time_constant = (!oscillatory && (decaying || growing)).then(|| 1.0 / sigma.abs());
    let cycles = |t: Option<f64>| t.zip(period).map(|(t, p)| t / p);

    // The weighed states: the core ones for a core mode, the navigation ones otherwise.
    let weighed: Vec<bool> = ignorable.iter().map(|&i| i != c.core).collect();
    let total: f64 = c
        .vector
        .iter()
        .zip(&weighed)
        .filter(|(_, &w)| w)
        .map(|(x, _)| x.norm_sqr())
        .sum::<f64>()
        .max(f64::MIN_POSITIVE);
    let largest = (0..c.vector.len())
        .max_by(|&i, &j| c.vector[i].norm().total_cmp(&c.vector[j].norm()))
        .unwrap_or(0);
    let reference = named
        .reference
        .as_deref()
        .or(named.kind.reference_state())
        .and_then(|s| model.state_index(s))
        .filter(|&i| c.vector[i].norm() > 1e-6 * c.vector[largest].norm())
        .unwrap_or(largest);
    // Shape in SI units: x = D^-1 x', relative to the reference state.
    let raw: Vec<Complex> = c.vector.iter().zip(scale).map(|(x, s)| x / s).collect();
    let r = raw[reference];
    let shape = raw
        .iter()
        .enumerate()
        .map(|(i, x)| {
            let z = if r.norm() > 0.0 { x / r } else { *x };
            ShapeComponent {
                state: model.states[i].clone(),
                unit: model.state_units[i].clone(),
                magnitude: z.norm(),
                phase: if z.norm() > 0.0 { z.arg() } else { 0.0 },
                energy: if weighed[i] {
                    c.vector[i].norm_sqr() / total
                } else {
                    0.0
                },
            }
        })
        .collect();
    Mode {
        name: named.name.clone(),
        kind: named.kind,
        model: model.name.clone(),
        eigenvalue: lambda,
        oscillatory,
        split: named.split,
        natural_frequency,
        damping_ratio,
        damped_frequency,
        period,
        time_constant,
        time_to_half,
        time_to_double,
        cycles_to_half: cycles(time_to_half),
        cycles_to_double: cycles(time_to_double),
        shape,
        shape_reference: model.states[reference].clone(),
        near_defective: c.near_defective,
    }
}

/// The modes of the four small-disturbance models.
pub fn analyze_small_disturbance(
    models: &SmallDisturbanceModels,
    derivatives: &DimensionalDerivatives,
) -> Result<Vec<ModalAnalysis>, ModesError> {
    let r = &derivatives.reference;
    models
        .all()
        .into_iter()
        .map(|m| analyze_model(m, r.u0, r.g))
        .collect()
}

/// The modes of a derivatives file's four models ([`crate::linearize::file`]).
pub fn analyze_derivatives(
    derivatives: &DimensionalDerivatives,
) -> Result<Vec<ModalAnalysis>, ModesError> {
    analyze_small_disturbance(&SmallDisturbanceModels::assemble(derivatives), derivatives)
}

/// The modes of every model of a linearization: the four small-disturbance models, then
/// the full model.
pub fn analyze(linearization: &Linearization) -> Result<Vec<ModalAnalysis>, ModesError> {
    let r = &linearization.derivatives.reference;
    let mut all = analyze_small_disturbance(&linearization.models, &linearization.derivatives)?;
    all.push(analyze_model(&linearization.full, r.u0, r.g)?);
    Ok(all)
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
    fn a_subnormal_reference_speed_is_an_error_not_a_hang() {
        // [u, w, q, theta] scaled by 1/u0 = inf: NaN rows, which once sent nalgebra's
        // uncapped SVD into an endless loop.
        let states = ["u", "w", "q", "theta"].map(String::from).to_vec();
        let model = LinearModel {
            name: "longitudinal".into(),
            states: states.clone(),
            state_units: states.clone(),
            inputs: vec![],
            input_units: vec![],
            a: DMatrix::from_row_slice(
                4,
                4,
                &[
                    -0.0069, 0.0, 0.0, -9.8, 0.0, -0.313, 1e-310, 0.0, 0.0, -0.0035, -0.428, 0.0,
                    0.0, 0.0, 1.0, 0.0,
                ],
            ),
            b: DMatrix::zeros(4, 0),
        };
        assert!(matches!(
            analyze_model(&model, 1e-310, 9.8),
            Err(ModesError::Reference { .. })
        ));
        assert!(analyze_model(&model, 1.0, 9.8).is_ok());
        let nan = DMatrix::from_element(2, 2, Complex::new(f64::NAN, 0.0));
        assert!(capped_svd(nan, true).is_none());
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
}
