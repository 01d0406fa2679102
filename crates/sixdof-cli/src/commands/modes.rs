//! `sixdof modes`: the modes of every model at a trim point (or of a derivatives file).

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use serde_json::json;
use sixdof::analysis::{analyze_point, AnalysisOptions};
use sixdof::linearize::file;
use sixdof::modes::{analyze_derivatives, ModalAnalysis};

use crate::args::{AircraftArgs, ConditionArgs};
use crate::{modes_report, plot, report};

#[derive(Args, Debug)]
pub struct ModesArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// The modes of a derivatives file's models instead of an aircraft's (the aircraft
    /// and condition options do not apply).
    #[arg(long, conflicts_with_all = crate::args::AIRCRAFT_AND_CONDITION)]
    pub derivatives: Option<PathBuf>,
    /// Only this model: longitudinal, longitudinal_alpha, lateral, lateral_beta or full.
    #[arg(long)]
    pub model: Option<String>,
    /// Print each mode's shape (magnitude and phase of every state).
    #[arg(long)]
    pub shapes: bool,
    /// Print one JSON document (SI units, radians).
    #[arg(long)]
    pub json: bool,
    /// Draw the roots on the complex plane (FILE.png or FILE.svg).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub fn run(args: ModesArgs) -> Result<()> {
    let (title, analyses, trim) = match &args.derivatives {
        Some(path) => {
            let d = file::load(path)?;
            (
                format!("modes of {}", path.display()),
                analyze_derivatives(&d)?,
                None,
            )
        }
        None => {
            let aircraft = args.aircraft.load()?;
            let spec = args.condition.spec(&aircraft)?;
            let point = sixdof::trim::trim(&aircraft, &spec)?;
            let analysis = analyze_point(&aircraft, &point, &AnalysisOptions::default());
            let trim = report::trim_json(&aircraft, &point);
            let title = format!("{}: {}", aircraft.name, report::condition_text(&point));
            (title, analysis.modes, Some(trim))
        }
    };
    let analyses: Vec<ModalAnalysis> = match &args.model {
        None => analyses,
        Some(name) => {
            let kept: Vec<ModalAnalysis> = analyses
                .iter()
                .filter(|a| &a.model == name)
                .cloned()
                .collect();
            if kept.is_empty() {
                let names: Vec<&str> = analyses.iter().map(|a| a.model.as_str()).collect();
                anyhow::bail!("--model '{name}': the models are {}", names.join(", "));
            }
            kept
        }
    };
    if let Some(path) = &args.plot {
        let modes: Vec<_> = analyses
            .iter()
            .flat_map(|a| a.modes.iter().cloned())
            .collect();
        plot::eigenvalues(path, &title, &modes)?;
    }
    if args.json {
        crate::emit_json(&json!({
            "units": "SI",
            "trim": trim,
            "modes": modes_report::modes_json(&analyses),
            "notes": analyses.iter().flat_map(|a| a.notes.iter()).collect::<Vec<_>>(),
        }))
    } else {
        crate::emit(&format!(
            "{title}\n\n{}",
            modes_report::modes_table(&analyses, args.shapes)
        ))
    }
}
