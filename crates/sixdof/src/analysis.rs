//! The analysis of one trim point: what `sixdof analyze` reports and what a sweep
//! records at every point of its grid — the linearization, the modes of every model,
//! the literal approximations beside the exact roots, and the handling qualities.

use crate::aircraft::Aircraft;
use crate::linearize::{
    linearize, Axes, DimensionalDerivatives, Linearization, SmallDisturbanceModels,
};
use crate::modes::approximations::{approximations, Approximation};
use crate::modes::handling::{evaluate, n_per_alpha, AircraftClass, Category, HandlingQualities};
use crate::modes::{analyze, analyze_model, ModalAnalysis, Mode, ModesError};
use crate::trim::TrimPoint;

/// How to rate the handling qualities.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AnalysisOptions {
    /// MIL-F-8785C aircraft class; `None` takes the aircraft file's.
    pub class: Option<AircraftClass>,
    /// Flight-phase category (B, cruise, by default).
    pub category: Category,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            class: None,
            category: Category::B,
        }
    }
}

/// What an analysis could not do, and why; `Display` gives it in words.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum AnalysisNote {
    /// The modes could not be found.
    NoModes(ModesError),
    /// The modes of one model could not be found.
    NoModelModes {
        /// The model's name.
        model: String,
        /// Why.
        error: ModesError,
    },
    /// The aircraft has no MIL-F-8785C class and none was given.
    NoClass {
        /// The aircraft's name.
        aircraft: String,
    },
    /// No handling-quality criterion could be rated: the handling evaluation's notes.
    NothingRated(Vec<String>),
}

impl std::fmt::Display for AnalysisNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AnalysisNote::NoModes(e) => write!(f, "no modes: {e}"),
            AnalysisNote::NoModelModes { model, error } => {
                write!(f, "no modes of the {model} model: {error}")
            }
            AnalysisNote::NoClass { aircraft } => write!(
                f,
                "no handling-quality levels: the aircraft '{aircraft}' has no MIL-F-8785C class \
                 (give one)"
            ),
            AnalysisNote::NothingRated(reasons) => write!(
                f,
                "no handling-quality levels: no criterion could be rated ({})",
                reasons.join("; ")
            ),
        }
    }
}

serialize_as_text!(AnalysisNote);

/// A trim point, its linear models and what they say.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct PointAnalysis {
    /// The derivative ledger, the small-disturbance and full models, their comparison
    /// and the coupling audit (stability axes), with the trim point itself.
    pub linearization: Linearization,
    /// The modes of each model: `longitudinal`, `longitudinal_alpha`, `lateral`,
    /// `lateral_beta` and `full`.
    pub modes: Vec<ModalAnalysis>,
    /// The classical literal approximations beside the exact roots.
    pub approximations: Vec<Approximation>,
    /// MIL-F-8785C levels, where the aircraft's class is known.
    pub handling: Option<HandlingQualities>,
    /// What could not be done, and why.
    pub notes: Vec<AnalysisNote>,
}

impl PointAnalysis {
    /// The trim point.
    pub fn trim(&self) -> &TrimPoint {
        &self.linearization.trim
    }

    /// The modes of one model, by its name.
    pub fn model_modes(&self, model: &str) -> Option<&ModalAnalysis> {
        self.modes.iter().find(|m| m.model == model)
    }

    /// The modes of the seed's longitudinal (`[u, w, q, theta]`) and lateral
    /// (`[v, p, r, phi]`) models, which the approximations and the handling qualities use.
    pub fn decoupled_modes(&self) -> Vec<Mode> {
        ["longitudinal", "lateral"]
            .iter()
            .filter_map(|m| self.model_modes(m))
            .flat_map(|m| m.modes.iter().cloned())
            .collect()
    }
}

/// Linearizes a trim point and analyses its models.
pub fn analyze_point(
    aircraft: &Aircraft,
    point: &TrimPoint,
    options: &AnalysisOptions,
) -> PointAnalysis {
    let linearization = linearize(aircraft, point, Axes::Stability);
    let mut notes = Vec::new();
    let modes = match analyze(&linearization) {
        Ok(modes) => modes,
        Err(e) => {
            notes.push(AnalysisNote::NoModes(e));
            Vec::new()
        }
    };
    let mut analysis = PointAnalysis {
        linearization,
        modes,
        approximations: Vec::new(),
        handling: None,
        notes,
    };
    let decoupled = analysis.decoupled_modes();
    let d = &analysis.linearization.derivatives;
    analysis.approximations = approximations(d, &decoupled);
    match options.class.or_else(|| AircraftClass::of(aircraft)) {
        Some(class) => {
            let hq = evaluate(&decoupled, n_per_alpha(d), class, options.category);
            analysis.handling = rated(hq, &mut analysis.notes);
        }
        None => analysis.notes.push(AnalysisNote::NoClass {
            aircraft: aircraft.name.clone(),
        }),
    }
    analysis
}

/// The handling qualities if at least one criterion was rated; otherwise `None` and a
/// note with the reasons (no modes, values that are not finite), never a Level 1 of
/// nothing.
fn rated(hq: HandlingQualities, notes: &mut Vec<AnalysisNote>) -> Option<HandlingQualities> {
    if hq.rated() {
        return Some(hq);
    }
    notes.push(AnalysisNote::NothingRated(hq.notes));
    None
}

/// What a sweep records at each point of its grid: the trim, the derivative ledger, the
/// modes of the seed's decoupled longitudinal and lateral models and the handling
/// qualities. Lighter than [`PointAnalysis`]: no full-model Jacobian, comparison or
/// coupling audit, no full-model modes.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct EnvelopePoint {
    /// The trim point.
    pub trim: TrimPoint,
    /// The dimensional derivatives at the trim (stability axes).
    pub derivatives: DimensionalDerivatives,
    /// The modes of the `longitudinal` and `lateral` models.
    pub modes: Vec<ModalAnalysis>,
    /// MIL-F-8785C levels, where the aircraft's class is known.
    pub handling: Option<HandlingQualities>,
    /// What could not be done, and why.
    pub notes: Vec<AnalysisNote>,
}

impl EnvelopePoint {
    /// Every mode of the two models.
    pub fn decoupled_modes(&self) -> Vec<Mode> {
        self.modes
            .iter()
            .flat_map(|m| m.modes.iter().cloned())
            .collect()
    }
}

/// The analysis of one point of an envelope sweep ([`EnvelopePoint`]).
pub fn analyze_envelope_point(
    aircraft: &Aircraft,
    point: &TrimPoint,
    options: &AnalysisOptions,
) -> EnvelopePoint {
    let derivatives = DimensionalDerivatives::of_aircraft(aircraft, point);
    let models = SmallDisturbanceModels::assemble(&derivatives);
    let r = &derivatives.reference;
    let mut notes = Vec::new();
    let modes: Vec<ModalAnalysis> = [&models.longitudinal, &models.lateral]
        .into_iter()
        .filter_map(|m| match analyze_model(m, r.u0, r.g) {
            Ok(a) => Some(a),
            Err(e) => {
                notes.push(AnalysisNote::NoModelModes {
                    model: m.name.clone(),
                    error: e,
                });
                None
            }
        })
        .collect();
    let decoupled: Vec<Mode> = modes.iter().flat_map(|m| m.modes.iter().cloned()).collect();
    let handling = options
        .class
        .or_else(|| AircraftClass::of(aircraft))
        .and_then(|class| {
            let hq = evaluate(
                &decoupled,
                n_per_alpha(&derivatives),
                class,
                options.category,
            );
            rated(hq, &mut notes)
        });
    EnvelopePoint {
        trim: point.clone(),
        derivatives,
        modes,
        handling,
        notes,
    }
}
