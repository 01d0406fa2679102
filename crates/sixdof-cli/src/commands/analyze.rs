//! `sixdof analyze`: the full report at a trim point (or of a derivatives file) — trim,
//! derivative ledger, state-space models, modes, approximations and handling qualities —
//! as tables, one JSON document, or a self-contained HTML page.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use serde_json::{json, Map, Value};
use sixdof::analysis::{analyze_point, AnalysisNote, AnalysisOptions};
use sixdof::linearize::{CouplingWarning, DimensionalDerivatives, SmallDisturbanceModels};
use sixdof::lti::LinearModel;
use sixdof::modes::approximations::{approximations, Approximation};
use sixdof::modes::handling::{evaluate, n_per_alpha, HandlingQualities};
use sixdof::modes::{analyze_small_disturbance, ModalAnalysis, Mode};
use sixdof::trim::TrimPoint;
use sixdof::Aircraft;

use crate::args::{AircraftArgs, ConditionArgs, HandlingArgs};
use crate::commands::linearize::{
    derivatives_json, ledger_text, model_json, model_text, reference_json, reference_text,
    DerivativesArgs,
};
use crate::{html, modes_report, plot, report};

#[derive(Args, Debug)]
pub struct AnalyzeArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[command(flatten)]
    pub derivatives: DerivativesArgs,
    #[command(flatten)]
    pub handling: HandlingArgs,
    /// Print one JSON document (SI units, radians).
    #[arg(long)]
    pub json: bool,
    /// Write the report as one self-contained HTML page (tables and plots inline).
    #[arg(long)]
    pub html: Option<PathBuf>,
    /// Draw the roots on the complex plane (FILE.png or FILE.svg).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Draw the handling-qualities chart (FILE.png or FILE.svg).
    #[arg(long)]
    pub handling_plot: Option<PathBuf>,
}

/// Where the models came from.
pub enum Source {
    /// An aircraft trimmed at a flight condition.
    Aircraft(Box<Aircraft>, Box<TrimPoint>),
    /// A derivatives file.
    File(PathBuf),
}

/// Everything `analyze` reports, computed once and shown as tables, JSON or HTML.
pub struct Report {
    /// What was analysed.
    pub source: Source,
    /// The heading: the aircraft and its condition, or the derivatives file.
    pub title: String,
    /// The dimensional derivatives (stability axes).
    pub derivatives: DimensionalDerivatives,
    /// The four small-disturbance models.
    pub models: Vec<LinearModel>,
    /// The full model (an aircraft's only), stability axes.
    pub full: Option<LinearModel>,
    /// The modes of every model.
    pub modes: Vec<ModalAnalysis>,
    /// The literal approximations beside the exact roots.
    pub approximations: Vec<Approximation>,
    /// MIL-F-8785C levels, where the class is known.
    pub handling: Option<HandlingQualities>,
    /// Where the decoupled models do not hold.
    pub warnings: Vec<CouplingWarning>,
    /// What could not be done, and why, in words (a derivatives file's notes name the
    /// program's options).
    pub notes: Vec<String>,
}

impl Report {
    /// An aircraft at the trim the condition describes.
    fn of_aircraft(aircraft: Aircraft, point: TrimPoint, options: &AnalysisOptions) -> Self {
        let analysis = analyze_point(&aircraft, &point, options);
        let title = format!("{}: {}", aircraft.name, report::condition_text(&point));
        let lin = analysis.linearization;
        Report {
            title,
            derivatives: lin.derivatives,
            models: lin.models.all().into_iter().cloned().collect(),
            full: Some(lin.full),
            modes: analysis.modes,
            approximations: analysis.approximations,
            handling: analysis.handling,
            warnings: lin.coupling.warnings,
            notes: analysis.notes.iter().map(ToString::to_string).collect(),
            source: Source::Aircraft(Box::new(aircraft), Box::new(point)),
        }
    }

    /// The four models of a derivatives file; handling qualities only with `--class`.
    fn of_file(path: &Path, d: DimensionalDerivatives, options: &AnalysisOptions) -> Self {
        let models = SmallDisturbanceModels::assemble(&d);
        let mut notes = Vec::new();
        let modes = analyze_small_disturbance(&models, &d).unwrap_or_else(|e| {
            notes.push(AnalysisNote::NoModes(e).to_string());
            Vec::new()
        });
        let decoupled: Vec<Mode> = modes
            .iter()
            .filter(|m| m.model == "longitudinal" || m.model == "lateral")
            .flat_map(|m| m.modes.iter().cloned())
            .collect();
        let handling = match options.class {
            Some(class) => Some(evaluate(
                &decoupled,
                n_per_alpha(&d),
                class,
                options.category,
            )),
            None => {
                notes.push(
                    "no handling-quality levels: a derivatives file has no MIL-F-8785C class \
                     (give one with --class)"
                        .to_string(),
                );
                None
            }
        };
        Report {
            source: Source::File(path.to_path_buf()),
            title: format!("derivatives file {}", path.display()),
            approximations: approximations(&d, &decoupled),
            derivatives: d,
            models: models.all().into_iter().cloned().collect(),
            full: None,
            modes,
            handling,
            warnings: Vec::new(),
            notes,
        }
    }

    /// The modes of the decoupled `longitudinal` and `lateral` models.
    pub fn decoupled_modes(&self) -> Vec<&Mode> {
        self.modes
            .iter()
            .filter(|m| m.model == "longitudinal" || m.model == "lateral")
            .flat_map(|m| m.modes.iter())
            .collect()
    }

    /// The modes the report's table shows: the decoupled models' and the full model's.
    pub fn shown_modes(&self) -> Vec<ModalAnalysis> {
        self.modes
            .iter()
            .filter(|m| m.model == "longitudinal" || m.model == "lateral" || m.model == "full")
            .cloned()
            .collect()
    }

    /// A model by name (the small-disturbance ones and the full one).
    pub fn model(&self, name: &str) -> Option<&LinearModel> {
        self.models
            .iter()
            .chain(self.full.as_ref())
            .find(|m| m.name == name)
    }
}

pub fn run(args: AnalyzeArgs) -> Result<()> {
    let options = args.handling.options()?;
    let report = match args.derivatives.load()? {
        Some((path, d)) => Report::of_file(path, d, &options),
        None => {
            let aircraft = args.aircraft.load()?;
            let spec = args.condition.spec(&aircraft)?;
            let point = sixdof::trim::trim(&aircraft, &spec)?;
            Report::of_aircraft(aircraft, point, &options)
        }
    };
    if let Some(path) = &args.plot {
        let modes: Vec<Mode> = report.decoupled_modes().into_iter().cloned().collect();
        plot::eigenvalues(path, &report.title, &modes)?;
    }
    if let Some(path) = &args.handling_plot {
        match &report.handling {
            Some(hq) => plot::handling(path, &report.title, hq)?,
            None => anyhow::bail!("no handling qualities to draw: give the MIL-F-8785C --class"),
        }
    }
    if let Some(path) = &args.html {
        let page = html::page(&report)?;
        std::fs::write(path, page).with_context(|| format!("cannot write {}", path.display()))?;
    }
    if args.json {
        return crate::emit_json(&to_json(&report));
    }
    crate::emit(&tables(&report))
}

fn to_json(r: &Report) -> Value {
    let (derivatives, units) = derivatives_json(&r.derivatives);
    let mut models = Map::new();
    for m in r.models.iter().chain(r.full.as_ref()) {
        models.insert(m.name.clone(), model_json(m));
    }
    let (aircraft, trim, file) = match &r.source {
        Source::Aircraft(aircraft, point) => (
            json!(aircraft.name),
            report::trim_json(aircraft, point),
            None,
        ),
        Source::File(path) => (Value::Null, Value::Null, Some(path.display().to_string())),
    };
    let mut doc = json!({
        "units": "SI",
        "aircraft": aircraft,
        "trim": trim,
        "reference": reference_json(&r.derivatives),
        "derivatives": derivatives,
        "derivative_units": units,
        "models": models,
        "modes": modes_report::modes_json(&r.modes),
        "approximations": modes_report::approximations_json(&r.approximations),
        "handling": r.handling.as_ref().map(modes_report::handling_json),
        "coupling_warnings": r.warnings,
        "notes": r.notes,
    });
    if let Some(file) = file {
        doc["derivatives_file"] = json!(file);
    }
    doc
}

fn tables(r: &Report) -> String {
    let mut s = match &r.source {
        Source::Aircraft(aircraft, point) => report::trim_table(aircraft, point),
        Source::File(path) => format!(
            "models from the derivatives file {}\n\n{}",
            path.display(),
            reference_text(&r.derivatives)
        ),
    };
    s.push('\n');
    s.push_str(&ledger_text(&r.derivatives));
    for m in &r.models {
        s.push_str(&model_text(m));
        s.push('\n');
    }
    s.push_str(&modes_report::modes_table(&r.shown_modes(), false));
    s.push_str(&modes_report::approximations_table(&r.approximations));
    s.push('\n');
    if let Some(hq) = &r.handling {
        s.push_str(&modes_report::handling_table(hq));
    }
    for w in &r.warnings {
        s.push_str(&format!("warning: {w}\n"));
    }
    for note in &r.notes {
        s.push_str(&format!("note: {note}\n"));
    }
    s
}
