//! `sixdof tf`: the transfer functions of a small-disturbance model.

use std::fmt::Write as _;

use anyhow::{bail, Result};
use clap::Args;
use serde_json::json;
use sixdof::linearize::{linearize, Axes, SmallDisturbanceModels};
use sixdof::lti::{Complex, LinearModel};
use sixdof::response::transfer_functions;

use crate::args::{AircraftArgs, ConditionArgs};
use crate::commands::linearize::DerivativesArgs;
use crate::report;

#[derive(Args, Debug)]
pub struct TfArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[command(flatten)]
    pub derivatives: DerivativesArgs,
    /// longitudinal, longitudinal_alpha, lateral or lateral_beta.
    #[arg(long, default_value = "longitudinal_alpha")]
    pub model: String,
    /// Print one JSON document.
    #[arg(long)]
    pub json: bool,
}

fn pick(models: SmallDisturbanceModels, name: &str) -> Result<LinearModel> {
    Ok(match name {
        "longitudinal" => models.longitudinal,
        "longitudinal_alpha" => models.longitudinal_alpha,
        "lateral" => models.lateral,
        "lateral_beta" => models.lateral_beta,
        other => bail!("--model '{other}' is not one of longitudinal, longitudinal_alpha, lateral, lateral_beta"),
    })
}

fn polynomial(c: &[f64]) -> String {
    let n = c.len().saturating_sub(1);
    let terms: Vec<String> = c
        .iter()
        .enumerate()
        .filter(|(_, a)| **a != 0.0)
        .map(|(i, a)| match n - i {
            0 => format!("{a:.6e}"),
            1 => format!("{a:.6e} s"),
            p => format!("{a:.6e} s^{p}"),
        })
        .collect();
    if terms.is_empty() {
        "0".into()
    } else {
        terms.join(" + ").replace("+ -", "- ")
    }
}

fn roots(r: &[Complex]) -> String {
    if r.is_empty() {
        return "none".into();
    }
    r.iter()
        .map(|z| {
            if z.im == 0.0 {
                format!("{:.5}", z.re)
            } else {
                format!("{:.5}{:+.5}i", z.re, z.im)
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

pub fn run(args: TfArgs) -> Result<()> {
    let (title, models) = match args.derivatives.load()? {
        Some((path, d)) => (
            format!("{}", path.display()),
            SmallDisturbanceModels::assemble(&d),
        ),
        None => {
            let aircraft = args.aircraft.load()?;
            let spec = args.condition.spec(&aircraft)?;
            let point = sixdof::trim::trim(&aircraft, &spec)?;
            let title = format!("{}: {}", aircraft.name, report::condition_text(&point));
            (title, linearize(&aircraft, &point, Axes::Stability).models)
        }
    };
    let model = pick(models, &args.model)?;
    let tfs = transfer_functions(&model)?;
    if args.json {
        return crate::emit_json(&json!({
            "units": "SI",
            "model": model.name,
            "transfer_functions": crate::report::to_json(&tfs),
        }));
    }
    let mut s = format!("transfer functions of the {} model of {title}\n(coefficients of s, highest power first; SI units, radians)\n", model.name);
    if let Some(first) = tfs.first() {
        let _ = writeln!(
            s,
            "\ndenominator {}\npoles {}",
            polynomial(&first.denominator),
            roots(&first.poles)
        );
    }
    for t in &tfs {
        let _ = writeln!(
            s,
            "\n{} ({}/{})\n  numerator {}\n  zeros {}\n  static gain {}",
            t.name,
            t.output_unit,
            t.input_unit,
            polynomial(&t.numerator),
            roots(&t.zeros),
            t.static_gain
                .map_or("none (a free integrator)".into(), |g| format!("{g:.6e}"))
        );
    }
    crate::emit(&s)
}
