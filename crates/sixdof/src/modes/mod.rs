//! Eigen-analysis of linear models: the modes of motion, identified and measured.
//!
//! [`analyze_model`] takes any [`LinearModel`] (the four small-disturbance models, the
//! full model, or the models of a derivatives file) and returns its [`Mode`]s: each
//! eigenvalue (one per conjugate pair, `im >= 0`), its natural frequency, damping ratio,
//! damped frequency, period, time constant, time to half or double amplitude and cycles to
//! half or double, and its mode shape, normalized to `theta` (longitudinal modes) or `phi`
//! (lateral modes), as magnitude and phase per state.
//!
//! The eigen-decomposition is [`crate::lti::eigen()`] (faer's general solver, its
//! vectors normalized and defective eigenvalues resolved): a mode is
//! [`Mode::near_defective`] where its eigenvector is within [`crate::lti::NEAR_DEFECTIVE_ANGLE`] of
//! another's, and a defective mode's shape is the direction it actually excites, a vector
//! of its Jordan chain, instead of a copy of its neighbour's.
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

use crate::linearize::{DimensionalDerivatives, Linearization, SmallDisturbanceModels};
use crate::lti::eigen::solve_shifted;
use crate::lti::{eigen, Complex, EigenError, LinearModel};

/// A real part within this fraction of the matrix's largest entry is neutral: the mode
/// neither decays nor grows, and its times to half and double are `None`.
const NEUTRAL: f64 = 1e-12;

/// Why a model's modes could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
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

/// What a mode is (the rule is in [`identify`]).
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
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
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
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
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// The name: `short_period`, `phugoid`, `roll`, ..., with `_real_1`, `_real_2` for
    /// the two real roots of a split oscillatory mode ([`identify`]).
    pub name: String,
    /// The model it is a mode of (`longitudinal`, `lateral_beta`, `full`, ...).
    pub model: String,
    /// What the mode is.
    pub kind: ModeKind,
    /// The eigenvalue, 1/s; `im >= 0` (a conjugate pair is one mode).
    #[cfg_attr(
        feature = "serde",
        serde(serialize_with = "crate::lti::serialize_complex")
    )]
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
    /// The eigenvector is within [`crate::lti::NEAR_DEFECTIVE_ANGLE`] of another mode's: the
    /// eigenvalue is (nearly) repeated without a full set of eigenvectors, and the shape
    /// is sensitive ([`crate::lti::eigen()`]).
    pub near_defective: bool,
    /// The state the shape is normalized to: `theta` for longitudinal modes, `phi` for
    /// lateral ones, the mode's own state for height, heading, position and engine modes,
    /// and the largest (scaled) component where that one is zero.
    pub shape_reference: String,
    /// The mode shape, every state of the model in order (serialised as
    /// `{state: [magnitude, phase]}`).
    #[cfg_attr(feature = "serde", serde(serialize_with = "serialize_shape"))]
    pub shape: Vec<ShapeComponent>,
}

/// A mode shape as `{state: [magnitude, phase]}` (with the `serde` feature).
#[cfg(feature = "serde")]
fn serialize_shape<S: serde::Serializer>(
    shape: &[ShapeComponent],
    s: S,
) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut m = s.serialize_map(Some(shape.len()))?;
    for c in shape {
        m.serialize_entry(&c.state, &[c.magnitude, c.phase])?;
    }
    m.end()
}

/// The modes of one model.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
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
    }
}
