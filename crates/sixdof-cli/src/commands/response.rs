//! `sixdof response`: the linear model's response to an input beside the nonlinear
//! simulation of the same input from the same trim, and where they part.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Args;
use serde_json::json;
use sixdof::linearize::{linearize, Axes, Linearization};
use sixdof::lti::LinearModel;
use sixdof::response::{
    compare_responses, linearity_check, AmplitudeSteps, ResponseOptions, TimeSeries,
};
use sixdof::simulate::{Control, Input};

use super::simulate::InputArg;
use crate::args::{time, AircraftArgs, ConditionArgs};
use crate::plot::{self, Line, Panel};
use crate::report;

#[derive(Args, Debug)]
pub struct ResponseArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// The input, CONTROL:SHAPE:ARGS as for simulate (elevator:doublet:1deg:1s:1s); may be
    /// given more than once.
    #[arg(long = "input", required = true, allow_hyphen_values = true, long_help = crate::args::INPUT_HELP)]
    pub inputs: Vec<InputArg>,
    /// Length of the response, e.g. 30s.
    #[arg(long, value_parser = time, default_value = "30s")]
    pub duration: f64,
    /// Time step of both the exact discretization and the nonlinear RK4.
    #[arg(long, value_parser = time, default_value = "0.01s")]
    pub dt: f64,
    /// The linear model: longitudinal, longitudinal_alpha, lateral, lateral_beta or full
    /// (default: longitudinal_alpha for elevator and throttle inputs, lateral_beta for
    /// aileron and rudder, full for inputs on both).
    #[arg(long)]
    pub model: Option<String>,
    /// Also find the input amplitude at which the linear prediction departs from the
    /// nonlinear one by more than 10 percent of the peak.
    #[arg(long)]
    pub linearity: bool,
    /// Draw the linearity check, error against amplitude (FILE.png or FILE.svg).
    #[arg(long)]
    pub linearity_plot: Option<PathBuf>,
    /// Write both responses: time, then linear_STATE and nonlinear_STATE columns (SI).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the responses overlaid, one panel per state (FILE.png or FILE.svg).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print one JSON document (SI units, radians).
    #[arg(long)]
    pub json: bool,
}

/// The model a response uses, by name.
fn model<'a>(lin: &'a Linearization, name: &str) -> Result<&'a LinearModel> {
    let m = &lin.models;
    Ok(match name {
        "longitudinal" => &m.longitudinal,
        "longitudinal_alpha" => &m.longitudinal_alpha,
        "lateral" => &m.lateral,
        "lateral_beta" => &m.lateral_beta,
        "full" => &lin.full,
        other => bail!(
            "--model '{other}' is not one of longitudinal, longitudinal_alpha, lateral, lateral_beta, full"
        ),
    })
}

pub fn run(args: ResponseArgs) -> Result<()> {
    let aircraft = args.aircraft.load()?;
    let spec = args.condition.spec(&aircraft)?;
    let point = sixdof::trim::trim(&aircraft, &spec)?;
    let lin = linearize(&aircraft, &point, Axes::Stability);
    let inputs: Vec<Input> = super::simulate::resolve_inputs(&args.inputs, &aircraft)?;
    let lateral = |c: &Control| matches!(c, Control::Aileron | Control::Rudder);
    // The seed's models have the four controls with a role; any other is in the full one.
    let further = inputs
        .iter()
        .any(|i| matches!(i.control, Control::Other { .. }));
    let mixed = further
        || inputs.iter().any(|i| lateral(&i.control))
            && inputs.iter().any(|i| !lateral(&i.control));
    let name = args.model.clone().unwrap_or_else(|| {
        if mixed {
            "full"
        } else if lateral(&inputs[0].control) {
            "lateral_beta"
        } else {
            "longitudinal_alpha"
        }
        .to_string()
    });
    if mixed && args.model.is_none() {
        if further {
            eprintln!("note: an input moves a control the seed's models do not have: the full model is used");
        } else {
            eprintln!(
                "note: the inputs move both longitudinal and lateral controls: the full model is used"
            );
        }
    }
    let model = model(&lin, &name)?;
    if let Some(input) = inputs
        .iter()
        .find(|i| !model.inputs.iter().any(|u| u == i.control.name()))
    {
        bail!(
            "the {name} model has no {} input: give --model full for inputs on both the \
             longitudinal and the lateral controls",
            input.control.name()
        );
    }
    super::simulate::warn_unstable(&aircraft, &point, args.duration);
    let options = ResponseOptions {
        duration: args.duration,
        dt: args.dt,
    };
    let comparison =
        compare_responses(&aircraft, &point, model, Axes::Stability, &inputs, &options)?;
    let linearity = if args.linearity || args.linearity_plot.is_some() {
        Some(linearity_check(
            &aircraft,
            &point,
            model,
            Axes::Stability,
            &inputs[0],
            &options,
            &AmplitudeSteps::default(),
        )?)
    } else {
        None
    };
    let title = format!("{}: {}", aircraft.name, report::condition_text(&point));
    if let Some(path) = &args.csv {
        write_csv(&comparison.linear, &comparison.nonlinear, path)?;
    }
    if let Some(path) = &args.plot {
        plot::series(
            path,
            &format!("{title}, {name} model"),
            "time (s)",
            &panels(&comparison.linear, &comparison.nonlinear),
        )?;
    }
    if let (Some(path), Some(check)) = (&args.linearity_plot, &linearity) {
        plot::linearity(path, &title, check)?;
    }
    for warning in &comparison.warnings {
        eprintln!("warning: {warning}");
    }
    if args.json {
        return crate::emit_json(&json!({
            "units": "SI",
            "trim": report::trim_json(&aircraft, &point),
            "model": name,
            "inputs": args.inputs.iter().map(|i| i.text.clone()).collect::<Vec<_>>(),
            "differences": report::to_json(&comparison.differences),
            "linearity": report::to_json(&linearity),
            "notes": comparison.notes,
            "warnings": comparison.warnings,
        }));
    }
    let mut s = format!("response of {title}\nlinear {name} model (exact discretization, dt {} s) against the nonlinear simulation (RK4), {} s\n\n", args.dt, args.duration);
    let _ = writeln!(
        s,
        "  {:<8} {:>6} {:>14} {:>10} {:>14} {:>10}",
        "state", "unit", "largest diff", "at s", "peak", "of peak"
    );
    for d in &comparison.differences {
        let _ = writeln!(
            s,
            "  {:<8} {:>6} {:>14.5e} {:>10.2} {:>14.5e} {:>10}",
            d.state,
            d.unit,
            d.largest,
            d.time,
            d.peak,
            d.relative
                .map_or("-".into(), |r| format!("{:.3} %", 100.0 * r))
        );
    }
    if let Some(c) = &linearity {
        s.push('\n');
        let show = |a: f64| {
            if c.unit == "rad" {
                format!("{:.3} deg", a.to_degrees())
            } else {
                format!("{a:.4}")
            }
        };
        match &c.departure {
            Some(d) => {
                let _ = writeln!(
                    s,
                    "linearity: the linear {} prediction departs by more than {:.0} % of the peak at {} {} ({} there{})",
                    d.state,
                    100.0 * c.threshold,
                    c.control,
                    show(d.amplitude),
                    format_args!("{:.1} %", 100.0 * d.error),
                    d.last_within.map_or(String::new(), |a| format!("; within it at {}", show(a)))
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "linearity: within {:.0} % of the peak up to {} {} (the limit of the sweep)",
                    100.0 * c.threshold,
                    c.control,
                    show(c.limit)
                );
            }
        }
        if let Some(stop) = &c.stopped {
            let _ = writeln!(
                s,
                "  the sweep stopped at {}: {}",
                show(stop.amplitude),
                stop.reason
            );
        }
    }
    for note in &comparison.notes {
        let _ = writeln!(s, "note: {note}");
    }
    if let Some(path) = &args.csv {
        let _ = writeln!(s, "wrote {}", path.display());
    }
    crate::emit(&s)
}

/// One panel per state: linear and nonlinear, angles and rates in degrees.
fn panels(linear: &TimeSeries, nonlinear: &TimeSeries) -> Vec<Panel> {
    linear
        .states
        .iter()
        .enumerate()
        .map(|(i, state)| {
            let unit = &linear.units[i];
            let (scale, shown) = match unit.as_str() {
                "rad" => (1f64.to_degrees(), "deg".to_string()),
                "rad/s" => (1f64.to_degrees(), "deg/s".to_string()),
                u => (1.0, u.to_string()),
            };
            let line = |label: &str, ts: &TimeSeries| Line {
                label: label.to_string(),
                points: ts
                    .time
                    .iter()
                    .zip(&ts.values[i])
                    .map(|(t, v)| (*t, v * scale))
                    .collect(),
            };
            Panel {
                y_label: format!("{state} ({shown})"),
                lines: vec![line("linear", linear), line("nonlinear", nonlinear)],
            }
        })
        .collect()
}

fn write_csv(linear: &TimeSeries, nonlinear: &TimeSeries, path: &PathBuf) -> Result<()> {
    let mut text = String::from("time");
    for s in &linear.states {
        let _ = write!(text, ",linear_{s},nonlinear_{s}");
    }
    for u in &linear.inputs {
        let _ = write!(text, ",{u}");
    }
    text.push('\n');
    for k in 0..linear.time.len() {
        let _ = write!(text, "{}", linear.time[k]);
        for i in 0..linear.states.len() {
            let _ = write!(text, ",{},{}", linear.values[i][k], nonlinear.values[i][k]);
        }
        for values in &linear.input_values {
            let _ = write!(text, ",{}", values[k]);
        }
        text.push('\n');
    }
    crate::output::write(path, text)
}
